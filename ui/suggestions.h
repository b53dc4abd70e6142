#pragma once
// The design assistant's graph suggestions in the designer (formation/suggest.h):
// the (C1) repair's edges shown dashed on the canvas while (C1) fails, with
// "Repair (C1): add N edges" (one undo step) in Edit > Suggestions, the
// canvas's context menu and the checks dock's (C1) row; and "Suggest Edges…",
// which opens the Edge Suggestions dock (ui/panels/edgesuggestpanel.*) whose
// hovered or selected entry is previewed on the canvas.

#include "formation/scenario.h"

#include <QObject>

#include <vector>

class QAction;
class QDockWidget;

namespace fd {

class ChecksPanel;
class EdgeSuggestPanel;
class MainWindow;
namespace canvas {
class ProposedEdges;
}

class Suggestions : public QObject {
    Q_OBJECT
public:
    Suggestions(MainWindow* window, ChecksPanel* checks);

    QAction* repairAction() const { return repair_; }
    QAction* suggestAction() const { return suggest_; }
    QDockWidget* dock() const { return dock_; }
    EdgeSuggestPanel* panel() const { return panel_; }
    canvas::ProposedEdges* proposed() const { return proposed_; }
    /// The (C1) repair of the current design (empty when (C1) holds).
    const std::vector<formation::Edge>& repairEdges() const { return edges_; }

public slots:
    /// Adds the repair's edges (one undo step).
    void applyRepair();
    /// Shows the Edge Suggestions dock and ranks the design.
    void suggestEdges();

private:
    void updateRepair();

    MainWindow* window_;
    canvas::ProposedEdges* proposed_;
    QAction* repair_;
    QAction* suggest_;
    QDockWidget* dock_;
    EdgeSuggestPanel* panel_;
    std::vector<formation::Edge> edges_;
    bool invalid_ = false;  ///< the design was invalid at the last update: any change may fix it
};

}  // namespace fd
