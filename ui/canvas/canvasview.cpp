#include "canvas/canvasview.h"

#include "canvas/canvas.h"
#include "canvas/canvasmenu.h"
#include "canvas/formationscene.h"
#include "canvas/robotitem.h"
#include "canvas/tool.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPixmapCache>
#include <QScrollBar>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace fd::canvas {

CanvasView::CanvasView(FormationScene* scene, QWidget* parent) : QGraphicsView(scene, parent), scene_(scene) {
    setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    // Only what changed is repainted (a drag at 10 000 robots touches a few items); the grid
    // labels and the scale bar, fixed to the viewport, are repainted whole on a scroll
    // (scrollContentsBy) and on a zoom (QGraphicsView repaints everything then).
    setViewportUpdateMode(QGraphicsView::MinimalViewportUpdate);
    setMouseTracking(true);
    // The robots, targets and edges cache their pixmaps (DeviceCoordinateCache). Qt's default
    // 10 MB holds a few thousand of them: a design of 10 000 robots (40 000 items) would
    // re-render every item it repaints. 192 MB holds them at the zoom that fits such a design.
    QPixmapCache::setCacheLimit(std::max(QPixmapCache::cacheLimit(), 192 * 1024));
    setRubberBandSelectionMode(Qt::IntersectsItemShape);
    setToolTip(QString());
    scale(2.0, 2.0);
    centerOn(0, 0);
    // The empty design's hint covers the view: it comes and goes with a full repaint.
    auto hint = [this] {
        const bool empty = scene_->document()->scenario().robots.empty();
        if (empty != emptyHint_) viewport()->update();
        emptyHint_ = empty;
    };
    connect(scene_->document(), &Document::changed, this, hint);
    connect(scene_->document(), &Document::replaced, this, hint);
    hint();
}

void CanvasView::setTool(Tool* tool) {
    if (tool_ == tool) return;
    if (tool_) tool_->deactivate();
    tool_ = tool;
    if (tool_) {
        tool_->activate();
        setDragMode(tool_->usesRubberBand() ? QGraphicsView::RubberBandDrag : QGraphicsView::NoDrag);
        viewport()->setCursor(tool_->cursor());
        message(tool_->hint(), 6000);
    }
}

double CanvasView::zoom() const { return transform().m11(); }

RobotItem* CanvasView::robotAt(QPoint viewportPos) const {
    for (QGraphicsItem* it : items(viewportPos))
        if (auto* r = dynamic_cast<RobotItem*>(it)) return r;
    return nullptr;
}

void CanvasView::zoomIn() { zoomBy(1.25); }
void CanvasView::zoomOut() { zoomBy(0.8); }

void CanvasView::zoomBy(double factor) {
    const double z = zoom() * factor;
    if (z < 0.02 || z > 80) return;
    scale(factor, factor);
    emit zoomChanged(zoom() * kUnitsPerMetre);
}

void CanvasView::fitDesign() {
    // The design and what the docks add (the simulated trajectories), not every overlay item of the scene
    // (contentRect): items drawn at a fixed size on screen have scene bounds that depend on the zoom.
    QRectF r = fitContent_ ? fitContent_() : scene_->designRect();
    if (r.isEmpty()) r = QRectF(-100, -100, 200, 200);  // 2 m around the origin
    const double margin = std::max(r.width(), r.height()) * 0.04 + 10;
    fitInView(r.adjusted(-margin, -margin, margin, margin), Qt::KeepAspectRatio);
    emit zoomChanged(zoom() * kUnitsPerMetre);
}

void CanvasView::mousePressEvent(QMouseEvent* e) {
    if (e->button() == Qt::MiddleButton) {
        panning_ = true;
        panLast_ = e->pos();
        viewport()->setCursor(Qt::ClosedHandCursor);
        e->accept();
        return;
    }
    if (tool_ && tool_->mousePress(e)) {
        e->accept();
        return;
    }
    QGraphicsView::mousePressEvent(e);
}

void CanvasView::mouseMoveEvent(QMouseEvent* e) {
    emit cursorMoved(toModel(mapToScene(e->pos())));
    if (panning_) {
        const QPoint d = e->pos() - panLast_;
        panLast_ = e->pos();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        e->accept();
        return;
    }
    if (tool_ && tool_->mouseMove(e)) {
        e->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(e);
}

void CanvasView::mouseReleaseEvent(QMouseEvent* e) {
    if (panning_ && e->button() == Qt::MiddleButton) {
        panning_ = false;
        viewport()->setCursor(tool_ ? tool_->cursor() : QCursor());
        e->accept();
        return;
    }
    if (tool_ && tool_->mouseRelease(e)) {
        e->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(e);
}

void CanvasView::wheelEvent(QWheelEvent* e) {
    const double steps = e->angleDelta().y() / 120.0;
    if (steps == 0) return;
    if (e->modifiers() & Qt::ControlModifier) {
        RobotItem* r = robotAt(e->position().toPoint());
        int robot = r ? r->index() : -1;
        if (robot < 0 && !scene_->selectedRobots().isEmpty()) robot = scene_->selectedRobots().front();
        if (robot < 0) {
            message(tr("Ctrl+wheel rotates the robot under the cursor (or the selected robot)."));
            return;
        }
        // Successive notches on the same robot merge into one undo step.
        if (robot != wheelRobot_ || !wheelTimer_.isValid() || wheelTimer_.elapsed() > 800) {
            wheelRobot_ = robot;
            wheelDragId_ = Document::newDragId();
        }
        wheelTimer_.restart();
        const double theta = scene_->document()->scenario().robots[robot].theta;
        double next = theta + steps * 5.0 * M_PI / 180.0;
        next = std::remainder(next, 2 * M_PI);
        if (next <= -M_PI) next += 2 * M_PI;
        scene_->document()->rotateRobot(robot, next, wheelDragId_);
        message(tr("Robot %1: \u03b8 = %2\u00b0").arg(robot + 1).arg(radToDeg(next), 0, 'f', 1), 2000);
        e->accept();
        return;
    }
    zoomBy(std::pow(1.2, steps));
    e->accept();
}

void CanvasView::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Escape) {
        if (tool_) tool_->cancel();
        scene_->clearSelection();
        e->accept();
        return;
    }
    QGraphicsView::keyPressEvent(e);
}

void CanvasView::contextMenuEvent(QContextMenuEvent* e) {
    QMenu* menu = createCanvasMenu(this, e->pos());
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->popup(e->globalPos());
    e->accept();
}

QString CanvasView::scaleBarText() const {
    const double step = gridStepMetres();
    return step >= 1.0 ? tr("%1 m grid").arg(QString::number(step, 'g', 4))
                       : tr("%1 cm grid").arg(QString::number(step * 100.0, 'g', 4));
}

double CanvasView::gridStepMetres() const {
    const double pxPerMetre = zoom() * kUnitsPerMetre;
    for (double s : {0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
        if (s * pxPerMetre >= 28) return s;
    return 100.0;
}

void CanvasView::scrollContentsBy(int dx, int dy) {
    QGraphicsView::scrollContentsBy(dx, dy);
    viewport()->update();  // the labels stay where they are: no scrolled pixels
}

void CanvasView::drawBackground(QPainter* p, const QRectF& rect) {
    p->fillRect(rect, QColor(0xfa, 0xfb, 0xfc));
    const double step = gridStepMetres() * kUnitsPerMetre;
    const double major = step * 5;
    auto lines = [&](double s, const QPen& pen) {
        p->setPen(pen);
        for (double x = std::floor(rect.left() / s) * s; x <= rect.right(); x += s)
            p->drawLine(QPointF(x, rect.top()), QPointF(x, rect.bottom()));
        for (double y = std::floor(rect.top() / s) * s; y <= rect.bottom(); y += s)
            p->drawLine(QPointF(rect.left(), y), QPointF(rect.right(), y));
    };
    lines(step, QPen(QColor(0xe8, 0xeb, 0xef), 0));
    lines(major, QPen(QColor(0xd2, 0xd7, 0xde), 0));
    p->setPen(QPen(QColor(0xa9, 0xb1, 0xbc), 0));
    p->drawLine(QPointF(rect.left(), 0), QPointF(rect.right(), 0));
    p->drawLine(QPointF(0, rect.top()), QPointF(0, rect.bottom()));
}

namespace {
/// A grid label: shortest form (2.5 stays 2.5; the grid step may be 2.5 m), no "-0".
QString metres(double v) { return QString::number(std::fabs(v) < 1e-9 ? 0.0 : v, 'g', 6); }
}  // namespace

void CanvasView::drawForeground(QPainter* p, const QRectF&) {
    // Metric labels of the major grid lines along the top and left edges.
    const double stepM = gridStepMetres() * 5;
    const double step = stepM * kUnitsPerMetre;
    const QRectF vis = mapToScene(viewport()->rect()).boundingRect();
    p->save();
    p->resetTransform();
    QFont f = font();
    f.setPixelSize(10);
    p->setFont(f);
    p->setPen(QColor(0x6b, 0x75, 0x82));
    for (double x = std::ceil(vis.left() / step) * step; x <= vis.right(); x += step) {
        const QPoint v = mapFromScene(QPointF(x, 0));
        p->drawText(v.x() + 3, 12, metres(x / kUnitsPerMetre) + " m");
    }
    for (double y = std::ceil(vis.top() / step) * step; y <= vis.bottom(); y += step) {
        const QPoint v = mapFromScene(QPointF(0, y));
        if (v.y() > 20) p->drawText(3, v.y() - 3, metres(-y / kUnitsPerMetre) + " m");
    }
    if (scene_->document()->scenario().robots.empty()) {
        // First-run hint on an empty design.
        QFont big = font();
        big.setPixelSize(15);
        p->setFont(big);
        p->setPen(QColor(0x6b, 0x75, 0x82));
        p->drawText(viewport()->rect().adjusted(40, 0, -40, -60), Qt::AlignCenter | Qt::TextWordWrap,
                    tr("Empty design. Press R (Add robot) and click to place the leader, robot 1,\n"
                       "then the followers; S selects and moves, C connects j \u2192 i by dragging."));
        p->setFont(f);
    }
    // Scale bar, bottom left.
    const double barPx = gridStepMetres() * kUnitsPerMetre * zoom();
    const int y0 = viewport()->height() - 14;
    p->setPen(QPen(QColor(0x3a, 0x44, 0x52), 2));
    p->drawLine(QPointF(12, y0), QPointF(12 + barPx, y0));
    p->drawText(QPointF(16 + barPx, y0 + 4), scaleBarText());
    p->restore();
}

}  // namespace fd::canvas
