#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "canvas/robotitem.h"
#include "canvas/targetitem.h"
#include "canvas/tool.h"

#include <QMouseEvent>
#include <cmath>

namespace fd::canvas {

FormationScene* Tool::scene() const { return view_->formationScene(); }

QString SelectTool::hint() const {
    return tr("Select: click or rubber-band to select, drag robots or dashed targets to move, drag the "
              "round handle (or Ctrl+wheel) to rotate, Delete removes.");
}

bool SelectTool::mousePress(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton) return false;
    QGraphicsItem* hit = nullptr;
    for (QGraphicsItem* it : view_->items(e->pos()))
        if (dynamic_cast<RotateHandle*>(it) || dynamic_cast<RobotItem*>(it) ||
            (dynamic_cast<TargetItem*>(it) && static_cast<TargetItem*>(it)->index() != 0) ||
            it->flags() & QGraphicsItem::ItemIsSelectable) {
            hit = it;
            break;
        }
    pressScene_ = view_->mapToScene(e->pos());
    pressView_ = e->pos();
    started_ = false;
    dragId_ = Document::newDragId();
    ids_.clear();
    startScene_.clear();
    if (auto* h = dynamic_cast<RotateHandle*>(hit)) {
        mode_ = Mode::Rotate;
        ids_ = {static_cast<RobotItem*>(h->parentItem())->index()};
        return true;
    }
    auto* robot = dynamic_cast<RobotItem*>(hit);
    auto* target = dynamic_cast<TargetItem*>(hit);
    if (!robot && !target) return false;  // edges and empty space: QGraphicsView (rubber band)
    if (e->modifiers() & Qt::ControlModifier) {
        hit->setSelected(!hit->isSelected());
        mode_ = Mode::Idle;
        return true;
    }
    if (!hit->isSelected()) {
        scene()->clearSelection();
        hit->setSelected(true);
    }
    if (robot) {
        mode_ = Mode::MoveRobots;
        ids_ = scene()->selectedRobots();
        for (int i : ids_) startScene_.push_back(scene()->robotItem(i)->pos());
        grabbed_ = ids_.indexOf(robot->index());
    } else {
        mode_ = Mode::MoveTargets;
        ids_ = scene()->selectedTargets();
        for (int i : ids_) startScene_.push_back(scene()->ghostPosition(i));
        grabbed_ = ids_.indexOf(target->index());
    }
    return true;
}

bool SelectTool::mouseMove(QMouseEvent* e) {
    if (mode_ == Mode::Idle) return false;
    if (!started_ && (e->pos() - pressView_).manhattanLength() < 3) return true;
    started_ = true;
    Document* doc = scene()->document();
    const QPointF here = view_->mapToScene(e->pos());
    const double snap = (e->modifiers() & Qt::ShiftModifier) ? 0.0 : view_->snapStep();
    if (mode_ == Mode::Rotate) {
        const int i = ids_.front();
        const QPointF c = scene()->robotItem(i)->pos();
        double theta = std::atan2(-(here.y() - c.y()), here.x() - c.x());
        if (e->modifiers() & Qt::ShiftModifier) theta = std::round(theta / (M_PI / 12)) * (M_PI / 12);
        if (theta <= -M_PI) theta += 2 * M_PI;
        doc->rotateRobot(i, theta, dragId_);
        view_->message(
            tr("Robot %1: \u03b8 = %2 rad (%3\u00b0)").arg(i + 1).arg(theta, 0, 'f', 3).arg(radToDeg(theta), 0, 'f', 1),
            2000);
        return true;
    }
    const QPointF delta = here - pressScene_;
    // Snap the grabbed item; the others keep their offsets to it.
    const QPointF grabbedModel = snappedModel(startScene_[grabbed_] + delta, snap);
    const QPointF shift = grabbedModel - toModel(startScene_[grabbed_]);
    QList<QPointF> out;
    for (int k = 0; k < ids_.size(); ++k) out.push_back(k == grabbed_ ? grabbedModel : toModel(startScene_[k]) + shift);
    if (mode_ == Mode::MoveRobots) {
        doc->moveRobots(ids_, out, dragId_);
        view_->message(tr("Robot %1 at (%2, %3) m").arg(ids_[grabbed_] + 1).arg(grabbedModel.x()).arg(grabbedModel.y()),
                       2000);
    } else {
        // The ghost is drawn at x_1 + p_i - p_1, so p_i = p_1 + (ghost - x_1).
        const auto& s = doc->scenario();
        const QPointF base(s.formation[0].x - s.robots[0].x, s.formation[0].y - s.robots[0].y);
        for (QPointF& p : out) p += base;
        doc->moveTargets(ids_, out, dragId_);
        const QPointF r = out[grabbed_] - QPointF(s.formation[0].x, s.formation[0].y);
        view_->message(
            tr("Target of robot %1: r = (%2, %3) m from the leader").arg(ids_[grabbed_] + 1).arg(r.x()).arg(r.y()),
            2000);
    }
    return true;
}

bool SelectTool::mouseRelease(QMouseEvent* e) {
    if (mode_ == Mode::Idle || e->button() != Qt::LeftButton) return false;
    mode_ = Mode::Idle;
    return true;
}

}  // namespace fd::canvas
