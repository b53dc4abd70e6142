// The trajectory CSV reads back bit for bit: every number is parsed with
// std::from_chars and compared with == to what the run computed (History).
#include "formation/csv_writer.h"
#include "formation/generate.h"
#include "formation/history.h"
#include "formation/simulator.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

using namespace formation;

namespace {

struct Row {
    int t = 0, robot = 0;
    double x = 0, y = 0, theta = 0, u1 = 0, u2 = 0;
    int u3 = 0;
    bool inputs = false;
};

double number(const std::string& s) {
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    EXPECT_TRUE(r.ec == std::errc() && r.ptr == s.data() + s.size()) << "'" << s << "'";
    return v;
}

std::vector<Row> parse(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "t,robot,x,y,theta,u1,u2,u3");
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::size_t a = 0;
        for (std::size_t b; (b = line.find(',', a)) != std::string::npos; a = b + 1) f.push_back(line.substr(a, b - a));
        f.push_back(line.substr(a));
        EXPECT_EQ(f.size(), 8u) << line;
        if (f.size() != 8) break;
        Row r;
        r.t = static_cast<int>(number(f[0]));
        r.robot = static_cast<int>(number(f[1]));
        r.x = number(f[2]);
        r.y = number(f[3]);
        r.theta = number(f[4]);
        r.inputs = !f[5].empty();
        if (r.inputs) {
            r.u1 = number(f[5]);
            r.u2 = number(f[6]);
            r.u3 = static_cast<int>(number(f[7]));
        } else {
            EXPECT_TRUE(f[6].empty() && f[7].empty()) << line;
        }
        rows.push_back(r);
    }
    return rows;
}

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }  // also -0.0 vs 0.0

Scenario generated(int n, unsigned seed, bool avoidance) {
    GenerateOptions g;
    g.robots = n;
    g.seed = seed;
    Scenario sc = generateScenario(g);
    sc.avoidance.enabled = avoidance;
    sc.steps = 300;
    return sc;
}

}  // namespace

TEST(CsvWriter, QuantizedRunReadsBackBitIdentical) {
    for (const auto& [n, avoid] : {std::pair{5, false}, std::pair{200, true}, std::pair{1500, false}}) {
        Scenario sc = generated(n, 11u + static_cast<unsigned>(n), avoid);
        if (n > 1000) sc.steps = 60;
        std::ostringstream out;
        CsvWriter csv(out, false);
        History h;
        simulate(sc, {}, {&csv, &h});
        const std::vector<Row> rows = parse(out.str());
        ASSERT_EQ(rows.size(), static_cast<std::size_t>(sc.steps + 1) * n);
        std::size_t k = 0;
        for (int t = 0; t <= sc.steps; ++t)
            for (int i = 0; i < n; ++i, ++k) {
                const Row& r = rows[k];
                ASSERT_EQ(r.t, t);
                ASSERT_EQ(r.robot, i + 1);
                ASSERT_TRUE(same(r.x, h.x(t, i)) && same(r.y, h.y(t, i)) && same(r.theta, h.theta(t, i)))
                    << "t=" << t << " i=" << i;
                ASSERT_EQ(r.inputs, t < sc.steps);
                if (!r.inputs) continue;
                const Input u = h.input(t, i);
                ASSERT_TRUE(same(r.u1, u.u1) && same(r.u2, u.u2)) << "t=" << t << " i=" << i;
                ASSERT_EQ(r.u3, u.u3);
            }
    }
}

TEST(CsvWriter, TwinReadsBackBitIdentical) {
    const Scenario sc = generated(300, 5u, false);
    std::ostringstream out;
    CsvWriter csv(out, true);
    History h;
    simulate(sc, {}, {&csv, &h});
    const std::vector<Row> rows = parse(out.str());
    const int n = sc.robotCount();
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(sc.steps + 1) * n);
    std::size_t k = 0;
    for (int t = 0; t <= sc.steps; ++t)
        for (int i = 0; i < n; ++i, ++k) {
            const Row& r = rows[k];
            const Vec2 p = h.twinPosition(t, i);
            ASSERT_TRUE(same(r.x, p.x) && same(r.y, p.y) && same(r.theta, sc.robots[i].theta)) << t << " " << i;
            if (t == sc.steps) continue;
            const Vec2 v = h.twinVelocity(t, i);
            ASSERT_TRUE(same(r.u1, std::hypot(v.x, v.y)) && same(r.u2, 0.0)) << t << " " << i;
            ASSERT_EQ(r.u3, 0);
        }
}

// Values a run rarely produces: signed zeros, subnormals, extremes, and many
// distinct values of one column (the per-column caches must not mix them up).
TEST(CsvWriter, ExtremeValuesReadBackBitIdentical) {
    const double special[] = {0.0,
                              -0.0,
                              5e-324,
                              -2.2250738585072014e-308,
                              1.7976931348623157e308,
                              0.1,
                              1.0 / 3.0,
                              -123456789.125,
                              1e-7,
                              1e21,
                              0.7853981633974483,
                              9007199254740993.0};
    const int n = 64;
    LoopState s{std::vector<RobotPose>(n)};
    StepInputs in;
    in.resize(n);
    std::ostringstream out;
    CsvWriter csv(out, false);
    const int steps = 40;
    std::vector<double> want;
    auto value = [&](int t, int i, int c) {
        const int k = t * 7 + i * 3 + c;
        return k % 5 == 0 ? special[(k / 5) % 12] : std::ldexp(1.0 + k * 1e-3, (k % 61) - 30) * (k % 2 ? -1 : 1);
    };
    for (int t = 0; t <= steps; ++t) {
        for (int i = 0; i < n; ++i) {
            s.x[i] = value(t, i, 0);
            s.y[i] = value(t, i, 1);
            s.theta[i] = t % 3 ? special[i % 12] : value(t, i, 2);  // repeats, then changes
            in.u1[i] = value(t, i, 3);
            in.u2[i] = (t + i) % 2 ? 0.0 : -0.0;
            in.u3[i] = static_cast<std::int8_t>((t + i) % 2);
        }
        Frame f;
        f.t = t;
        f.steps = steps;
        f.state = &s;
        f.inputs = t < steps ? &in : nullptr;
        csv.onFrame(f);
        for (int i = 0; i < n; ++i)
            want.insert(want.end(), {s.x[i], s.y[i], s.theta[i], in.u1[i], in.u2[i], static_cast<double>(in.u3[i])});
    }
    const std::vector<Row> rows = parse(out.str());
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(steps + 1) * n);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const Row& r = rows[k];
        const double* w = &want[6 * k];
        ASSERT_TRUE(same(r.x, w[0]) && same(r.y, w[1]) && same(r.theta, w[2])) << "row " << k;
        if (!r.inputs) continue;
        ASSERT_TRUE(same(r.u1, w[3]) && same(r.u2, w[4])) << "row " << k;
        ASSERT_EQ(r.u3, static_cast<int>(w[5]));
    }
}

// The same writer for a second run writes a second header and the rows again.
TEST(CsvWriter, SecondRunOnOneWriter) {
    Scenario sc = generated(7, 3u, false);
    sc.steps = 4;
    std::ostringstream out, once;
    {
        CsvWriter a(once, false);
        simulate(sc, {}, {&a});
    }
    CsvWriter b(out, false);
    simulate(sc, {}, {&b});
    simulate(sc, {}, {&b});
    EXPECT_EQ(out.str(), once.str() + once.str());
}
