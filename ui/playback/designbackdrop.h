#pragma once
// The design (start poses, targets, edges) as one image while a run is shown
// past t = 0. There the design is only dimmed context under the moving robots,
// and every frame repaints the whole view: a design of 10 000 robots has
// 40 000 items, whose painting alone takes some 200 ms a frame. Above
// kMinItems items the overlay captures them once (their own paint(), at the
// view's scale, so the image looks as they did), makes them fully transparent
// (not painted, not hit; selection and everything else kept) and draws the
// image dimmed instead: a frame then costs one blit. A mouse press on the view
// gives the items back at once, so that they can be picked and dragged; an
// export (scene->render(), no widget) paints the items themselves, as vectors.

#include <QGraphicsItem>
#include <QImage>
#include <QList>
#include <QPointer>

class QGraphicsView;

namespace fd {

class DesignBackdrop : public QGraphicsItem {
public:
    /// Designs with at most this many items are dimmed item by item.
    static constexpr int kMinItems = 2500;
    /// The image's longer side at most (pixels), its area at most kMaxPixels.
    static constexpr int kMaxSide = 4096;
    static constexpr double kMaxPixels = 16e6;

    explicit DesignBackdrop(double opacity);

    /// Renders `items` (with their children) at `view`'s scale and hides them behind the image.
    void capture(const QList<QGraphicsItem*>& items, const QGraphicsView* view);
    /// The items again as they were (their opacity restored), the image dropped.
    void release();
    bool isActive() const { return !items_.isEmpty(); }

    QRectF boundingRect() const override { return rect_; }
    void paint(QPainter* p, const QStyleOptionGraphicsItem* o, QWidget* w) override;

private:
    QList<QGraphicsItem*> items_;
    QList<QGraphicsItem*> sorted_;  ///< items_ in z order, for an export (paint() without a widget)
    QList<qreal> opacities_;
    QImage image_;
    QRectF rect_;
    double dim_;
};

}  // namespace fd
