// AtomicFile: the target appears only at commit, with the bytes written and
// the usual mode; nothing else is ever visible in the directory with an
// unnamed temporary file; the named fallback is removed by discard(), by the
// destructor and by removeUncommittedFiles(); a failed commit keeps the
// previous file.

#include "formation/atomic_file.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <sys/stat.h>

namespace fs = std::filesystem;
using formation::AtomicFile;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("fd-atomic-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::set<std::string> names(const fs::path& d) {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(d)) out.insert(e.path().filename().string());
    return out;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct NamedFallback {  // FD_ATOMIC_FILE_NAMED=1 for one test
    NamedFallback() { ::setenv("FD_ATOMIC_FILE_NAMED", "1", 1); }
    ~NamedFallback() { ::unsetenv("FD_ATOMIC_FILE_NAMED"); }
};

}  // namespace

TEST(AtomicFile, UnnamedFileIsInvisibleUntilCommit) {
    const fs::path d = freshDir("unnamed");
    std::ofstream(d / "out.csv") << "previous\n";
    AtomicFile f((d / "out.csv").string());
    ASSERT_TRUE(f.ok()) << f.error();
    if (!f.unnamed()) GTEST_SKIP() << "no O_TMPFILE on " << d << ": the named fallback is tested below";
    {
        std::ofstream out(f.writePath(), std::ios::binary | std::ios::trunc);
        out << "a,b\n1,2\n";
    }
    EXPECT_EQ(names(d), std::set<std::string>{"out.csv"});
    EXPECT_EQ(slurp(d / "out.csv"), "previous\n");
    EXPECT_EQ(f.commit(), "");
    EXPECT_EQ(names(d), std::set<std::string>{"out.csv"});
    EXPECT_EQ(slurp(d / "out.csv"), "a,b\n1,2\n");
    fs::remove_all(d);
}

TEST(AtomicFile, CommitGivesTheUsualMode) {
    const fs::path d = freshDir("mode");
    const mode_t old = ::umask(022);
    for (const bool named : {false, true}) {
        if (named) ::setenv("FD_ATOMIC_FILE_NAMED", "1", 1);
        const fs::path target = d / (named ? "named.json" : "unnamed.json");
        EXPECT_EQ(formation::writeFileAtomically(target.string(), "{}\n"), "");
        struct stat st {};
        ASSERT_EQ(::stat(target.c_str(), &st), 0);
        EXPECT_EQ(st.st_mode & 0777, 0644u) << target;
        EXPECT_EQ(slurp(target), "{}\n");
    }
    ::unsetenv("FD_ATOMIC_FILE_NAMED");
    ::umask(old);
    EXPECT_EQ(names(d), (std::set<std::string>{"named.json", "unnamed.json"}));
    fs::remove_all(d);
}

TEST(AtomicFile, DiscardKeepsThePreviousFile) {
    const fs::path d = freshDir("discard");
    std::ofstream(d / "out.h5") << "previous\n";
    for (const bool named : {false, true}) {
        if (named) ::setenv("FD_ATOMIC_FILE_NAMED", "1", 1);
        {
            AtomicFile f((d / "out.h5").string());
            ASSERT_TRUE(f.ok()) << f.error();
            EXPECT_TRUE(f.write("new bytes"));
        }  // not committed
        EXPECT_EQ(names(d), std::set<std::string>{"out.h5"});
        EXPECT_EQ(slurp(d / "out.h5"), "previous\n");
    }
    ::unsetenv("FD_ATOMIC_FILE_NAMED");
    fs::remove_all(d);
}

TEST(AtomicFile, NamedFallbackIsRemovedByTheSignalPath) {
    const fs::path d = freshDir("named");
    NamedFallback named;
    AtomicFile f((d / "run.csv").string());
    ASSERT_TRUE(f.ok()) << f.error();
    EXPECT_FALSE(f.unnamed());
    const std::string tmp = fs::path(f.writePath()).filename().string();
    EXPECT_EQ(tmp.rfind("run.csv.partial-", 0), 0u) << tmp;
    EXPECT_EQ(names(d), std::set<std::string>{tmp});
    formation::removeUncommittedFiles();  // what the SIGINT/SIGTERM handler does
    EXPECT_TRUE(names(d).empty());
    fs::remove_all(d);
}

TEST(AtomicFile, FailuresSayWhyAndLeaveNothing) {
    const fs::path d = freshDir("fail");
    AtomicFile missing((d / "no-such-dir" / "out.csv").string());
    EXPECT_FALSE(missing.ok());
    EXPECT_NE(missing.error().find("no-such-dir"), std::string::npos) << missing.error();
    EXPECT_NE(missing.commit(), "");
    // A directory in the target's place: the commit fails and the directory stays.
    fs::create_directories(d / "taken" / "inside");
    for (const bool named : {false, true}) {
        if (named) ::setenv("FD_ATOMIC_FILE_NAMED", "1", 1);
        AtomicFile f((d / "taken").string());
        ASSERT_TRUE(f.ok()) << f.error();
        EXPECT_TRUE(f.write("x"));
        const std::string why = f.commit();
        EXPECT_NE(why.find("cannot replace the file"), std::string::npos) << why;
        EXPECT_EQ(names(d), std::set<std::string>{"taken"});
        EXPECT_TRUE(fs::is_directory(d / "taken" / "inside"));
    }
    ::unsetenv("FD_ATOMIC_FILE_NAMED");
    fs::remove_all(d);
}
