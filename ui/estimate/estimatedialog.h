#pragma once
// Analysis > Estimate E...: runs formation::estimateE (docs/estimate.md) on a
// snapshot of the document off the UI thread, with progress and Cancel; shows
// the histogram of the valid indices with the Theorem 1 bound and the file's
// own index marked, the estimate and the ratio, and opens the worst start in
// a new window as an untitled document. An edit or another document marks the
// shown estimate stale (isCurrent()).

#include "formation/estimate.h"

#include <QDialog>
#include <QFutureWatcher>

#include <atomic>
#include <memory>

class QCheckBox;
class QCPBars;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTimer;

namespace fd {

class Document;
class FileController;

class EstimateDialog : public QDialog {
    Q_OBJECT
public:
    EstimateDialog(Document* doc, FileController* files, QWidget* parent = nullptr);
    /// Cancels a running estimate and waits for it.
    ~EstimateDialog() override;

    QSpinBox* samplesBox() const { return samples_; }
    QDoubleSpinBox* spreadBox() const { return spread_; }
    QSpinBox* seedBox() const { return seed_; }
    QPushButton* runButton() const { return run_; }
    QPushButton* cancelButton() const { return cancel_; }
    QPushButton* openWorstButton() const { return openWorst_; }
    QProgressBar* progressBar() const { return progress_; }
    QCustomPlot* plot() const { return plot_; }
    bool isRunning() const { return running_; }
    /// The last finished estimate (null before the first or after an error).
    const formation::EstimateResult* result() const { return result_.get(); }
    /// The last estimate is of the document as it is now (the same scenario up to its name): another
    /// document or an edit since the run makes it stale, marked so in the dialog and left out of the report.
    bool isCurrent() const;
    QString statusText() const;

public slots:
    void start();
    void cancel();
    /// Opens the scenario at the worst start in a new window, as an untitled document named after the
    /// estimate; the current document is left as it is.
    bool openWorstStart();

signals:
    void finished(bool ok);

private:
    struct Outcome {
        std::shared_ptr<formation::EstimateResult> result;
        QString error;
        bool cancelled = false;
    };
    void done();
    void showResult();
    void updatePlotRange();
    void documentChanged();

    Document* doc_;
    FileController* files_;
    formation::Scenario scenario_;  ///< the snapshot the last run used
    QString runFile_;  ///< the document's name then (the worst start is named after it)
    QSpinBox *samples_, *seed_;
    QDoubleSpinBox* spread_;
    QPushButton *run_, *cancel_, *openWorst_;
    QCheckBox* toBound_;
    QProgressBar* progress_;
    QLabel *summary_, *status_, *stale_;
    QCustomPlot* plot_;
    QCPBars *randomBars_, *localBars_;
    QTimer* poll_;
    QFutureWatcher<Outcome> watcher_;
    std::atomic<bool> cancelFlag_{false};
    std::atomic<long long> done_{0};
    long long total_ = 0;
    bool running_ = false;
    std::shared_ptr<formation::EstimateResult> result_;
};

}  // namespace fd
