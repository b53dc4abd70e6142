#include "plots/historyseries.h"

#include <cmath>

namespace fd {

QVector<double> HistorySeries::times() const {
    QVector<double> t(valid() ? steps() + 1 : 0);
    for (int k = 0; k < t.size(); ++k) t[k] = k;
    return t;
}

QVector<double> HistorySeries::input(int robot, int component) const {
    if (!valid() || robot < 0 || robot >= robotCount() || steps() < 1) return {};
    const formation::History& h = *r_.history;
    QVector<double> v(steps() + 1);
    for (int t = 0; t < steps(); ++t) {
        const formation::Input u = h.input(t, robot);
        v[t] = component == 0 ? u.u1 : component == 1 ? u.u2 : static_cast<double>(u.u3);
    }
    v[steps()] = v[steps() - 1];
    return v;
}

QVector<double> HistorySeries::formationError(int robot) const {
    if (!valid()) return {};
    if (robot == 0) return finiteOrEmpty(r_.series.maxFormationError);
    const int k = robot - 2;
    if (k < 0 || k >= static_cast<int>(r_.series.formationError.size())) return {};
    return finiteOrEmpty(r_.series.formationError[k]);
}

QVector<double> HistorySeries::twinFormationError() const {
    return valid() ? finiteOrEmpty(r_.series.maxTwinFormationError) : QVector<double>{};
}

QVector<double> HistorySeries::twinDeviation() const { return finiteOrEmpty(r_.series.twinDeviation); }

QVector<double> HistorySeries::minDistance() const { return finiteOrEmpty(r_.series.minDistance); }

QVector<double> HistorySeries::finiteOrEmpty(const std::vector<double>& v) {
    for (double x : v)
        if (!std::isfinite(x)) return {};
    return QVector<double>(v.begin(), v.end());
}

}  // namespace fd
