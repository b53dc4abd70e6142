#pragma once
// Installs the simulation and analysis views in the designer's main window:
// the simulation toolbar, the Checks dock, the plot docks, the canvas overlay
// and a Simulation menu (play/step/reset, overlay options, exports). Every
// change of the document resets to t = 0 and recomputes off the UI thread.

#include <QObject>

class QAction;

namespace fd {

class MainWindow;
class SimModel;
class SimOverlay;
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
    /// "Follow the robots" (on by default): while playing the view keeps every robot in sight.
    QAction* followAction() const { return follow_; }

private:
    void recompute();
    void createMenu();
    void exportCsv(bool twin);
    void exportCommands();
    void exportFrame();
    void exportFrames();
    void follow();

    MainWindow* window_;
    SimModel* model_;
    SimOverlay* overlay_;
    SimControls* controls_;
    ChecksPanel* checks_;
    PlotPanel* inputs_;
    PlotPanel* analysis_;
    QAction* follow_ = nullptr;
    bool pending_ = false;
};

}  // namespace fd
