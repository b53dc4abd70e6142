#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "canvas/robotitem.h"
#include "canvas/tool.h"

#include <QMouseEvent>
#include <cmath>

namespace fd::canvas {

QString AddRobotTool::hint() const {
    return tr("Add robot: click on the canvas to place the next robot (the first one is the leader); keep "
              "the button down and drag to aim its heading. Positions snap to a 5 cm grid (Shift: free).");
}

bool AddRobotTool::mousePress(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton) return false;
    if (RobotItem* r = view_->robotAt(e->pos())) {
        view_->message(tr("Robot %1 is already here; click on empty space.").arg(r->index() + 1));
        return true;
    }
    const double snap = (e->modifiers() & Qt::ShiftModifier) ? 0.0 : view_->snapStep();
    const QPointF p = snappedModel(view_->mapToScene(e->pos()), snap);
    robot_ = scene()->document()->addRobot(p);
    pressView_ = e->pos();
    dragId_ = Document::newDragId();
    view_->message(tr("Added robot %1%2 at (%3, %4) m.")
                       .arg(robot_ + 1)
                       .arg(robot_ == 0 ? tr(" (the leader)") : QString())
                       .arg(p.x())
                       .arg(p.y()));
    return true;
}

bool AddRobotTool::mouseMove(QMouseEvent* e) {
    if (robot_ < 0) return false;
    if ((e->pos() - pressView_).manhattanLength() < 8) return true;
    const QPointF c = scene()->robotItem(robot_)->pos();
    const QPointF h = view_->mapToScene(e->pos());
    double theta = std::atan2(-(h.y() - c.y()), h.x() - c.x());
    if (e->modifiers() & Qt::ShiftModifier) theta = std::round(theta / (M_PI / 12)) * (M_PI / 12);
    if (theta <= -M_PI) theta += 2 * M_PI;
    scene()->document()->rotateRobot(robot_, theta, dragId_);
    return true;
}

bool AddRobotTool::mouseRelease(QMouseEvent* e) {
    if (robot_ < 0 || e->button() != Qt::LeftButton) return false;
    robot_ = -1;
    return true;
}

}  // namespace fd::canvas
