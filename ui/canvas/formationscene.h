#pragma once
// The scene mirrors a Document: one RobotItem and one TargetItem per robot and
// one EdgeItem per edge, rebuilt or moved in syncWithModel(). See canvas.h for
// coordinates and the z-order bands other modules may use for overlays.

#include "document.h"

#include <QGraphicsScene>
#include <QList>
#include <vector>

namespace fd::canvas {

class RobotItem;
class TargetItem;
class EdgeItem;

class FormationScene : public QGraphicsScene {
    Q_OBJECT
public:
    explicit FormationScene(Document* doc, QObject* parent = nullptr);
    Document* document() const { return doc_; }

    RobotItem* robotItem(int i) const;
    TargetItem* targetItem(int i) const;
    const std::vector<EdgeItem*>& edgeItems() const { return edges_; }
    /// Scene position where robot i's ghost (target) is drawn.
    QPointF ghostPosition(int i) const;

    QList<int> selectedRobots() const;
    QList<int> selectedTargets() const;
    QList<int> selectedEdges() const;
    /// Removes the selected robots and edges (one undo step).
    void deleteSelection();
    void selectAllRobots();
    /// Bounding rect of the design items.
    QRectF designRect() const;
    /// The design and every visible overlay (trails, desired path, poses): for fit-to-view and export.
    QRectF contentRect() const;

public slots:
    void syncWithModel(fd::Document::Changes what = fd::Document::Everything);

private:
    void syncRobots();
    void syncEdges();
    Document* doc_;
    std::vector<RobotItem*> robots_;
    std::vector<TargetItem*> targets_;
    std::vector<EdgeItem*> edges_;
};

}  // namespace fd::canvas
