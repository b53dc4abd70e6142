#pragma once
// Runs formation::sweep (formation/sweep.h) on a snapshot of the document off
// the UI thread, with progress and cancel, and the analysis of the snapshot
// itself (quick and dense stages) for the "current" marks of the plots.

#include "formation/sweep.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

class QTimer;

namespace fd {

struct SweepOutcome {
    std::shared_ptr<const formation::SweepResult> result;
    formation::Report current;  ///< the snapshot's own figures (no run)
    formation::Scenario scenario;  ///< the snapshot
    QString error;  ///< one line when the sweep could not run
    bool cancelled = false;
};

class SweepRunner : public QObject {
    Q_OBJECT
public:
    explicit SweepRunner(QObject* parent = nullptr);
    /// Cancels a running sweep and waits for it.
    ~SweepRunner() override;

    /// Starts a sweep (cancelling one that runs).
    void start(const formation::Scenario& scenario, std::vector<formation::SweepAxis> axes, bool run);
    void cancel();
    bool isRunning() const { return running_; }
    int done() const { return done_.load(); }
    int total() const { return total_; }
    const SweepOutcome& outcome() const { return outcome_; }

signals:
    void progress(int done, int total);
    void finished();

private:
    QFutureWatcher<SweepOutcome> watcher_;
    QTimer* poll_;
    std::atomic<bool> cancel_{false};
    std::atomic<int> done_{0};
    int total_ = 0;
    bool running_ = false;
    SweepOutcome outcome_;
};

}  // namespace fd
