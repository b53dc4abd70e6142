#include "design/sweepplot.h"

#include "atomicwrite.h"
#include "plots/plotexport.h"
#include "sim/checks.h"

#include <QClipboard>
#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QRegularExpression>
#include <QStringList>
#include <QToolTip>

#include <cmath>

namespace fd {

namespace {

using formation::Report;

double orNaN(std::optional<double> v) { return v && std::isfinite(*v) ? *v : NAN; }
double theorem1(const Report& r) { return orNaN(r.theorem1Bound); }
double lemma1(const Report& r) { return orNaN(r.lemma1Bound); }
double index(const Report& r) { return r.simulated ? r.run.performanceIndex : NAN; }
double finalError(const Report& r) { return r.simulated ? r.run.finalFormationError : NAN; }

struct Series {
    const char* name;
    const char* label;
    QColor color;
    double (*value)(const Report&);
};
const Series kSeries[] = {
    {"theorem1", "Theorem 1 (21)", QColor(200, 40, 40), &theorem1},
    {"lemma1", "Lemma 1 (13)", QColor(230, 140, 20), &lemma1},
    {"index", "index (19), run", QColor(30, 90, 200), &index},
    {"final", "final error, run", QColor(40, 150, 70), &finalError},
};

QString axisLabel(const formation::SweepParameter* p) {
    for (const formation::ParameterSpec* s : formation::allParameters())
        if (std::string_view(s->key) == p->key) return QString::fromUtf8(s->symbol) + " (" + p->key + ")";
    return QString::fromUtf8(p->key == std::string_view("rotation_divisions") ? "m (rotation step \u03c0/m)" : p->key);
}

/// Position of v among sorted values as a fractional index (for marks on the heatmap).
std::optional<double> fractionalIndex(const std::vector<double>& values, double v) {
    if (values.empty()) return std::nullopt;
    if (values.size() == 1) return v == values[0] ? std::optional<double>(0.0) : std::nullopt;
    const bool up = values.back() >= values.front();
    for (std::size_t k = 0; k + 1 < values.size(); ++k) {
        const double a = values[k], b = values[k + 1];
        if ((up && v >= a && v <= b) || (!up && v <= a && v >= b))
            return static_cast<double>(k) + (b == a ? 0.0 : (v - a) / (b - a));
    }
    return std::nullopt;
}

void verticalMark(QCustomPlot* plot, double x, const QColor& color, const QString& label, const QString& name,
                  int row) {
    auto* line = new QCPItemStraightLine(plot);
    line->setObjectName(name);
    line->setPen(QPen(color, 1.5, Qt::DashLine));
    line->point1->setCoords(x, 1.0);
    line->point2->setCoords(x, 2.0);
    auto* text = new QCPItemText(plot);
    text->setObjectName(name);
    text->setText(label);
    text->setColor(color);
    text->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    text->position->setTypeX(QCPItemPosition::ptPlotCoords);
    text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    text->position->setCoords(x, 0.0);
    text->setPadding(QMargins(4, 2 + 15 * row, 0, 0));
}

}  // namespace

SweepPlot::SweepPlot(View view, QWidget* parent) : QCustomPlot(parent), view_(view) {
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    setMouseTracking(true);  // hovers show the point's values
    setAutoAddPlottableToLegend(false);
    legend->setVisible(true);
    legend->setFont(QFont(font().family(), font().pointSize() - 1));
    legend->setFillOrder(QCPLegend::foColumnsFirst);
    legend->setWrap(2);  // two entries a row: a dock-wide legend never clips its names
    axisRect()->insetLayout()->take(legend);  // below the axes: it never covers data
    plotLayout()->addElement(1, 0, legend);
    plotLayout()->setRowStretchFactor(1, 0.001);
    setMinimumSize(240, 140);
    setToolTip(view == View::TradeOff
                   ? tr("Theorem 1 bound against the steps the twin needs to settle, one point per \u03ba of the "
                        "sweep; click a point to set \u03ba (one undo step)")
                   : tr("The figures of every sweep point; click a point to set the parameter (one undo step); "
                        "right-click to export"));
    clear();
}

QString SweepPlot::heading() const {
    if (view_ == View::TradeOff) return tr("Trade-off: Theorem 1 bound vs settling steps");
    if (result_ && result_->parameters.size() == 2) return tr("Theorem 1 bound over two parameters");
    return tr("Bounds and measured figures of the sweep");
}

void SweepPlot::clear() {
    result_.reset();
    rebuild();
}

void SweepPlot::setResult(std::shared_ptr<const formation::SweepResult> result, std::vector<double> current,
                          const Report& currentReport, bool logX) {
    result_ = std::move(result);
    current_ = std::move(current);
    currentReport_ = currentReport;
    logX_ = logX;
    rebuild();
}

void SweepPlot::setCurrent(std::vector<double> current) {
    current_ = std::move(current);
    rebuild();
}

void SweepPlot::setLogY(bool on) {
    logY_ = on;
    rebuild();
}

QCPGraph* SweepPlot::graphNamed(const QString& name) const {
    for (int i = 0; i < graphCount(); ++i)
        if (graph(i)->name() == name || graph(i)->objectName() == name) return graph(i);
    return nullptr;
}

void SweepPlot::rebuild() {
    clearPlottables();
    clearItems();
    legend->clearItems();
    map_ = nullptr;
    if (scale_) {
        plotLayout()->remove(scale_);
        scale_ = nullptr;
        plotLayout()->simplify();
    }
    xAxis->setScaleType(QCPAxis::stLinear);
    xAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
    yAxis->setScaleType(QCPAxis::stLinear);
    yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
    xAxis->setLabel(QString());
    yAxis->setLabel(QString());
    legend->setVisible(true);
    auto message = [this](const QString& text) {
        auto* t = new QCPItemText(this);
        t->position->setType(QCPItemPosition::ptAxisRectRatio);
        t->position->setCoords(0.5, 0.5);
        t->setText(text);
        t->setColor(Qt::darkGray);
        legend->setVisible(false);
    };
    if (!result_ || result_->points.empty())
        message(tr("No sweep yet: choose a parameter and a range, then Run"));
    else if (view_ == View::TradeOff)
        buildTradeOff();
    else if (result_->parameters.size() == 2)
        buildHeatmap();
    else if (result_->parameters.size() == 1)
        buildCurves();
    else
        message(tr("Plots show one or two parameters"));
    replot();
}

void SweepPlot::buildCurves() {
    const auto& pts = result_->points;
    xAxis->setLabel(axisLabel(result_->parameters[0]));
    yAxis->setLabel(logY_ ? tr("bound / error (log)") : tr("bound / error"));
    if (logX_) {
        xAxis->setScaleType(QCPAxis::stLogarithmic);
        xAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    }
    if (logY_) {
        yAxis->setScaleType(QCPAxis::stLogarithmic);
        yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    }
    double lo = INFINITY, hi = -INFINITY;
    const auto guaranteed = [&](std::size_t k) { return pts[k].error.empty() && pts[k].report.theorem1Guaranteed; };
    for (const Series& s : kSeries) {
        QCPGraph* g = addGraph();
        g->setName(s.label);
        g->setObjectName(s.name);
        g->setPen(QPen(s.color, 2));
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, s.color, Qt::white, 5));
        // Theorem 1 where its premises fail is a figure, not a bound: its own dashed, hollow curve
        // (joined to the guaranteed one at the switch), never the solid red line.
        QCPGraph* u = nullptr;
        if (s.value == &theorem1) {
            u = addGraph();
            u->setName(tr("(21) not guaranteed"));
            u->setObjectName("theorem1_unguaranteed");
            u->setPen(QPen(QColor(150, 150, 150), 1.6, Qt::DashLine));
            u->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(150, 150, 150), Qt::white, 5));
        }
        bool unguaranteedShown = false;
        for (std::size_t k = 0; k < pts.size(); ++k) {
            const auto& p = pts[k];
            double y = p.error.empty() ? s.value(p.report) : NAN;
            if (logY_ && !(y > 0)) y = NAN;
            if (u) {
                const bool near =
                    !guaranteed(k) || (k > 0 && !guaranteed(k - 1)) || (k + 1 < pts.size() && !guaranteed(k + 1));
                u->addData(p.values[0], near ? y : NAN);
                unguaranteedShown |= !guaranteed(k) && std::isfinite(y);
                g->addData(p.values[0], guaranteed(k) ? y : NAN);
            } else {
                g->addData(p.values[0], y);
            }
            if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
        }
        if (g->dataCount() > 0 && std::isfinite(hi)) g->addToLegend();
        if (u && unguaranteedShown) u->addToLegend();
        if (s.value == &lemma1) noteWhereLemma1Stops(g);
    }
    // A margin around the points, so the marks on the first and last one show.
    const double x0 = std::min(pts.front().values[0], pts.back().values[0]);
    const double x1 = std::max(pts.front().values[0], pts.back().values[0]);
    if (logX_)
        xAxis->setRange(x0 / 1.12, x1 * 1.12);
    else
        xAxis->setRange(x0 - 0.03 * (x1 - x0), x1 + 0.03 * (x1 - x0));
    if (xAxis->range().size() == 0) xAxis->setRange(x0 * 0.9, x0 * 1.1);
    if (std::isfinite(lo)) yAxis->setRange(logY_ ? lo / 1.5 : 0.0, logY_ ? hi * 1.5 : hi * 1.1);
    addMarks();
}

void SweepPlot::noteWhereLemma1Stops(QCPGraph* lemma) {
    // The Lemma 1 curve ends where its premises stop holding (sat acts, a premise fails): its legend
    // entry says so; a hover on a point there says why.
    const auto& pts = result_->points;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        const bool here = pts[k].error.empty() && std::isfinite(lemma1(pts[k].report));
        const bool next = pts[k + 1].error.empty() && std::isfinite(lemma1(pts[k + 1].report));
        if (here != next) {
            lemma->setName(lemma->name() + tr(" if applicable"));
            return;
        }
    }
}

QString SweepPlot::pointText(int k) const {
    if (!result_ || k < 0 || k >= static_cast<int>(result_->points.size())) return {};
    const auto& p = result_->points[static_cast<std::size_t>(k)];
    QStringList head;
    for (std::size_t a = 0; a < result_->parameters.size() && a < p.values.size(); ++a)
        head << QStringLiteral("%1 = %2")
                    .arg(axisLabel(result_->parameters[a]).section(' ', 0, 0))
                    .arg(p.values[a], 0, 'g', 4);
    QStringList lines{tr("Point %1: %2").arg(k + 1).arg(head.join(QStringLiteral(", ")))};
    if (!p.error.empty()) return lines.join('\n') + '\n' + QString::fromStdString(p.error);
    const Report& r = p.report;
    if (r.theorem1Bound && r.theorem1Guaranteed)
        lines << tr("Theorem 1: E \u2264 %1, guaranteed").arg(formatNumber(*r.theorem1Bound));
    else if (r.theorem1Bound)
        lines << tr("Theorem 1 figure %1, not guaranteed: %2")
                     .arg(formatNumber(*r.theorem1Bound),
                          QString::fromStdString(r.theorem1Note).remove(QRegularExpression("^not guaranteed: ")));
    else
        lines << tr("Theorem 1: no finite bound (%1)").arg(QString::fromStdString(r.theorem1.reason));
    lines << (r.lemma1Bound ? tr("Lemma 1: \u2264 %1").arg(formatNumber(*r.lemma1Bound))
                            : tr("Lemma 1: %1").arg(QString::fromStdString(r.lemma1Note)));
    if (r.simulated)
        lines << tr("index (19) %1, final error %2")
                     .arg(formatNumber(r.run.performanceIndex), formatNumber(r.run.finalFormationError));
    return lines.join('\n');
}

void SweepPlot::mouseMoveEvent(QMouseEvent* e) {
    QCustomPlot::mouseMoveEvent(e);
    if (e->buttons() != Qt::NoButton) return;  // dragging pans
    const auto k = pointAt(e->position());
    hover_ = k ? pointText(*k) : QString();
    if (k)
        QToolTip::showText(e->globalPosition().toPoint(), hover_, this);
    else
        QToolTip::hideText();
}

void SweepPlot::addMarks() {
    const auto& pts = result_->points;
    int row = 0;
    if (std::string_view(result_->parameters[0]->key) == "kappa") {
        std::optional<double> km;
        for (const auto& p : pts)
            if (p.error.empty() && p.report.c2.kappaMax) km = p.report.c2.kappaMax;
        if (km)
            verticalMark(this, *km, QColor(200, 40, 40), tr("\u03ba_max = %1").arg(*km, 0, 'g', 4), "kappaMax", row++);
    }
    if (!current_.empty())
        verticalMark(this, current_[0], Qt::darkGray, tr("now %1").arg(current_[0], 0, 'g', 4), "current", row++);
    if (result_->best) {
        const auto& b = pts[*result_->best];
        QCPGraph* g = addGraph();
        g->setObjectName("best");
        g->setName(tr("best"));
        g->setLineStyle(QCPGraph::lsNone);
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssStar, QColor(200, 40, 40), 14));
        g->addData(b.values[0], theorem1(b.report));
        g->addToLegend();
    }
}

void SweepPlot::buildHeatmap() {
    const auto& axes = result_->axes;
    const int n1 = static_cast<int>(axes[0].size()), n2 = static_cast<int>(axes[1].size());
    xAxis->setLabel(axisLabel(result_->parameters[0]));
    yAxis->setLabel(axisLabel(result_->parameters[1]));
    auto ticks = [](const std::vector<double>& v) {
        auto t = QSharedPointer<QCPAxisTickerText>(new QCPAxisTickerText);
        const int every = std::max(1, static_cast<int>(v.size()) / 6);
        for (std::size_t k = 0; k < v.size(); k += static_cast<std::size_t>(every))
            t->addTick(static_cast<double>(k), QString::number(v[k], 'g', 3));
        return t;
    };
    xAxis->setTicker(ticks(axes[0]));
    yAxis->setTicker(ticks(axes[1]));
    map_ = new QCPColorMap(xAxis, yAxis);
    map_->setName(tr("log10 Theorem 1 bound"));
    map_->data()->setSize(n1, n2);
    map_->data()->setRange(QCPRange(0, std::max(n1 - 1, 1)), QCPRange(0, std::max(n2 - 1, 1)));
    for (const auto& p : result_->points) {
        const int i = p.index / n2, j = p.index % n2;
        const double b = p.error.empty() ? theorem1(p.report) : NAN;
        map_->data()->setCell(i, j, b > 0 ? std::log10(b) : NAN);
    }
    QCPColorGradient gradient(QCPColorGradient::gpThermal);
    gradient.setNanHandling(QCPColorGradient::nhTransparent);
    map_->setGradient(gradient);
    map_->rescaleDataRange(true);
    scale_ = new QCPColorScale(this);
    plotLayout()->addElement(0, 1, scale_);
    scale_->setLabel(tr("log\u2081\u2080 Theorem 1 bound"));
    map_->setColorScale(scale_);
    map_->rescaleDataRange(true);
    xAxis->setRange(-0.5, n1 - 0.5);
    yAxis->setRange(-0.5, n2 - 0.5);
    legend->setVisible(true);
    auto mark = [this](double x, double y, QCPScatterStyle::ScatterShape shape, const QColor& c, const QString& name,
                       const QString& label) {
        QCPGraph* g = addGraph();
        g->setObjectName(name);
        g->setName(label);
        g->setLineStyle(QCPGraph::lsNone);
        g->setScatterStyle(QCPScatterStyle(shape, QPen(c, 2), Qt::NoBrush, 14));
        g->addData(x, y);
        g->addToLegend();
    };
    // Cells whose figure is not guaranteed (sat acts, a premise fails): crossed out.
    QCPGraph* crossed = addGraph();
    crossed->setObjectName("unguaranteed");
    crossed->setName(tr("not guaranteed"));
    crossed->setLineStyle(QCPGraph::lsNone);
    crossed->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssCross, QPen(QColor(235, 235, 235), 1.5), Qt::NoBrush, 9));
    for (const auto& p : result_->points)
        if (p.error.empty() && p.report.theorem1Bound && !p.report.theorem1Guaranteed)
            crossed->addData(p.index / n2, p.index % n2);
    if (crossed->dataCount() > 0) crossed->addToLegend();
    if (result_->best) {
        const int k = result_->points[*result_->best].index;
        mark(k / n2, k % n2, QCPScatterStyle::ssStar, QColor(255, 190, 0), "best", tr("best"));
    }
    if (current_.size() == 2) {
        const auto x = fractionalIndex(axes[0], current_[0]), y = fractionalIndex(axes[1], current_[1]);
        if (x && y) mark(*x, *y, QCPScatterStyle::ssCrossCircle, Qt::cyan, "current", tr("now"));
    }
}

void SweepPlot::buildTradeOff() {
    if (result_->parameters.size() != 1 || std::string_view(result_->parameters[0]->key) != "kappa") {
        auto* t = new QCPItemText(this);
        t->position->setType(QCPItemPosition::ptAxisRectRatio);
        t->position->setCoords(0.5, 0.5);
        t->setText(tr("The trade-off needs a sweep of \u03ba alone"));
        t->setColor(Qt::darkGray);
        legend->setVisible(false);
        return;
    }
    xAxis->setLabel(tr("settling steps, certified worst case (log)"));
    yAxis->setLabel(tr("bound / error (log)"));
    for (QCPAxis* a : {xAxis, yAxis}) {
        a->setScaleType(QCPAxis::stLogarithmic);
        a->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    }
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (const Series& s : kSeries) {
        if (s.value == &lemma1) continue;
        auto* c = new QCPCurve(xAxis, yAxis);
        c->setName(s.label);
        c->setObjectName(s.name);
        c->setPen(QPen(s.color, 2));
        c->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, s.color, Qt::white, 5));
        for (const auto& p : result_->points) {
            if (!p.error.empty() || !p.report.settlingSteps) continue;
            const double x = *p.report.settlingSteps, y = s.value(p.report);
            if (!(y > 0)) continue;
            c->addData(p.values[0], x, y);  // ordered by kappa
            xlo = std::min(xlo, x), xhi = std::max(xhi, x), ylo = std::min(ylo, y), yhi = std::max(yhi, y);
        }
        if (c->dataCount() > 0) c->addToLegend();
    }
    if (currentReport_.settlingSteps && currentReport_.theorem1Bound) {
        QCPGraph* g = addGraph();
        g->setObjectName("current");
        g->setName(tr("now (\u03ba = %1)").arg(current_.empty() ? 0.0 : current_[0], 0, 'g', 3));
        g->setLineStyle(QCPGraph::lsNone);
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QPen(Qt::black, 2), Qt::NoBrush, 14));
        g->addData(*currentReport_.settlingSteps, *currentReport_.theorem1Bound);
        g->addToLegend();
    }
    if (std::isfinite(xlo)) {
        xAxis->setRange(xlo / 1.3, xhi * 1.3);
        yAxis->setRange(ylo / 1.5, yhi * 1.5);
    }
}

std::optional<QPointF> SweepPlot::pixelOf(std::size_t k) const {
    if (!result_ || k >= result_->points.size()) return std::nullopt;
    const auto& p = result_->points[k];
    if (view_ == View::TradeOff) {
        if (!p.report.settlingSteps || !(theorem1(p.report) > 0)) return std::nullopt;
        return QPointF(xAxis->coordToPixel(*p.report.settlingSteps), yAxis->coordToPixel(theorem1(p.report)));
    }
    if (result_->parameters.size() == 2) {
        const int n2 = static_cast<int>(result_->axes[1].size());
        return QPointF(xAxis->coordToPixel(p.index / n2), yAxis->coordToPixel(p.index % n2));
    }
    const double y = theorem1(p.report);
    return QPointF(xAxis->coordToPixel(p.values[0]),
                   std::isfinite(y) && y > 0 ? yAxis->coordToPixel(y) : axisRect()->center().y());
}

std::optional<int> SweepPlot::pointAt(QPointF pos) const {
    if (!result_ || !axisRect()->rect().contains(pos.toPoint())) return std::nullopt;
    if (view_ != View::TradeOff && result_->parameters.size() == 2) {
        const int n1 = static_cast<int>(result_->axes[0].size()), n2 = static_cast<int>(result_->axes[1].size());
        const long i = std::lround(xAxis->pixelToCoord(pos.x())), j = std::lround(yAxis->pixelToCoord(pos.y()));
        if (i < 0 || j < 0 || i >= n1 || j >= n2) return std::nullopt;
        const int index = static_cast<int>(i) * n2 + static_cast<int>(j);
        for (std::size_t k = 0; k < result_->points.size(); ++k)
            if (result_->points[k].index == index) return static_cast<int>(k);
        return std::nullopt;
    }
    std::optional<int> best;
    double bestDistance = 14.0;  // pixels
    for (std::size_t k = 0; k < result_->points.size(); ++k) {
        const auto px = pixelOf(k);
        if (!px) continue;
        const double d =
            view_ == View::TradeOff ? std::hypot(px->x() - pos.x(), px->y() - pos.y()) : std::abs(px->x() - pos.x());
        if (d < bestDistance) bestDistance = d, best = static_cast<int>(k);
    }
    return best;
}

void SweepPlot::mousePressEvent(QMouseEvent* e) {
    pressPos_ = e->pos();
    QCustomPlot::mousePressEvent(e);
}

void SweepPlot::mouseReleaseEvent(QMouseEvent* e) {
    QCustomPlot::mouseReleaseEvent(e);
    if (e->button() != Qt::LeftButton || (e->pos() - pressPos_).manhattanLength() > 4) return;
    if (const auto k = pointAt(e->position())) emit pointClicked(*k);
}

bool SweepPlot::exportTo(const QString& fileName, QString* error) {
    if (QFileInfo(fileName).suffix().toLower() != "csv") return exportPlot(this, fileName, heading(), error);
    QString why;
    if (writeFileAtomically(fileName, csvText().toUtf8(), &why)) return true;
    if (error) *error = tr("%1: cannot write the CSV: %2 (the previous file is unchanged)").arg(fileName, why);
    return false;
}

QString SweepPlot::csvText() const {
    return result_ ? QString::fromStdString(formation::sweepToCsv(*result_)) : QString();
}

void SweepPlot::exportDialog(const QString& suffix) {
    const QString filter = suffix == "svg"   ? tr("SVG drawing (*.svg)")
                           : suffix == "pdf" ? tr("PDF (*.pdf)")
                           : suffix == "csv" ? tr("CSV table (*.csv)")
                                             : tr("PNG image (*.png)");
    QString file = QFileDialog::getSaveFileName(this, tr("Export sweep"), QStringLiteral("sweep.") + suffix, filter);
    if (file.isEmpty()) return;
    if (QFileInfo(file).suffix().isEmpty()) file += '.' + suffix;
    QString error;
    if (!exportTo(file, &error)) QMessageBox::warning(this, tr("Export sweep"), error);
}

void SweepPlot::contextMenuEvent(QContextMenuEvent* e) {
    QMenu menu(this);
    if (view_ == View::Curves && (!result_ || result_->parameters.size() == 1)) {
        QAction* log = menu.addAction(tr("&Log scale"));
        log->setCheckable(true);
        log->setChecked(logY_);
        log->setToolTip(tr("Logarithmic y axis (the default: bounds and measured errors differ by decades)"));
        connect(log, &QAction::toggled, this, &SweepPlot::setLogY);
        menu.addSeparator();
    }
    for (const char* s : {"png", "svg", "pdf", "csv"}) {
        QAction* a = menu.addAction(tr("Export as %1\u2026").arg(QString(s).toUpper()), this,
                                    [this, suffix = QString(s)] { exportDialog(suffix); });
        a->setEnabled(result_ != nullptr || QString(s) != "csv");
    }
    menu.addAction(tr("&Copy data as CSV"), this, [this] { QGuiApplication::clipboard()->setText(csvText()); })
        ->setEnabled(result_ != nullptr);
    menu.exec(e->globalPos());
}

}  // namespace fd
