#include "formation/estimate.h"

#include "formation/analysis.h"
#include "formation/error.h"
#include "formation/expression.h"
#include "formation/scenario_io.h"
#include "formation/simulator.h"
#include "parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace formation {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The engine of one sample (tag 0, a = sample index) or one local-search
/// chain (tag 1, a = chain): std::mt19937_64 seeded from std::seed_seq of
/// the 32-bit halves of (tag, seed, a). Both are fully specified by the C++
/// standard, so the stream is the same on every platform.
std::mt19937_64 engine(std::uint32_t tag, std::uint64_t seed, std::uint64_t a) {
    std::seed_seq seq{tag, static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(a >> 32)};
    return std::mt19937_64(seq);
}

/// The top 53 bits of a draw as an integer in [0, 2^53).
double bits53(std::uint64_t r) { return static_cast<double>(r >> 11); }
/// Uniform in [-1, 1] (both ends included).
double symmetric(std::uint64_t r) { return 2.0 * bits53(r) / 9007199254740991.0 - 1.0; }
/// Uniform in (-pi, pi].
double heading(std::uint64_t r) { return kPi - 2.0 * kPi * (bits53(r) / 9007199254740992.0); }

double wrap(double theta) {
    if (theta > kPi) return theta - 2.0 * kPi;
    if (theta <= -kPi) return theta + 2.0 * kPi;
    return theta;
}

/// A start as offsets from the desired formation around x_1(0): offset[i]
/// (zero for the leader) and every heading.
struct StartPoint {
    std::vector<Vec2> offset;
    std::vector<double> theta;
};

StartPoint samplePoint(int n, std::uint64_t seed, double spread, long long index) {
    std::mt19937_64 g = engine(0, seed, static_cast<std::uint64_t>(index));
    StartPoint p;
    p.offset.assign(static_cast<std::size_t>(n), Vec2{});
    p.theta.assign(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i) {
        if (i > 0) {
            p.offset[i].x = spread * symmetric(g());
            p.offset[i].y = spread * symmetric(g());
        }
        p.theta[i] = heading(g());
    }
    return p;
}

std::vector<RobotPose> startOf(const Scenario& sc, const StartPoint& p) {
    const int n = sc.robotCount();
    std::vector<RobotPose> robots(static_cast<std::size_t>(n));
    const RobotPose leader = sc.robots[0];
    const Vec2 p1 = sc.formation[0];
    for (int i = 0; i < n; ++i) {
        robots[i].x = i == 0 ? leader.x : leader.x + (sc.formation[i].x - p1.x) + p.offset[i].x;
        robots[i].y = i == 0 ? leader.y : leader.y + (sc.formation[i].y - p1.y) + p.offset[i].y;
        robots[i].theta = p.theta[i];
    }
    return robots;
}

enum class Outcome { Valid, Saturated, Failed };

/// Keeps max_tau ||x(tau) - x*(tau)||_inf like FiguresObserver and stops the
/// run (through its cancel flag) at the first t where sat acted.
class ScoreObserver : public SimulationObserver {
public:
    bool needsTwinNorms() const override { return false; }  ///< reads positions and sat only
    void onFrame(const Frame& f) override {
        const LoopState& s = *f.state;
        const LoopState& w = *f.twin;
        const int n = s.size();
        if (f.t == 0) score = 0.0;
        double dev = 0.0;
        for (int i = 0; i < n; ++i) dev = std::max({dev, std::fabs(s.x[i] - w.x[i]), std::fabs(s.y[i] - w.y[i])});
        if (dev > score) score = dev;
        for (const StepInputs* in : {f.inputs, f.twinInputs})
            if (in && std::any_of(in->sat.begin(), in->sat.end(), [](std::uint8_t v) { return v != 0; }))
                stop.store(true, std::memory_order_relaxed);
    }
    double score = 0.0;
    std::atomic<bool> stop{false};
};

/// Runs starts of one scenario: the scenario copy, d_1(t) and the observer are
/// made once per thread.
class Evaluator {
public:
    explicit Evaluator(const Scenario& sc) : scenario_(sc), d1_(sampleLeaderVelocity(sc.leaderVelocity, sc.steps)) {}

    Outcome run(const std::vector<RobotPose>& start, double& score) {
        scenario_.robots = start;
        observer_.stop.store(false, std::memory_order_relaxed);
        SimulationOptions so;
        so.twin = true;
        so.cancel = &observer_.stop;
        so.leaderVelocity = &d1_;
        so.concurrent = false;  // the samples already run in parallel
        try {
            simulate(scenario_, so, {&observer_});
        } catch (const Cancelled&) {
            return Outcome::Saturated;
        } catch (const NumericalError&) {
            return Outcome::Failed;
        }
        if (observer_.stop.load(std::memory_order_relaxed)) return Outcome::Saturated;  // at t = N - 1
        score = observer_.score;
        return Outcome::Valid;
    }

private:
    Scenario scenario_;
    std::vector<Vec2> d1_;
    ScoreObserver observer_;
};

long long fineBin(double score, double width) {
    const double b = std::floor(score / width);
    return b < 1125899906842624.0 ? static_cast<long long>(b) : 1125899906842624LL;  // 2^50
}

bool before(const EstimateSample& a, const EstimateSample& b) {
    return a.score > b.score || (a.score == b.score && a.index < b.index);
}

/// What a set of random samples gave; joins are commutative and associative,
/// so the result does not depend on how the samples were split.
struct Partial {
    EstimatePhase phase;
    std::map<long long, long long> fine;
    std::vector<EstimateSample> top;

    void addValid(const EstimateSample& s, double width, const std::optional<double>& bound) {
        ++phase.valid;
        if (!phase.max || s.score > *phase.max) phase.max = s.score;
        if (bound && s.score > *bound) ++phase.violations;
        ++fine[fineBin(s.score, width)];
        insertTop(s);
    }
    void insertTop(const EstimateSample& s) {
        top.insert(std::upper_bound(top.begin(), top.end(), s, before), s);
        if (top.size() > static_cast<std::size_t>(kEstimateChains)) top.pop_back();
    }
    void join(const Partial& o) {
        phase.samples += o.phase.samples;
        phase.valid += o.phase.valid;
        phase.saturated += o.phase.saturated;
        phase.failed += o.phase.failed;
        phase.violations += o.phase.violations;
        if (o.phase.max && (!phase.max || *o.phase.max > *phase.max)) phase.max = o.phase.max;
        for (const auto& [bin, count] : o.fine) fine[bin] += count;
        for (const EstimateSample& s : o.top) insertTop(s);
    }
};

void checkCancel(const EstimateOptions& o) {
    if (o.cancel && o.cancel->load(std::memory_order_relaxed)) throw Cancelled();
}

/// The scenario's own figures, the bound in force and the identity of the run.
EstimateResult prepare(const Scenario& sc, const EstimateOptions& o) {
    if (o.samples < 1 || o.samples > kEstimateMaxSamples)
        throw InputError("--samples", "must be in 1.." + std::to_string(kEstimateMaxSamples));
    if (!std::isfinite(o.spread) || o.spread < 0.0 || o.spread > kEstimateMaxSpread)
        throw InputError("--spread", "must be a number in 0..1e6");
    if (o.bound && (!std::isfinite(*o.bound) || *o.bound < 0.0))
        throw InputError("--bound", "must be a finite number >= 0");
    AnalysisOptions ao;
    ao.cancel = o.cancel;
    const Report report = analyze(sc, ao);
    for (int i = 1; i < sc.robotCount(); ++i) {
        const double reach = std::max(std::fabs(sc.robots[0].x + sc.formation[i].x - sc.formation[0].x),
                                      std::fabs(sc.robots[0].y + sc.formation[i].y - sc.formation[0].y));
        if (reach + o.spread > Limits::kMaxMagnitude)
            throw InputError("--spread", "starts of robot " + std::to_string(i + 1) + " would exceed the limit 1e9");
    }
    EstimateResult r;
    r.scenarioJson = toJson(sc);
    r.seed = o.seed;
    r.spread = o.spread;
    r.budget = o.samples;
    r.shardIndex = o.shardIndex;
    r.shardCount = o.shardCount;
    r.theorem1Bound = report.theorem1Bound;
    r.boundFromOption = o.bound.has_value();
    r.bound = o.bound ? o.bound : report.theorem1Bound;
    r.quantizationErrorBound = report.quantizationErrorBound;
    r.fileIndex = report.run.performanceIndex;
    r.fileSaturated = report.run.saturated;
    r.fineWidth = report.quantizationErrorBound / kEstimateFineBinsPerEbar;
    if (!(r.fineWidth > 0.0)) r.fineWidth = 1e-6;
    return r;
}

long long randomCount(long long budget) { return budget - budget * kEstimateLocalPercent / 100; }

void randomPhase(const Scenario& sc, const EstimateOptions& o, EstimateResult& r) {
    const long long total = randomCount(r.budget);
    if (o.shardCount < 1 || o.shardIndex < 0 || o.shardIndex >= o.shardCount || o.shardCount > total)
        throw InputError("--shard", "needs 1 <= I <= K <= " + std::to_string(total) + " (the random samples)");
    const long long begin = total * o.shardIndex / o.shardCount;
    const long long end = total * (o.shardIndex + 1) / o.shardCount;
    const int n = sc.robotCount();
    tbb::enumerable_thread_specific<Evaluator> evaluators(sc);  // each thread's Evaluator(sc)
    tbb::enumerable_thread_specific<Partial> partials;
    detail::onThreads(o.threads, [&] {
        tbb::parallel_for(tbb::blocked_range<long long>(begin, end, 16), [&](const tbb::blocked_range<long long>& rg) {
            Evaluator& ev = evaluators.local();
            Partial& part = partials.local();
            for (long long k = rg.begin(); k != rg.end(); ++k) {
                checkCancel(o);
                double score = 0.0;
                const Outcome out = ev.run(startOf(sc, samplePoint(n, r.seed, r.spread, k)), score);
                ++part.phase.samples;
                if (out == Outcome::Valid)
                    part.addValid({k, score}, r.fineWidth, r.bound);
                else if (out == Outcome::Saturated)
                    ++part.phase.saturated;
                else
                    ++part.phase.failed;
                if (o.progress) o.progress->fetch_add(1, std::memory_order_relaxed);
            }
        });
    });
    Partial all;
    for (const Partial& p : partials) all.join(p);
    r.random = all.phase;
    r.fine = std::move(all.fine);
    r.top = std::move(all.top);
}

/// One hill-climbing chain (docs/estimate.md, "Local search").
struct Chain {
    EstimatePhase phase;
    std::map<long long, long long> fine;
    long long improvements = 0;
    double best = 0.0;
    long long bestStep = -1;  ///< -1: the chain's start
    std::vector<RobotPose> bestStart;
};

Chain climb(const Scenario& sc, const EstimateResult& r, int c, long long steps, Evaluator& ev,
            const EstimateOptions& o) {
    const int n = sc.robotCount();
    const double spread = r.spread;
    StartPoint cur = samplePoint(n, r.seed, spread, r.top[c].index);
    Chain ch;
    ch.best = r.top[c].score;
    ch.bestStart = startOf(sc, cur);
    double score = ch.best;
    double scale = 0.1;
    std::mt19937_64 g = engine(1, r.seed, static_cast<std::uint64_t>(c));
    for (long long k = 0; k < steps; ++k) {
        checkCancel(o);
        StartPoint next = cur;
        const bool one = bits53(g()) < 4503599627370496.0;  // probability 1/2: move one robot, else all
        const int only = static_cast<int>(g() % static_cast<std::uint64_t>(n));
        for (int i = 0; i < n; ++i) {
            if (one && i != only) continue;
            if (i > 0) {
                next.offset[i].x = std::clamp(next.offset[i].x + scale * spread * symmetric(g()), -spread, spread);
                next.offset[i].y = std::clamp(next.offset[i].y + scale * spread * symmetric(g()), -spread, spread);
            }
            next.theta[i] = wrap(next.theta[i] + scale * kPi * symmetric(g()));
        }
        double s = 0.0;
        const std::vector<RobotPose> start = startOf(sc, next);
        const Outcome out = ev.run(start, s);
        ++ch.phase.samples;
        if (o.progress) o.progress->fetch_add(1, std::memory_order_relaxed);
        if (out == Outcome::Saturated) ++ch.phase.saturated;
        if (out == Outcome::Failed) ++ch.phase.failed;
        bool raised = false;
        if (out == Outcome::Valid) {
            ++ch.phase.valid;
            if (!ch.phase.max || s > *ch.phase.max) ch.phase.max = s;
            if (r.bound && s > *r.bound) ++ch.phase.violations;
            ++ch.fine[fineBin(s, r.fineWidth)];
            if (s >= score) {  // plateaus are crossed, not only climbed
                raised = s > score;
                score = s;
                cur = std::move(next);
            }
        }
        if (raised) {
            ++ch.improvements;
            ch.best = score;
            ch.bestStep = k;
            ch.bestStart = start;
            scale = std::min(1.0, scale * 1.5);
        } else {
            scale *= 0.9;
            if (scale < 1e-4) scale = 0.1;
        }
    }
    return ch;
}

/// The local search on the (merged) random phase, then the worst start.
void finish(const Scenario& sc, const EstimateOptions& o, EstimateResult& r) {
    const long long budget = r.budget - randomCount(r.budget);
    r.chains = static_cast<int>(std::min<std::size_t>(r.top.size(), kEstimateChains));
    std::vector<Chain> chains(static_cast<std::size_t>(r.chains));
    if (r.chains > 0 && budget > 0) {
        tbb::enumerable_thread_specific<Evaluator> evaluators(sc);  // each thread's Evaluator(sc)
        detail::onThreads(o.threads, [&] {
            tbb::parallel_for(0, r.chains, [&](int c) {
                const long long steps = budget / r.chains + (c < budget % r.chains ? 1 : 0);
                chains[c] = climb(sc, r, c, steps, evaluators.local(), o);
            });
        });
    }
    r.local = {};
    r.fineLocal.clear();
    r.improvements = 0;
    if (!r.top.empty()) {
        r.estimate = r.top[0].score;
        r.start = startOf(sc, samplePoint(sc.robotCount(), r.seed, r.spread, r.top[0].index));
        r.origin = {false, 0, r.top[0].index};
    }
    for (int c = 0; c < static_cast<int>(chains.size()); ++c) {  // in chain order: ties keep the earlier
        const Chain& ch = chains[c];
        r.local.samples += ch.phase.samples;
        r.local.valid += ch.phase.valid;
        r.local.saturated += ch.phase.saturated;
        r.local.failed += ch.phase.failed;
        r.local.violations += ch.phase.violations;
        if (ch.phase.max && (!r.local.max || *ch.phase.max > *r.local.max)) r.local.max = ch.phase.max;
        for (const auto& [bin, count] : ch.fine) {
            r.fine[bin] += count;
            r.fineLocal[bin] += count;
        }
        r.improvements += ch.improvements;
        if (ch.bestStep >= 0 && ch.best > *r.estimate) {
            r.estimate = ch.best;
            r.start = ch.bestStart;
            r.origin = {true, c, ch.bestStep};
        }
    }
    r.complete = true;
    r.shardIndex = 0;
    r.shardCount = 1;
}

}  // namespace

std::vector<RobotPose> estimateSampleStart(const Scenario& sc, std::uint64_t seed, double spread, long long index) {
    return startOf(sc, samplePoint(sc.robotCount(), seed, spread, index));
}

std::optional<double> estimateScore(const Scenario& sc, const std::vector<RobotPose>& start) {
    Evaluator ev(sc);
    double score = 0.0;
    if (ev.run(start, score) != Outcome::Valid) return std::nullopt;
    return score;
}

Scenario withStart(const Scenario& sc, const std::vector<RobotPose>& start) {
    Scenario out = sc;
    out.robots = start;
    return out;
}

EstimateResult estimateE(const Scenario& sc, const EstimateOptions& o) {
    EstimateResult r = prepare(sc, o);
    randomPhase(sc, o, r);
    if (o.shardCount == 1)
        finish(sc, o, r);
    else if (!r.top.empty()) {  // a shard reports its best random start
        r.estimate = r.top[0].score;
        r.start = estimateSampleStart(sc, r.seed, r.spread, r.top[0].index);
        r.origin = {false, 0, r.top[0].index};
    }
    return r;
}

EstimateResult mergeEstimates(std::vector<EstimateResult> shards, const EstimateOptions& options,
                              const std::vector<std::string>& names) {
    if (shards.empty()) throw InputError("--merge", "needs at least one shard file");
    const EstimateResult& a = shards[0];
    const int k = a.shardCount;
    std::vector<int> seen(static_cast<std::size_t>(k), -1);
    for (std::size_t s = 0; s < shards.size(); ++s) {
        const EstimateResult& b = shards[s];
        const std::string& name = names.at(s);
        if (b.complete) throw InputError(name, "is a finished estimate, not a shard (--shard I/K)");
        if (b.scenarioJson != a.scenarioJson) throw InputError(name, "is a shard of another scenario than " + names[0]);
        if (b.seed != a.seed || b.spread != a.spread || b.budget != a.budget || b.shardCount != k ||
            b.boundFromOption != a.boundFromOption || (b.boundFromOption && b.bound != a.bound))
            throw InputError(name, "is a shard of another run (seed, spread, samples, shard count or --bound) than " +
                                       names[0]);
        if (b.shardIndex < 0 || b.shardIndex >= k) throw InputError(name, "shard index out of range");
        if (seen[b.shardIndex] >= 0)
            throw InputError(name, "shard " + std::to_string(b.shardIndex + 1) + "/" + std::to_string(k) + " is also " +
                                       names[seen[b.shardIndex]]);
        seen[b.shardIndex] = static_cast<int>(s);
    }
    for (int i = 0; i < k; ++i)
        if (seen[i] < 0)
            throw InputError("--merge", "shard " + std::to_string(i + 1) + "/" + std::to_string(k) + " is missing");
    const Scenario sc = parseScenario(a.scenarioJson).scenario;
    EstimateOptions o = options;
    o.samples = a.budget;
    o.seed = a.seed;
    o.spread = a.spread;
    o.bound = a.boundFromOption ? a.bound : std::nullopt;
    o.shardIndex = 0;
    o.shardCount = 1;
    EstimateResult r = prepare(sc, o);
    Partial all;
    for (const EstimateResult& b : shards) {
        Partial p;
        p.phase = b.random;
        p.fine = b.fine;
        p.top = b.top;
        all.join(p);
    }
    // The best samples are re-run: a shard edited by hand (or of another build) cannot pass off a score.
    Evaluator check(sc);
    for (const EstimateSample& e : all.top) {
        double score = 0.0;
        if (check.run(startOf(sc, samplePoint(sc.robotCount(), o.seed, o.spread, e.index)), score) != Outcome::Valid ||
            score != e.score)
            throw InputError("--merge", "sample " + std::to_string(e.index + 1) +
                                            " of the shards does not give the score they report");
    }
    r.random = all.phase;
    r.fine = std::move(all.fine);
    r.top = std::move(all.top);
    finish(sc, o, r);
    return r;
}

EstimateHistogram estimateHistogram(const EstimateResult& r) {
    EstimateHistogram h;
    if (r.fine.empty()) return h;
    const long long bins = r.fine.rbegin()->first + 1;  // fine bins 0..max
    const long long group = (bins + kEstimateHistogramBins - 1) / kEstimateHistogramBins;
    const long long count = (bins + group - 1) / group;
    h.counts.assign(static_cast<std::size_t>(count), 0);
    h.localCounts.assign(static_cast<std::size_t>(count), 0);
    for (long long b = 0; b <= count; ++b) h.edges.push_back(static_cast<double>(b * group) * r.fineWidth);
    for (const auto& [bin, c] : r.fine) h.counts[static_cast<std::size_t>(bin / group)] += c;
    for (const auto& [bin, c] : r.fineLocal) h.localCounts[static_cast<std::size_t>(bin / group)] += c;
    return h;
}

}  // namespace formation
