#include "plots/simplot.h"

#include "plots/historyseries.h"
#include "sim/checks.h"

#include <algorithm>
#include <cmath>

namespace fd {

namespace {

QString sub(int n) {
    static const QString digits = QStringLiteral("₀₁₂₃₄₅₆₇₈₉");
    QString s;
    for (QChar c : QString::number(n)) s += digits[c.digitValue()];
    return s;
}

QColor paletteColor(int k) {
    static const QColor c[] = {QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44), QColor(148, 103, 189),
                               QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127), QColor(188, 189, 34),
                               QColor(23, 190, 207)};
    return c[k % 9];
}

double maxOf(const QVector<double>& v) { return v.isEmpty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
double minOf(const QVector<double>& v) { return v.isEmpty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

} // namespace

QString SimPlot::title(Kind kind) {
    switch (kind) {
    case Kind::Inputs: return tr("Inputs u_i(t) of robot i (Fig. 8)");
    case Kind::FormationError: return tr("Formation error with the Lemma 1 bound");
    case Kind::TwinDeviation: return tr("Quantization effect ‖x(t) − x*(t)‖∞ with the Theorem 1 bound");
    case Kind::MinDistance: return tr("Minimum inter-robot distance");
    }
    return {};
}

SimPlot::SimPlot(Kind kind, QWidget* parent) : QCustomPlot(parent), kind_(kind) {
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    setNoAntialiasingOnDrag(true);
    setAutoAddPlottableToLegend(false);
    plotLayout()->clear();
    heading_ = new QCPTextElement(this, title(kind), QFont(font().family(), font().pointSize(), QFont::Bold));
    plotLayout()->addElement(0, 0, heading_);
    auto* group = new QCPMarginGroup(this);
    const int rows = kind == Kind::Inputs ? 3 : 1;
    for (int r = 0; r < rows; ++r) {
        auto* rect = new QCPAxisRect(this);
        plotLayout()->addElement(r + 1, 0, rect);
        rect->setMarginGroup(QCP::msLeft | QCP::msRight, group);
        rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
        rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
        auto* legend = new QCPLegend;
        rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
        legend->setLayer(QStringLiteral("legend"));
        QFont f = font();
        f.setPointSizeF(f.pointSizeF() * 0.85);
        legend->setFont(f);
        legend->setBrush(QColor(255, 255, 255, 210));
        legend->setVisible(kind != Kind::Inputs);  // the axis labels name the three inputs
        if (kind == Kind::Inputs) rect->axis(QCPAxis::atLeft)->ticker()->setTickCount(3);
        rect->axis(QCPAxis::atBottom)->setLabel(r == rows - 1 ? tr("t (steps)") : QString());
        rects_ << rect;
    }
    // One time axis for the stacked plots.
    for (QCPAxisRect* a : rects_)
        for (QCPAxisRect* b : rects_)
            if (a != b)
                connect(a->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
                        b->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
    setMinimumHeight(kind == Kind::Inputs ? 260 : 150);
    // The time cursors have a layer of their own with its own paint buffer:
    // a new t redraws that layer only, not the (possibly long) graphs.
    addLayer(QStringLiteral("cursor"), layer(QStringLiteral("main")), limAbove);
    layer(QStringLiteral("cursor"))->setMode(QCPLayer::lmBuffered);
    connect(this, &QCustomPlot::afterReplot, this, [this] { fullReplotDue_ = false; });
    rebuild();
}

QCPGraph* SimPlot::graphNamed(const QString& name) const {
    for (int k = 0; k < graphCount(); ++k)
        if (graph(k)->objectName() == name) return graph(k);
    return nullptr;
}

bool SimPlot::exportTo(const QString& fileName) {
    if (fileName.endsWith(QStringLiteral(".pdf"), Qt::CaseInsensitive)) return savePdf(fileName);
    return savePng(fileName, 0, 0, 2.0);
}

void SimPlot::setResult(const SimResultPtr& result) {
    result_ = result;
    rebuild();
}

void SimPlot::setRobot(int robot) {
    if (robot == robot_) return;
    robot_ = robot;
    if (kind_ == Kind::Inputs) rebuild();
}

void SimPlot::setTime(int t) {
    t_ = t;
    for (QCPItemStraightLine* c : cursors_) {
        c->point1->setCoords(t, 0);
        c->point2->setCoords(t, 1);
    }
    // The queued full replot of new graphs draws the cursor too.
    if (!fullReplotDue_) layer(QStringLiteral("cursor"))->replot();
}

void SimPlot::showEvent(QShowEvent* e) {
    QCustomPlot::showEvent(e);
    if (fullReplotDue_) replot(rpQueuedReplot);
}

QCPGraph* SimPlot::addLine(QCPAxisRect* rect, const QString& name, const QVector<double>& t,
                           const QVector<double>& v, const QPen& pen) {
    QCPGraph* g = addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    g->setObjectName(name);
    g->setName(name);
    g->setData(t.mid(0, v.size()), v, true);
    g->setPen(pen);
    g->addToLegend(qobject_cast<QCPLegend*>(rect->insetLayout()->elementAt(0)));
    return g;
}

QCPGraph* SimPlot::addLevel(QCPAxisRect* rect, const QString& name, double level, const QPen& pen) {
    const double n = result_ ? std::max(1, result_->steps()) : 1;
    return addLine(rect, name, {0.0, n}, {level, level}, pen);
}

void SimPlot::addCursor(QCPAxisRect* rect) {
    auto* c = new QCPItemStraightLine(this);
    c->setLayer(QStringLiteral("cursor"));
    c->setClipAxisRect(rect);
    c->point1->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    c->point2->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    c->point1->setCoords(t_, 0);
    c->point2->setCoords(t_, 1);
    c->setPen(QPen(QColor(220, 0, 0, 160), 1.5, Qt::SolidLine));
    cursors_ << c;
}

void SimPlot::rebuild() {
    // The legends are ours (not QCustomPlot::legend): clearGraphs() would
    // leave their items pointing at the deleted graphs.
    for (QCPAxisRect* rect : rects_)
        if (auto* legend = qobject_cast<QCPLegend*>(rect->insetLayout()->elementAt(0))) legend->clearItems();
    clearGraphs();
    clearItems();
    cursors_.clear();
    static const SimResult kNone;
    const SimResult& src = result_ ? *result_ : kNone;
    const HistorySeries hs(src);
    const QVector<double> t = result_ ? hs.times() : QVector<double>{};
    const double n = std::max(1, hs.steps());
    const formation::Report* rep = result_ && result_->hasReport ? &result_->report : nullptr;
    auto rect0 = rects_.front();
    auto yAxis0 = rect0->axis(QCPAxis::atLeft);
    // Long runs: lines as segments without join geometry (a third of the
    // replot time at N = 1000, where the step plots are dense anyway).
    setPlottingHint(QCP::phFastPolylines, hs.steps() > 300);

    switch (kind_) {
    case Kind::Inputs: {
        const int i = robot_ + 1;
        heading_->setText(tr("Inputs of robot %1: u_i1, u_i2, u_i3 of eq. (8) (Fig. 8)").arg(i));
        const QString units[3] = {tr("(m)"), tr("(rad)"), tr("")};
        const double lo[3] = {0, -0.1, -0.15}, hi[3] = {0, 0.9, 1.15};
        for (int c = 0; c < 3; ++c) {
            const QVector<double> u = result_ ? hs.input(robot_, c) : QVector<double>{};
            const QString name = QStringLiteral("u%1%2").arg(sub(i), sub(c + 1));
            QCPGraph* g = addLine(rects_[c], name, t, u, QPen(paletteColor(c), 1.6));
            g->setObjectName(QStringLiteral("u_%1%2").arg(i).arg(c + 1));
            g->setLineStyle(QCPGraph::lsStepLeft);
            rects_[c]->axis(QCPAxis::atLeft)->setLabel(name + QStringLiteral(" ") + units[c]);
            if (c == 0) {
                const double a = std::min(0.0, minOf(u)), b = std::max(0.01, maxOf(u));
                rects_[c]->axis(QCPAxis::atLeft)->setRange(a - 0.1 * (b - a), b + 0.1 * (b - a));
            } else {
                rects_[c]->axis(QCPAxis::atLeft)->setRange(lo[c], hi[c]);
            }
        }
        break;
    }
    case Kind::FormationError: {
        const int followers = result_ ? static_cast<int>(result_->series.formationError.size()) : 0;
        double top = 0.01;
        for (int k = 0; k < followers; ++k) {
            const QVector<double> e = hs.formationError(k + 2);
            addLine(rect0, tr("robot %1 (quantized)").arg(k + 2), t, e, QPen(paletteColor(k), 1.3))
                ->setObjectName(QStringLiteral("e_%1").arg(k + 2));
            top = std::max(top, maxOf(e));
        }
        if (result_ && hs.robotCount() - 1 > followers) {
            const QVector<double> e = hs.formationError(0);
            addLine(rect0, tr("max over all followers (quantized)"), t, e, QPen(Qt::black, 1.3))->setObjectName("e_max");
            top = std::max(top, maxOf(e));
        }
        // Lemma 1 bounds the unquantized system: the twin's error is drawn against it.
        const QVector<double> twin = hs.twinFormationError();
        if (!twin.isEmpty()) {
            addLine(rect0, tr("twin x*: max_i ‖x*_i − x*_1 − r_i1‖ (Lemma 1)"), t, twin,
                    QPen(QColor(200, 0, 0), 1.8, Qt::DotLine))->setObjectName("twin_max");
            top = std::max(top, maxOf(twin));
        }
        if (rep && rep->lemma1Bound && result_->complete) {
            addLevel(rect0, tr("Lemma 1 bound (13) on the twin = %1 (d̄_1 over t = 0..%2)")
                                .arg(formatNumber(*rep->lemma1Bound)).arg(rep->d1Horizon - 1),
                     *rep->lemma1Bound, QPen(QColor(200, 0, 0), 1.5, Qt::DashLine))->setObjectName("lemma1");
            top = std::max(top, *rep->lemma1Bound);
        }
        yAxis0->setLabel(tr("‖x_i − x_1 − r_i1‖∞ (m)"));
        yAxis0->setRange(0, top * 1.1);
        break;
    }
    case Kind::TwinDeviation: {
        const QVector<double> d = hs.twinDeviation();
        addLine(rect0, tr("‖x − x*‖∞"), t, d, QPen(QColor(31, 119, 180), 1.6))->setObjectName("deviation");
        double top = std::max(0.01, maxOf(d));
        if (rep) {
            addLevel(rect0, tr("ē (Lemma 2) = %1").arg(formatNumber(rep->quantizationErrorBound)),
                     rep->quantizationErrorBound, QPen(QColor(255, 127, 14), 1.4, Qt::DotLine))->setObjectName("ebar");
            top = std::max(top, rep->quantizationErrorBound);
            if (rep->theorem1Bound) {
                // Without its premises the figure is a number, not a bound (the checks say which fail).
                const QString label = rep->theorem1Guaranteed
                                          ? tr("Theorem 1 bound (21) = %1").arg(formatNumber(*rep->theorem1Bound))
                                          : tr("Theorem 1 figure (21) = %1, not guaranteed (see Checks)")
                                                .arg(formatNumber(*rep->theorem1Bound));
                const QColor colour = rep->theorem1Guaranteed ? QColor(200, 0, 0) : QColor(150, 150, 150);
                addLevel(rect0, label, *rep->theorem1Bound, QPen(colour, 1.8, Qt::DashLine))->setObjectName("theorem1");
                top = std::max(top, *rep->theorem1Bound);
            } else {
                auto* note = new QCPItemText(this);
                note->setClipAxisRect(rect0);
                note->position->setType(QCPItemPosition::ptAxisRectRatio);
                note->position->setAxisRect(rect0);
                note->position->setCoords(0.02, 0.05);
                note->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
                const bool notComputed = rep->theorem1.reason.rfind("not computed", 0) == 0;
                note->setText(!result_->complete ? tr("Theorem 1 bound: being computed…")
                              : notComputed      ? tr("Theorem 1 bound %1").arg(QString::fromStdString(rep->theorem1.reason))
                                                 : tr("Theorem 1 bound not finite (see Checks)"));
                note->setColor(notComputed || !result_->complete ? QColor(120, 120, 120) : QColor(200, 0, 0));
                note->setObjectName("theorem1_note");
            }
        }
        yAxis0->setLabel(tr("‖x(t) − x*(t)‖∞ (m)"));
        yAxis0->setRange(0, top * 1.1);
        break;
    }
    case Kind::MinDistance: {
        const QVector<double> d = hs.minDistance();
        addLine(rect0, tr("min ‖x_i − x_j‖₂"), t, d, QPen(QColor(31, 119, 180), 1.6))->setObjectName("mindist");
        double top = std::max(0.01, maxOf(d));
        if (result_) {
            const double r = result_->scenario.avoidance.radius;
            addLevel(rect0, tr("radius r = %1 m").arg(formatNumber(r)), r,
                     QPen(QColor(44, 160, 44), 1.4, Qt::DashLine))->setObjectName("radius");
            addLevel(rect0, tr("body width %1 m").arg(formatNumber(kRobotBodyWidth)), kRobotBodyWidth,
                     QPen(QColor(200, 0, 0), 1.4, Qt::DotLine))->setObjectName("width");
            top = std::max(top, r);
            QVector<double> ct, cd;
            for (int k : result_->series.collisionTimes) { ct << k; cd << d.value(k); }
            if (!ct.isEmpty()) {
                QCPGraph* g = addLine(rect0, tr("collision"), ct, cd, QPen(Qt::red));
                g->setLineStyle(QCPGraph::lsNone);
                g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, Qt::red, 7));
                g->setObjectName("collisions");
            }
        }
        yAxis0->setLabel(tr("distance (m)"));
        yAxis0->setRange(0, top * 1.1);
        break;
    }
    }
    for (QCPAxisRect* rect : rects_) {
        rect->axis(QCPAxis::atBottom)->setRange(0, n);
        addCursor(rect);
    }
    // Hidden plots (other tabs) replot when shown, not for every result.
    fullReplotDue_ = true;
    if (isVisible()) replot(rpQueuedReplot);
}

void SimPlot::resetRange() { rebuild(); }

void SimPlot::mousePressEvent(QMouseEvent* e) {
    pressPos_ = e->pos();
    QCustomPlot::mousePressEvent(e);
}

void SimPlot::mouseReleaseEvent(QMouseEvent* e) {
    QCustomPlot::mouseReleaseEvent(e);
    if (e->button() != Qt::LeftButton || (e->pos() - pressPos_).manhattanLength() > 3 || !result_) return;
    for (QCPAxisRect* rect : rects_) {
        if (!rect->rect().contains(e->pos())) continue;
        const double x = rect->axis(QCPAxis::atBottom)->pixelToCoord(e->pos().x());
        if (std::isfinite(x)) emit timeClicked(std::clamp(static_cast<int>(std::lround(x)), 0, result_->steps()));
        return;
    }
}

void SimPlot::mouseDoubleClickEvent(QMouseEvent* e) {
    QCustomPlot::mouseDoubleClickEvent(e);
    resetRange();
}

} // namespace fd
