#pragma once
// A directed edge j -> i (robot i observes robot j) drawn as an arrow from
// robot j to robot i. shape() covers the shaft and the arrowhead so edges are
// easy to click; a pair j -> i, i -> j is drawn as two offset arrows.

#include "canvas/canvas.h"

#include <QGraphicsItem>
#include <QPainterPath>

namespace fd::canvas {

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
    QPolygonF arrowHead() const;
    int edgeIndex_, from_, to_;
    QPointF a_, b_;  ///< shaft start (near j) and arrow tip (near i)
    bool placed_ = false;
    // shape() and boundingRect() of the current ends, computed on first use.
    mutable QPainterPath shape_;
    mutable QRectF bounds_;
    mutable bool cached_ = false;
};

}  // namespace fd::canvas
