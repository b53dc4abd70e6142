#include "playback/simoverlayitems.h"

#include "canvas/canvas.h"
#include "sim/comparemodel.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

namespace fd {

using canvas::toScene;

namespace {

const QColor kLeader(0xf2, 0xa9, 0x00);
const QColor kFollower(0x2f, 0x6f, 0xb5);
const QColor kOutline(0x1d, 0x26, 0x33);

/// The canvas body (nose at +x), 28 x 16 scene units, as a polygon.
const QPolygonF& bodyPolygon() {
    static const QPolygonF p({QPointF(14, 0), QPointF(6, -8), QPointF(-11, -8), QPointF(-14, -5), QPointF(-14, 5),
                              QPointF(-11, 8), QPointF(6, 8)});
    return p;
}

void setUp(QGraphicsItem* item, int z) {
    item->setAcceptedMouseButtons(Qt::NoButton);
    item->setAcceptHoverEvents(false);
    item->setZValue(z);
}

}  // namespace

QRectF trajectoryBounds(const SimResult& r, double margin) {
    if (!r.history || r.history->robotCount() == 0) return {};
    const formation::History& h = *r.history;
    double x0 = h.x(0, 0), x1 = x0, y0 = h.y(0, 0), y1 = y0;
    for (int t = 0; t <= h.steps(); ++t)
        for (int i = 0; i < h.robotCount(); ++i) {
            x0 = std::min(x0, h.x(t, i));
            x1 = std::max(x1, h.x(t, i));
            y0 = std::min(y0, h.y(t, i));
            y1 = std::max(y1, h.y(t, i));
            if (h.hasTwin()) {
                const formation::Vec2 q = h.twinPosition(t, i);
                x0 = std::min(x0, q.x);
                x1 = std::max(x1, q.x);
                y0 = std::min(y0, q.y);
                y1 = std::max(y1, q.y);
            }
        }
    for (const formation::Vec2& p : r.series.desiredLeader) {
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
    }
    return QRectF(toScene(x0, y1), toScene(x1, y0)).adjusted(-margin, -margin, margin, margin);
}

OverlayRoot::OverlayRoot() {
    setFlag(ItemHasNoContents);
    setUp(this, canvas::ZOverlay);
}

SimPathItem::SimPathItem(QGraphicsItem* parent) : QGraphicsPathItem(parent) {
    setUp(this, 1);
    setCacheMode(DeviceCoordinateCache);  // fixed for a result: a blit per frame
    QPen pen(QColor(220, 20, 20, 200), 4.0);
    pen.setCosmetic(true);
    pen.setCapStyle(Qt::RoundCap);
    setPen(pen);
    setToolTip(QObject::tr("Desired leader trajectory x_1(0) + Σ d_1(τ)"));
}

void SimPathItem::setResult(const SimResultPtr& r) {
    QPainterPath path;
    if (r)
        for (std::size_t t = 0; t < r->series.desiredLeader.size(); ++t) {
            const QPointF p = toScene(r->series.desiredLeader[t]);
            t == 0 ? path.moveTo(p) : path.lineTo(p);
        }
    setPath(path);
}

SimTrailsItem::SimTrailsItem(QGraphicsItem* parent) : QGraphicsItem(parent) { setUp(this, 2); }

void SimTrailsItem::setResult(const SimResultPtr& r, const QRectF* trajectory) {
    prepareGeometryChange();
    r_ = r;
    bounds_ = r && trajectory ? trajectory->adjusted(-20, -20, 20, 20) : QRectF();  // trajectoryBounds(*r)
    paths_.clear();
    built_ = -1;
    cachedT_ = -1;
    setTime(0);
}

void SimTrailsItem::setTime(int t) {
    if (!r_ || !r_->history) return;
    const formation::History& h = *r_->history;
    t = std::clamp(t, 0, h.steps());
    if (t == built_) return;
    if (t < built_ || paths_.size() != h.robotCount()) {
        paths_ = QVector<QPainterPath>(h.robotCount());
        for (int i = 0; i < h.robotCount(); ++i) paths_[i].moveTo(toScene(h.position(0, i)));
        built_ = 0;
    }
    for (int i = 0; i < h.robotCount(); ++i)
        for (int k = built_ + 1; k <= t; ++k) paths_[i].lineTo(toScene(h.position(k, i)));
    built_ = t;
    update();
}

void SimTrailsItem::setGhostColor(const QColor& color) {
    ghost_ = color;
    cachedT_ = -1;
    update();
}

namespace {
bool manyTrails(int n) { return n > 100; }
}  // namespace

/// The trails from step `from` to `to` (from = 0: the whole paths).
void SimTrailsItem::drawPaths(QPainter* p, int from, int to) const {
    const bool many = manyTrails(paths_.size());
    p->setRenderHint(QPainter::Antialiasing, !many);
    QPen pen(kFollower.lighter(130), many ? 0.0 : 1.3);  // width 0: 1-pixel cosmetic fast path
    pen.setCosmetic(true);
    if (ghost_.isValid() && !many) pen.setStyle(Qt::DashLine);
    const formation::History& h = *r_->history;
    QPolygonF line;
    for (int i = 0; i < paths_.size(); ++i) {
        if (ghost_.isValid())
            pen.setColor(QColor(ghost_.red(), ghost_.green(), ghost_.blue(), i == 0 ? 200 : 150));
        else
            pen.setColor(i == 0 ? kLeader : QColor(kFollower.red(), kFollower.green(), kFollower.blue(), 170));
        p->setPen(pen);
        if (from == 0) {
            p->drawPath(paths_[i]);
            continue;
        }
        line.resize(to - from + 1);
        for (int k = from; k <= to; ++k) line[k - from] = toScene(h.position(k, i));
        p->drawPolyline(line);
    }
}

bool SimTrailsItem::paintCached(QPainter* p, QWidget* widget) {
    // Only for a view's viewport (not scene->render() exports) and 1-pixel lines.
    if (!widget || !manyTrails(paths_.size()) || !r_ || !r_->history || built_ < 0) return false;
    const qreal dpr = widget->devicePixelRatioF();
    const QSize size = widget->size() * dpr;
    if (size.isEmpty()) return false;
    const QTransform xf = p->worldTransform();
    if (cachedT_ < 0 || cachedT_ > built_ || widget != cacheWidget_ || xf != cacheTransform_ || cache_.size() != size) {
        cache_ = QImage(size, QImage::Format_ARGB32_Premultiplied);
        cache_.setDevicePixelRatio(dpr);
        cacheWidget_ = widget;
        cacheTransform_ = xf;
        cachedT_ = -1;
    }
    if (cachedT_ != built_) {
        if (cachedT_ < 0) cache_.fill(Qt::transparent);
        QPainter cp(&cache_);
        cp.setTransform(xf);
        drawPaths(&cp, cachedT_ < 0 ? 0 : cachedT_, built_);
        cachedT_ = built_;
    }
    // Only the part of the viewport the trajectories can cover.
    const QRect area = xf.mapRect(bounds_).toAlignedRect().adjusted(-2, -2, 2, 2) & QRect(QPoint(), widget->size());
    p->save();
    p->resetTransform();
    if (!area.isEmpty())
        p->drawImage(QRectF(area), cache_, QRectF(QPointF(area.topLeft()) * dpr, QSizeF(area.size()) * dpr));
    p->restore();
    return true;
}

void SimTrailsItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget* widget) {
    if (paths_.isEmpty() || paintCached(p, widget)) return;
    drawPaths(p, 0, built_);
}

SimRobotsItem::SimRobotsItem(Mode mode, QGraphicsItem* parent) : QGraphicsItem(parent), mode_(mode) {
    // The twin and the desired positions are outlines above the robots, so neither hides under them.
    // The ghosts of another law's run lie just under the robots.
    setUp(this, mode == Mode::Robots    ? 10
                : mode == Mode::Twin    ? 12
                : mode == Mode::Desired ? 11
                : mode == Mode::Ghost   ? 9
                                        : 4);
    // exposedRect in paint(): a small repaint (a drag at 10 000 robots) draws only the robots in it.
    setFlag(ItemUsesExtendedStyleOption);
}

void SimRobotsItem::setResult(const SimResultPtr& r, const QRectF* trajectory) {
    prepareGeometryChange();
    r_ = r;
    bounds_ = r && trajectory ? trajectory->adjusted(-30, -30, 30, 30) : QRectF();  // trajectoryBounds(*r, 30)
    if (mode_ == Mode::Desired && r && trajectory && !r->scenario.formation.empty()) {
        // r_i1 in scene units: x_1(t) + r_i1 lies in the leader's bounds moved by these offsets.
        double left = 0, top = 0, right = 0, bottom = 0;
        const formation::Vec2 p1 = r->scenario.formation.front();
        for (const formation::Vec2& q : r->scenario.formation) {
            const QPointF o = toScene(q - p1);
            left = std::min(left, o.x()), right = std::max(right, o.x());
            top = std::min(top, o.y()), bottom = std::max(bottom, o.y());
        }
        bounds_.adjust(left, top, right, bottom);
    }
    update();
}

void SimRobotsItem::setTimes(const QVector<int>& times) {
    if (times == times_) return;
    times_ = times;
    update();
}

void SimRobotsItem::paint(QPainter* p, const QStyleOptionGraphicsItem* o, QWidget*) {
    if (!r_ || !r_->history) return;
    const formation::History& h = *r_->history;
    const int n = h.robotCount();
    const double lod = o->levelOfDetailFromTransform(p->worldTransform());
    // Robots whose centre lies farther than a body (or a ring) outside the exposed rect are not drawn.
    const QRectF exposed = o->exposedRect.adjusted(-20, -20, 20, 20);
    auto outside = [&exposed](QPointF at) { return !exposed.contains(at); };
    p->setRenderHint(QPainter::Antialiasing, n <= 200);
    const QTransform base = p->transform();
    QFont font = p->font();
    font.setPixelSize(11);
    p->setFont(font);
    for (int t : times_) {
        if (t < 0 || t > h.steps()) continue;
        if (mode_ == Mode::Desired) {  // x_1(t) + r_i1 with r_i1 = p_i - p_1: where follower i should be
            const auto& f = r_->scenario.formation;
            if (static_cast<int>(f.size()) != n) return;
            QPen pen(QColor(0x2e, 0x8b, 0x57, 220), 1.3, Qt::DashLine);
            if (n > 100) pen = QPen(QColor(0x2e, 0x8b, 0x57, 150), 0);  // solid 1-pixel rings: the fast path
            pen.setCosmetic(true);
            p->setPen(pen);
            p->setBrush(Qt::NoBrush);
            const formation::Vec2 x1 = h.position(t, 0);
            for (int i = 1; i < n; ++i) {
                const QPointF at = toScene(x1 + (f[i] - f[0]));
                if (!outside(at)) p->drawEllipse(at, 16.0, 16.0);
            }
            continue;
        }
        if (mode_ == Mode::Twin) {
            if (!h.hasTwin()) return;
            QPen pen(QColor(120, 60, 160, 200), 1.2, Qt::DashLine);
            if (n > 100) pen = QPen(QColor(120, 60, 160, 170), 0);  // solid 1-pixel rings: the fast path
            pen.setCosmetic(true);
            p->setPen(pen);
            p->setBrush(QColor(150, 90, 200, 40));
            for (int i = 0; i < n; ++i) {
                const QPointF at = toScene(h.twinPosition(t, i));
                if (!outside(at)) p->drawEllipse(at, 8.0, 8.0);
            }
            continue;
        }
        const bool snapshot = mode_ == Mode::Snapshots, ghost = mode_ == Mode::Ghost;
        const QColor ghostColor = compareColor();
        QPen pen(snapshot ? QColor(60, 60, 60, 150) : ghost ? ghostColor : kOutline, snapshot ? 0.8 : 1.2);
        if (ghost) pen.setStyle(Qt::DashLine);
        if (n > 100) pen.setWidthF(0);  // 1-pixel cosmetic lines: the fast path
        pen.setCosmetic(true);
        p->setPen(pen);
        const QPolygonF& body = bodyPolygon();
        QPolygonF poly(body.size());
        QColor leaderFill = ghost ? ghostColor : kLeader, followerFill = ghost ? ghostColor : kFollower;
        leaderFill.setAlpha(snapshot ? 70 : ghost ? 110 : 235);
        followerFill.setAlpha(snapshot ? 70 : ghost ? 60 : 235);
        for (int i = 0; i < n; ++i) {
            const QPointF at = toScene(h.position(t, i));
            if (i <= 1) p->setBrush(i == 0 ? leaderFill : followerFill);  // one brush change per item
            if (outside(at)) continue;
            // Rotate the body by -theta (scene y points down) without a painter transform.
            const double c = std::cos(h.theta(t, i)), s = std::sin(h.theta(t, i));
            for (int k = 0; k < body.size(); ++k)
                poly[k] =
                    QPointF(at.x() + c * body[k].x() + s * body[k].y(), at.y() - s * body[k].x() + c * body[k].y());
            p->drawPolygon(poly);
            if (!snapshot && n <= 60 && lod > 0.6) {
                p->setPen(ghost ? ghostColor.darker(160) : QColor(Qt::white));
                p->drawText(QRectF(at.x() - 12, at.y() - 8, 24, 16), Qt::AlignCenter, QString::number(i + 1));
                p->setPen(pen);
            }
        }
        p->setTransform(base);
        if (snapshot && lod > 0.3) {
            const QPointF at = toScene(h.position(t, 0));
            p->setPen(QColor(80, 80, 80));
            p->drawText(at + QPointF(-10, -14), QStringLiteral("t=%1").arg(t));
        }
    }
    p->setTransform(base);
}

SimMarksItem::SimMarksItem(QGraphicsItem* parent) : QGraphicsItem(parent) { setUp(this, 20); }

void SimMarksItem::setResult(const SimResultPtr& r) {
    collisions_.clear();
    if (r && r->history) {
        const formation::History& h = *r->history;
        int last = -2;
        for (int t : r->series.collisionTimes) {
            if (t == last + 1) {
                last = t;
                continue;
            }  // mark where a contact starts
            last = t;
            std::vector<double> xs(h.robotCount()), ys(h.robotCount());
            for (int i = 0; i < h.robotCount(); ++i) {
                xs[i] = h.x(t, i);
                ys[i] = h.y(t, i);
            }
            int a = 0, b = 0;
            formation::closestPair(xs.data(), ys.data(), h.robotCount(), &a, &b);
            collisions_.push_back({t, (toScene(h.position(t, a)) + toScene(h.position(t, b))) / 2.0});
            if (collisions_.size() >= 500) break;
        }
    }
    updateBounds();
}

void SimMarksItem::setTime(int t) {
    if (t == t_) return;
    t_ = t;
    if (!collisions_.isEmpty()) update();
}

void SimMarksItem::setHighlighted(const QVector<QPointF>& points) {
    if (points == rings_) return;  // the Checks dock sends its highlights with every result
    rings_ = points;
    updateBounds();
}

void SimMarksItem::updateBounds() {
    prepareGeometryChange();
    QRectF b;
    for (const Mark& m : collisions_) b |= QRectF(m.at, QSizeF(0, 0)).adjusted(-20, -20, 20, 20);
    for (const QPointF& q : rings_) b |= QRectF(q, QSizeF(0, 0)).adjusted(-26, -26, 26, 26);
    bounds_ = b;
    update();
}

void SimMarksItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
    p->setRenderHint(QPainter::Antialiasing);
    QPen pen(QColor(215, 25, 28), 2.5);
    pen.setCosmetic(true);
    p->setPen(pen);
    p->setBrush(Qt::NoBrush);
    for (const QPointF& q : rings_) p->drawEllipse(q, 22.0, 22.0);
    for (const Mark& m : collisions_) {
        if (m.t > t_) break;
        p->drawEllipse(m.at, 14.0, 14.0);
        p->drawLine(m.at + QPointF(-9, -9), m.at + QPointF(9, 9));
        p->drawLine(m.at + QPointF(-9, 9), m.at + QPointF(9, -9));
    }
}

}  // namespace fd
