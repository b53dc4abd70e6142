// H5Writer replaces its file only on commit(): a run that fails midway (here
// cancelled after some frames) leaves the previous file and no temporary file.
#include "formation/error.h"
#include "formation/h5_writer.h"
#include "formation/scenario.h"
#include "formation/simulator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace formation;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

fs::path freshDir(const char* name) {
    const fs::path d = fs::path(::testing::TempDir()) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

struct CancelAt : SimulationObserver {
    int at;
    std::atomic<bool>* flag;
    void onFrame(const Frame& f) override {
        if (f.t == at) flag->store(true);
    }
};

}  // namespace

TEST(H5Writer, FailedRunLeavesThePreviousFile) {
    const fs::path dir = freshDir("h5_cancel");
    const fs::path out = dir / "run.h5";
    std::ofstream(out) << "previous";
    std::atomic<bool> cancel{false};
    CancelAt stop;
    stop.at = 20;
    stop.flag = &cancel;
    SimulationOptions o;
    o.cancel = &cancel;
    {
        H5Writer h5(out.string(), "{}");
        EXPECT_THROW(simulate(paperExample(), o, {&h5, &stop}), Cancelled);
    }
    EXPECT_EQ(slurp(out), "previous");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);  // no temporary file
}

TEST(H5Writer, CommitReplacesTheFile) {
    const fs::path dir = freshDir("h5_commit");
    const fs::path out = dir / "run.h5";
    std::ofstream(out) << "previous";
    Scenario sc = paperExample();
    sc.steps = 10;
    {
        H5Writer h5(out.string(), "{}");
        simulate(sc, {}, {&h5});
        EXPECT_EQ(slurp(out), "previous");  // not before commit()
        h5.commit("{}");
    }
    EXPECT_EQ(slurp(out).substr(0, 8), "\x89HDF\r\n\x1a\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

TEST(H5Writer, UnwritablePathNamesTheFile) {
    const std::string bad = (freshDir("h5_bad") / "missing" / "run.h5").string();
    try {
        H5Writer h5(bad, "{}");
        FAIL() << "no error";
    } catch (const OutputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(bad + ": ", 0), 0u) << e.what();
    }
}
