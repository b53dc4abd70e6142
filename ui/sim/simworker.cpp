#include "sim/simworker.h"

#include "sim/lowpriority.h"
#include "sim/simcompute.h"

#include "formation/error.h"

#include <QFutureWatcher>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include <chrono>

namespace fd {

struct SimWorker::Job {
    std::uint64_t generation = 0;
    std::shared_ptr<std::atomic<bool>> cancel = std::make_shared<std::atomic<bool>>(false);
    QFutureWatcher<SimResultPtr>* watcher = nullptr;
};

SimWorker::SimWorker(QObject* parent) : QObject(parent) {
    qRegisterMetaType<fd::SimResultPtr>("fd::SimResultPtr");
    // A new request starts at once even while two cancelled ones are still winding down.
    pool_.setMaxThreadCount(3);
}

SimWorker::~SimWorker() {
    cancel();
    pool_.waitForDone();
}

std::uint64_t SimWorker::request(const formation::Scenario& scenario) {
    const bool wasBusy = isBusy();
    if (current_) current_->cancel->store(true);
    auto* job = new Job;
    job->generation = ++generation_;
    current_ = job;
    job->watcher = new QFutureWatcher<SimResultPtr>(this);
    connect(job->watcher, &QFutureWatcherBase::finished, this, [this, job] { onJobDone(job); });

    const std::uint64_t gen = job->generation;
    auto cancelFlag = job->cancel;
    QPointer<SimWorker> self(this);
    auto run = [scenario, gen, cancelFlag, self]() -> SimResultPtr {
        lowerThisThread();
        auto last = std::chrono::steady_clock::now();
        int lastPct = 0;
        SimProgress progress = [&](int pct, const QString& what) {
            const auto now = std::chrono::steady_clock::now();
            // At most one report per 50 ms, but never drop the switch between a fraction and an
            // indeterminate bar (the bar would keep showing the run's fraction while the bounds run).
            const bool sameKind = (pct < 0) == (lastPct < 0);
            if (pct < 100 && sameKind && now - last < std::chrono::milliseconds(50)) return;
            last = now;
            lastPct = pct;
            // Queued to the worker's thread; the destructor waits for the pool, so self stays valid.
            QMetaObject::invokeMethod(
                self.data(),
                [self, gen, pct, what] {
                    if (self && self->generation_ == gen) emit self->progress(gen, pct, what);
                },
                Qt::QueuedConnection);
        };
        // The early and the quick result, queued to the worker's thread; dropped when superseded.
        auto deliver = [&self](void (SimWorker::*signal)(fd::SimResultPtr)) {
            return [self, signal](SimResultPtr first) {
                QMetaObject::invokeMethod(
                    self.data(),
                    [self, signal, first] {
                        if (self && self->current_ && self->generation_ == first->generation)
                            emit(self.data()->*signal)(first);
                    },
                    Qt::QueuedConnection);
            };
        };
        try {
            SimResultPtr result;
            runBelowTheUi([&] {
                result = computeSimulation(scenario, gen, cancelFlag.get(), progress, deliver(&SimWorker::resultReady),
                                           deliver(&SimWorker::quickReady));
            });
            return result;
        } catch (const formation::Cancelled&) {
            return nullptr;
        } catch (const std::exception& e) {  // e.g. bad_alloc: report, never crash
            auto r = std::make_shared<SimResult>();
            r->generation = gen;
            r->scenario = scenario;
            r->error = QString::fromStdString(e.what()).simplified();
            return r;
        }
    };
    ++running_;
    job->watcher->setFuture(QtConcurrent::run(&pool_, run));
    emit started(gen);
    if (!wasBusy) emit busyChanged(true);
    return gen;
}

void SimWorker::cancel() {
    if (!current_) return;
    current_->cancel->store(true);
    current_ = nullptr;
    emit busyChanged(false);
}

void SimWorker::waitForDone() { pool_.waitForDone(); }

void SimWorker::onJobDone(Job* job) {
    --running_;
    SimResultPtr result = job->watcher->future().result();
    job->watcher->deleteLater();
    const bool latest = job == current_;
    if (latest) current_ = nullptr;
    delete job;
    if (!latest || !result) return;  // superseded or cancelled: dropped
    emit busyChanged(false);
    emit resultReady(result);
    emit finished(result);
}

}  // namespace fd
