#include "suggestions.h"

#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "canvas/proposededges.h"
#include "document.h"
#include "mainwindow.h"
#include "panels/checkspanel.h"
#include "panels/edgesuggestpanel.h"

#include "formation/analysis.h"
#include "formation/suggest.h"

#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QStatusBar>

#include <cmath>

namespace fd {

Suggestions::Suggestions(MainWindow* window, ChecksPanel* checks) : QObject(window), window_(window) {
    Document* doc = window->document();
    proposed_ = new canvas::ProposedEdges(window->scene(), this);

    repair_ = new QAction(tr("&Repair (C1)"), this);
    repair_->setObjectName("repairC1Action");
    repair_->setShortcut(QKeySequence(tr("Ctrl+Shift+R")));
    repair_->setStatusTip(tr("Add the fewest edges that make every follower reachable from robot 1, (C1): one into "
                             "each unreachable group, from the nearest reachable robot (shown dashed on the canvas)."));
    repair_->setToolTip(repair_->statusTip());
    connect(repair_, &QAction::triggered, this, &Suggestions::applyRepair);

    suggest_ = new QAction(tr("&Suggest Edges\u2026"), this);
    suggest_->setObjectName("suggestEdgesAction");
    suggest_->setShortcut(QKeySequence(tr("Ctrl+Shift+G")));
    suggest_->setStatusTip(tr("Rank the edges you could add (or remove) by the Theorem 1 bound after the change; "
                              "pick one to see it on the canvas and apply it."));
    suggest_->setToolTip(suggest_->statusTip());
    connect(suggest_, &QAction::triggered, this, &Suggestions::suggestEdges);

    panel_ = new EdgeSuggestPanel(doc);
    dock_ = new QDockWidget(tr("Edge Suggestions"), window);
    dock_->setObjectName("edgeSuggestionsDock");
    dock_->setWidget(panel_);
    window->addDock(dock_, Qt::RightDockWidgetArea);
    dock_->hide();
    connect(panel_, &EdgeSuggestPanel::previewChanged, this,
            [this](std::optional<formation::Edge> e, bool removal, const QString& why) {
                proposed_->setPreview(
                    e, removal ? canvas::ProposedEdgeItem::Kind::Remove : canvas::ProposedEdgeItem::Kind::Add, why);
            });

    QMenu* menu = window->editMenu()->addMenu(tr("S&uggestions"));
    menu->setObjectName("suggestionsMenu");
    menu->setToolTipsVisible(true);
    menu->addAction(repair_);
    menu->addAction(suggest_);
    window->view()->addContextAction(repair_);
    window->view()->addContextAction(suggest_);
    if (checks) checks->setRepairAction(repair_);

    connect(doc, &Document::changed, this, [this](Document::Changes what) {
        // The formation only picks the repair's sources: while (C1) holds there is none to pick.
        if ((what & (Document::Edges | Document::RobotSet)) ||
            ((what & Document::Formation) && (!edges_.empty() || invalid_)))
            updateRepair();
    });
    updateRepair();
}

void Suggestions::updateRepair() {
    const formation::Scenario& s = window_->document()->scenario();
    try {
        edges_ = formation::c1Repair(s);
        invalid_ = false;
    } catch (const std::exception&) {  // an invalid design has no repair to offer
        edges_.clear();
        invalid_ = true;
    }
    QStringList why;
    for (const formation::Edge& e : edges_) {
        const double d =
            std::hypot(s.formation[e.from].x - s.formation[e.to].x, s.formation[e.from].y - s.formation[e.to].y);
        why << tr("<b>Proposed edge %1 \u2192 %2</b> (the (C1) repair)<br>Robot %2 cannot be reached from robot 1, "
                  "and no other unreachable robot feeds its group;<br>robot %1 is the reachable robot nearest to it "
                  "in the formation (%3 m).<br>Edit \u25b8 Suggestions \u25b8 Repair (C1) adds every proposed edge.")
                   .arg(e.from + 1)
                   .arg(e.to + 1)
                   .arg(d, 0, 'g', 3);
    }
    proposed_->setRepair(edges_, why);
    const int n = static_cast<int>(edges_.size());
    repair_->setEnabled(n > 0);
    repair_->setText(n == 0   ? tr("&Repair (C1): nothing to repair")
                     : n == 1 ? tr("&Repair (C1): add 1 edge")
                              : tr("&Repair (C1): add %1 edges").arg(n));
}

void Suggestions::applyRepair() {
    updateRepair();
    if (edges_.empty()) return;
    const int n = static_cast<int>(edges_.size());
    QString why;
    if (!window_->document()->addEdges(
            edges_, n == 1 ? tr("Repair (C1): add 1 edge") : tr("Repair (C1): add %1 edges").arg(n), &why))
        window_->statusBar()->showMessage(why, 6000);
    else
        window_->statusBar()->showMessage(tr("Added %1 edge(s): every follower is reachable from robot 1.").arg(n),
                                          5000);
}

void Suggestions::suggestEdges() {
    const bool first = !dock_->isVisible();
    dock_->show();
    dock_->raise();
    if (first && !dock_->isFloating()) window_->resizeDocks({dock_}, {360}, Qt::Vertical);  // room for the list
    panel_->compute();
}

}  // namespace fd
