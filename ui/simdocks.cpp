#include "simdocks.h"

#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "document.h"
#include "icons.h"
#include "mainwindow.h"
#include "panels/checkspanel.h"
#include "panels/comparepanel.h"
#include "playback/compareoverlay.h"
#include "playback/simcontrols.h"
#include "playback/simexport.h"
#include "playback/simoverlay.h"
#include "playback/simoverlayitems.h"
#include "plots/plotpanel.h"
#include "suggestions.h"

#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>

namespace fd {

namespace {
QDockWidget* makeDock(MainWindow* w, const QString& title, const char* name, QWidget* body) {
    auto* dock = new QDockWidget(title, w);
    dock->setObjectName(QString::fromLatin1(name));
    dock->setWidget(body);
    return dock;
}
}  // namespace

SimDocks::SimDocks(MainWindow* window) : QObject(window), window_(window) {
    model_ = new SimModel(this);
    overlay_ = new SimOverlay(model_, window->scene(), this);
    controls_ = new SimControls(model_, window);
    window->addToolBarBreak();
    window->addToolBar(Qt::TopToolBarArea, controls_);

    checks_ = new ChecksPanel(model_);
    compare_ = new CompareModel(this);
    compareOverlay_ = new CompareOverlay(model_, compare_, window->view(), this);
    comparePanel_ = new ComparePanel(model_, compare_);
    comparePanel_->hide();
    auto* checksBody = new QSplitter(Qt::Vertical);
    checksBody->addWidget(checks_);
    checksBody->addWidget(comparePanel_);
    checksBody->setChildrenCollapsible(false);
    auto* checksDock = makeDock(window, tr("Checks"), "checksDock", checksBody);
    checksDock->setMinimumWidth(320);
    window->addDock(checksDock, Qt::LeftDockWidgetArea);
    inputs_ = new PlotPanel(model_, {SimPlot::Kind::Inputs});
    auto* inputsDock = makeDock(window, tr("Inputs plot"), "inputsPlotDock", inputs_);
    window->addDock(inputsDock, Qt::BottomDockWidgetArea);
    analysis_ = new PlotPanel(
        model_, {SimPlot::Kind::TwinDeviation, SimPlot::Kind::FormationError, SimPlot::Kind::MinDistance});
    analysis_->setCompareModel(compare_);
    auto* analysisDock = makeDock(window, tr("Analysis plots"), "analysisPlotsDock", analysis_);
    window->addDock(analysisDock, Qt::BottomDockWidgetArea);
    window->splitDockWidget(inputsDock, analysisDock, Qt::Horizontal);
    // Their sizes and tabs: arrangeDocks (docklayout.h) when the window is first shown.
    follow_ = new QAction(tr("F&ollow the Robots"), this);
    follow_->setCheckable(true);
    follow_->setChecked(true);
    follow_->setToolTip(tr("While playing, the view moves with the robots so that none leaves it"));
    controls_->addAction(follow_);
    connect(model_, &SimModel::timeChanged, this, &SimDocks::follow);
    createCompare();
    createMenu();

    // Fit to View (F, Ctrl+0, the tool button) frames the design and the trajectories.
    window->view()->setFitContent([this] { return fitContent(); });
    new Suggestions(window, checks_);  // the (C1) repair and the edge suggestions (formation/suggest.h)
    connect(checks_, &ChecksPanel::highlightRobots, overlay_, &SimOverlay::setHighlightedRobots);
    connect(compare_, &CompareModel::resultChanged, this, [this](const SimResultPtr& r) {
        if (r) window_->scene()->setSceneRect(window_->scene()->sceneRect().united(trajectoryBounds(*r, 200.0)));
    });
    connect(model_, &SimModel::resultChanged, this, [this](const SimResultPtr& r) {
        if (!r) return;
        QGraphicsScene* scene = window_->scene();
        scene->setSceneRect(scene->sceneRect().united(trajectoryBounds(*r, 200.0)));
        if (!model_->errorText().isEmpty() && !r->scenario.robots.empty())
            window_->statusBar()->showMessage(tr("Simulation: %1").arg(model_->errorText()), 8000);
    });
    Document* doc = window->document();
    connect(doc, &Document::changed, this, &SimDocks::recompute);
    connect(doc, &Document::replaced, this, &SimDocks::recompute);
    recompute();
}

void SimDocks::recompute() {
    // Several changes in one event-loop turn give one request.
    if (pending_) return;
    pending_ = true;
    QTimer::singleShot(0, this, [this] {
        pending_ = false;
        model_->setScenario(window_->document()->scenario());
        compare_->setScenario(window_->document()->scenario());
    });
}

void SimDocks::createCompare() {
    compareAction_ = new QAction(makeIcon(IconId::Compare), tr("&Compare Laws"), this);
    compareAction_->setObjectName(QStringLiteral("compareAction"));
    compareAction_->setCheckable(true);
    compareAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    compareAction_->setStatusTip(tr("Run the same scenario under the other followers' law too (proposed (9) ↔ "
                                    "existing (5)): its robots as ghosts, its curves on the plots, both laws' "
                                    "figures in the Checks dock"));
    compareAction_->setToolTip(tr("Compare laws (Ctrl+L)<br>%1").arg(compareAction_->statusTip()));
    // A view setting, not an edit of the design: no undo step, no [*].
    connect(compareAction_, &QAction::toggled, this, &SimDocks::setComparing);
    controls_->addSeparator();
    controls_->addAction(compareAction_);
    if (auto* button = qobject_cast<QToolButton*>(controls_->widgetForAction(compareAction_)))
        button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);  // a toggle with a name, as Follow the Robots
    if (window_->usesSettings()) compareAction_->setChecked(QSettings().value("simulation/compare", false).toBool());
}

void SimDocks::setComparing(bool on) {
    compare_->setEnabled(on);
    comparePanel_->setVisible(on);
    if (window_->usesSettings()) QSettings().setValue("simulation/compare", on);
    if (on) window_->statusBar()->showMessage(tr("Compare laws: computing the other law’s run…"), 3000);
}

void SimDocks::createMenu() {
    QMenu* menu = new QMenu(tr("&Simulation"), window_);
    window_->menuBar()->insertMenu(window_->viewMenu()->menuAction(), menu);
    menu->addAction(controls_->playAction());
    menu->addAction(controls_->stepAction());
    menu->addAction(controls_->stepBackAction());
    menu->addAction(controls_->resetAction());
    menu->addSeparator();
    auto toggle = [&](const QString& text, bool on, auto slot) {
        QAction* a = menu->addAction(text);
        a->setCheckable(true);
        a->setChecked(on);
        connect(a, &QAction::toggled, overlay_, slot);
        return a;
    };
    connect(toggle(tr("Show &trails"), true, &SimOverlay::setShowTrails), &QAction::toggled, compareOverlay_,
            &CompareOverlay::setShowTrails);
    toggle(tr("Show &desired leader trajectory"), true, &SimOverlay::setShowDesiredPath);
    toggle(tr("Show desired &positions x\u2081(t) + r\u1d62\u2081"), true, &SimOverlay::setShowDesiredPositions);
    toggle(tr("Show unquantized &twin (ghosts)"), false, &SimOverlay::setShowTwin);
    connect(toggle(tr("Show simulation &overlay"), true, &SimOverlay::setVisible), &QAction::toggled, compareOverlay_,
            &CompareOverlay::setVisible);
    menu->addAction(compareAction_);
    menu->addAction(tr("Add &snapshot at current t"), overlay_, &SimOverlay::addSnapshotAtCurrentTime);
    menu->addAction(tr("&Clear snapshots"), overlay_, &SimOverlay::clearSnapshots);
    menu->addAction(tr("&Fit trajectories in view"), this, &SimDocks::fitAll);
    menu->addAction(follow_);
    menu->addSeparator();
    // File > Export > Robot commands: the inputs of the run, as formation-cli commands writes them.
    QAction* commands =
        window_->exportMenu()->addAction(tr("Robot &commands (CSV or JSON)…"), this, &SimDocks::exportCommands);
    commands->setObjectName("exportRobotCommands");
    commands->setStatusTip(tr("The inputs u1, u2, u3 of (8) each robot is given each step, with a plain reading "
                              "(\"rotate +45°, walk lateral 0.05 m\"), as formation-cli commands writes them; "
                              "JSON when the name ends in .json"));
    commands->setToolTip(commands->statusTip());
    menu->addAction(tr("Export trajectories as CSV…"), this, [this] { exportCsv(false); });
    menu->addAction(tr("Export unquantized twin as CSV…"), this, [this] { exportCsv(true); });
    menu->addAction(tr("Export current frame as PNG…"), this, &SimDocks::exportFrame);
    menu->addAction(tr("Export frame sequence (PNG per t)…"), this, &SimDocks::exportFrames);
    menu->addAction(tr("Export plot…"), analysis_, &PlotPanel::exportPlot);
}

QRectF SimDocks::fitContent() const {
    const formation::Scenario& now = window_->document()->scenario();
    QRectF r = window_->scene()->designRect();
    // Only runs of the design shown (just after an open, the previous document's run is still there).
    if (const SimResultPtr res = model_->result(); res && res->scenario.robots == now.robots)
        r = r.united(trajectoryBounds(*res, 0.0));
    if (const SimResultPtr res = compare_->result(); res && res->scenario.robots == now.robots)
        r = r.united(trajectoryBounds(*res, 0.0));
    return r;
}

void SimDocks::fitAll() { window_->view()->fitDesign(); }

void SimDocks::follow() {
    const SimResultPtr r = model_->result();
    if (!follow_->isChecked() || !model_->isPlaying() || !r || !r->history) return;
    QRectF robots;
    for (int i = 0; i < r->history->robotCount(); ++i)
        robots |= QRectF(overlay_->robotScenePos(i), QSizeF(0, 0)).adjusted(-30, -30, 30, 30);
    canvas::CanvasView* view = window_->view();
    const QRectF visible = view->mapToScene(view->viewport()->rect()).boundingRect();
    if (visible.contains(robots)) return;
    if (robots.width() < visible.width() && robots.height() < visible.height())
        view->centerOn(robots.center());
    else
        view->fitInView(robots, Qt::KeepAspectRatio);
}

bool SimDocks::showTime(int t, int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    auto busy = [this] {
        const bool comparing = compare_->isEnabled() && (compare_->isStale() || !compare_->result());
        return pending_ || model_->isStale() || !model_->result() || !model_->result()->complete || comparing;
    };
    while (busy() && clock.elapsed() < timeoutMs) QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    if (!model_->result()) return false;
    model_->setTime(t);
    fitAll();
    // Let the docks lay out their new rows and the plots run their queued replots.
    for (int k = 0; k < 3; ++k) QCoreApplication::processEvents();
    return true;
}

void SimDocks::exportCsv(bool twin) {
    const QString file = QFileDialog::getSaveFileName(
        window_, tr("Export trajectories"), twin ? "trajectories-twin.csv" : "trajectories.csv", tr("CSV (*.csv)"));
    if (file.isEmpty()) return;
    QString error;
    if (!writeTrajectoryCsv(window_->document()->scenario(), file, twin, &error))
        QMessageBox::warning(window_, tr("Export trajectories"), error);
    else
        window_->statusBar()->showMessage(tr("Wrote %1").arg(file), 5000);
}

void SimDocks::exportCommands() {
    const QString file = QFileDialog::getSaveFileName(window_, tr("Export robot commands"), "commands.csv",
                                                      tr("CSV (*.csv);;JSON (*.json)"));
    if (file.isEmpty()) return;
    QString error;
    if (!writeRobotCommands(window_->document()->scenario(), file, &error))
        QMessageBox::warning(window_, tr("Export robot commands"), error);
    else
        window_->statusBar()->showMessage(tr("Wrote %1").arg(file), 5000);
}

void SimDocks::exportFrame() {
    const QString file = QFileDialog::getSaveFileName(window_, tr("Export frame"), "frame.png", tr("PNG (*.png)"));
    if (file.isEmpty()) return;
    QString error;
    if (!exportFramePng(window_->scene(), file, &error)) QMessageBox::warning(window_, tr("Export frame"), error);
}

void SimDocks::exportFrames() {
    const QString dir = QFileDialog::getExistingDirectory(window_, tr("Folder for the frames"));
    if (dir.isEmpty()) return;
    QProgressDialog progress(tr("Writing frames…"), tr("Cancel"), 0, model_->steps(), window_);
    progress.setWindowModality(Qt::WindowModal);
    QString error;
    const int n = exportFrameSequence(model_, window_->scene(), dir, "frame", &error, [&](int t, int) {
        progress.setValue(t);
        return !progress.wasCanceled();
    });
    if (!error.isEmpty())
        QMessageBox::warning(window_, tr("Export frames"), error);
    else
        window_->statusBar()->showMessage(tr("Wrote %1 frames to %2").arg(n).arg(dir), 5000);
}

}  // namespace fd
