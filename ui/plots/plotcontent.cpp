#include "plots/plotcontent.h"

#include "sim/checks.h"
#include "sim/comparemodel.h"

#include "formation/robot_model.h"

#include <QCoreApplication>
#include <algorithm>
#include <numeric>
#include <optional>

namespace fd {

namespace {

QString tr(const char* s) { return QCoreApplication::translate("fd::SimPlot", s); }

QString sub(int n) {
    static const QString digits = QStringLiteral("₀₁₂₃₄₅₆₇₈₉");
    QString s;
    for (QChar c : QString::number(n)) s += digits[c.digitValue()];
    return s;
}

QColor paletteColor(int k) {
    static const QColor c[] = {QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),
                               QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194),
                               QColor(127, 127, 127), QColor(188, 189, 34), QColor(23, 190, 207)};
    return c[k % 9];
}

double maxOf(const QVector<double>& v) { return v.isEmpty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
double minOf(const QVector<double>& v) { return v.isEmpty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

Curve line(QString id, QString name, const QVector<double>& t, const QVector<double>& v, QPen pen) {
    return {std::move(id), std::move(name), t.mid(0, v.size()), v, std::move(pen), Curve::Style::Line, 0};
}

Curve level(QString id, QString name, double value, int steps, QPen pen) {
    const double n = std::max(1, steps);
    return {std::move(id), std::move(name), {0.0, n}, {value, value}, std::move(pen), Curve::Style::Level, 0};
}

PlotContent inputs(const SimResult& r, const HistorySeries& hs, int robot) {
    PlotContent c;
    const int i = robot + 1;
    // Unicode subscripts: an underscore at the text's baseline is clipped in the heading.
    const QString u = QStringLiteral("u") + sub(i);  // no placeholder next to a subscript digit (QString::arg)
    c.heading = tr("Inputs of robot %1: %2, %3, %4 of eq. (8) (Fig. 8)")
                    .arg(QString::number(i), u + sub(1), u + sub(2), u + sub(3));
    // u_i2 in multiples of the rotation step pi/m (docs/rotation-step.md): 0 .. m/2 - 1.
    const int m = r.scenario.controller.rotationDivisions;
    const QString units[3] = {tr("(m)"), tr("(\u00d7 \u03c0/%1)").arg(m), QString()};
    const double lo[3] = {0, -0.15, -0.15}, hi[3] = {0, m / 2 - 1 + 0.15, 1.15};
    const QVector<double> t = hs.valid() ? hs.times() : QVector<double>{};
    for (int k = 0; k < 3; ++k) {
        QVector<double> u = hs.valid() ? hs.input(robot, k) : QVector<double>{};
        if (k == 1)
            for (double& v : u) v /= formation::kPi / m;
        const QString name = QStringLiteral("u%1%2").arg(sub(i), sub(k + 1));
        Curve g = line(QStringLiteral("u_%1%2").arg(i).arg(k + 1), name, t, u, QPen(paletteColor(k), 1.6));
        g.style = Curve::Style::Step;
        g.row = k;
        c.curves << g;
        c.yLabels << name + QStringLiteral(" ") + units[k];
        if (k == 0) {
            const double a = std::min(0.0, minOf(u)), b = std::max(0.01, maxOf(u));
            c.yRanges << qMakePair(a - 0.1 * (b - a), b + 0.1 * (b - a));
        } else {
            c.yRanges << qMakePair(lo[k], hi[k]);
        }
    }
    return c;
}

PlotContent formationError(const SimResult& r, const HistorySeries& hs, int) {
    PlotContent c;
    c.heading = plotDef(PlotKind::FormationError).title;
    const QVector<double> t = hs.valid() ? hs.times() : QVector<double>{};
    const int followers = hs.valid() ? static_cast<int>(r.series.formationError.size()) : 0;
    const int all = hs.robotCount() - 1;
    // A bounded legend: the worst kMaxLegendRobots followers by their peak error are named; the others are
    // drawn in grey under one entry, and the max over all followers is the summary curve.
    QVector<QVector<double>> e(followers);
    QVector<double> peak(followers);
    for (int k = 0; k < followers; ++k) {
        e[k] = hs.formationError(k + 2);
        peak[k] = maxOf(e[k]);
    }
    QVector<int> order(followers);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return peak[a] > peak[b]; });
    const bool bounded = all > kMaxLegendRobots;
    QVector<bool> named(followers, !bounded);
    for (int k = 0; bounded && k < std::min(followers, kMaxLegendRobots); ++k) named[order[k]] = true;
    double top = 0.01;
    bool greyNamed = false;
    for (int k = 0; k < followers; ++k) {  // the grey ones first, under the named ones
        if (named[k]) continue;
        QString name;
        if (!greyNamed) name = tr("%1 other robots").arg(all - std::min(followers, kMaxLegendRobots));
        greyNamed = true;
        c.curves << line(QStringLiteral("e_%1").arg(k + 2), name, t, e[k], QPen(QColor(170, 170, 170), 1.0));
        top = std::max(top, peak[k]);
    }
    for (int j = 0; j < followers; ++j) {
        const int k = bounded ? order[j] : j;
        if (!named[k]) continue;
        c.curves << line(QStringLiteral("e_%1").arg(k + 2), tr("robot %1 (quantized)").arg(k + 2), t, e[k],
                         QPen(paletteColor(j), 1.3));
        top = std::max(top, peak[k]);
    }
    if (hs.valid() && (bounded || all > followers)) {
        const QVector<double> m = hs.formationError(0);
        c.curves << line("e_max", tr("max over all %1 followers (quantized)").arg(all), t, m, QPen(Qt::black, 1.6));
        top = std::max(top, maxOf(m));
        if (!greyNamed && all > followers)
            c.curves << line("e_others", tr("%1 other robots (in the max)").arg(all - followers), {}, {},
                             QPen(QColor(170, 170, 170), 1.0));
    }
    // Lemma 1 bounds the unquantized system: the twin's error is drawn against it.
    const QVector<double> twin = hs.valid() ? hs.twinFormationError() : QVector<double>{};
    if (!twin.isEmpty()) {
        c.curves << line("twin_max", tr("twin x*: max_i ‖x*_i − x*_1 − r_i1‖ (Lemma 1)"), t, twin,
                         QPen(QColor(200, 0, 0), 1.8, Qt::DotLine));
        top = std::max(top, maxOf(twin));
    }
    const formation::Report* rep = hs.valid() && r.hasReport ? &r.report : nullptr;
    if (rep && rep->lemma1Bound && r.complete) {
        c.curves << level("lemma1",
                          tr("Lemma 1 bound (certified) on the twin = %1 (d̄_1 over t = 0..%2)")
                              .arg(formatNumber(*rep->lemma1Bound))
                              .arg(rep->d1Horizon - 1),
                          *rep->lemma1Bound, hs.steps(), QPen(QColor(200, 0, 0), 1.5, Qt::DashLine));
        top = std::max(top, *rep->lemma1Bound);
    }
    c.yLabels << tr("‖x\u1d62 − x\u2081 − r\u1d62\u2081‖∞ (m)");
    c.yRanges << qMakePair(0.0, top * 1.1);
    return c;
}

PlotContent twinDeviation(const SimResult& r, const HistorySeries& hs, int) {
    PlotContent c;
    c.heading = plotDef(PlotKind::TwinDeviation).title;
    const QVector<double> t = hs.valid() ? hs.times() : QVector<double>{};
    const QVector<double> d = hs.twinDeviation();
    c.curves << line("deviation", tr("‖x − x*‖∞"), t, d, QPen(QColor(31, 119, 180), 1.6));
    double top = std::max(0.01, maxOf(d));
    const formation::Report* rep = hs.valid() && r.hasReport ? &r.report : nullptr;
    if (rep) {
        c.curves << level("ebar", tr("ē (Lemma 2) = %1").arg(formatNumber(rep->quantizationErrorBound)),
                          rep->quantizationErrorBound, hs.steps(), QPen(QColor(255, 127, 14), 1.4, Qt::DotLine));
        top = std::max(top, rep->quantizationErrorBound);
        if (rep->theorem1Bound) {
            // Without its premises the figure is a number, not a bound (the checks say which fail).
            const QString label = rep->theorem1Guaranteed
                                      ? tr("Theorem 1 bound (21) = %1").arg(formatNumber(*rep->theorem1Bound))
                                      : tr("Theorem 1 figure (21) = %1, not guaranteed (see Checks)")
                                            .arg(formatNumber(*rep->theorem1Bound));
            const QColor colour = rep->theorem1Guaranteed ? QColor(200, 0, 0) : QColor(150, 150, 150);
            c.curves << level("theorem1", label, *rep->theorem1Bound, hs.steps(), QPen(colour, 1.8, Qt::DashLine));
            top = std::max(top, *rep->theorem1Bound);
        } else {
            const bool notComputed = rep->theorem1.reason.rfind("not computed", 0) == 0;
            c.note = !r.complete   ? tr("Theorem 1 bound: being computed…")
                     : notComputed ? tr("Theorem 1 bound %1").arg(QString::fromStdString(rep->theorem1.reason))
                                   : tr("Theorem 1 bound not finite (see Checks)");
            c.noteColor = notComputed || !r.complete ? QColor(120, 120, 120) : QColor(200, 0, 0);
            c.noteId = "theorem1_note";
        }
    }
    c.yLabels << tr("‖x(t) − x*(t)‖∞ (m)");
    c.yRanges << qMakePair(0.0, top * 1.1);
    return c;
}

/// The run's collisions as red crosses on its minimum-distance curve `d`, or none.
std::optional<Curve> collisionMarks(const SimResult& r, const QVector<double>& d) {
    QVector<double> ct, cd;
    for (int k : r.series.collisionTimes) {
        ct << k;
        cd << d.value(k);
    }
    if (ct.isEmpty()) return std::nullopt;
    Curve g = line("collisions", tr("collision"), ct, cd, QPen(Qt::red));
    g.style = Curve::Style::Points;
    return g;
}

PlotContent minDistance(const SimResult& r, const HistorySeries& hs, int) {
    PlotContent c;
    c.heading = plotDef(PlotKind::MinDistance).title;
    const QVector<double> t = hs.valid() ? hs.times() : QVector<double>{};
    const QVector<double> d = hs.minDistance();
    c.curves << line("mindist", tr("min ‖x_i − x_j‖₂"), t, d, QPen(QColor(31, 119, 180), 1.6));
    double top = std::max(0.01, maxOf(d));
    if (hs.valid()) {
        const double radius = r.scenario.avoidance.radius;
        c.curves << level("radius", tr("radius r = %1 m").arg(formatNumber(radius)), radius, hs.steps(),
                          QPen(QColor(44, 160, 44), 1.4, Qt::DashLine));
        c.curves << level("width", tr("body width %1 m").arg(formatNumber(kRobotBodyWidth)), kRobotBodyWidth,
                          hs.steps(), QPen(QColor(200, 0, 0), 1.4, Qt::DotLine));
        top = std::max(top, radius);
        if (auto marks = collisionMarks(r, d)) c.curves << *marks;
    }
    c.yLabels << tr("distance (m)");
    c.yRanges << qMakePair(0.0, top * 1.1);
    return c;
}

// The summary curves the comparison of two laws shows (PlotDef::compared).
QVector<Curve> formationErrorCompared(const SimResult&, const HistorySeries& hs) {
    if (!hs.valid()) return {};
    return {line("e_max", tr("max over followers"), hs.times(), hs.formationError(0), QPen(Qt::black, 1.6))};
}

QVector<Curve> twinDeviationCompared(const SimResult& r, const HistorySeries& hs) {
    if (!hs.valid()) return {};
    QVector<Curve> out{
        line("deviation", tr("‖x − x*‖∞"), hs.times(), hs.twinDeviation(), QPen(QColor(31, 119, 180), 1.6))};
    // Each law's own Theorem 1 figure (for (5): Remark 1's), dashed; dotted where it is not guaranteed.
    if (r.hasReport && r.complete && r.report.theorem1Bound)
        out << level("theorem1",
                     r.report.theorem1Guaranteed
                         ? tr("Theorem 1 bound = %1").arg(formatNumber(*r.report.theorem1Bound))
                         : tr("Theorem 1 figure = %1, not guaranteed").arg(formatNumber(*r.report.theorem1Bound)),
                     *r.report.theorem1Bound, hs.steps(),
                     QPen(QColor(200, 0, 0), 1.6, r.report.theorem1Guaranteed ? Qt::DashLine : Qt::DotLine));
    return out;
}

QVector<Curve> minDistanceCompared(const SimResult& r, const HistorySeries& hs) {
    if (!hs.valid()) return {};
    const QVector<double> d = hs.minDistance();
    QVector<Curve> out{line("mindist", tr("min ‖x_i − x_j‖₂"), hs.times(), d, QPen(QColor(31, 119, 180), 1.6))};
    if (auto marks = collisionMarks(r, d)) out << *marks;  // each law's own collisions
    return out;
}

}  // namespace

void addComparison(PlotContent& c, const PlotDef& def, const SimResult& main, const SimResult& other) {
    if (!def.compared) return;
    const HistorySeries mainSeries(main), otherSeries(other);
    const QString mainLaw = lawLabel(main.scenario.controller.law);
    for (Curve k : def.compared(main, mainSeries)) {
        auto same = std::find_if(c.curves.begin(), c.curves.end(), [&](const Curve& e) { return e.id == k.id; });
        if (same != c.curves.end()) {
            same->name = mainLaw + QStringLiteral(": ") + same->name;
            continue;
        }
        k.name = mainLaw + QStringLiteral(": ") + k.name;
        c.curves << k;
    }
    const QString otherLaw = lawLabel(other.scenario.controller.law);
    for (Curve k : def.compared(other, otherSeries)) {
        k.id = QStringLiteral("compare_") + k.id;
        k.name = otherLaw + QStringLiteral(": ") + k.name;
        k.pen.setColor(compareColor());
        k.pen.setWidthF(std::max(k.pen.widthF(), 1.8));
        const int row = std::clamp(k.row, 0, std::max(0, static_cast<int>(c.yRanges.size()) - 1));
        if (row < c.yRanges.size()) c.yRanges[row].second = std::max(c.yRanges[row].second, maxOf(k.v) * 1.1);
        c.curves << k;
    }
}

const PlotDef& plotDef(PlotKind kind) {
    static const PlotDef defs[] = {
        {PlotKind::Inputs, tr("Inputs"), tr("Inputs u\u1d62(t) of robot i (Fig. 8)"), 3, false, true, &inputs, nullptr},
        {PlotKind::FormationError, tr("Formation error"), tr("Formation error with the Lemma 1 bound"), 1, true, false,
         &formationError, &formationErrorCompared},
        {PlotKind::TwinDeviation, tr("‖x − x*‖ and Theorem 1"),
         tr("Quantization effect ‖x(t) − x*(t)‖∞ with the Theorem 1 bound"), 1, true, false, &twinDeviation,
         &twinDeviationCompared},
        {PlotKind::MinDistance, tr("Min distance"), tr("Minimum inter-robot distance"), 1, true, false, &minDistance,
         &minDistanceCompared},
    };
    for (const PlotDef& d : defs)
        if (d.kind == kind) return d;
    return defs[0];
}

}  // namespace fd
