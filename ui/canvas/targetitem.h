#pragma once
// The ghost of robot i's desired position, drawn at x_1 + (p_i - p_1): the
// formation anchored at the leader's current position. Dashed, draggable on
// its own (the leader's ghost is the anchor and does not move by itself). A
// faint dotted link joins it to its robot. A ghost its robot covers (a new
// robot, or after "Formation from current positions") is drawn on top of the
// robot as a dashed ring around it, grabbable by the ring (the body stays the
// robot's), so that every target can be seen and dragged.

#include "canvas/canvas.h"

#include <QGraphicsItem>

namespace fd::canvas {

class TargetItem : public QGraphicsItem {
public:
    explicit TargetItem(int index);
    int type() const override { return TargetType; }
    int index() const { return index_; }
    void setIndex(int index);
    /// Scene positions of the ghost and of its robot (for the link).
    void setPlacement(QPointF ghostScene, QPointF robotScene, formation::Vec2 offset);

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override;
    /// The robot covers the ghost: drawn as a ring above the robot.
    bool isCovered() const { return covered_; }
    static constexpr double kRingRadius = 19.0;

private:
    void updateToolTip();
    int index_;
    QPointF robotLocal_;
    formation::Vec2 offset_;
    bool covered_ = false;
};

}  // namespace fd::canvas
