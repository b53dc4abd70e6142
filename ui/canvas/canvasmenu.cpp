#include "canvas/canvasmenu.h"

#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "canvas/edgeitem.h"
#include "canvas/formationscene.h"
#include "canvas/robotitem.h"
#include "document.h"

#include <QMenu>

namespace fd::canvas {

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
            const int dropped = doc->setLeader(i);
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
                                if (!doc->reverseEdge(k, &why)) view->message(why, 6000);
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
