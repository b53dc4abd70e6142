#include "canvas/targetitem.h"

#include <QCursor>
#include <QPainter>

#include <cmath>

namespace fd::canvas {

namespace {
const QColor kGhost(0x55, 0x62, 0x75);
}

TargetItem::TargetItem(int index) : index_(index) {
    setZValue(ZTargets);
    setCacheMode(DeviceCoordinateCache);
    setIndex(index);
}

void TargetItem::setIndex(int index) {
    index_ = index;
    setFlag(ItemIsSelectable, index_ != 0);
    setCursor(QCursor(index_ == 0 ? Qt::ArrowCursor : Qt::SizeAllCursor));
    updateToolTip();
    update();
}

void TargetItem::setPlacement(QPointF ghostScene, QPointF robotScene, formation::Vec2 offset) {
    if (ghostScene == pos() && robotScene - ghostScene == robotLocal_ && offset.x == offset_.x && offset.y == offset_.y)
        return;  // unchanged (the scene syncs every target on each edit)
    prepareGeometryChange();
    setPos(ghostScene);
    robotLocal_ = robotScene - ghostScene;
    offset_ = offset;
    covered_ = index_ != 0 && std::hypot(robotLocal_.x(), robotLocal_.y()) < kRobotRadius + 6;
    setZValue(covered_ ? ZRobots + 1 : ZTargets);
    updateToolTip();
    update();
}

void TargetItem::updateToolTip() {
    if (index_ == 0) {
        setToolTip(QObject::tr("Formation anchor: the desired formation is drawn relative to the leader's "
                               "current position."));
        return;
    }
    setToolTip(QObject::tr("<b>Target of robot %1</b><br>r<sub>%1,1</sub> = p<sub>%1</sub> \u2212 p<sub>1</sub>"
                           " = (%2, %3) m<br>Drag to change the desired formation.")
                   .arg(index_ + 1)
                   .arg(offset_.x, 0, 'g', 6)
                   .arg(offset_.y, 0, 'g', 6));
}

QRectF TargetItem::boundingRect() const {
    const double r = kRingRadius + 4;
    return QRectF(-r, -r, 2 * r, 2 * r).united(QRectF(robotLocal_, QSizeF(1, 1)).adjusted(-2, -2, 2, 2));
}

QPainterPath TargetItem::shape() const {
    QPainterPath p;
    if (index_ == 0) return p;
    if (covered_) {  // the ring only: a click on the body still takes the robot
        p.addEllipse(QPointF(0, 0), kRingRadius + 3, kRingRadius + 3);
        p.addEllipse(QPointF(0, 0), kRingRadius - 3, kRingRadius - 3);
        return p;
    }
    p.addEllipse(QPointF(0, 0), 11, 11);
    return p;
}

void TargetItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
    p->setRenderHint(QPainter::Antialiasing);
    if (index_ == 0) {  // the anchor: a dashed cross-hair under the leader
        p->setPen(QPen(kGhost, 0, Qt::DashLine));
        p->drawLine(QPointF(-22, 0), QPointF(22, 0));
        p->drawLine(QPointF(0, -22), QPointF(0, 22));
        return;
    }
    if (covered_) {
        QPen pen(isSelected() ? QColor(0xff, 0x6a, 0x00) : kGhost, 1.6, Qt::DashLine);
        p->setPen(pen);
        p->setBrush(Qt::NoBrush);
        p->drawEllipse(QPointF(0, 0), kRingRadius, kRingRadius);
        return;
    }
    const double len = std::hypot(robotLocal_.x(), robotLocal_.y());
    if (len > 14) {
        p->setPen(QPen(QColor(0x88, 0x93, 0xa3), 0, Qt::DotLine));
        p->drawLine(robotLocal_ * (1.0 - kRobotRadius / len), robotLocal_ * (10.0 / len));
    }
    QPen pen(isSelected() ? QColor(0xff, 0x6a, 0x00) : kGhost, 1.3, Qt::DashLine);
    p->setPen(pen);
    p->setBrush(QColor(255, 255, 255, 150));
    p->drawEllipse(QPointF(0, 0), 10, 10);
    QFont f = p->font();
    f.setPixelSize(9);
    p->setFont(f);
    p->setPen(kGhost);
    p->drawText(QRectF(-10, -8, 20, 16), Qt::AlignCenter, QString::number(index_ + 1));
}

}  // namespace fd::canvas
