#pragma once
// A directed edge j -> i (robot i observes robot j) drawn as an arrow from
// robot j to robot i. shape() covers the shaft and the arrowhead so edges are
// easy to click; a pair j -> i, i -> j is drawn as two offset arrows.

#include "canvas/canvas.h"

#include <QGraphicsItem>
#include <QPainterPath>

#include <utility>

namespace fd::canvas {

/// The shaft of an arrow between two robot centres, trimmed to the bodies;
/// `offset` shifts a two-way pair apart. Both ends equal `from` when the centres meet.
std::pair<QPointF, QPointF> edgeShaft(QPointF fromScene, QPointF toScene, bool offset);
/// The arrowhead at the tip b of the shaft a -> b (empty when a == b), `length`
/// along the shaft and `halfWidth` to each side.
QPolygonF arrowHeadOf(QPointF a, QPointF b, double length, double halfWidth);

class EdgeItem : public QGraphicsItem {
public:
    EdgeItem(int edgeIndex, int from, int to);
    int type() const override { return EdgeType; }
    int edgeIndex() const { return edgeIndex_; }
    int from() const { return from_; }
    int to() const { return to_; }
    /// Scene centres of robot j and robot i; `offset` shifts a two-way pair apart.
    void setEnds(QPointF fromScene, QPointF toScene, bool offset);

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override;

private:
    int edgeIndex_, from_, to_;
    QPointF a_, b_;  ///< shaft start (near j) and arrow tip (near i)
    bool placed_ = false;
    // shape() and boundingRect() of the current ends, computed on first use.
    mutable QPainterPath shape_;
    mutable QRectF bounds_;
    mutable bool cached_ = false;
};

}  // namespace fd::canvas
