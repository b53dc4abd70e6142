#include "mainwindow.h"

#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "canvas/tool.h"
#include "docklayout.h"
#include "document.h"
#include "estimate/estimatedialog.h"
#include "filecontroller.h"
#include "icons.h"
#include "panels/parameterpanel.h"
#include "shortcutfilter.h"
#include "shortcutsdialog.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QGuiApplication>
#include <QLabel>
#include <QLayout>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>

namespace fd {

namespace {
/// The title bar and borders a window manager adds (the frame is not known before the window is shown).
const QMargins kFrameGuess(4, 30, 4, 4);
}  // namespace

MainWindow::MainWindow(bool useSettings, QWidget* parent)
    : QMainWindow(parent), useSettings_(useSettings), doc_(new Document(this)) {
    scene_ = new canvas::FormationScene(doc_, this);
    view_ = new canvas::CanvasView(scene_, this);
    setCentralWidget(view_);
    files_ = new FileController(doc_, scene_, this);
    tools_ = {new canvas::SelectTool(view_, this), new canvas::AddRobotTool(view_, this),
              new canvas::ConnectTool(view_, this)};

    createActions();
    createMenus();
    createToolBars();
    createStatusBar();
    createDocks();

    connect(doc_, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(doc_, &Document::fileNameChanged, this, &MainWindow::updateTitle);
    connect(doc_, &Document::replaced, view_, &canvas::CanvasView::fitDesign);
    connect(files_, &FileController::message, statusBar(), &QStatusBar::showMessage);
    connect(view_, &canvas::CanvasView::statusMessage, statusBar(), &QStatusBar::showMessage);
    connect(view_, &canvas::CanvasView::connectFromRequested, this, [this](int robot) {
        setTool(2);
        static_cast<canvas::ConnectTool*>(tools_[2])->startFrom(robot);
    });
    updateTitle();
    qApp->installEventFilter(new ShortcutFilter(this));  // window shortcuts also while a text field has focus
    // Until the docks are arranged (setVisible), the layout does not impose its minimum size: that of the
    // docks as the modules add them (side by side) would widen the window for good (1436 px at 1280).
    layout()->setSizeConstraint(QLayout::SetNoConstraint);
    // The default size on the screen it opens on (1440x900 at most); a saved geometry is read now, before
    // the native window exists, so that it is placed once (restored later, it crept down by the title bar).
    const QScreen* screen = this->screen() ? this->screen() : QGuiApplication::primaryScreen();
    const QRect available = screen ? screen->availableGeometry() : QRect(0, 0, 1440, 900);
    resize(fitToScreen(QRect(available.topLeft(), QSize(1440, 900)), available, kFrameGuess).size());
    if (useSettings_) readGeometry();
    setTool(0);  // the dock layout is restored or arranged when first shown (showEvent)
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
    QUndoStack* stack = doc_->undoStack();
    undo_ = stack->createUndoAction(this, tr("&Undo"));
    undo_->setShortcut(QKeySequence::Undo);
    undo_->setIcon(style()->standardIcon(QStyle::SP_ArrowBack));
    redo_ = stack->createRedoAction(this, tr("&Redo"));
    // QKeySequence::Redo is Ctrl+Shift+Z on X11 (and Ctrl+Y on Windows): listing it next to an explicit
    // Ctrl+Shift+Z bound that key twice, an ambiguous shortcut that does nothing.
    redo_->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    redo_->setIcon(style()->standardIcon(QStyle::SP_ArrowForward));

    delete_ = new QAction(makeIcon(IconId::Delete), tr("&Delete"), this);
    delete_->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
    delete_->setStatusTip(tr("Delete the selected robots and edges."));
    connect(delete_, &QAction::triggered, scene_, &canvas::FormationScene::deleteSelection);
    selectAll_ = new QAction(tr("Select &All Robots"), this);
    selectAll_->setShortcut(QKeySequence::SelectAll);
    connect(selectAll_, &QAction::triggered, scene_, &canvas::FormationScene::selectAllRobots);
    formation_ = new QAction(makeIcon(IconId::Formation), tr("&Formation from Current Positions"), this);
    formation_->setShortcut(QKeySequence(tr("Ctrl+Shift+F")));
    formation_->setStatusTip(tr("Set the desired formation to the current layout: p\u1d62 = x\u1d62 \u2212 x\u2081."));
    connect(formation_, &QAction::triggered, doc_, &Document::formationFromCurrentPositions);

    zoomIn_ = new QAction(makeIcon(IconId::ZoomIn), tr("Zoom &In"), this);
    zoomIn_->setShortcuts({QKeySequence::ZoomIn, QKeySequence(tr("Ctrl+="))});
    connect(zoomIn_, &QAction::triggered, view_, &canvas::CanvasView::zoomIn);
    zoomOut_ = new QAction(makeIcon(IconId::ZoomOut), tr("Zoom &Out"), this);
    zoomOut_->setShortcut(QKeySequence::ZoomOut);
    connect(zoomOut_, &QAction::triggered, view_, &canvas::CanvasView::zoomOut);
    fit_ = new QAction(makeIcon(IconId::Fit), tr("&Fit to View"), this);
    fit_->setShortcuts({QKeySequence(tr("Ctrl+0")), QKeySequence(tr("F"))});
    connect(fit_, &QAction::triggered, view_, &canvas::CanvasView::fitDesign);
    snap_ = new QAction(tr("&Snap to 5 cm Grid"), this);
    snap_->setCheckable(true);
    snap_->setChecked(true);
    snap_->setStatusTip(tr("New and dragged robots and targets snap to a 5 cm grid (hold Shift for free placement)."));
    connect(snap_, &QAction::toggled, view_, &canvas::CanvasView::setSnapEnabled);

    toolGroup_ = new QActionGroup(this);
    const struct {
        IconId icon;
        QString text;
        QString key;
    } specs[] = {{IconId::Select, tr("&Select / Move"), "S"},
                 {IconId::AddRobot, tr("&Add Robot"), "R"},
                 {IconId::Connect, tr("&Connect"), "C"}};
    for (int i = 0; i < 3; ++i) {
        auto* a = new QAction(makeIcon(specs[i].icon), specs[i].text, toolGroup_);
        a->setCheckable(true);
        a->setShortcut(QKeySequence(specs[i].key));
        a->setToolTip(
            QString("%1 (%2)<br>%3").arg(QString(specs[i].text).remove('&'), specs[i].key, tools_[i]->hint()));
        a->setStatusTip(tools_[i]->hint());
        connect(a, &QAction::triggered, this, [this, i] { setTool(i); });
        toolActions_.push_back(a);
    }
    for (QAction* a : {undo_, redo_, delete_, formation_, zoomIn_, zoomOut_, fit_})
        if (a->toolTip().isEmpty() || a->toolTip() == a->text().remove('&'))
            a->setToolTip(a->statusTip().isEmpty() ? a->text().remove('&') : a->statusTip());

    quit_ = new QAction(tr("&Quit"), this);
    quit_->setShortcut(QKeySequence::Quit);
    connect(quit_, &QAction::triggered, this, &QWidget::close);
    about_ = new QAction(tr("&About Formation Designer"), this);
    connect(about_, &QAction::triggered, this, [this] {
        QMessageBox::about(this, tr("About Formation Designer"),
                           tr("<b>Formation Designer %1</b><p>Leader\u2013follower formations of four-legged "
                              "robots with discrete-valued inputs (Izumi &amp; Xin, 2023).</p>")
                               .arg(QApplication::applicationVersion()));
    });
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(files_->newAction());
    file->addAction(files_->openAction());
    file->addMenu(files_->recentMenu());
    file->addMenu(files_->examplesMenu());
    file->addSeparator();
    file->addAction(files_->saveAction());
    file->addAction(files_->saveAsAction());
    file->addAction(files_->exportAction());
    exportMenu_ = file->addMenu(tr("E&xport"));
    exportMenu_->setObjectName("exportMenu");
    exportMenu_->addAction(files_->exportAction());
    file->addSeparator();
    file->addAction(quit_);

    QMenu* edit = editMenu_ = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(undo_);
    edit->addAction(redo_);
    edit->addSeparator();
    edit->addAction(delete_);
    edit->addAction(selectAll_);
    edit->addSeparator();
    edit->addAction(formation_);

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    tools->addActions(toolActions_);

    QMenu* analysis = analysisMenu_ = menuBar()->addMenu(tr("&Analysis"));
    QAction* estimate = analysis->addAction(tr("&Estimate E…"), this, [this] {
        auto* dialog = findChild<EstimateDialog*>();
        if (!dialog) dialog = new EstimateDialog(doc_, files_, this);
        dialog->show();
        dialog->raise();
        dialog->activateWindow();
    });
    estimate->setObjectName("estimateAction");
    estimate->setStatusTip(tr("Estimate the performance index E (19) from below over random starts"));
    estimate->setToolTip(estimate->statusTip());

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    viewMenu_->addAction(zoomIn_);
    viewMenu_->addAction(zoomOut_);
    viewMenu_->addAction(fit_);
    viewMenu_->addAction(snap_);
    viewMenu_->addSeparator();
    docksMenu_ = viewMenu_->addMenu(tr("&Docks"));
    QMenu* layouts = viewMenu_->addMenu(tr("&Layout"));
    layouts->setObjectName("layoutMenu");
    layouts->setToolTipsVisible(true);
    auto* group = new QActionGroup(this);
    const struct {
        DockLayout layout;
        QString text, tip;
    } kinds[] = {{DockLayout::Design, tr("&Design"),
                  tr("The canvas first: checks and parameters at the sides, the plots as tabs of one low row")},
                 {DockLayout::Analysis, tr("&Analysis"), tr("The Inputs and Analysis plots side by side, taller")}};
    for (const auto& k : kinds) {
        QAction* a = layouts->addAction(k.text);
        a->setObjectName(layoutKey(k.layout) + "LayoutAction");
        a->setCheckable(true);
        a->setChecked(k.layout == layout_);
        a->setStatusTip(k.tip + tr(" (each layout keeps its changes)"));
        a->setToolTip(a->statusTip());
        group->addAction(a);
        const DockLayout l = k.layout;
        connect(a, &QAction::triggered, this, [this, l] { switchLayout(l); });
    }
    layouts->addSeparator();
    QAction* reset = layouts->addAction(tr("&Reset Layout"), this, [this] { arrangeDocks(this, layout_); });
    reset->setObjectName("resetLayoutAction");
    reset->setStatusTip(tr("Arrange the docks of the current layout as they first were"));
    reset->setToolTip(reset->statusTip());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* keys = help->addAction(tr("&Keyboard Shortcuts"), this, [this] {
        auto* dialog = new ShortcutsDialog(this);  // built now: it lists the actions other modules added too
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->show();
    });
    keys->setStatusTip(tr("List every key and gesture of the designer."));
    help->addAction(about_);
}

void MainWindow::createToolBars() {
    mainBar_ = addToolBar(tr("Main"));
    mainBar_->setObjectName("mainToolBar");
    mainBar_->setIconSize(QSize(22, 22));
    mainBar_->addAction(files_->newAction());
    mainBar_->addAction(files_->openAction());
    mainBar_->addAction(files_->saveAction());
    mainBar_->addSeparator();
    mainBar_->addAction(undo_);
    mainBar_->addAction(redo_);
    mainBar_->addSeparator();
    mainBar_->addActions(toolActions_);
    mainBar_->addSeparator();
    mainBar_->addAction(formation_);
    mainBar_->addAction(delete_);
    mainBar_->addSeparator();
    mainBar_->addAction(zoomIn_);
    mainBar_->addAction(zoomOut_);
    mainBar_->addAction(fit_);
    docksMenu_->addAction(mainBar_->toggleViewAction());
    docksMenu_->addSeparator();
}

void MainWindow::createStatusBar() {
    cursorLabel_ = new QLabel(this);
    countLabel_ = new QLabel(this);
    zoomLabel_ = new QLabel(this);
    // Room between the temporary hint on the left and the permanent labels.
    for (QLabel* l : {countLabel_, cursorLabel_, zoomLabel_}) l->setContentsMargins(12, 0, 4, 0);
    cursorLabel_->setMinimumWidth(170);
    zoomLabel_->setMinimumWidth(80);
    cursorLabel_->setToolTip(tr("Cursor position in metres"));
    countLabel_->setToolTip(tr("Robots n and directed edges |E| of the design"));
    zoomLabel_->setToolTip(tr("Zoom: screen pixels per metre"));
    statusBar()->addPermanentWidget(countLabel_);
    statusBar()->addPermanentWidget(cursorLabel_);
    statusBar()->addPermanentWidget(zoomLabel_);
    connect(view_, &canvas::CanvasView::cursorMoved, this, [this](QPointF p) {
        cursorLabel_->setText(tr("x = %1 m, y = %2 m").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2));
    });
    connect(view_, &canvas::CanvasView::zoomChanged, this,
            [this](double ppm) { zoomLabel_->setText(tr("%1 px/m").arg(ppm, 0, 'f', 0)); });
    auto counts = [this] {
        countLabel_->setText(
            tr("n = %1 robots, %2 edges").arg(doc_->scenario().robotCount()).arg(doc_->scenario().edges.size()));
    };
    connect(doc_, &Document::changed, this, counts);
    counts();
}

// ---- Docks: the parameter panel and the undo history. Other modules add
// their docks through addDock() (e.g. simulation and analysis views). ----
void MainWindow::createDocks() {
    setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
    // The side docks take the full height (the plot docks fit between them), so the parameters need no scrolling.
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    auto* paramDock = new QDockWidget(tr("Parameters"), this);
    paramDock->setObjectName("parametersDock");
    params_ = new ParameterPanel(doc_, paramDock);
    auto* scroll = new QScrollArea(paramDock);
    scroll->setWidget(params_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    paramDock->setWidget(scroll);
    paramDock->setMinimumWidth(300);
    addDock(paramDock, Qt::RightDockWidgetArea);

    auto* undoDock = new QDockWidget(tr("Undo History"), this);
    undoDock->setObjectName("undoHistoryDock");
    auto* undoView = new QUndoView(doc_->undoStack(), undoDock);
    undoView->setEmptyLabel(tr("<opened / new document>"));
    undoView->setToolTip(tr("Every edit of the document; click a row to go back to that state."));
    undoDock->setWidget(undoView);
    addDock(undoDock, Qt::RightDockWidgetArea);
    tabifyDockWidget(paramDock, undoDock);  // a tab behind the parameters: they get the whole column
    paramDock->raise();
}

void MainWindow::addDock(QDockWidget* dock, Qt::DockWidgetArea area) {
    addDockWidget(area, dock);
    restoreDockWidget(dock);  // a dock added after readSettings() gets its saved place
    docksMenu_->addAction(dock->toggleViewAction());
}

void MainWindow::setTool(int index) {
    if (index < 0 || index >= tools_.size()) return;
    toolActions_[index]->setChecked(true);
    view_->setTool(tools_[index]);
}

bool MainWindow::openFile(const QString& path) { return files_->openPath(path); }

void MainWindow::updateTitle() {
    setWindowTitle(tr("%1[*] \u2014 Formation Designer").arg(doc_->displayName()));
    setWindowModified(doc_->isModified());
}

void MainWindow::setVisible(bool visible) {
    // The dock layout is restored (or arranged) here, not in the constructor, so that docks and tool bars
    // other modules add after construction get their saved places too.
    const bool first = visible && !settingsRestored_;
    bool restored = false;
    if (first) {
        settingsRestored_ = true;
        if (useSettings_) restored = readSettings();
        if (!restored) arrangeDocks(this, layout_);
        // The arranged docks' minimum from now on, set while the window is hidden (set on a shown window,
        // it is one more request to the window system).
        layout()->setSizeConstraint(QLayout::SetDefaultConstraint);
        layout()->activate();
    }
    QMainWindow::setVisible(visible);
    if (first && !restored) sizeDocks(this, layout_);  // now that the window has its own size
}

DockLayout MainWindow::dockLayout() const { return layout_; }

void MainWindow::switchLayout(DockLayout layout) {
    if (auto* a = findChild<QAction*>(layoutKey(layout) + "LayoutAction")) a->setChecked(true);
    if (layout == layout_) return;
    QSettings s;
    if (useSettings_) s.setValue("layout/" + layoutKey(layout_), saveState());
    layout_ = layout;
    const QString key = "layout/" + layoutKey(layout);
    if (!useSettings_ || !s.contains(key) || !restoreState(s.value(key).toByteArray())) arrangeDocks(this, layout);
    if (useSettings_) s.setValue("layout/current", layoutKey(layout));
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (!files_->maybeSave()) {
        e->ignore();
        return;
    }
    if (useSettings_) writeSettings();
    e->accept();
}

void MainWindow::readGeometry() {
    QSettings s;
    QRect wanted;
    if (s.contains("window/rect"))
        wanted = s.value("window/rect").toRect();
    else if (s.contains("window/geometry") && restoreGeometry(s.value("window/geometry").toByteArray()))
        wanted = geometry();  // saved by an earlier version
    if (!wanted.isValid()) return;
    const QScreen* screen = QGuiApplication::screenAt(wanted.center());
    if (!screen) screen = this->screen() ? this->screen() : QGuiApplication::primaryScreen();
    // A geometry saved on a larger screen (or one no longer attached) is fitted to this one.
    if (screen) wanted = fitToScreen(wanted, screen->availableGeometry(), kFrameGuess);
    setGeometry(wanted);
    if (s.value("window/maximized", false).toBool()) setWindowState(windowState() | Qt::WindowMaximized);
}

bool MainWindow::readSettings() {
    QSettings s;
    layout_ = s.value("layout/current").toString() == layoutKey(DockLayout::Analysis) ? DockLayout::Analysis
                                                                                      : DockLayout::Design;
    if (auto* a = findChild<QAction*>(layoutKey(layout_) + "LayoutAction")) a->setChecked(true);
    snap_->setChecked(s.value("canvas/snap", true).toBool());
    return s.contains("window/state") && restoreState(s.value("window/state").toByteArray());
}

void MainWindow::writeSettings() {
    QSettings s;
    // The client area, not saveGeometry()'s frame: restored with setGeometry() it round-trips exactly.
    s.setValue("window/rect", isMaximized() || isFullScreen() ? normalGeometry() : geometry());
    s.setValue("window/maximized", isMaximized());
    s.remove("window/geometry");
    s.setValue("window/state", saveState());
    s.setValue("layout/" + layoutKey(layout_), saveState());
    s.setValue("layout/current", layoutKey(layout_));
    s.setValue("canvas/snap", snap_->isChecked());
}

}  // namespace fd
