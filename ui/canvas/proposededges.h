#pragma once
// The suggestions shown on the canvas: the (C1) repair's edges and one
// previewed graph change (the entry hovered or selected in the edge
// suggestions). Owns its ProposedEdgeItems and keeps their ends on the robots
// as the document changes.

#include "canvas/proposededgeitem.h"
#include "document.h"

#include <QObject>
#include <QPointer>
#include <QStringList>

#include <optional>
#include <vector>

namespace fd::canvas {

class FormationScene;

class ProposedEdges : public QObject {
    Q_OBJECT
public:
    explicit ProposedEdges(FormationScene* scene, QObject* parent = nullptr);
    ~ProposedEdges() override;

    /// The (C1) repair: one item per edge, `why[k]` its tooltip (empty list: none shown).
    void setRepair(const std::vector<formation::Edge>& edges, const QStringList& why);
    /// One previewed change (nullopt: none).
    void setPreview(std::optional<formation::Edge> edge, ProposedEdgeItem::Kind kind = ProposedEdgeItem::Kind::Add,
                    const QString& why = {});
    const std::vector<ProposedEdgeItem*>& repairItems() const { return repair_; }
    ProposedEdgeItem* previewItem() const { return preview_; }

private:
    void place();
    void place(ProposedEdgeItem* item);
    QPointer<FormationScene> scene_;  ///< null once the scene (and with it the items) is gone
    std::vector<ProposedEdgeItem*> repair_;
    ProposedEdgeItem* preview_ = nullptr;
};

}  // namespace fd::canvas
