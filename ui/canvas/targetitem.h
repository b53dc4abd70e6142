#pragma once
// The ghost of robot i's desired position, drawn at x_1 + (p_i - p_1): the
// formation anchored at the leader's current position. Dashed, draggable on
// its own (the leader's ghost is the anchor and does not move by itself). A
// faint dotted link joins it to its robot.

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

private:
    void updateToolTip();
    int index_;
    QPointF robotLocal_;
    formation::Vec2 offset_;
};

} // namespace fd::canvas
