#include "plots/simplot.h"

#include "plots/historyseries.h"
#include "plots/plotexport.h"

#include <QClipboard>
#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QMenu>
#include <QMessageBox>
#include <algorithm>
#include <cmath>
#include <memory>

namespace fd {

QString SimPlot::title(Kind kind) { return plotDef(kind).title; }

SimPlot::SimPlot(Kind kind, QWidget* parent) : QCustomPlot(parent), kind_(kind) {
    const PlotDef& def = plotDef(kind);
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    setNoAntialiasingOnDrag(true);
    setAutoAddPlottableToLegend(false);
    plotLayout()->clear();
    heading_ = new QCPTextElement(this, def.title, QFont(font().family(), font().pointSize(), QFont::Bold));
    plotLayout()->addElement(0, 0, heading_);
    auto* group = new QCPMarginGroup(this);
    for (int r = 0; r < def.rows; ++r) {
        auto* rect = new QCPAxisRect(this);
        plotLayout()->addElement(r + 1, 0, rect);
        rect->setMarginGroup(QCP::msLeft | QCP::msRight, group);
        rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
        rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
        if (def.rows > 1) rect->axis(QCPAxis::atLeft)->ticker()->setTickCount(3);
        rect->axis(QCPAxis::atBottom)->setLabel(r == def.rows - 1 ? tr("t (steps)") : QString());
        rects_ << rect;
    }
    if (def.legend) {  // below the axes, wrapped in columns: never over the data
        legend_ = new QCPLegend;
        plotLayout()->addElement(def.rows + 1, 0, legend_);
        plotLayout()->setRowStretchFactor(def.rows + 1, 0.001);
        legend_->setLayer(QStringLiteral("legend"));
        legend_->setFillOrder(QCPLayoutGrid::foColumnsFirst);
        legend_->setWrap(3);
        legend_->setBorderPen(Qt::NoPen);
        legend_->setMargins(QMargins(4, 0, 4, 2));
        QFont f = font();
        f.setPointSizeF(f.pointSizeF() * 0.85);
        legend_->setFont(f);
    }
    // One time axis for the stacked plots.
    for (QCPAxisRect* a : rects_)
        for (QCPAxisRect* b : rects_)
            if (a != b)
                connect(a->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
                        b->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
    // Small minimums: the plots share a row below the canvas, which keeps at least half of the window.
    setMinimumHeight(def.rows > 1 ? 120 : 90);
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

void SimPlot::setResult(const SimResultPtr& result) {
    result_ = result;
    rebuild();
}

void SimPlot::setCompareResult(const SimResultPtr& result) {
    if (result == compare_) return;
    const bool shown = compare_ || result;
    compare_ = result;
    if (shown && plotDef(kind_).compared) rebuild();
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

QSize SimPlot::minimumSizeHint() const {
    const int heading = QFontMetrics(heading_->font()).horizontalAdvance(heading_->text());
    return QSize(std::max(260, heading + 24), minimumHeight());
}

void SimPlot::resizeEvent(QResizeEvent* e) {
    fitLegend();  // first: the replot of the new size lays the legend out
    QCustomPlot::resizeEvent(e);
}

void SimPlot::fitLegend() {
    // Up to three columns (row by row, as foColumnsFirst fills them), as many as the width holds, but
    // never so few that the legend takes almost half the height from the axes.
    if (!legend_ || legend_->elementCount() == 0) return;
    QVector<int> widths;
    int rowHeight = 0;
    for (int i = 0; i < legend_->itemCount(); ++i)  // the grid's cells in fill order; empty ones are null
        if (QCPAbstractLegendItem* item = legend_->item(i)) {
            widths << item->minimumOuterSizeHint().width();
            rowHeight = std::max(rowHeight, item->minimumOuterSizeHint().height() + legend_->rowSpacing());
        }
    if (widths.isEmpty()) return;
    const int room = width() - legend_->margins().left() - legend_->margins().right() - 8;
    int wrap = 3;
    for (; wrap > 1; --wrap) {
        QVector<int> column(wrap, 0);
        for (int i = 0; i < widths.size(); ++i) column[i % wrap] = std::max(column[i % wrap], widths[i]);
        int total = legend_->columnSpacing() * (wrap - 1);
        for (int c : column) total += c;
        if (total <= room) break;
    }
    auto rows = [&](int columns) { return (static_cast<int>(widths.size()) + columns - 1) / columns; };
    while (wrap < 3 && rows(wrap) * rowHeight > height() * 0.45) ++wrap;
    if (wrap == legend_->wrap()) return;
    legend_->setWrap(wrap);
    legend_->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);  // re-flows the items
    fullReplotDue_ = true;  // a hidden plot replots when shown
    if (isVisible()) replot(rpQueuedReplot);
}

void SimPlot::showEvent(QShowEvent* e) {
    QCustomPlot::showEvent(e);
    if (fullReplotDue_) replot(rpQueuedReplot);
}

void SimPlot::addCurve(const Curve& c) {
    QCPAxisRect* rect = rects_.value(std::clamp(c.row, 0, static_cast<int>(rects_.size()) - 1));
    QCPGraph* g = addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    g->setObjectName(c.id);
    g->setName(c.name);
    g->setData(c.t, c.v, true);
    g->setPen(c.pen);
    if (c.style == Curve::Style::Step) g->setLineStyle(QCPGraph::lsStepLeft);
    if (c.style == Curve::Style::Points) {
        g->setLineStyle(QCPGraph::lsNone);
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, c.pen.color(), 7));
    }
    if (legend_ && !c.name.isEmpty()) g->addToLegend(legend_);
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
    // The legend is ours (not QCustomPlot::legend): clearGraphs() would leave
    // its items pointing at the deleted graphs.
    if (legend_) legend_->clearItems();
    clearGraphs();
    clearItems();
    cursors_.clear();
    static const SimResult kNone;
    const SimResult& src = result_ ? *result_ : kNone;
    const HistorySeries hs(src);
    content_ = plotDef(kind_).build(src, hs, robot_);
    if (compare_ && result_) addComparison(content_, plotDef(kind_), *result_, *compare_);
    // Long runs: lines as segments without join geometry (a third of the
    // replot time at N = 1000, where the step plots are dense anyway).
    setPlottingHint(QCP::phFastPolylines, hs.steps() > 300);
    heading_->setText(content_.heading);
    // While the design is recomputed the bound lines are the old design's: grey, and named so.
    if (stale_)
        for (Curve& c : content_.curves)
            if (c.style == Curve::Style::Level && (c.id.startsWith("theorem1") || c.id.startsWith("lemma1"))) {
                c.pen.setColor(QColor(175, 175, 175));
                if (!c.name.isEmpty()) c.name += tr(" — previous design, being recomputed");
            }
    if (!userLog_) {
        // Bound lines far above the data (rows of the first axis): a log axis by default.
        double data = 0.0, bound = 0.0;
        for (const Curve& c : content_.curves) {
            if (c.row != 0) continue;
            double& peak = c.style == Curve::Style::Level ? bound : data;
            for (double v : c.v)
                if (std::isfinite(v)) peak = std::max(peak, v);
        }
        const bool wanted = logScaleAllowed() && data > 0.0 && bound > kAutoLogRatio * data;
        if (wanted != log_) {
            log_ = wanted;
            emit logScaleChanged(log_);
        }
    }
    for (const Curve& c : content_.curves) addCurve(c);
    for (int r = 0; r < rects_.size(); ++r) rects_[r]->axis(QCPAxis::atLeft)->setLabel(content_.yLabels.value(r));
    if (!content_.note.isEmpty()) {
        auto* note = new QCPItemText(this);
        note->setClipAxisRect(rects_.front());
        note->position->setType(QCPItemPosition::ptAxisRectRatio);
        note->position->setAxisRect(rects_.front());
        note->position->setCoords(0.02, 0.05);
        note->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
        note->setText(content_.note);
        note->setColor(content_.noteColor);
        note->setObjectName(content_.noteId);
    }
    const double n = std::max(1, hs.steps());
    for (QCPAxisRect* rect : rects_) {
        rect->axis(QCPAxis::atBottom)->setRange(0, n);
        addCursor(rect);
    }
    applyYRanges();
    fitLegend();
    // Hidden plots (other tabs) replot when shown, not for every result.
    fullReplotDue_ = true;
    if (isVisible()) replot(rpQueuedReplot);
}

void SimPlot::applyYRanges() {
    for (int r = 0; r < rects_.size(); ++r) {
        QCPAxis* y = rects_[r]->axis(QCPAxis::atLeft);
        if (!log_) {
            y->setScaleType(QCPAxis::stLinear);
            y->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
            if (rects_.size() > 1) y->ticker()->setTickCount(3);
            const auto range = content_.yRanges.value(r, qMakePair(0.0, 1.0));
            y->setRange(range.first, range.second);
            continue;
        }
        // Log scale: from the smallest positive value to the largest (bounds included), in decades.
        double lo = INFINITY, hi = 0;
        for (const Curve& c : content_.curves)
            if (c.row == r)
                for (double v : c.v)
                    if (v > 0 && std::isfinite(v)) {
                        lo = std::min(lo, v);
                        hi = std::max(hi, v);
                    }
        if (!(hi > 0)) lo = 1e-3, hi = 1;
        y->setScaleType(QCPAxis::stLogarithmic);
        y->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
        y->setRange(std::pow(10.0, std::floor(std::log10(lo))), std::pow(10.0, std::ceil(std::log10(hi * 1.01))));
    }
}

void SimPlot::setBoundsStale(bool stale) {
    if (stale == stale_) return;
    stale_ = stale;
    // Only plots that draw bound lines change; the others (inputs, min distance) are not rebuilt.
    const bool bounds = std::any_of(content_.curves.begin(), content_.curves.end(), [](const Curve& c) {
        return c.style == Curve::Style::Level && (c.id.startsWith("theorem1") || c.id.startsWith("lemma1"));
    });
    if (bounds) rebuild();
}

void SimPlot::setLogScale(bool on) {
    userLog_ = true;
    if (on == log_ || (on && !logScaleAllowed())) return;
    log_ = on;
    applyYRanges();
    replot(rpQueuedReplot);
    emit logScaleChanged(on);
}

void SimPlot::resetRange() {
    const double n = std::max(1, result_ ? result_->steps() : 1);
    for (QCPAxisRect* rect : rects_) rect->axis(QCPAxis::atBottom)->setRange(0, n);
    applyYRanges();
    replot(rpQueuedReplot);
}

QString SimPlot::csvText() const {
    // Curves on the time grid 0..N become columns; a bound is a constant column; markers are left out.
    QVector<const Curve*> cols;
    int rows = 0;
    for (const Curve& c : content_.curves) {
        if (c.style == Curve::Style::Points || c.v.isEmpty()) continue;
        cols << &c;
        if (c.style != Curve::Style::Level) rows = std::max(rows, static_cast<int>(c.v.size()));
    }
    auto quote = [](QString s) {
        if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"'))) return s;
        return QStringLiteral("\"") + s.replace(QStringLiteral("\""), QStringLiteral("\"\"")) + QStringLiteral("\"");
    };
    QStringList header{QStringLiteral("t")};
    for (const Curve* c : cols) header << quote(c->name.isEmpty() ? c->id : c->name);
    QString out = header.join(',') + '\n';
    for (int k = 0; k < rows; ++k) {
        QStringList line{QString::number(k)};
        for (const Curve* c : cols) {
            const bool constant = c->style == Curve::Style::Level;
            line << (constant || k < c->v.size() ? QString::number(c->v[constant ? 0 : k], 'g', 17) : QString());
        }
        out += line.join(',') + '\n';
    }
    return out;
}

bool SimPlot::exportTo(const QString& fileName, QString* error) {
    return exportPlot(this, fileName, content_.heading, error);
}

void SimPlot::exportDialog(const QString& suffix) {
    const QString filter = suffix == "svg"   ? tr("SVG drawing (*.svg)")
                           : suffix == "pdf" ? tr("PDF (*.pdf)")
                                             : tr("PNG image (*.png)");
    QString file = QFileDialog::getSaveFileName(this, tr("Export plot"), QStringLiteral("plot.") + suffix, filter);
    if (file.isEmpty()) return;
    if (QFileInfo(file).suffix().isEmpty()) file += '.' + suffix;
    QString error;
    if (!exportTo(file, &error)) QMessageBox::warning(this, tr("Export plot"), error);
}

QMenu* SimPlot::createContextMenu() {
    auto* menu = new QMenu(this);
    QAction* log = menu->addAction(tr("&Log scale"));
    log->setCheckable(true);
    log->setChecked(log_);
    log->setEnabled(logScaleAllowed());
    log->setToolTip(logScaleAllowed() ? tr("Logarithmic y axis: small measured values next to large bounds")
                                      : tr("Not for the inputs: they take negative values and zero"));
    connect(log, &QAction::toggled, this, &SimPlot::setLogScale);
    menu->addAction(tr("&Reset view"), this, &SimPlot::resetRange);
    menu->addSeparator();
    menu->addAction(tr("Export as &PNG\u2026"), this, [this] { exportDialog("png"); });
    menu->addAction(tr("Export as &SVG\u2026"), this, [this] { exportDialog("svg"); });
    menu->addAction(tr("Export as P&DF\u2026"), this, [this] { exportDialog("pdf"); });
    menu->addSeparator();
    menu->addAction(tr("&Copy data as CSV"), this, [this] { QGuiApplication::clipboard()->setText(csvText()); });
    return menu;
}

void SimPlot::contextMenuEvent(QContextMenuEvent* e) {
    QMenu* menu = createContextMenu();
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->popup(e->globalPos());
    e->accept();
}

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

}  // namespace fd
