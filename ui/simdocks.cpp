#include "simdocks.h"

#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "document.h"
#include "mainwindow.h"
#include "panels/checkspanel.h"
#include "playback/simcontrols.h"
#include "playback/simexport.h"
#include "playback/simoverlay.h"
#include "playback/simoverlayitems.h"
#include "plots/plotpanel.h"

#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStatusBar>
#include <QTimer>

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
    auto* checksDock = makeDock(window, tr("Checks"), "checksDock", checks_);
    checksDock->setMinimumWidth(320);
    window->addDock(checksDock, Qt::LeftDockWidgetArea);
    inputs_ = new PlotPanel(model_, {SimPlot::Kind::Inputs});
    auto* inputsDock = makeDock(window, tr("Inputs plot"), "inputsPlotDock", inputs_);
    window->addDock(inputsDock, Qt::BottomDockWidgetArea);
    analysis_ = new PlotPanel(
        model_, {SimPlot::Kind::TwinDeviation, SimPlot::Kind::FormationError, SimPlot::Kind::MinDistance});
    auto* analysisDock = makeDock(window, tr("Analysis plots"), "analysisPlotsDock", analysis_);
    window->addDock(analysisDock, Qt::BottomDockWidgetArea);
    window->splitDockWidget(inputsDock, analysisDock, Qt::Horizontal);
    window->resizeDocks({checksDock}, {330}, Qt::Horizontal);
    window->resizeDocks({inputsDock, analysisDock}, {560, 560}, Qt::Horizontal);
    window->resizeDocks({inputsDock}, {340}, Qt::Vertical);
    follow_ = new QAction(tr("F&ollow the Robots"), this);
    follow_->setCheckable(true);
    follow_->setChecked(true);
    follow_->setToolTip(tr("While playing, the view moves with the robots so that none leaves it"));
    controls_->addAction(follow_);
    connect(model_, &SimModel::timeChanged, this, &SimDocks::follow);
    createMenu();

    connect(checks_, &ChecksPanel::highlightRobots, overlay_, &SimOverlay::setHighlightedRobots);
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
    });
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
    toggle(tr("Show &trails"), true, &SimOverlay::setShowTrails);
    toggle(tr("Show &desired leader trajectory"), true, &SimOverlay::setShowDesiredPath);
    toggle(tr("Show desired &positions x\u2081(t) + r\u1d62\u2081"), true, &SimOverlay::setShowDesiredPositions);
    toggle(tr("Show unquantized &twin (ghosts)"), false, &SimOverlay::setShowTwin);
    toggle(tr("Show simulation &overlay"), true, &SimOverlay::setVisible);
    menu->addAction(tr("Add &snapshot at current t"), overlay_, &SimOverlay::addSnapshotAtCurrentTime);
    menu->addAction(tr("&Clear snapshots"), overlay_, &SimOverlay::clearSnapshots);
    menu->addAction(tr("&Fit trajectories in view"), this, &SimDocks::fitAll);
    menu->addAction(follow_);
    menu->addSeparator();
    menu->addAction(tr("Export trajectories as CSV…"), this, [this] { exportCsv(false); });
    menu->addAction(tr("Export unquantized twin as CSV…"), this, [this] { exportCsv(true); });
    QAction* commands = menu->addAction(tr("Export robot &commands (CSV or JSON)…"), this, &SimDocks::exportCommands);
    commands->setObjectName("exportRobotCommands");
    commands->setToolTip(tr("The inputs u1, u2, u3 of (8) each robot is given each step, with a plain reading "
                            "(\"rotate +45°, walk lateral 0.05 m\"), as formation-cli commands writes them; "
                            "JSON when the name ends in .json"));
    menu->addAction(tr("Export current frame as PNG…"), this, &SimDocks::exportFrame);
    menu->addAction(tr("Export frame sequence (PNG per t)…"), this, &SimDocks::exportFrames);
    menu->addAction(tr("Export plot…"), analysis_, &PlotPanel::exportPlot);
}

void SimDocks::fitAll() {
    QRectF r = window_->scene()->designRect();
    if (const SimResultPtr res = model_->result()) r = r.united(trajectoryBounds(*res));
    if (r.isEmpty()) return window_->view()->fitDesign();
    const double margin = std::max(r.width(), r.height()) * 0.06 + 20;
    window_->view()->fitInView(r.adjusted(-margin, -margin, margin, margin), Qt::KeepAspectRatio);
}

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
    auto busy = [this] { return pending_ || model_->isStale() || !model_->result() || !model_->result()->complete; };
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
