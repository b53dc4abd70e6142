#include "canvas/robotitem.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <cmath>

namespace fd::canvas {

namespace {
const QColor kLeaderFill(0xf2, 0xa9, 0x00);
const QColor kFollowerFill(0x2f, 0x6f, 0xb5);
const QColor kOutline(0x1d, 0x26, 0x33);
const QColor kSelection(0xff, 0x6a, 0x00);

// Body in local coordinates: nose at +x (the heading), length 26, width 16.
QPainterPath makeBodyPath() {
    QPainterPath p;
    p.moveTo(14, 0);
    p.lineTo(6, -8);
    p.lineTo(-11, -8);
    p.quadTo(-14, -8, -14, -5);
    p.lineTo(-14, 5);
    p.quadTo(-14, 8, -11, 8);
    p.lineTo(6, 8);
    p.closeSubpath();
    return p;
}

const QPainterPath& bodyPath() {
    static const QPainterPath p = makeBodyPath();
    return p;
}
}  // namespace

RotateHandle::RotateHandle(QGraphicsItem* parent) : QGraphicsItem(parent) {
    setPos(kDistance, 0);
    setCursor(Qt::CrossCursor);
    setToolTip(QObject::tr("Drag to rotate the heading \u03b8_i (Shift: 15\u00b0 steps).\n"
                           "Ctrl+wheel over a robot rotates too."));
    setVisible(false);
}

QRectF RotateHandle::boundingRect() const { return {-kDistance + 12, -6, kDistance - 12 + 6, 12}; }

QPainterPath RotateHandle::shape() const {
    QPainterPath p;
    p.addEllipse(QPointF(0, 0), 6, 6);
    return p;
}

void RotateHandle::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
    p->setRenderHint(QPainter::Antialiasing);
    p->setPen(QPen(kSelection, 0, Qt::DotLine));
    p->drawLine(QPointF(-kDistance + 14, 0), QPointF(-5, 0));
    p->setPen(QPen(kSelection, 1.2));
    p->setBrush(Qt::white);
    p->drawEllipse(QPointF(0, 0), 4.5, 4.5);
}

RobotItem::RobotItem(int index) : index_(index), handle_(new RotateHandle(this)) {
    setFlag(ItemIsSelectable);
    setZValue(ZRobots);
    // The item is never rotated (the heading is drawn rotated): Qt rebuilds the
    // pixmap cache of a rotated item on every paint.
    setCacheMode(DeviceCoordinateCache);
    setAcceptHoverEvents(true);
    setCursor(Qt::SizeAllCursor);
    updateToolTip();
}

void RobotItem::setPose(double x, double y, double theta) {
    // The scene syncs every robot on each edit: the unchanged ones cost nothing.
    if (x == x_ && y == y_ && theta == theta_ && pos() == toScene(x, y)) return;
    x_ = x;
    y_ = y;
    theta_ = theta;
    setPos(toScene(x, y));
    // The handle sits on the heading ray, its own x axis along the heading.
    handle_->setPos(RotateHandle::kDistance * std::cos(theta), -RotateHandle::kDistance * std::sin(theta));
    handle_->setRotation(-radToDeg(theta));
    updateToolTip();
    update();
}

void RobotItem::setIndex(int index) {
    if (index == index_) return;
    prepareGeometryChange();
    index_ = index;
    updateToolTip();
    update();
}

void RobotItem::setHighlighted(bool on) {
    if (on == highlighted_) return;
    highlighted_ = on;
    update();
}

void RobotItem::updateToolTip() {
    setToolTip(QObject::tr("<b>Robot %1</b>%2<br>x = (%3, %4) m, \u03b8 = %5 rad (%6\u00b0)<br>"
                           "Drag to move, drag the handle or Ctrl+wheel to rotate, Delete removes.")
                   .arg(index_ + 1)
                   .arg(index_ == 0 ? QObject::tr(" \u2014 leader (follows d<sub>1</sub>(t))") : QString())
                   .arg(x_, 0, 'g', 6)
                   .arg(y_, 0, 'g', 6)
                   .arg(theta_, 0, 'f', 3)
                   .arg(radToDeg(theta_), 0, 'f', 1));
}

QRectF RobotItem::boundingRect() const { return {-18, -18, 36, 36}; }

QPainterPath RobotItem::shape() const {
    QPainterPath p;
    p.addEllipse(QPointF(0, 0), kRobotRadius + 2, kRobotRadius + 2);
    return p;
}

void RobotItem::paint(QPainter* p, const QStyleOptionGraphicsItem* option, QWidget*) {
    p->setRenderHint(QPainter::Antialiasing);
    const bool leader = index_ == 0;
    const double lod = option->levelOfDetailFromTransform(p->worldTransform());
    const QColor fill = leader ? kLeaderFill : kFollowerFill;

    if (isSelected() || highlighted_) {
        p->setPen(Qt::NoPen);
        p->setBrush(highlighted_ ? QColor(0x3c, 0xb3, 0x71, 110) : QColor(0xff, 0x6a, 0x00, 90));
        p->drawEllipse(QPointF(0, 0), 17, 17);
    }
    p->save();
    p->rotate(-radToDeg(theta_));  // nose along the heading
    // Four legs (short strokes at the corners).
    static const QLineF legs[4] = {{-9, -8, -6, -12}, {-9, 8, -6, 12}, {4, -8, 7, -12}, {4, 8, 7, 12}};
    p->setPen(QPen(kOutline, 2.2, Qt::SolidLine, Qt::RoundCap));
    p->drawLines(legs, 4);  // one stroke for the four
    p->setPen(QPen(kOutline, lod < 0.4 ? 0 : 1.2));
    p->setBrush(fill);
    p->drawPath(bodyPath());
    // Heading tick: visible even when zoomed far out (cosmetic pen).
    p->setPen(QPen(kOutline, 2.0 / std::max(lod, 0.05) > 6 ? 6 : 2.0 / std::max(lod, 0.05)));
    p->drawLine(QPointF(6, 0), QPointF(14, 0));
    if (leader) {
        p->setPen(QPen(kLeaderFill.darker(140), 1.2, Qt::SolidLine));
        p->setBrush(Qt::NoBrush);
        p->drawEllipse(QPointF(0, 0), 15.5, 15.5);
    }
    p->restore();
    if (lod > 0.25) {
        // The number stays upright whatever the heading.
        p->save();
        QFont f = p->font();
        f.setPixelSize(10);
        f.setBold(true);
        p->setFont(f);
        p->setPen(leader ? QColor(0x20, 0x18, 0x00) : Qt::white);
        p->drawText(QRectF(-9, -7, 18, 14), Qt::AlignCenter, QString::number(index_ + 1));
        p->restore();
    }
}

QVariant RobotItem::itemChange(GraphicsItemChange change, const QVariant& value) {
    if (change == ItemSelectedHasChanged) handle_->setVisible(value.toBool());
    return QGraphicsItem::itemChange(change, value);
}

}  // namespace fd::canvas
