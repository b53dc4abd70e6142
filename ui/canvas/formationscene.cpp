#include "canvas/formationscene.h"

#include "canvas/edgeitem.h"
#include "canvas/robotitem.h"
#include "canvas/targetitem.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace fd::canvas {

FormationScene::FormationScene(Document* doc, QObject* parent) : QGraphicsScene(parent), doc_(doc) {
    setItemIndexMethod(QGraphicsScene::NoIndex);  // items move constantly while dragging
    setSceneRect(-5000, -5000, 10000, 10000);  // +-50 m; grows with the items
    connect(doc_, &Document::changed, this, &FormationScene::syncWithModel);
    syncWithModel();
}

RobotItem* FormationScene::robotItem(int i) const {
    return i >= 0 && i < static_cast<int>(robots_.size()) ? robots_[i] : nullptr;
}

TargetItem* FormationScene::targetItem(int i) const {
    return i >= 0 && i < static_cast<int>(targets_.size()) ? targets_[i] : nullptr;
}

QPointF FormationScene::ghostPosition(int i) const {
    const auto& s = doc_->scenario();
    if (s.robots.empty() || i < 0 || i >= static_cast<int>(s.formation.size())) return {};
    const formation::Vec2 x1{s.robots[0].x, s.robots[0].y};
    return toScene(x1 + (s.formation[i] - s.formation[0]));
}

void FormationScene::syncWithModel(Document::Changes what) {
    if (what & (Document::RobotSet | Document::RobotPoses | Document::Formation)) syncRobots();
    if (what & (Document::RobotSet | Document::RobotPoses | Document::Edges)) syncEdges();
    const QRectF r = designRect().adjusted(-1000, -1000, 1000, 1000);
    if (!sceneRect().contains(r)) setSceneRect(sceneRect().united(r));
}

void FormationScene::syncRobots() {
    const auto& s = doc_->scenario();
    const int n = s.robotCount();
    if (static_cast<int>(robots_.size()) != n) clearSelection();
    while (static_cast<int>(robots_.size()) > n) {
        delete robots_.back();
        robots_.pop_back();
        delete targets_.back();
        targets_.pop_back();
    }
    while (static_cast<int>(robots_.size()) < n) {
        const int i = static_cast<int>(robots_.size());
        robots_.push_back(new RobotItem(i));
        addItem(robots_.back());
        targets_.push_back(new TargetItem(i));
        addItem(targets_.back());
    }
    for (int i = 0; i < n; ++i) {
        const auto& r = s.robots[i];
        robots_[i]->setPose(r.x, r.y, r.theta);
        const formation::Vec2 off =
            i < static_cast<int>(s.formation.size()) ? s.formation[i] - s.formation[0] : formation::Vec2{};
        targets_[i]->setPlacement(ghostPosition(i), toScene(r.x, r.y), off);
    }
}

void FormationScene::syncEdges() {
    const auto& s = doc_->scenario();
    const int n = s.robotCount();
    // Rebuild when the edge list changed; otherwise only move the ends.
    bool same = edges_.size() == s.edges.size();
    for (std::size_t e = 0; same && e < edges_.size(); ++e)
        same = edges_[e]->from() == s.edges[e].from && edges_[e]->to() == s.edges[e].to;
    if (!same) {
        for (EdgeItem* e : edges_) delete e;
        edges_.clear();
        for (std::size_t e = 0; e < s.edges.size(); ++e) {
            edges_.push_back(new EdgeItem(static_cast<int>(e), s.edges[e].from, s.edges[e].to));
            addItem(edges_.back());
        }
    }
    std::vector<std::pair<int, int>> present;  // sorted: one allocation, not one per edge
    present.reserve(s.edges.size());
    for (const auto& e : s.edges) present.push_back({e.from, e.to});
    std::sort(present.begin(), present.end());
    for (EdgeItem* e : edges_) {
        if (e->from() < 0 || e->to() < 0 || e->from() >= n || e->to() >= n) {
            e->setVisible(false);
            continue;
        }
        const auto& a = s.robots[e->from()];
        const auto& b = s.robots[e->to()];
        e->setEnds(toScene(a.x, a.y), toScene(b.x, b.y),
                   std::binary_search(present.begin(), present.end(), std::pair{e->to(), e->from()}));
    }
}

QList<int> FormationScene::selectedRobots() const {
    QList<int> out;
    for (RobotItem* r : robots_)
        if (r->isSelected()) out.push_back(r->index());
    return out;
}

QList<int> FormationScene::selectedTargets() const {
    QList<int> out;
    for (TargetItem* t : targets_)
        if (t->isSelected()) out.push_back(t->index());
    return out;
}

QList<int> FormationScene::selectedEdges() const {
    QList<int> out;
    for (EdgeItem* e : edges_)
        if (e->isSelected()) out.push_back(e->edgeIndex());
    return out;
}

void FormationScene::deleteSelection() {
    const QList<int> r = selectedRobots();
    const QList<int> e = selectedEdges();
    clearSelection();
    doc_->removeItems(r, e);
}

void FormationScene::selectAllRobots() {
    for (RobotItem* r : robots_) r->setSelected(true);
}

QRectF FormationScene::designRect() const {
    QRectF r;
    const auto& robots = doc_->scenario().robots;
    for (std::size_t k = 0; k < robots_.size(); ++k) {
        // The bounds of the body rotated by the heading, as fit-to-view always used.
        const double theta = k < robots.size() ? robots[k].theta : 0.0;
        r = r.united(QTransform()
                         .translate(robots_[k]->x(), robots_[k]->y())
                         .rotate(-radToDeg(theta))
                         .mapRect(robots_[k]->boundingRect()));
    }
    for (TargetItem* t : targets_) r = r.united(t->mapRectToScene(QRectF(-14, -14, 28, 28)));
    return r;
}

QRectF FormationScene::contentRect() const {
    QRectF r = designRect();
    for (QGraphicsItem* it : items())
        if (it->isVisible() && it->topLevelItem()->zValue() < static_cast<qreal>(ZToolFeedback) &&
            it->type() != RotateHandleType && !it->boundingRect().isEmpty())
            r = r.united(it->sceneBoundingRect());
    return r;
}

}  // namespace fd::canvas
