#pragma once
// A thin non-owning adapter from a SimResult (core History + derived series)
// to the key/value vectors QCustomPlot wants. It copies nothing until asked
// and keeps no reference beyond its own lifetime.

#include "sim/simresult.h"

#include <QVector>

namespace fd {

class HistorySeries {
public:
    explicit HistorySeries(const SimResult& result) : r_(result) {}

    bool valid() const { return r_.history != nullptr; }
    int steps() const { return r_.history ? r_.history->steps() : 0; }
    int robotCount() const { return r_.history ? r_.history->robotCount() : 0; }

    /// Keys 0..N.
    QVector<double> times() const;
    /// u_i1, u_i2 or u_i3 (component 0, 1, 2) of robot i for t = 0..N-1, with
    /// the value at N-1 repeated at N so a step plot shows the last step.
    QVector<double> input(int robot, int component) const;
    /// ||x_i(t) - x_1(t) - r_i1||_inf for follower robot (1-based index >= 2,
    /// within SimSeries::kMaxFormationSeries followers), or the max over all (robot = 0).
    QVector<double> formationError(int robot) const;
    /// The twin's max_i ||x*_i(t) - x*_1(t) - r_i1||_inf (empty without the twin).
    QVector<double> twinFormationError() const;
    /// ||x(t) - x*(t)||_inf (empty without the twin).
    QVector<double> twinDeviation() const;
    /// Minimum inter-robot distance; non-finite values (n < 2) are dropped to 0 length.
    QVector<double> minDistance() const;

private:
    static QVector<double> finiteOrEmpty(const std::vector<double>& v);
    const SimResult& r_;
};

}  // namespace fd
