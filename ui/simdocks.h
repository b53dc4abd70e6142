#pragma once
// Installs the simulation and analysis views in the designer's main window:
// the simulation toolbar, the Checks dock, the plot docks, the canvas overlay
// and a Simulation menu (play/step/reset, overlay options, Compare laws,
// exports). Every change of the document resets to t = 0 and recomputes off
// the UI thread, the other law's run too while Compare laws is on.

#include <QObject>
#include <QRectF>

class QAction;

namespace fd {

class MainWindow;
class SimModel;
class SimOverlay;
class CompareModel;
class CompareOverlay;
class ComparePanel;
class SimControls;
class ChecksPanel;
class PlotPanel;

class SimDocks : public QObject {
    Q_OBJECT
public:
    explicit SimDocks(MainWindow* window);

    SimModel* model() const { return model_; }
    SimOverlay* overlay() const { return overlay_; }
    ChecksPanel* checks() const { return checks_; }
    PlotPanel* inputsPlot() const { return inputs_; }
    PlotPanel* analysisPlots() const { return analysis_; }

    /// Waits (event loop) for the current computation, then shows time t and
    /// fits the view to the design and the trajectories. For --screenshot.
    bool showTime(int t, int timeoutMs = 60000);
    /// Fits the view to the design and the simulated trajectories.
    void fitAll();
    /// The design and the simulated trajectories of both runs (scene coordinates): what Fit to View frames.
    QRectF fitContent() const;
    /// "Follow the robots" (on by default): while playing the view keeps every robot in sight.
    QAction* followAction() const { return follow_; }
    /// "Compare laws" (checkable, remembered in QSettings; not a document edit): the other law's run too.
    QAction* compareAction() const { return compareAction_; }
    CompareModel* compareModel() const { return compare_; }
    CompareOverlay* compareOverlay() const { return compareOverlay_; }
    ComparePanel* comparePanel() const { return comparePanel_; }

private:
    void recompute();
    void createMenu();
    void exportCsv(bool twin);
    void exportCommands();
    void exportFrame();
    void exportFrames();
    void follow();
    void createCompare();
    void setComparing(bool on);

    MainWindow* window_;
    SimModel* model_;
    SimOverlay* overlay_;
    SimControls* controls_;
    ChecksPanel* checks_;
    PlotPanel* inputs_;
    PlotPanel* analysis_;
    QAction* follow_ = nullptr;
    CompareModel* compare_ = nullptr;
    CompareOverlay* compareOverlay_ = nullptr;
    ComparePanel* comparePanel_ = nullptr;
    QAction* compareAction_ = nullptr;
    bool pending_ = false;
};

}  // namespace fd
