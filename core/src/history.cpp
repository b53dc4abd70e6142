#include "formation/history.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation {

void History::onFrame(const Frame& f) {
    const LoopState& s = *f.state;
    if (f.t == 0) {
        n_ = s.size();
        steps_ = f.steps;
        const std::size_t states = static_cast<std::size_t>(f.steps + 1) * n_;
        const std::size_t ins = static_cast<std::size_t>(f.steps) * n_;
        x_.clear();
        y_.clear();
        th_.clear();
        tx_.clear();
        ty_.clear();
        u1_.clear();
        u2_.clear();
        u3_.clear();
        vx_.clear();
        vy_.clear();
        sat_.clear();
        tvx_.clear();
        tvy_.clear();
        x_.reserve(states);
        y_.reserve(states);
        th_.reserve(states);
        u1_.reserve(ins);
        u2_.reserve(ins);
        u3_.reserve(ins);
        vx_.reserve(ins);
        vy_.reserve(ins);
        sat_.reserve(ins);
        if (f.twin) {
            tx_.reserve(states);
            ty_.reserve(states);
            tvx_.reserve(ins);
            tvy_.reserve(ins);
        }
    }
    x_.insert(x_.end(), s.x.begin(), s.x.end());
    y_.insert(y_.end(), s.y.begin(), s.y.end());
    th_.insert(th_.end(), s.theta.begin(), s.theta.end());
    if (f.twin) {
        tx_.insert(tx_.end(), f.twin->x.begin(), f.twin->x.end());
        ty_.insert(ty_.end(), f.twin->y.begin(), f.twin->y.end());
    }
    if (f.inputs) {
        const StepInputs& in = *f.inputs;
        u1_.insert(u1_.end(), in.u1.begin(), in.u1.end());
        u2_.insert(u2_.end(), in.u2.begin(), in.u2.end());
        u3_.insert(u3_.end(), in.u3.begin(), in.u3.end());
        vx_.insert(vx_.end(), in.vx.begin(), in.vx.end());
        vy_.insert(vy_.end(), in.vy.begin(), in.vy.end());
        sat_.insert(sat_.end(), in.sat.begin(), in.sat.end());
    }
    if (f.twinInputs) {
        tvx_.insert(tvx_.end(), f.twinInputs->vx.begin(), f.twinInputs->vx.end());
        tvy_.insert(tvy_.end(), f.twinInputs->vy.begin(), f.twinInputs->vy.end());
    }
}

Input History::input(int t, int i) const {
    const std::size_t k = idx(t, i);
    return {u1_[k], u2_[k], u3_[k]};
}

double History::twinDeviation(int t) const {
    double m = 0.0;
    for (int i = 0; i < n_; ++i) {
        const std::size_t k = idx(t, i);
        m = std::max({m, std::fabs(x_[k] - tx_[k]), std::fabs(y_[k] - ty_[k])});
    }
    return m;
}

double History::minDistance(int t) const { return closestPair(&x_[idx(t, 0)], &y_[idx(t, 0)], n_); }

double closestPair(const double* x, const double* y, int n, int* first, int* second) {
    NeighbourGrid grid;
    return closestPair(x, y, n, grid, first, second);
}

void FiguresObserver::onFrame(const Frame& f) {
    const LoopState& s = *f.state;
    const int n = s.size();
    if (f.t == 0) {
        figures_ = RunFigures{};
        figures_.minDistance = std::numeric_limits<double>::infinity();
    }
    if (f.twin) {
        double dev = 0.0;
        for (int i = 0; i < n; ++i)
            dev = std::max({dev, std::fabs(s.x[i] - f.twin->x[i]), std::fabs(s.y[i] - f.twin->y[i])});
        if (dev > figures_.performanceIndex) {
            figures_.performanceIndex = dev;
            figures_.performanceIndexTime = f.t;
        }
    }
    for (const StepInputs* in : {f.inputs, f.twinInputs}) {
        if (!in || figures_.saturated) continue;
        if (std::any_of(in->sat.begin(), in->sat.end(), [](std::uint8_t v) { return v != 0; })) {
            figures_.saturated = true;
            figures_.firstSaturationTime = f.t;
        }
    }
    int a = 0, b = 0;
    const double d = closestPair(s.x.data(), s.y.data(), n, grid_, &a, &b);
    if (d < figures_.minDistance) {
        figures_.minDistance = d;
        figures_.minDistanceTime = f.t;
        figures_.minDistancePair[0] = a;
        figures_.minDistancePair[1] = b;
    }
    if (f.t == f.steps) {
        double e = 0.0;
        const Vec2 p1 = formation_[0];
        for (int i = 1; i < n; ++i) {
            const Vec2 pi = formation_[i];
            e = std::max({e, std::fabs(s.x[i] - s.x[0] - (pi.x - p1.x)), std::fabs(s.y[i] - s.y[0] - (pi.y - p1.y))});
        }
        figures_.finalFormationError = e;
    }
}

}  // namespace formation
