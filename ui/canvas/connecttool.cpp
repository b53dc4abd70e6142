#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "canvas/robotitem.h"
#include "canvas/tool.h"

#include <QGraphicsLineItem>
#include <QMouseEvent>
#include <QPen>

namespace fd::canvas {

QString ConnectTool::hint() const {
    return tr("Connect: drag from robot j onto robot i to add the edge j \u2192 i (robot i observes robot j). "
              "Click an edge to select it; Delete removes it.");
}

void ConnectTool::startFrom(int from) {
    cancel();
    RobotItem* r = scene()->robotItem(from);
    if (!r) return;
    from_ = from;
    clickMode_ = true;
    line_ = new QGraphicsLineItem(QLineF(r->pos(), r->pos()));
    line_->setPen(QPen(QColor(0x3c, 0xb3, 0x71), 0, Qt::DashLine));
    line_->setZValue(ZToolFeedback);
    scene()->addItem(line_);
    view_->viewport()->setMouseTracking(true);
    view_->message(tr("Edge from robot %1: click the robot that should observe it (Esc cancels).").arg(from + 1), 0);
}

bool ConnectTool::mousePress(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton) return false;
    if (clickMode_ && from_ >= 0) return true;  // the release over a robot ends the edge
    RobotItem* r = view_->robotAt(e->pos());
    if (!r) return false;  // edges stay selectable
    from_ = r->index();
    scene()->clearSelection();
    line_ = new QGraphicsLineItem(QLineF(r->pos(), r->pos()));
    line_->setPen(QPen(QColor(0x3c, 0xb3, 0x71), 0, Qt::DashLine));
    line_->setZValue(ZToolFeedback);
    scene()->addItem(line_);
    view_->message(tr("Edge from robot %1: release over the robot that should observe it.").arg(from_ + 1), 0);
    return true;
}

bool ConnectTool::mouseMove(QMouseEvent* e) {
    if (from_ < 0 || !line_) return false;
    const QPointF here = view_->mapToScene(e->pos());
    line_->setLine(QLineF(line_->line().p1(), here));
    RobotItem* r = view_->robotAt(e->pos());
    setCandidate(r && r->index() != from_ && r->index() != 0 ? r : nullptr);  // the leader observes no one
    return true;
}

bool ConnectTool::mouseRelease(QMouseEvent* e) {
    if (from_ < 0 || e->button() != Qt::LeftButton) return false;
    const int from = from_;
    RobotItem* r = view_->robotAt(e->pos());
    cancel();
    if (!r) {
        view_->message(tr("No edge: release the drag over a robot."));
        return true;
    }
    QString why;
    if (scene()->document()->connectRobots(from, r->index(), &why))
        view_->message(tr("Added edge %1 \u2192 %2: robot %2 observes robot %1.").arg(from + 1).arg(r->index() + 1));
    else
        view_->message(why, 6000);
    return true;
}

void ConnectTool::setCandidate(RobotItem* r) {
    if (candidate_ == r) return;
    if (candidate_) candidate_->setHighlighted(false);
    candidate_ = r;
    if (candidate_) candidate_->setHighlighted(true);
}

void ConnectTool::cancel() {
    setCandidate(nullptr);
    delete line_;
    line_ = nullptr;
    from_ = -1;
    clickMode_ = false;
}

}  // namespace fd::canvas
