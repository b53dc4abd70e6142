#pragma once
// Runs computeSimulation() off the UI thread for scenario snapshots tagged
// with a generation number. A newer request cancels the older computation
// (the core polls a std::atomic<bool>), and results of older generations are
// dropped: finished() only ever carries the latest generation.

#include "sim/simresult.h"

#include <QObject>
#include <QThreadPool>

#include <atomic>
#include <memory>

template <typename T>
class QFutureWatcher;

namespace fd {

class SimWorker : public QObject {
    Q_OBJECT
public:
    explicit SimWorker(QObject* parent = nullptr);
    /// Cancels running work and waits for it (a few ms: the core polls cancel every t).
    ~SimWorker() override;

    /// Starts work for a copy of `scenario`; returns its generation.
    std::uint64_t request(const formation::Scenario& scenario);
    /// Cancels the current work (no finished() for it).
    void cancel();
    bool isBusy() const { return current_ != nullptr; }
    int runningJobs() const { return running_; }
    std::uint64_t generation() const { return generation_; }
    /// Blocks until the thread pool is idle (for tests and --screenshot).
    void waitForDone();

signals:
    void started(quint64 generation);
    void progress(quint64 generation, int percent, const QString& what);
    /// A result of the latest request: first an early one (complete = false:
    /// simulation, (C1), (C2)), then the final one. Never an older generation.
    void resultReady(fd::SimResultPtr result);
    /// The quick result of the current request (SimResult::simulating): (C1), (C2) before the run.
    void quickReady(fd::SimResultPtr result);
    /// The final result of the latest request (emitted right after its resultReady()).
    void finished(fd::SimResultPtr result);
    void busyChanged(bool busy);

private:
    struct Job;
    void onJobDone(Job* job);

    QThreadPool pool_;
    std::uint64_t generation_ = 0;
    Job* current_ = nullptr;
    int running_ = 0;
};

}  // namespace fd

Q_DECLARE_METATYPE(fd::SimResultPtr)
