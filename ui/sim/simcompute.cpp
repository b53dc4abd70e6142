#include "sim/simcompute.h"

#include "formation/error.h"
#include "formation/expression.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace fd {

namespace {

using namespace formation;

/// Reports simulation progress every few frames.
class ProgressObserver : public SimulationObserver {
public:
    ProgressObserver(const SimProgress& progress, int from, int to)
        : progress_(progress), from_(from), to_(to) {}
    void onFrame(const Frame& f) override {
        if (!progress_ || f.steps <= 0) return;
        const int pct = from_ + static_cast<int>(static_cast<long long>(to_ - from_) * f.t / f.steps);
        if (pct != last_) {
            last_ = pct;
            progress_(pct, QStringLiteral("simulating t = %1 of %2").arg(f.t).arg(f.steps));
        }
    }

private:
    const SimProgress& progress_;
    int from_, to_;
    int last_ = -1;
};

void deriveSeries(const Scenario& sc, const History& h, SimSeries& s) {
    const int n = h.robotCount(), steps = h.steps();
    const std::size_t count = static_cast<std::size_t>(steps) + 1;
    s.minDistance.resize(count);
    s.maxFormationError.assign(count, 0.0);
    const int followers = std::min(n - 1, SimSeries::kMaxFormationSeries);
    s.formationError.assign(static_cast<std::size_t>(std::max(followers, 0)), std::vector<double>(count, 0.0));
    if (h.hasTwin()) s.twinDeviation.resize(count);
    for (int t = 0; t <= steps; ++t) {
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

QString oneLine(const char* what) {
    QString s = QString::fromStdString(what).simplified();
    return s.isEmpty() ? QStringLiteral("unknown error") : s;
}

} // namespace

SimResultPtr computeSimulation(const Scenario& sc, std::uint64_t generation,
                               const std::atomic<bool>* cancel, const SimProgress& progress) {
    const auto start = std::chrono::steady_clock::now();
    auto r = std::make_shared<SimResult>();
    r->generation = generation;
    r->scenario = sc;
    if (sc.robots.empty()) {
        r->error = QStringLiteral("no robots: add a leader (robot 1) and followers");
        return r;
    }
    // Analysis: (C1), (C2), Lemma 1, Lemma 2, Theorem 1.
    try {
        AnalysisOptions ao;
        ao.simulate = false;
        ao.cancel = cancel;
        if (progress)
            ao.theorem1.progress = [&](int terms, double tail) {
                progress(std::min(30, terms / 100), QStringLiteral("Theorem 1: %1 terms, tail %2")
                                                        .arg(terms).arg(tail, 0, 'g', 3));
                return !(cancel && cancel->load());
            };
        r->report = analyze(sc, ao);
        r->hasReport = true;
    } catch (const Cancelled&) {
        throw;
    } catch (const std::exception& e) {
        r->error = oneLine(e.what());
        return r;
    }
    // Simulation with the unquantized twin (Sect. 4).
    try {
        auto history = std::make_shared<History>();
        FiguresObserver figures(sc.formation);
        ProgressObserver prog(progress, 30, 90);
        SimulationOptions so;
        so.steps = r->report.steps;
        so.twin = true;
        so.cancel = cancel;
        simulate(sc, so, {history.get(), &figures, &prog});
        if (progress) progress(92, QStringLiteral("deriving plotted series"));
        deriveSeries(sc, *history, r->series);
        r->report.run = figures.figures();
        r->report.simulated = true;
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
    if (progress) progress(100, QStringLiteral("done"));
    r->elapsedMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return r;
}

} // namespace fd
