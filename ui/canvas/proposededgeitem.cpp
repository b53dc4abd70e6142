#include "canvas/proposededgeitem.h"

#include "canvas/edgeitem.h"

#include <QPainter>
#include <QPainterPathStroker>

#include <cmath>

namespace fd::canvas {

namespace {
constexpr double kHeadLength = 11.0;
constexpr double kHeadWidth = 5.5;
}  // namespace

QColor ProposedEdgeItem::addColor() { return QColor(0x8e, 0x2b, 0xc9); }

ProposedEdgeItem::ProposedEdgeItem(int from, int to, Kind kind, const QString& why)
    : from_(from), to_(to), kind_(kind) {
    setZValue(ZProposedEdges);
    setAcceptedMouseButtons(Qt::NoButton);
    setAcceptHoverEvents(true);
    setCacheMode(DeviceCoordinateCache);
    setToolTip(why);
}

void ProposedEdgeItem::setEnds(QPointF fromScene, QPointF toScene, bool offset) {
    const auto [a, b] = edgeShaft(fromScene, toScene, offset);  // the same geometry as the graph's edges
    if (a == a_ && b == b_) return;
    prepareGeometryChange();
    a_ = a;
    b_ = b;
}

QRectF ProposedEdgeItem::boundingRect() const { return shape().boundingRect().adjusted(-3, -3, 3, 3); }

QPainterPath ProposedEdgeItem::shape() const {
    QPainterPath line;
    line.moveTo(a_);
    line.lineTo(b_);
    QPainterPathStroker stroker;
    stroker.setWidth(2 * kHeadWidth + 2);
    return stroker.createStroke(line);
}

void ProposedEdgeItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
    const QPointF d = b_ - a_;
    const double len = std::hypot(d.x(), d.y());
    if (len < 1e-9) return;
    p->setRenderHint(QPainter::Antialiasing);
    const QPointF u = d / len;
    const QPointF n(-u.y(), u.x());
    const QColor c = kind_ == Kind::Add ? addColor() : QColor(0xd7, 0x19, 0x1c);
    // A pale halo under the dashes keeps them readable over the grid and the trails.
    QColor halo = c;
    halo.setAlpha(50);
    p->setPen(QPen(halo, 7, Qt::SolidLine, Qt::RoundCap));
    p->drawLine(a_, b_);
    QPen dash(c, 2.2, Qt::CustomDashLine, Qt::FlatCap);
    dash.setDashPattern({3.0, 2.0});
    p->setPen(dash);
    const QPointF base = b_ - u * std::min(kHeadLength, len);
    p->drawLine(a_, base);
    p->setPen(Qt::NoPen);
    p->setBrush(kind_ == Kind::Add ? c : Qt::white);
    if (kind_ == Kind::Remove) p->setPen(QPen(c, 1.6));
    p->drawPolygon(arrowHeadOf(a_, b_, kHeadLength, kHeadWidth));
    if (kind_ == Kind::Remove) {  // a cross at the middle: "take this one away"
        const QPointF m = (a_ + b_) / 2;
        p->setPen(QPen(c, 2.4, Qt::SolidLine, Qt::RoundCap));
        p->drawLine(m - (u + n) * 5, m + (u + n) * 5);
        p->drawLine(m - (u - n) * 5, m + (u - n) * 5);
    }
}

}  // namespace fd::canvas
