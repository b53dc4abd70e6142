#include "canvas/canvasmenu.h"

#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "canvas/edgeitem.h"
#include "canvas/formationscene.h"
#include "canvas/robotitem.h"
#include "commands/connectrobots.h"
#include "commands/disconnectrobots.h"
#include "commands/setleader.h"
#include "document.h"

#include <QMenu>
#include <QUndoStack>

namespace fd::canvas {

namespace {

/// Edge j -> i becomes i -> j in one undo step; refused (false, *why) into the leader or when i -> j exists.
bool reverseEdge(Document* doc, int edge, QString* why) {
    const auto& edges = doc->scenario().edges;
    if (edge < 0 || edge >= static_cast<int>(edges.size())) return false;
    const formation::Edge e = edges[edge];
    if (e.from == 0) {
        *why = QObject::tr("Refused: the reverse %1 \u2192 1 would go into the leader, which follows d\u2081(t).")
                   .arg(e.to + 1);
        return false;
    }
    for (const auto& other : edges)
        if (other.from == e.to && other.to == e.from) {
            *why = QObject::tr("Refused: edge %1 \u2192 %2 already exists.").arg(e.to + 1).arg(e.from + 1);
            return false;
        }
    QUndoStack* stack = doc->undoStack();
    stack->beginMacro(QObject::tr("Reverse %1 \u2192 %2").arg(e.from + 1).arg(e.to + 1));
    stack->push(new DisconnectRobots(doc, {edge}));
    stack->push(new ConnectRobots(doc, {e.to, e.from}));
    stack->endMacro();
    return true;
}

/// Robot i becomes robot 1 (numbers 1 and i swap); returns how many edges into it were dropped.
int setLeader(Document* doc, int robot) {
    if (robot <= 0 || robot >= doc->scenario().robotCount()) return 0;
    auto* c = new SetLeader(doc, robot);
    const int dropped = c->droppedEdges();
    doc->undoStack()->push(c);
    return dropped;
}

}  // namespace

QMenu* createCanvasMenu(CanvasView* view, QPoint at) {
    auto* menu = new QMenu(view);
    FormationScene* scene = view->formationScene();
    Document* doc = scene->document();
    if (RobotItem* r = view->robotAt(at)) {
        const int i = r->index();
        QList<int> robots = scene->selectedRobots();
        if (!robots.contains(i)) robots = {i};
        menu->addAction(robots.size() == 1 ? QObject::tr("&Delete robot %1").arg(i + 1)
                                           : QObject::tr("&Delete %1 selected robots").arg(robots.size()),
                        view, [doc, robots] { doc->removeItems(robots, {}); });
        QAction* leader = menu->addAction(QObject::tr("Set robot %1 as &leader").arg(i + 1), view, [view, doc, i] {
            const int dropped = setLeader(doc, i);
            view->message(dropped == 0 ? QObject::tr("Robot %1 is now robot 1, the leader.").arg(i + 1)
                                       : QObject::tr("Robot %1 is now robot 1, the leader; %2 edge(s) into it were "
                                                     "removed (the leader follows d\u2081(t)).")
                                             .arg(i + 1)
                                             .arg(dropped),
                          6000);
        });
        leader->setEnabled(i != 0);
        leader->setStatusTip(
            QObject::tr("Robots 1 and %1 swap numbers; edges into the new leader are removed.").arg(i + 1));
        menu->addAction(QObject::tr("&Connect from robot %1\u2026").arg(i + 1), view,
                        [view, i] { emit view->connectFromRequested(i); });
        return menu;
    }
    for (QGraphicsItem* it : view->items(at))
        if (auto* e = dynamic_cast<EdgeItem*>(it)) {
            const int k = e->edgeIndex();
            const formation::Edge ed = doc->scenario().edges[k];
            menu->addAction(QObject::tr("&Delete edge %1 \u2192 %2").arg(ed.from + 1).arg(ed.to + 1), view,
                            [doc, k] { doc->disconnectEdges({k}); });
            menu->addAction(QObject::tr("&Reverse to %1 \u2192 %2").arg(ed.to + 1).arg(ed.from + 1), view,
                            [view, doc, k] {
                                QString why;
                                if (!reverseEdge(doc, k, &why)) view->message(why, 6000);
                            });
            return menu;
        }
    const QPointF model =
        view->snapStep() > 0 ? snappedModel(view->mapToScene(at), view->snapStep()) : toModel(view->mapToScene(at));
    menu->addAction(QObject::tr("&Add robot here"), view, [doc, model] { doc->addRobot(model); });
    menu->addAction(QObject::tr("&Fit to view"), view, &CanvasView::fitDesign);
    bool separated = false;
    for (QAction* a : view->contextActions())
        if (a->isEnabled()) {
            if (!separated) menu->addSeparator();
            separated = true;
            menu->addAction(a);
        }
    return menu;
}

}  // namespace fd::canvas
