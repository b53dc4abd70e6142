#include "canvas/proposededges.h"

#include "canvas/formationscene.h"

namespace fd::canvas {

ProposedEdges::ProposedEdges(FormationScene* scene, QObject* parent) : QObject(parent), scene_(scene) {
    connect(scene_->document(), &Document::changed, this, [this](Document::Changes what) {
        if (what & (Document::RobotPoses | Document::RobotSet | Document::Edges)) place();
    });
}

ProposedEdges::~ProposedEdges() {
    // The scene may be destroyed first (it deletes its items); only delete what it still holds.
    if (!scene_) return;
    setRepair({}, {});
    setPreview(std::nullopt);
}

void ProposedEdges::setRepair(const std::vector<formation::Edge>& edges, const QStringList& why) {
    for (ProposedEdgeItem* it : repair_) delete it;
    repair_.clear();
    for (std::size_t k = 0; k < edges.size(); ++k) {
        auto* it =
            new ProposedEdgeItem(edges[k].from, edges[k].to, ProposedEdgeItem::Kind::Add,
                                 k < static_cast<std::size_t>(why.size()) ? why[static_cast<int>(k)] : QString());
        scene_->addItem(it);
        repair_.push_back(it);
        place(it);
    }
}

void ProposedEdges::setPreview(std::optional<formation::Edge> edge, ProposedEdgeItem::Kind kind, const QString& why) {
    delete preview_;
    preview_ = nullptr;
    if (!edge) return;
    preview_ = new ProposedEdgeItem(edge->from, edge->to, kind, why);
    scene_->addItem(preview_);
    place(preview_);
}

void ProposedEdges::place() {
    for (ProposedEdgeItem* it : repair_) place(it);
    if (preview_) place(preview_);
}

void ProposedEdges::place(ProposedEdgeItem* item) {
    const auto& s = scene_->document()->scenario();
    const int n = s.robotCount();
    if (item->from() >= n || item->to() >= n) {
        item->setVisible(false);
        return;
    }
    bool reverse = false;
    for (const auto& e : s.edges) reverse |= e.from == item->to() && e.to == item->from();
    const auto& a = s.robots[item->from()];
    const auto& b = s.robots[item->to()];
    item->setVisible(true);
    item->setEnds(toScene(a.x, a.y), toScene(b.x, b.y), reverse);
}

}  // namespace fd::canvas
