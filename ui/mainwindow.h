#pragma once
// The designer's main window: menus, tool bars, docks and settings. It only
// wires things together; the work is in Document, the canvas, the panels and
// FileController.
//
// Extending it: docks are created in createDocks(); other modules add theirs
// with addDock(), which also lists them in View > Docks. document(), scene()
// and view() give access to the model and the canvas (see canvas/canvas.h for
// the z-order bands of overlay items).

#include "docklayout.h"

#include <QMainWindow>

class QActionGroup;
class QDockWidget;
class QLabel;
class QToolBar;

namespace fd {

class Document;
class FileController;
class ParameterPanel;
namespace canvas {
class CanvasView;
class FormationScene;
class Tool;
}  // namespace canvas

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// `useSettings` = false: no restored geometry/docks (screenshots, tests).
    explicit MainWindow(bool useSettings = true, QWidget* parent = nullptr);
    ~MainWindow() override;

    Document* document() const { return doc_; }
    canvas::FormationScene* scene() const { return scene_; }
    canvas::CanvasView* view() const { return view_; }
    FileController* files() const { return files_; }
    ParameterPanel* parameterPanel() const { return params_; }
    QMenu* viewMenu() const { return viewMenu_; }
    QMenu* editMenu() const { return editMenu_; }
    /// False for screenshots and tests: nothing is read from or written to QSettings.
    bool usesSettings() const { return useSettings_; }
    /// Analysis: where the analysis tools (estimate, sweeps) add their entries.
    QMenu* analysisMenu() const { return analysisMenu_; }
    /// File > Export: the canvas, and what other modules add (video, report, robot commands).
    QMenu* exportMenu() const { return exportMenu_; }
    QMenu* docksMenu() const { return docksMenu_; }

    /// Adds a dock and lists it in View > Docks (objectName must be set for the saved layout).
    void addDock(QDockWidget* dock, Qt::DockWidgetArea area);
    /// Selects a tool: 0 = Select, 1 = Add robot, 2 = Connect.
    void setTool(int index);
    bool openFile(const QString& path);
    /// View > Layout: the current dock layout; switching saves the current one's state (QSettings)
    /// and restores the other's, or arranges it (arrangeDocks) the first time.
    DockLayout dockLayout() const;
    void switchLayout(DockLayout layout);

protected:
    void closeEvent(QCloseEvent* e) override;
    void setVisible(bool visible) override;

private:
    void createActions();
    void createMenus();
    void createToolBars();
    void createDocks();
    void createStatusBar();
    void updateTitle();
    void readGeometry();
    /// The layout, snapping and dock state; false if no dock state was restored.
    bool readSettings();
    void writeSettings();

    bool useSettings_;
    bool settingsRestored_ = false;
    DockLayout layout_ = DockLayout::Design;
    Document* doc_;
    canvas::FormationScene* scene_;
    canvas::CanvasView* view_;
    FileController* files_;
    ParameterPanel* params_ = nullptr;
    QList<canvas::Tool*> tools_;
    QList<QAction*> toolActions_;
    QActionGroup* toolGroup_ = nullptr;
    QAction *undo_ = nullptr, *redo_ = nullptr, *delete_ = nullptr, *selectAll_ = nullptr;
    QAction *formation_ = nullptr, *zoomIn_ = nullptr, *zoomOut_ = nullptr, *fit_ = nullptr;
    QAction *snap_ = nullptr, *quit_ = nullptr, *about_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* editMenu_ = nullptr;
    QMenu* analysisMenu_ = nullptr;
    QMenu* exportMenu_ = nullptr;
    QMenu* docksMenu_ = nullptr;
    QToolBar* mainBar_ = nullptr;
    QLabel* cursorLabel_ = nullptr;
    QLabel* countLabel_ = nullptr;
    QLabel* zoomLabel_ = nullptr;
};

}  // namespace fd
