#pragma once
// The Design dock (docs/architecture.md): sweeps of one or two scenario
// parameters (formation/sweep.h) run off the UI thread on a snapshot of the
// document, with progress and Cancel. Two tabs: the sweep (curves for one
// parameter, a heatmap of the Theorem 1 bound for two) and the kappa
// trade-off (Theorem 1 bound against settling steps). Clicking a point sets
// the swept parameter(s) to its values as one undo step. An edit that changes
// more than the swept parameters cancels a running sweep and marks a finished
// one as stale.

#include <QDockWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTabWidget;

namespace formation {
struct SweepParameter;
struct Scenario;
}  // namespace formation

namespace fd {

class Document;
class MainWindow;
class SweepPlot;
class SweepRunner;

class DesignDock : public QDockWidget {
    Q_OBJECT
public:
    explicit DesignDock(Document* doc, QWidget* parent = nullptr);

    /// One axis of the form: parameter combo and range.
    struct AxisForm {
        QComboBox* parameter;
        QDoubleSpinBox *from, *to;
        QSpinBox* count;
        QCheckBox* log;
    };
    const AxisForm& axis(int k) const { return axes_[static_cast<std::size_t>(k)]; }
    QPushButton* runButton() const { return run_; }
    QPushButton* cancelButton() const { return cancel_; }
    QCheckBox* simulateBox() const { return simulate_; }
    QProgressBar* progressBar() const { return progress_; }
    SweepPlot* sweepPlot() const { return plot_; }
    SweepPlot* tradeOffPlot() const { return tradeOff_; }
    QTabWidget* tabs() const { return tabs_; }
    SweepRunner* runner() const { return runner_; }
    QString statusText() const;
    bool isStale() const { return stale_; }
    /// The shown sweep is of the document as it is now (up to the swept parameters): another
    /// document or any other edit since the run makes it stale (the report then leaves it out).
    bool isCurrent() const;

public slots:
    void start();
    void cancel();
    /// Sets the swept parameters to the values of point k of the shown result (one undo step).
    void applyPoint(int k);

private:
    AxisForm makeAxis(bool optional);
    void parameterChosen(int k);
    void finished();
    void documentChanged();
    std::vector<double> valuesOf(int k) const;
    std::vector<double> currentValues() const;
    void setStatus(const QString& text);

    Document* doc_;
    std::vector<AxisForm> axes_;
    QPushButton *run_, *cancel_;
    QCheckBox* simulate_;
    QProgressBar* progress_;
    QLabel* status_;
    QTabWidget* tabs_;
    SweepPlot *plot_, *tradeOff_;
    SweepRunner* runner_;
    std::vector<const formation::SweepParameter*> shownParameters_;  ///< of the shown result
    bool stale_ = false;
};

/// Creates the Design dock in `window` (a tab beside the analysis plots) and
/// its entry Analysis > Sweep Parameters... (Ctrl+Shift+W), which shows it.
DesignDock* installDesignDock(MainWindow* window);

}  // namespace fd
