// Regression against the independent golden computation in tests/data/golden:
// runs formation-cli and compares its CSVs and analysis figures to 1e-9.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kCli = FD_CLI_PATH;
const std::string kData = FD_GOLDEN_DIR;

std::string run(const std::string& args, int* status = nullptr) {
    std::string out;
    FILE* p = popen((kCli + " " + args).c_str(), "r");
    if (!p) return out;
    std::array<char, 4096> buf;
    size_t k;
    while ((k = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), k);
    const int st = pclose(p);
    if (status) *status = st;
    return out;
}

using Table = std::vector<std::vector<std::string>>;
Table readCsv(const std::string& path) {
    std::ifstream in(path);
    Table t;
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line[0] == '#') continue;  // the provenance comment (docs/cli.md)
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        t.push_back(cells);
    }
    return t;
}

double angleDiff(double a, double b) {
    const double d = std::fmod(std::fabs(a - b), 2 * std::numbers::pi);
    return std::min(d, 2 * std::numbers::pi - d);
}

void compareCsv(const std::string& mine, const std::string& gold, bool compareTheta) {
    const Table a = readCsv(mine), b = readCsv(gold);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a[0], b[0]);
    for (size_t r = 1; r < a.size(); ++r) {
        ASSERT_EQ(a[r].size(), 8u) << "row " << r;
        ASSERT_EQ(b[r].size(), 8u) << "row " << r;
        EXPECT_EQ(a[r][0], b[r][0]);
        EXPECT_EQ(a[r][1], b[r][1]);
        for (size_t c = 2; c < 8; ++c) {
            if (c == 4 && !compareTheta) continue;
            if (b[r][c].empty()) {
                EXPECT_TRUE(a[r][c].empty()) << "row " << r << " col " << c;
                continue;
            }
            ASSERT_FALSE(a[r][c].empty()) << "row " << r << " col " << c;
            const double x = std::stod(a[r][c]), y = std::stod(b[r][c]);
            const double d = c == 4 ? angleDiff(x, y) : std::fabs(x - y);
            EXPECT_LE(d, 1e-9) << "row " << r << " (t=" << b[r][0] << ", robot " << b[r][1] << ") col " << b[0][c]
                               << ": " << a[r][c] << " vs golden " << b[r][c];
        }
    }
}

}  // namespace

TEST(Golden, QuantizedTrajectory) {
    const std::string out = ::testing::TempDir() + "golden_q.csv";
    int st = -1;
    run("simulate " + kData + "/v-formation.json --csv " + out, &st);
    ASSERT_EQ(st, 0);
    compareCsv(out, kData + "/v-formation.quantized.csv", true);
}

TEST(Golden, UnquantizedTwin) {
    const std::string out = ::testing::TempDir() + "golden_u.csv";
    int st = -1;
    run("simulate " + kData + "/v-formation.json --unquantized --csv " + out, &st);
    ASSERT_EQ(st, 0);
    compareCsv(out, kData + "/v-formation.unquantized.csv", false);  // heading not meaningful for the twin
}

TEST(Golden, AnalysisFigures) {
    int st = -1;
    const std::string out = run("analyze " + kData + "/v-formation.json", &st);
    ASSERT_EQ(st, 0);
    const auto mine = nlohmann::json::parse(out);
    std::ifstream in(kData + "/v-formation.analysis.json");
    const auto gold = nlohmann::json::parse(in);
    for (auto it = gold.begin(); it != gold.end(); ++it) {
        SCOPED_TRACE(it.key());
        // The golden lemma1_bound is the paper's (13), 2 d-bar_1 ||(I - M)^{-1}||.
        // This program reports (13) as lemma1_paper; its lemma1_bound is the
        // certified Lemma 1 (docs/analysis.md), because (13) is not a bound for
        // every bounded d_1 (docs/paper-notes.md). So (13) is compared with (13).
        const std::string key = it.key() == "lemma1_bound" ? "lemma1_paper" : it.key();
        ASSERT_TRUE(mine.contains(key));
        const auto& a = mine[key];
        const auto& b = it.value();
        // The golden d-bar_1 is the max over 10 N samples of d_1 = [0.02, 0.03 sin(0.05 t)]; this
        // program samples max(10 N, 20 000) (docs/analysis.md, "d-bar_1"), which can only come nearer
        // the sup 0.03. (13) is proportional to d-bar_1: its factor 2 ||(I - M)^{-1}|| is compared.
        if (key == "d1_bar") {
            EXPECT_GE(a.get<double>(), b.get<double>());
            EXPECT_LE(a.get<double>(), 0.03);
            continue;
        }
        if (key == "lemma1_paper") {
            EXPECT_NEAR(a.get<double>() / mine["d1_bar"].get<double>(), b.get<double>() / gold["d1_bar"].get<double>(),
                        1e-9);
            continue;
        }
        if (b.is_boolean())
            EXPECT_EQ(a, b);
        else if (b.is_number())
            EXPECT_NEAR(a.get<double>(), b.get<double>(), 1e-9);
        else if (b.is_array()) {
            ASSERT_EQ(a.size(), b.size());
            const std::string fa = a.flatten().dump(), fb = b.flatten().dump();
            const auto flatA = a.flatten(), flatB = b.flatten();
            for (auto e = flatB.begin(); e != flatB.end(); ++e)
                EXPECT_NEAR(flatA.at(e.key()).get<double>(), e.value().get<double>(), 1e-9) << e.key();
        }
    }
}
