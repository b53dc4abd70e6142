#include "designerwindow.h"

#include "canvas/canvasview.h"
#include "design/designdock.h"
#include "document.h"
#include "exportactions.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "recovery/autosaver.h"
#include "recovery/recoverysetup.h"
#include "simdocks.h"

#include "formation/scenario.h"

#include <QTimer>

namespace fd {

SimDocks* assembleWindow(MainWindow* window) {
    auto* sim = new SimDocks(window);
    installDesignDock(window);
    installExportActions(window, sim);
    return sim;
}

MainWindow* openInNewWindow(MainWindow* from, const formation::Scenario& scenario, const QString& untitledName) {
    auto* w = new MainWindow(from->usesSettings());
    w->setAttribute(Qt::WA_DeleteOnClose);
    w->files()->setQuiet(from->files()->isQuiet());
    assembleWindow(w);
    w->document()->reset(scenario, QString(), untitledName);
    w->resize(from->size());
    w->move(from->pos() + QPoint(32, 32));
    w->show();
    QTimer::singleShot(0, w->view(), &canvas::CanvasView::fitDesign);  // once the canvas has its size
    if (from->findChild<AutoSaver*>()) installRecovery(w, false);  // its own recovery file, no second prompt
    return w;
}

}  // namespace fd
