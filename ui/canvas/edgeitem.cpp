#include "canvas/edgeitem.h"

#include <QPainter>
#include <QPainterPathStroker>
#include <QtMath>

namespace fd::canvas {

namespace {
constexpr double kHeadLength = 10.0;
constexpr double kHeadWidth = 5.0;
}  // namespace

EdgeItem::EdgeItem(int edgeIndex, int from, int to) : edgeIndex_(edgeIndex), from_(from), to_(to) {
    setFlag(ItemIsSelectable);
    setZValue(ZEdges);
    setCacheMode(DeviceCoordinateCache);
    setAcceptHoverEvents(true);
    setToolTip(QObject::tr("<b>Edge %1 \u2192 %2</b><br>Robot %2 observes robot %1 (%1 \u2208 N<sub>%2</sub>)."
                           "<br>Click to select, Delete removes.")
                   .arg(from + 1)
                   .arg(to + 1));
}

std::pair<QPointF, QPointF> edgeShaft(QPointF fromScene, QPointF toScene, bool offset) {
    QPointF a = fromScene, b = fromScene;
    const QPointF d = toScene - fromScene;
    const double len = std::hypot(d.x(), d.y());
    if (len >= 1e-9) {
        const QPointF u = d / len;
        const QPointF n(-u.y(), u.x());
        const QPointF shift = offset ? n * 4.0 : QPointF();
        const double trim = std::min(kRobotRadius + 3, len / 2 - 1);
        a = fromScene + u * trim + shift;
        b = toScene - u * trim + shift;
    }
    return {a, b};
}

void EdgeItem::setEnds(QPointF fromScene, QPointF toScene, bool offset) {
    const auto [a, b] = edgeShaft(fromScene, toScene, offset);
    if (placed_ && a == a_ && b == b_) return;  // unchanged: the scene syncs every edge on each edit
    prepareGeometryChange();
    placed_ = true;
    a_ = a;
    b_ = b;
    cached_ = false;
}

QPolygonF arrowHeadOf(QPointF a, QPointF b, double length, double halfWidth) {
    const QPointF d = b - a;
    const double len = std::hypot(d.x(), d.y());
    if (len < 1e-9) return {};
    const QPointF u = d / len;
    const QPointF n(-u.y(), u.x());
    const QPointF base = b - u * std::min(length, len);
    return QPolygonF({b, base + n * halfWidth, base - n * halfWidth});
}

QRectF EdgeItem::boundingRect() const {
    if (!cached_) shape();
    return bounds_;
}

QPainterPath EdgeItem::shape() const {
    if (cached_) return shape_;
    QPainterPath line;
    line.moveTo(a_);
    line.lineTo(b_);
    QPainterPathStroker stroker;
    stroker.setWidth(7);
    stroker.setCapStyle(Qt::RoundCap);
    QPainterPath s = stroker.createStroke(line);
    QPainterPath head;
    head.addPolygon(arrowHeadOf(a_, b_, kHeadLength, kHeadWidth));
    head.closeSubpath();
    shape_ = s.united(head);
    bounds_ = shape_.boundingRect().adjusted(-2, -2, 2, 2);
    cached_ = true;
    return shape_;
}

void EdgeItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
    p->setRenderHint(QPainter::Antialiasing);
    const QColor c = isSelected() ? QColor(0xff, 0x6a, 0x00) : QColor(0x3a, 0x44, 0x52);
    const QPointF d = b_ - a_;
    const double len = std::hypot(d.x(), d.y());
    if (len < 1e-9) return;
    p->setPen(QPen(c, isSelected() ? 2.4 : 1.5, Qt::SolidLine, Qt::RoundCap));
    p->drawLine(a_, b_ - d / len * (kHeadLength * 0.8));
    p->setPen(Qt::NoPen);
    p->setBrush(c);
    p->drawPolygon(arrowHeadOf(a_, b_, kHeadLength, kHeadWidth));
}

}  // namespace fd::canvas
