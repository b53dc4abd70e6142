#include "sim/simcompute.h"

#include "formation/error.h"
#include "formation/expression.h"
#include "formation/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

namespace fd {

namespace {

using namespace formation;

/// The pipeline's progress as the worker's percent, only where a fraction is
/// known: the run's t of N (0..99); -1 (an indeterminate bar) for the
/// series of the bounds, whose length is not known before they converge.
class PercentProgress {
public:
    explicit PercentProgress(const SimProgress& progress) : progress_(progress) {}
    void operator()(const StageProgress& p) {
        if (p.stage == Stage::Run) {
            if (p.total <= 0) return;
            const int pct = static_cast<int>(std::min<long long>(99, 100LL * p.done / p.total));
            if (pct == last_) return;
            last_ = pct;
            progress_(pct, QStringLiteral("simulating: t = %1 of %2").arg(p.done).arg(p.total));
        } else if (p.stage == Stage::Dense) {
            progress_(kIndeterminate, p.done > 1
                                          ? QStringLiteral("the bounds: Theorem 1 series, %1 terms summed").arg(p.done)
                                          : QStringLiteral("the bounds: Lemma 1 and the Theorem 1 series"));
        }
    }

private:
    const SimProgress& progress_;
    int last_ = -1;
};

void deriveSeries(const Scenario& sc, const History& h, SimSeries& s, const std::atomic<bool>* cancel) {
    const int n = h.robotCount(), steps = h.steps();
    const std::size_t count = static_cast<std::size_t>(steps) + 1;
    s.minDistance.resize(count);
    s.maxFormationError.assign(count, 0.0);
    const int followers = std::min(n - 1, SimSeries::kMaxFormationSeries);
    s.formationError.assign(static_cast<std::size_t>(std::max(followers, 0)), std::vector<double>(count, 0.0));
    if (h.hasTwin()) {
        s.twinDeviation.resize(count);
        s.maxTwinFormationError.assign(count, 0.0);
    }
    for (int t = 0; t <= steps; ++t) {
        // Every 64 steps (some 10 ms at n = 10 000): a newer edit cancels this one.
        if (cancel && (t & 63) == 0 && cancel->load(std::memory_order_relaxed)) throw Cancelled();
        s.minDistance[t] = h.minDistance(t);
        if (s.minDistance[t] < kRobotBodyWidth) s.collisionTimes.push_back(t);
        if (h.hasTwin()) s.twinDeviation[t] = h.twinDeviation(t);
        const Vec2 x1 = h.position(t, 0);
        for (int i = 1; i < n; ++i) {
            // ||x_i - x_1 - r_i1||_inf, r_i1 = p_i - p_1 (Lemma 1, eq. (13))
            const double e = normInf(h.position(t, i) - x1 - (sc.formation[i] - sc.formation[0]));
            if (i - 1 < followers) s.formationError[i - 1][t] = e;
            s.maxFormationError[t] = std::max(s.maxFormationError[t], e);
        }
        if (h.hasTwin()) {
            // The twin's ||x*_i - x*_1 - r_i1||_inf: what Lemma 1, eq. (13), bounds.
            const Vec2 tx1 = h.twinPosition(t, 0);
            double m = 0.0;
            for (int i = 1; i < n; ++i)
                m = std::max(m, normInf(h.twinPosition(t, i) - tx1 - (sc.formation[i] - sc.formation[0])));
            s.maxTwinFormationError[t] = m;
        }
        if (t < steps) {
            for (int i = 0; i < n; ++i) {
                // e_i(t) = g(theta_i(t), u_i(t)) - v_i(t), Lemma 2
                const Vec2 g = h.position(t + 1, i) - h.position(t, i);
                s.maxQuantizationError = std::max(s.maxQuantizationError, normInf(g - h.velocity(t, i)));
            }
        }
    }
    if (n > 0) {
        const std::vector<Vec2> d1 = sampleLeaderVelocity(sc.leaderVelocity, steps);
        s.desiredLeader.reserve(count);
        Vec2 p{sc.robots[0].x, sc.robots[0].y};
        s.desiredLeader.push_back(p);
        for (int t = 0; t < steps; ++t) s.desiredLeader.push_back(p += d1[t]);
    }
}

/// Histories whose storage is handed to the next computation once no result
/// holds them any more: a fresh History touches all its pages (about 50 MB at
/// n = 500, N = 1000), which cost this machine more than the run itself; a
/// recycled one keeps its capacity (History::onFrame clears, then reserves).
/// Histories above kMaxBytes are freed as usual. Never destroyed (results may
/// outlive any static).
class HistoryPool {
public:
    static HistoryPool& instance() {
        static auto* pool = new HistoryPool;
        return *pool;
    }
    std::shared_ptr<History> get() {
        std::unique_ptr<History> h;
        {
            const std::lock_guard lock(mutex_);
            if (!free_.empty()) {
                h = std::move(free_.back());
                free_.pop_back();
            }
        }
        if (!h) h = std::make_unique<History>();
        return std::shared_ptr<History>(h.release(), [this](History* p) { recycle(p); });
    }

private:
    static constexpr double kMaxBytes = 256e6;
    static constexpr std::size_t kKeep = 2;
    void recycle(History* p) {
        const double bytes = 100.0 * p->robotCount() * (p->steps() + 1.0);  // ~12 doubles per robot-step
        {
            const std::lock_guard lock(mutex_);
            if (bytes <= kMaxBytes && free_.size() < kKeep) {
                free_.emplace_back(p);
                return;
            }
        }
        delete p;
    }
    std::mutex mutex_;
    std::vector<std::unique_ptr<History>> free_;
};

QString oneLine(const char* what) {
    QString s = QString::fromStdString(what).simplified();
    return s.isEmpty() ? QStringLiteral("unknown error") : s;
}

}  // namespace

SimResultPtr computeSimulation(const Scenario& sc, std::uint64_t generation, const std::atomic<bool>* cancel,
                               const SimProgress& progress, const std::function<void(SimResultPtr)>& early,
                               const std::function<void(SimResultPtr)>& quick) {
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    };
    auto r = std::make_shared<SimResult>();
    r->generation = generation;
    r->scenario = sc;
    if (sc.robots.empty()) {
        r->error = QStringLiteral("no robots: add a leader (robot 1) and followers");
        return r;
    }
    // The stages of formation/pipeline.h (the same formation::analyze() runs);
    // an error of one stage is shown and the others still run where they can.
    Report& rep = r->report;
    PipelineHooks hooks;
    hooks.cancel = cancel;
    PercentProgress percent(progress);
    if (progress) hooks.progress = [&percent](const StageProgress& p) { percent(p); };
    try {
        quickStage(sc, sc.steps, rep);
        rep.theorem1.reason = "being computed";
        r->hasReport = true;
    } catch (const std::exception& e) {
        r->error = oneLine(e.what());
        return r;
    }
    if (cancel && cancel->load()) throw Cancelled();
    if (quick && static_cast<double>(sc.robotCount()) * rep.steps >= kQuickResultWork) {
        auto first = std::make_shared<SimResult>(*r);
        first->complete = false;
        first->simulating = true;
        first->elapsedMs = elapsed();
        quick(first);
    }
    try {
        std::shared_ptr<History> history = HistoryPool::instance().get();
        hooks.observers = {history.get()};
        runStage(sc, rep, hooks);
        hooks.observers.clear();
        if (progress) progress(kIndeterminate, QStringLiteral("the plotted series"));
        deriveSeries(sc, *history, r->series, cancel);
        r->history = std::move(history);
    } catch (const Cancelled&) {
        throw;
    } catch (const NumericalError& e) {
        r->simError = QStringLiteral("t = %1: %2").arg(e.time()).arg(oneLine(e.what()));
        r->series = {};
    } catch (const std::exception& e) {
        r->simError = oneLine(e.what());
        r->series = {};
    }
    hooks.observers.clear();
    if (progress) progress(kIndeterminate, QStringLiteral("the bounds: Lemma 1 and the Theorem 1 series"));
    if (early) {
        auto first = std::make_shared<SimResult>(*r);
        first->complete = false;
        first->elapsedMs = elapsed();
        early(first);
    }
    try {
        denseStage(sc, rep, hooks);
    } catch (const Cancelled&) {
        throw;
    } catch (const std::exception& e) {
        rep.theorem1.finite = false;
        rep.theorem1.reason = oneLine(e.what()).toStdString();
    }
    if (progress) progress(100, QStringLiteral("done"));
    r->elapsedMs = elapsed();
    return r;
}

}  // namespace fd
