#pragma once
// The QGraphicsItems of SimOverlay (internal). Coordinates follow
// canvas/canvas.h: scene = (100 x, -100 y), rotation -theta.

#include "sim/simresult.h"

#include <QGraphicsPathItem>
#include <QImage>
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
/// extended when t grows and rebuilt only when t goes back. With many robots
/// (1-pixel lines) a view paints them from an image of its viewport that only
/// gets the new segments when t grows; a new view transform, size or result
/// redraws it whole.
class SimTrailsItem : public QGraphicsItem {
public:
    explicit SimTrailsItem(QGraphicsItem* parent);
    /// `trajectory`: trajectoryBounds(*r, 0), null without a history (computed once per result).
    void setResult(const SimResultPtr& r, const QRectF* trajectory);
    void setTime(int t);
    /// Every trail in this colour, dashed (the other law's ghosts); invalid: leader and follower colours.
    void setGhostColor(const QColor& color);
    QRectF boundingRect() const override { return bounds_; }
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override;

private:
    void drawPaths(QPainter* p, int from, int to) const;
    bool paintCached(QPainter* p, QWidget* widget);

    SimResultPtr r_;
    QVector<QPainterPath> paths_;
    int built_ = -1;
    QRectF bounds_;
    // Viewport image of the trails up to cachedT_, drawn with cacheTransform_.
    QImage cache_;
    QTransform cacheTransform_;
    const QWidget* cacheWidget_ = nullptr;
    int cachedT_ = -1;
    QColor ghost_;
};

/// Robots at one or more times: bodies with headings (Robots, Snapshots),
/// small dashed discs at the unquantized twin's positions (Twin), dashed
/// rings at the desired positions x_1(t) + r_i1 of the followers (Desired), or
/// semi-transparent bodies in compareColor() of another law's run (Ghost, below the robots).
class SimRobotsItem : public QGraphicsItem {
public:
    enum class Mode { Robots, Snapshots, Twin, Desired, Ghost };
    SimRobotsItem(Mode mode, QGraphicsItem* parent);
    void setResult(const SimResultPtr& r, const QRectF* trajectory);  ///< as SimTrailsItem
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
    struct Mark {
        int t;
        QPointF at;
    };
    QVector<Mark> collisions_;
    QVector<QPointF> rings_;
    int t_ = 0;
    QRectF bounds_;
};

/// Bounding rectangle (scene units) of all states of a result, with a margin.
QRectF trajectoryBounds(const SimResult& r, double margin = 20.0);

}  // namespace fd
