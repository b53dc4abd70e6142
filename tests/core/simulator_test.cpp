// The simulation loop: the unquantized twin against (16)-(17), frames and faults.
#include "formation/error.h"
#include "formation/history.h"
#include "formation/simulator.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace formation;

TEST(Simulator, UnquantizedTwinFollowsEq16And17) {
    Scenario sc = paperExample();
    sc.edges.push_back({0, 3});  // a follower with two neighbours, so the 1/|N_i| average matters
    sc.controller.vbar = 100.0;  // (16)-(17) assume sat never acts
    sc.steps = 60;
    History h;
    simulate(sc, {}, {&h});
    ASSERT_TRUE(h.hasTwin());
    const Topology topo = Topology::fromEdges(sc.robotCount(), sc.edges);
    const int n = sc.robotCount();
    // Direct recursion with x(-1) = x(0) (y_j(0) = 0).
    std::vector<Vec2> prev(n), cur(n);
    for (int i = 0; i < n; ++i) prev[i] = cur[i] = {sc.robots[i].x, sc.robots[i].y};
    const double kappa = sc.controller.kappa;
    for (int t = 0; t < sc.steps; ++t) {
        std::vector<Vec2> next(n);
        next[0] = cur[0] + Vec2{0.02, 0.03 * std::sin(0.05 * t)};  // (16)
        for (int i = 1; i < n; ++i) {  // (17)
            Vec2 acc;
            for (int j : topo.in(i)) {
                const Vec2 r = sc.formation[i] - sc.formation[j];
                acc += (cur[j] - prev[j]) - kappa * (cur[i] - cur[j] - r);
            }
            next[i] = cur[i] + (1.0 / topo.degree(i)) * acc;
        }
        prev = cur;
        cur = next;
        for (int i = 0; i < n; ++i) {
            EXPECT_NEAR(h.twinPosition(t + 1, i).x, cur[i].x, 1e-12) << "t=" << t + 1 << " i=" << i;
            EXPECT_NEAR(h.twinPosition(t + 1, i).y, cur[i].y, 1e-12) << "t=" << t + 1 << " i=" << i;
        }
    }
}

TEST(Simulator, FramesCoverZeroToN) {
    Scenario sc = paperExample();
    sc.steps = 7;
    struct Counter : SimulationObserver {
        std::vector<int> ts;
        int withInputs = 0;
        void onFrame(const Frame& f) override {
            ts.push_back(f.t);
            withInputs += f.inputs != nullptr;
        }
    } c;
    simulate(sc, {}, {&c});
    EXPECT_EQ(c.ts, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(c.withInputs, 7);
    SimulationOptions o;
    o.steps = 3;
    c.ts.clear();
    simulate(sc, o, {&c});
    EXPECT_EQ(c.ts.size(), 4u);
}

TEST(Simulator, QuantizedInputsTakeDiscreteValues) {
    History h;
    simulate(paperExample(), {}, {&h});
    for (int t = 0; t < h.steps(); ++t)
        for (int i = 0; i < h.robotCount(); ++i) {
            const Input u = h.input(t, i);
            const double k = u.u1 / 0.05;
            EXPECT_NEAR(k, std::round(k), 1e-9);
            EXPECT_TRUE(u.u2 == 0.0 || u.u2 == kPi / 4);
            EXPECT_TRUE(u.u3 == 0 || u.u3 == 1);
            // x(t+1) - x(t) = g(theta(t), u(t)) (1)
            const Vec2 g = displacement(h.theta(t, i), u);
            EXPECT_NEAR(h.x(t + 1, i) - h.x(t, i), g.x, 1e-12);
            EXPECT_NEAR(h.y(t + 1, i) - h.y(t, i), g.y, 1e-12);
        }
}

TEST(Simulator, CancelStops) {
    std::atomic<bool> cancel{true};
    SimulationOptions o;
    o.cancel = &cancel;
    EXPECT_THROW(simulate(paperExample(), o, {}), Cancelled);
}

TEST(CsvWriter, HeaderRowsAndEmptyLastInputs) {
    Scenario sc = paperExample();
    sc.steps = 2;
    std::ostringstream out;
    CsvWriter w(out, false);
    simulate(sc, {}, {&w});
    std::istringstream in(out.str());
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(in, line)) lines.push_back(line);
    ASSERT_EQ(lines.size(), 1u + 3 * 5);
    EXPECT_EQ(lines[0], "t,robot,x,y,theta,u1,u2,u3");
    EXPECT_EQ(lines[1].substr(0, 4), "0,1,");
    EXPECT_EQ(lines.back().substr(0, 4), "2,5,");
    EXPECT_EQ(lines.back().substr(lines.back().size() - 3), ",,,");
}

TEST(ClosestPair, GridEqualsBruteForce) {
    std::vector<double> x, y;
    unsigned s = 12345;
    auto rnd = [&] {
        s = s * 1103515245u + 12345u;
        return (s >> 8) / 16777216.0;
    };
    for (int i = 0; i < 500; ++i) {
        x.push_back(rnd() * 30);
        y.push_back(rnd() * 10);
    }
    double brute = 1e9;
    for (int i = 0; i < 500; ++i)
        for (int j = i + 1; j < 500; ++j) brute = std::min(brute, std::hypot(x[i] - x[j], y[i] - y[j]));
    EXPECT_DOUBLE_EQ(closestPair(x.data(), y.data(), 500), brute);
    x.resize(2);
    y.resize(2);
    EXPECT_DOUBLE_EQ(closestPair(x.data(), y.data(), 2), std::hypot(x[0] - x[1], y[0] - y[1]));
}

// The twin's u1 = ||v||_2 is computed only when an observer reads it; nothing
// else of the run changes (compared with ==).
TEST(Simulator, TwinNormsOnlyWhenAsked) {
    Scenario sc = paperExample();
    sc.steps = 80;
    struct Probe : SimulationObserver {
        bool norms;
        explicit Probe(bool n) : norms(n) {}
        std::vector<double> seen;  // twin x, y, vx, vy, u1 at every t < N
        void onFrame(const Frame& f) override {
            if (!f.twinInputs) return;
            for (int i = 0; i < f.twin->size(); ++i)
                seen.insert(seen.end(), {f.twin->x[i], f.twin->y[i], f.twinInputs->vx[i], f.twinInputs->vy[i],
                                         f.twinInputs->u1[i]});
        }
        bool needsTwinNorms() const override { return norms; }
    };
    Probe with(true), without(false);
    simulate(sc, {}, {&with});
    simulate(sc, {}, {&without});
    ASSERT_EQ(with.seen.size(), without.seen.size());
    for (std::size_t k = 0; k < with.seen.size(); k += 5) {
        for (std::size_t c = 0; c < 4; ++c) ASSERT_EQ(with.seen[k + c], without.seen[k + c]) << k;
        EXPECT_EQ(with.seen[k + 4], std::hypot(with.seen[k + 2], with.seen[k + 3])) << k;
        EXPECT_TRUE(std::isnan(without.seen[k + 4])) << k;
    }
}
