#include "playback/designbackdrop.h"

#include <QGraphicsScene>
#include <QGraphicsView>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

namespace fd {

namespace {

/// Paints `item` and its visible children as the scene would (the item's scene transform on
/// top of `toImage`, children in their z order above or below their parent), at `opacity`.
void paintTree(QPainter& p, QGraphicsItem* item, const QTransform& toImage, double opacity) {
    if (!item->isVisible()) return;
    QList<QGraphicsItem*> children = item->childItems();
    std::stable_sort(children.begin(), children.end(),
                     [](const QGraphicsItem* a, const QGraphicsItem* b) { return a->zValue() < b->zValue(); });
    auto below = [item](const QGraphicsItem* c) { return c->flags() & QGraphicsItem::ItemStacksBehindParent; };
    for (QGraphicsItem* c : children)
        if (below(c)) paintTree(p, c, toImage, opacity);
    if (!(item->flags() & QGraphicsItem::ItemHasNoContents)) {
        QStyleOptionGraphicsItem o;
        o.state = item->isSelected() ? QStyle::State_Selected : QStyle::State_None;
        o.exposedRect = item->boundingRect();
        p.save();
        p.setTransform(item->sceneTransform() * toImage);
        p.setOpacity(opacity);
        item->paint(&p, &o, nullptr);
        p.restore();
    }
    for (QGraphicsItem* c : children)
        if (!below(c)) paintTree(p, c, toImage, opacity);
}

}  // namespace

DesignBackdrop::DesignBackdrop(double opacity) : dim_(opacity) {
    setAcceptedMouseButtons(Qt::NoButton);
    setAcceptHoverEvents(false);
}

void DesignBackdrop::capture(const QList<QGraphicsItem*>& items, const QGraphicsView* view) {
    release();
    QRectF bounds;
    for (const QGraphicsItem* it : items)
        if (it->isVisible()) bounds |= it->sceneBoundingRect();
    if (bounds.isEmpty()) return;
    // The view's scale (device pixels per scene unit), less where the image would be too large.
    double scale = view ? std::hypot(view->transform().m11(), view->transform().m12()) : 1.0;
    if (view) scale *= view->devicePixelRatioF();
    scale = std::min({scale, kMaxSide / bounds.width(), kMaxSide / bounds.height(),
                      std::sqrt(kMaxPixels / (bounds.width() * bounds.height()))});
    const QSize size(std::max(1, int(std::ceil(bounds.width() * scale))),
                     std::max(1, int(std::ceil(bounds.height() * scale))));
    QList<QGraphicsItem*> sorted;
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    {
        QPainter p(&image);
        p.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
        const QTransform toImage =
            QTransform::fromTranslate(-bounds.left(), -bounds.top()) * QTransform::fromScale(scale, scale);
        sorted = items;
        std::stable_sort(sorted.begin(), sorted.end(),
                         [](const QGraphicsItem* a, const QGraphicsItem* b) { return a->zValue() < b->zValue(); });
        for (QGraphicsItem* it : sorted) paintTree(p, it, toImage, 1.0);
    }
    sorted_ = std::move(sorted);
    prepareGeometryChange();
    image_ = std::move(image);
    rect_ = bounds;
    items_ = items;
    opacities_.clear();
    for (QGraphicsItem* it : items_) {
        opacities_.push_back(it->opacity());
        it->setOpacity(0.0);  // not painted, not hit (hiding would also drop the selection)
    }
    update();
}

void DesignBackdrop::release() {
    if (items_.isEmpty()) return;
    // An edit may have deleted some of them meanwhile (the scene syncs before the overlay hears of it).
    QList<QGraphicsItem*> present = scene() ? scene()->items() : QList<QGraphicsItem*>();
    std::sort(present.begin(), present.end());
    for (int k = 0; k < items_.size(); ++k)
        if (std::binary_search(present.begin(), present.end(), items_[k])) items_[k]->setOpacity(opacities_[k]);
    items_.clear();
    sorted_.clear();
    opacities_.clear();
    prepareGeometryChange();
    image_ = QImage();
    rect_ = QRectF();
}

void DesignBackdrop::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget* widget) {
    if (image_.isNull()) return;
    if (!widget) {
        // scene->render(): an export (SVG, PDF, PNG, video frame) gets the items themselves, as
        // vectors, each dimmed as on screen (the image is for the views only).
        const QTransform base = p->worldTransform();
        for (QGraphicsItem* it : sorted_) paintTree(*p, it, base, dim_);
        p->setWorldTransform(base);
        return;
    }
    p->setOpacity(dim_);
    p->setRenderHint(QPainter::SmoothPixmapTransform, false);  // a blit, even when zoomed
    p->drawImage(rect_, image_);
}

}  // namespace fd
