#include "icons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

namespace fd {

namespace {

void robot(QPainter& p, QPointF c, double scale, const QColor& fill) {
    p.save();
    p.translate(c);
    p.scale(scale, scale);
    QPainterPath b;
    b.moveTo(7, 0);
    b.lineTo(3, -4);
    b.lineTo(-6, -4);
    b.lineTo(-6, 4);
    b.lineTo(3, 4);
    b.closeSubpath();
    p.setPen(QPen(QColor(0x1d, 0x26, 0x33), 1.0 / scale * 1.2));
    p.setBrush(fill);
    p.drawPath(b);
    p.restore();
}

void draw(QPainter& p, IconId id) {
    const QColor ink(0x2b, 0x33, 0x40);
    const QColor blue(0x2f, 0x6f, 0xb5);
    p.setRenderHint(QPainter::Antialiasing);
    switch (id) {
    case IconId::Select: {
        QPainterPath a;
        a.moveTo(8, 4);
        a.lineTo(8, 24);
        a.lineTo(13, 19);
        a.lineTo(17, 27);
        a.lineTo(20, 25.5);
        a.lineTo(16, 18);
        a.lineTo(23, 18);
        a.closeSubpath();
        p.setPen(QPen(ink, 1.5));
        p.setBrush(Qt::white);
        p.drawPath(a);
        break;
    }
    case IconId::AddRobot:
        robot(p, {13, 18}, 1.4, blue);
        p.setPen(QPen(QColor(0x1e, 0x8e, 0x3e), 2.6, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(24, 3), QPointF(24, 13));
        p.drawLine(QPointF(19, 8), QPointF(29, 8));
        break;
    case IconId::Connect: {
        p.setPen(QPen(ink, 1.6));
        p.setBrush(blue);
        p.drawEllipse(QPointF(7, 24), 4, 4);
        p.drawEllipse(QPointF(25, 8), 4, 4);
        p.drawLine(QPointF(10, 21), QPointF(19, 13));
        p.setBrush(ink);
        p.drawPolygon(QPolygonF({QPointF(21.5, 10.5), QPointF(14.5, 13.5), QPointF(18.5, 17.5)}));
        break;
    }
    case IconId::Formation:
        p.setPen(QPen(ink, 1.3, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        for (QPointF c : {QPointF(24, 16), QPointF(15, 9), QPointF(15, 23), QPointF(6, 4), QPointF(6, 28)})
            p.drawEllipse(c, 3.2, 3.2);
        break;
    case IconId::Fit:
        p.setPen(QPen(ink, 2));
        for (int sx : {-1, 1})
            for (int sy : {-1, 1}) {
                const QPointF c(16 + sx * 11, 16 + sy * 11);
                p.drawLine(c, c - QPointF(sx * 6, 0));
                p.drawLine(c, c - QPointF(0, sy * 6));
            }
        robot(p, {16, 16}, 1.2, blue);
        break;
    case IconId::ZoomIn:
    case IconId::ZoomOut:
        p.setPen(QPen(ink, 2.2));
        p.setBrush(Qt::white);
        p.drawEllipse(QPointF(13, 13), 8, 8);
        p.drawLine(QPointF(19, 19), QPointF(28, 28));
        p.drawLine(QPointF(9, 13), QPointF(17, 13));
        if (id == IconId::ZoomIn) p.drawLine(QPointF(13, 9), QPointF(13, 17));
        break;
    case IconId::Compare: {  // a robot and its ghost under the other law, each with its trail
        QColor ghost(196, 30, 110, 120);
        p.setPen(QPen(QColor(196, 30, 110), 1.6, Qt::DashLine));
        p.drawLine(QPointF(3, 28), QPointF(12, 22));
        robot(p, {14, 21}, 1.2, ghost);
        p.setPen(QPen(blue, 1.6));
        p.drawLine(QPointF(3, 16), QPointF(17, 8));
        robot(p, {21, 8}, 1.2, blue);
        break;
    }
    case IconId::Delete:
        p.setPen(QPen(QColor(0xb3, 0x26, 0x1e), 3, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(8, 8), QPointF(24, 24));
        p.drawLine(QPointF(24, 8), QPointF(8, 24));
        break;
    }
}

}  // namespace

QIcon makeIcon(IconId id) {
    QIcon icon;
    for (int size : {16, 24, 32, 48}) {
        QPixmap pm(size, size);
        pm.fill(Qt::transparent);
        QPainter p(&pm);
        p.scale(size / 32.0, size / 32.0);
        draw(p, id);
        p.end();
        icon.addPixmap(pm);
    }
    return icon;
}

}  // namespace fd
