#pragma once
// A suggested graph change drawn on the canvas: a dashed arrow j -> i in the
// suggestion colour for an edge proposed for addition (the (C1) repair, an
// entry of the edge suggestions), or a dashed red arrow over an existing edge
// proposed for removal. Not selectable and deaf to mouse buttons (the tools
// keep working through it); its tooltip says why it is proposed.

#include "canvas/canvas.h"

#include <QGraphicsItem>

namespace fd::canvas {

class ProposedEdgeItem : public QGraphicsItem {
public:
    enum class Kind { Add, Remove };
    /// The colour of a proposed addition (the legend of the suggestions uses it too).
    static QColor addColor();

    ProposedEdgeItem(int from, int to, Kind kind, const QString& why);
    int type() const override { return ProposedEdgeType; }
    int from() const { return from_; }
    int to() const { return to_; }
    Kind kind() const { return kind_; }
    /// Scene centres of robot j and robot i; `offset` shifts it like a two-way pair's arrow.
    void setEnds(QPointF fromScene, QPointF toScene, bool offset);

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override;

private:
    int from_, to_;
    Kind kind_;
    QPointF a_, b_;  ///< shaft start (near j) and arrow tip (near i)
};

}  // namespace fd::canvas
