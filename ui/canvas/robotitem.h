#pragma once
// A robot on the canvas: an oriented four-legged body with its number; the
// leader (robot 1) is drawn in amber with a ring. Mirrors the document only.

#include "canvas/canvas.h"

#include <QGraphicsItem>

namespace fd::canvas {

/// The small circle a selected robot shows ahead of its nose; drag it to rotate.
class RotateHandle : public QGraphicsItem {
public:
    explicit RotateHandle(QGraphicsItem* parent);
    int type() const override { return RotateHandleType; }
    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override;
    static constexpr double kDistance = 30.0;
};

class RobotItem : public QGraphicsItem {
public:
    explicit RobotItem(int index);
    int type() const override { return RobotType; }
    int index() const { return index_; }
    /// Updates from the model: pose (metres, radians) and the robot's number.
    void setPose(double x, double y, double theta);
    void setIndex(int index);
    void setHighlighted(bool on);  ///< connect tool: candidate end of an edge

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* p, const QStyleOptionGraphicsItem* option, QWidget*) override;

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    void updateToolTip();
    int index_;
    double x_ = 0, y_ = 0, theta_ = 0;
    bool highlighted_ = false;
    RotateHandle* handle_;
};

}  // namespace fd::canvas
