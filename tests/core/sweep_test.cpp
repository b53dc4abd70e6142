// Sweeps (formation/sweep.h): every point is analyze() of the scenario with the
// value written in, the output does not depend on the threads, shards merge
// to the whole sweep, and `best` follows its rule.

#include "formation/error.h"
#include "formation/sweep.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace formation;

namespace {

SweepAxis axis(const char* key, std::vector<double> values) { return {findSweepParameter(key), std::move(values)}; }

}  // namespace

TEST(SweepRange, EndsExactAndEvenlySpaced) {
    const auto lin = sweepRange(0.01, 0.2, 5, false);
    ASSERT_EQ(lin.size(), 5u);
    EXPECT_EQ(lin.front(), 0.01);
    EXPECT_EQ(lin.back(), 0.2);
    EXPECT_DOUBLE_EQ(lin[2], 0.105);
    const auto lg = sweepRange(0.001, 0.1, 3, true);
    EXPECT_EQ(lg.front(), 0.001);
    EXPECT_DOUBLE_EQ(lg[1], 0.01);
    EXPECT_EQ(lg.back(), 0.1);
    EXPECT_EQ(sweepRange(0.3, 0.9, 1, false), std::vector<double>{0.3});
    EXPECT_THROW(sweepRange(0.0, 1.0, 3, true), InputError);
    EXPECT_THROW(sweepRange(0.1, 1.0, 0, false), InputError);
}

TEST(SweepParameters, EveryKeyAndItsLimits) {
    for (const char* key : {"kappa", "k", "vbar", "step", "kappa_phi", "radius", "rotation_divisions"})
        EXPECT_NE(findSweepParameter(key), nullptr) << key;
    EXPECT_EQ(findSweepParameter("gain"), nullptr);
    const SweepParameter& kappa = *findSweepParameter("kappa");
    EXPECT_TRUE(checkSweepValue(kappa, 0.05).empty());
    EXPECT_FALSE(checkSweepValue(kappa, -1.0).empty());
    EXPECT_FALSE(checkSweepValue(kappa, 0.0).empty());
    const SweepParameter& m = *findSweepParameter("rotation_divisions");
    EXPECT_TRUE(checkSweepValue(m, 8).empty());
    EXPECT_FALSE(checkSweepValue(m, 3).empty());
    EXPECT_FALSE(checkSweepValue(m, 4.5).empty());
    EXPECT_THROW(sweep(paperExample(), {axis("kappa", {0.05, -0.1})}), InputError);
}

TEST(Sweep, EveryPointIsAnalyzeWithTheValueWrittenIn) {
    const Scenario sc = paperExample();
    const std::vector<std::pair<const char*, std::vector<double>>> cases{
        {"kappa", {0.01, 0.2}}, {"vbar", {0.1, 0.3}}, {"step", {0.02, 0.1}}, {"rotation_divisions", {2, 8}}};
    for (const auto& [key, values] : cases) {
        const SweepResult r = sweep(sc, {axis(key, values)});
        ASSERT_EQ(r.points.size(), values.size());
        for (std::size_t k = 0; k < values.size(); ++k) {
            Scenario changed = sc;
            findSweepParameter(key)->set(changed, values[k]);
            EXPECT_EQ(reportToJson(r.points[k].report), reportToJson(analyze(changed))) << key << " " << values[k];
        }
    }
}

TEST(Sweep, TwoAxesLastVariesFastestAndThreadsDoNotMatter) {
    const Scenario sc = paperExample();
    const std::vector<SweepAxis> axes{axis("kappa", {0.02, 0.05, 0.1}), axis("step", {0.03, 0.05})};
    SweepOptions one;
    one.threads = 1;
    SweepOptions two;
    two.threads = 2;
    const SweepResult a = sweep(sc, axes, one), b = sweep(sc, axes, two);
    ASSERT_EQ(a.points.size(), 6u);
    EXPECT_EQ(a.points[1].values, (std::vector<double>{0.02, 0.05}));
    EXPECT_EQ(a.points[2].values, (std::vector<double>{0.05, 0.03}));
    EXPECT_EQ(sweepToJson(a), sweepToJson(b));
    EXPECT_EQ(sweepToCsv(a), sweepToCsv(b));
}

TEST(Sweep, BestIsTheSmallestGuaranteedBoundThatSettlesInTime) {
    const Scenario sc = paperExample();  // the bound grows with kappa; settling falls
    const std::vector<SweepAxis> axes{axis("kappa", {0.0001, 0.05, 0.2, 0.95})};
    SweepOptions o;
    const SweepResult all = sweep(sc, axes, o);
    ASSERT_TRUE(all.best);
    EXPECT_EQ(all.points[*all.best].values[0], 0.0001);
    // Worst-case settling: 0.0001 in 59911 steps, 0.05 in 116 (its rate: 90), 0.2 in 27, 0.95 in 7.
    o.maxSettling = 120;
    const SweepResult fast = sweep(sc, axes, o);
    ASSERT_TRUE(fast.best);
    EXPECT_EQ(fast.points[*fast.best].values[0], 0.05);
    o.maxSettling = 100;  // 0.05 meets it at its rate (90) only: not in the worst case
    const SweepResult rate = sweep(sc, axes, o);
    EXPECT_FALSE(rate.best);
    // 0.2 and 0.95 settle within 30 steps, but sat acts from t = 0 there: no guaranteed point.
    o.maxSettling = 30;
    const SweepResult sat = sweep(sc, axes, o);
    EXPECT_FALSE(sat.best);
    const auto js = nlohmann::json::parse(sweepToJson(sat));
    EXPECT_TRUE(js["best"].is_null());
    EXPECT_NE(js["best_note"].get<std::string>().find("guaranteed"), std::string::npos);
    o.maxSettling = 1;
    EXPECT_FALSE(sweep(sc, axes, o).best);
    const auto j = nlohmann::json::parse(sweepToJson(fast));
    EXPECT_EQ(j["best"]["values"]["kappa"], 0.05);
    EXPECT_EQ(j["best"]["by"], "theorem1_bound");
    EXPECT_EQ(j["best"]["among"], "theorem1_guaranteed");
    EXPECT_EQ(j["points"][1]["rate_steps"], 90);
    EXPECT_EQ(j["points"][1]["settling_steps"], 116);
    // Without a run sat is not checked: nothing is guaranteed, so there is no best.
    o.run = false;
    o.maxSettling.reset();
    EXPECT_FALSE(sweep(sc, axes, o).best);
    // (C2) fails at kappa = 1.5 (kappa_max = 1): never best even when its bound were smaller.
    const SweepResult c2 = sweep(sc, {axis("kappa", {1.5})}, o);
    EXPECT_FALSE(c2.best);
}

TEST(Sweep, ShardsMergeToTheWholeSweep) {
    const Scenario sc = paperExample();
    const std::vector<SweepAxis> axes{axis("kappa", {0.02, 0.05, 0.1, 0.2, 0.4})};
    SweepOptions o;
    o.run = false;
    const std::string whole = sweepToJson(sweep(sc, axes, o));
    std::vector<std::pair<std::string, std::string>> shards;
    for (int i = 2; i >= 0; --i) {  // any order
        o.shardIndex = i;
        o.shardCount = 3;
        shards.emplace_back("shard" + std::to_string(i), sweepToJson(sweep(sc, axes, o)));
    }
    EXPECT_EQ(mergeSweepShards(shards), whole);
    shards.pop_back();
    EXPECT_THROW(mergeSweepShards(shards), InputError);  // a shard missing
    shards.push_back(shards.front());
    EXPECT_THROW(mergeSweepShards(shards), InputError);  // a shard twice
}

TEST(Sweep, CancelStops) {
    std::atomic<bool> cancel{true};
    SweepOptions o;
    o.cancel = &cancel;
    EXPECT_THROW(sweep(paperExample(), {axis("kappa", {0.02, 0.05})}, o), Cancelled);
}
