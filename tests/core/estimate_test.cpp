// The estimate of E (19) from below (docs/estimate.md): the sample stream, the
// score against an independent run, reproducibility over threads and shards,
// the histogram, and the violation path.

#include "formation/analysis.h"
#include "formation/error.h"
#include "formation/estimate.h"
#include "formation/history.h"
#include "formation/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace formation {
namespace {

constexpr double kPi = 3.14159265358979323846;

EstimateOptions small(long long samples, int threads = 2) {
    EstimateOptions o;
    o.samples = samples;
    o.seed = 12345;
    o.threads = threads;
    return o;
}

TEST(Estimate, SamplesAreInTheBoxAroundTheFormation) {
    const Scenario sc = paperExample();
    const double r = 0.7;
    for (long long k = 0; k < 200; ++k) {
        const std::vector<RobotPose> s = estimateSampleStart(sc, 9, r, k);
        ASSERT_EQ(s.size(), sc.robots.size());
        EXPECT_EQ(s[0].x, sc.robots[0].x);
        EXPECT_EQ(s[0].y, sc.robots[0].y);
        for (std::size_t i = 0; i < s.size(); ++i) {
            EXPECT_GT(s[i].theta, -kPi);
            EXPECT_LE(s[i].theta, kPi);
            if (i == 0) continue;
            const Vec2 home = Vec2{sc.robots[0].x, sc.robots[0].y} + (sc.formation[i] - sc.formation[0]);
            EXPECT_LE(std::fabs(s[i].x - home.x), r + 1e-12);
            EXPECT_LE(std::fabs(s[i].y - home.y), r + 1e-12);
        }
    }
    // The stream is a function of (seed, index) only.
    EXPECT_EQ(estimateSampleStart(sc, 9, r, 17), estimateSampleStart(sc, 9, r, 17));
    EXPECT_NE(estimateSampleStart(sc, 9, r, 17), estimateSampleStart(sc, 9, r, 18));
    EXPECT_NE(estimateSampleStart(sc, 9, r, 17), estimateSampleStart(sc, 10, r, 17));
}

TEST(Estimate, ScoreIsTheIndexOfAnIndependentRun) {
    const Scenario sc = paperExample();
    int valid = 0, saturated = 0;
    for (long long k = 0; k < 60; ++k) {
        const Scenario s = withStart(sc, estimateSampleStart(sc, 4, 1.5, k));
        FiguresObserver figures(s.formation);
        simulate(s, SimulationOptions{}, {&figures});
        const std::optional<double> score = estimateScore(sc, s.robots);
        EXPECT_EQ(score.has_value(), !figures.figures().saturated) << k;
        if (score) {
            EXPECT_EQ(*score, figures.figures().performanceIndex) << k;
            ++valid;
        } else {
            ++saturated;
        }
    }
    EXPECT_GT(valid, 0);
    EXPECT_GT(saturated, 0);  // spread 1.5 m: sat acts in some samples
}

TEST(Estimate, SameResultForAnyThreadCount) {
    const Scenario sc = paperExample();
    const std::string one = estimateToJson(estimateE(sc, small(600, 1)));
    EXPECT_EQ(one, estimateToJson(estimateE(sc, small(600, 2))));
    EXPECT_EQ(one, estimateToJson(estimateE(sc, small(600, 5))));
}

TEST(Estimate, ShardsMergeIntoTheSingleRun) {
    const Scenario sc = paperExample();
    const std::string whole = estimateToJson(estimateE(sc, small(700)));
    for (int k : {1, 2, 3, 7}) {
        std::vector<EstimateResult> shards;
        std::vector<std::string> names;
        for (int i = k - 1; i >= 0; --i) {  // any order
            EstimateOptions o = small(700, 1 + i % 2);
            o.shardIndex = i;
            o.shardCount = k;
            if (k == 1) {  // a 1/1 shard is the whole run already
                EXPECT_EQ(estimateToJson(estimateE(sc, o)), whole);
                continue;
            }
            shards.push_back(estimateFromJson(estimateToJson(estimateE(sc, o))));  // through the file format
            names.push_back("shard" + std::to_string(i));
        }
        if (k > 1) {
            EXPECT_EQ(estimateToJson(mergeEstimates(shards, small(0, 2), names)), whole) << k;
        }
    }
}

TEST(Estimate, EstimateIsWhatItsStartGives) {
    const Scenario sc = paperExample();
    const EstimateResult r = estimateE(sc, small(500));
    ASSERT_TRUE(r.estimate);
    EXPECT_EQ(r.samples(), 500);
    EXPECT_EQ(r.local.samples, 50);
    const Report again = analyze(withStart(sc, r.start));
    EXPECT_FALSE(again.run.saturated);
    EXPECT_EQ(again.run.performanceIndex, *r.estimate);
    EXPECT_EQ(*r.estimate, std::max(*r.random.max, r.local.max.value_or(0.0)));
    // Nothing valid above the estimate; the bound holds on fig07.
    EXPECT_EQ(r.violations(), 0);
    ASSERT_TRUE(r.theorem1Bound);
    EXPECT_LT(*r.estimate, *r.theorem1Bound);
}

TEST(Estimate, HistogramCountsEveryValidSampleOnce) {
    const Scenario sc = paperExample();
    const EstimateResult r = estimateE(sc, small(800));
    const EstimateHistogram h = estimateHistogram(r);
    ASSERT_FALSE(h.counts.empty());
    ASSERT_LE(h.counts.size(), static_cast<std::size_t>(kEstimateHistogramBins));
    ASSERT_EQ(h.edges.size(), h.counts.size() + 1);
    EXPECT_EQ(std::accumulate(h.counts.begin(), h.counts.end(), 0LL), r.valid());
    EXPECT_EQ(std::accumulate(h.localCounts.begin(), h.localCounts.end(), 0LL), r.local.valid);
    EXPECT_EQ(h.edges.front(), 0.0);
    EXPECT_GT(h.edges.back(), *r.estimate);  // the last bin holds the maximum
    EXPECT_LE(h.edges[h.edges.size() - 2], *r.estimate);
    EXPECT_GT(h.counts.back(), 0);
    EXPECT_EQ(r.valid() + r.random.saturated + r.local.saturated + r.random.failed + r.local.failed, r.samples());
}

TEST(Estimate, ABoundBelowTheIndexIsReportedAsAViolation) {
    const Scenario sc = paperExample();
    EstimateOptions o = small(300);
    o.bound = 0.01;  // far below fig07's own index 0.0747
    const EstimateResult r = estimateE(sc, o);
    ASSERT_TRUE(r.estimate);
    EXPECT_EQ(r.violations(), r.valid());
    EXPECT_GT(r.violations(), 0);
    const std::string json = estimateToJson(r);
    EXPECT_NE(json.find("\"violation\": true"), std::string::npos);
    EXPECT_NE(json.find("\"bound_source\": \"--bound\""), std::string::npos);
    EXPECT_EQ(*estimateScore(sc, r.start), *r.estimate);  // the start is kept
    const std::string plain = estimateToJson(estimateE(sc, small(300)));
    EXPECT_NE(plain.find("\"violation\": false"), std::string::npos);
}

TEST(Estimate, MergeRefusesShardsThatDoNotFit) {
    const Scenario sc = paperExample();
    auto shard = [&](int i, int k, std::uint64_t seed) {
        EstimateOptions o = small(200);
        o.seed = seed;
        o.shardIndex = i;
        o.shardCount = k;
        return estimateFromJson(estimateToJson(estimateE(sc, o)));
    };
    EXPECT_THROW(mergeEstimates({shard(0, 2, 1)}, small(0), {"a"}), InputError);  // missing 2/2
    EXPECT_THROW(mergeEstimates({shard(0, 2, 1), shard(0, 2, 1)}, small(0), {"a", "b"}), InputError);  // twice
    EXPECT_THROW(mergeEstimates({shard(0, 2, 1), shard(1, 2, 2)}, small(0), {"a", "b"}), InputError);  // seeds
    EXPECT_THROW(estimateFromJson(estimateToJson(estimateE(sc, small(50)))), InputError);  // not a shard
    EXPECT_THROW(estimateFromJson("{"), InputError);
    std::vector<EstimateResult> forged{shard(0, 2, 1), shard(1, 2, 1)};
    forged[1].top[0].score += 1e-9;  // a score its sample does not give
    EXPECT_THROW(mergeEstimates(forged, small(0), {"a", "b"}), InputError);
    EstimateOptions bad = small(10);
    bad.shardIndex = 0;
    bad.shardCount = 10;  // more shards than the 9 random samples
    EXPECT_THROW(estimateE(sc, bad), InputError);
}

TEST(Estimate, CancelStopsTheRun) {
    const Scenario sc = paperExample();
    std::atomic<bool> cancel{true};
    EstimateOptions o = small(100000);
    o.cancel = &cancel;
    EXPECT_THROW(estimateE(sc, o), Cancelled);
}

}  // namespace
}  // namespace formation
