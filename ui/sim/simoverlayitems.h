#pragma once
// The QGraphicsItems of SimOverlay (internal). Coordinates follow
// canvas/canvas.h: scene = (100 x, -100 y), rotation -theta.

#include "sim/simresult.h"

#include <QGraphicsPathItem>
#include <QVector>

namespace fd {

/// Parent of the overlay items: no contents, no mouse buttons.
class OverlayRoot : public QGraphicsItem {
public:
    OverlayRoot();
    QRectF boundingRect() const override { return {}; }
    void paint(QPainter*, const QStyleOptionGraphicsItem*, QWidget*) override {}
};

/// The desired leader trajectory (red thick line, Fig. 7).
class SimPathItem : public QGraphicsPathItem {
public:
    explicit SimPathItem(QGraphicsItem* parent);
    void setResult(const SimResultPtr& r);
};

/// Trails of the past trajectory x_i(0..t), one QPainterPath per robot,
/// extended when t grows and rebuilt only when t goes back.
class SimTrailsItem : public QGraphicsItem {
public:
    explicit SimTrailsItem(QGraphicsItem* parent);
    void setResult(const SimResultPtr& r);
    void setTime(int t);
    QRectF boundingRect() const override { return bounds_; }
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override;

private:
    SimResultPtr r_;
    QVector<QPainterPath> paths_;
    int built_ = -1;
    QRectF bounds_;
};

/// Robots at one or more times: bodies with headings (Robots, Snapshots) or
/// small dashed discs at the unquantized twin's positions (Twin).
class SimRobotsItem : public QGraphicsItem {
public:
    enum class Mode { Robots, Snapshots, Twin };
    SimRobotsItem(Mode mode, QGraphicsItem* parent);
    void setResult(const SimResultPtr& r);
    void setTimes(const QVector<int>& times);
    const QVector<int>& times() const { return times_; }
    QRectF boundingRect() const override { return bounds_; }
    void paint(QPainter* p, const QStyleOptionGraphicsItem* o, QWidget*) override;

private:
    Mode mode_;
    SimResultPtr r_;
    QVector<int> times_;
    QRectF bounds_;
};

/// Collision markers up to t and rings around highlighted robots.
class SimMarksItem : public QGraphicsItem {
public:
    explicit SimMarksItem(QGraphicsItem* parent);
    void setResult(const SimResultPtr& r);
    void setTime(int t);
    void setHighlighted(const QVector<QPointF>& scenePoints);
    QRectF boundingRect() const override { return bounds_; }
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override;

private:
    void updateBounds();
    struct Mark { int t; QPointF at; };
    QVector<Mark> collisions_;
    QVector<QPointF> rings_;
    int t_ = 0;
    QRectF bounds_;
};

/// Bounding rectangle (scene units) of all states of a result, with a margin.
QRectF trajectoryBounds(const SimResult& r, double margin = 20.0);

} // namespace fd
