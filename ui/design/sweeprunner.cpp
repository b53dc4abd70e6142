#include "design/sweeprunner.h"

#include "formation/error.h"
#include "formation/pipeline.h"

#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace fd {

SweepRunner::SweepRunner(QObject* parent) : QObject(parent), poll_(new QTimer(this)) {
    poll_->setInterval(100);
    connect(poll_, &QTimer::timeout, this, [this] { emit progress(done_.load(), total_); });
    connect(&watcher_, &QFutureWatcher<SweepOutcome>::finished, this, [this] {
        poll_->stop();
        running_ = false;
        outcome_ = watcher_.result();
        emit progress(done_.load(), total_);
        emit finished();
    });
}

SweepRunner::~SweepRunner() {
    cancel_ = true;
    watcher_.waitForFinished();
}

void SweepRunner::cancel() {
    if (running_) cancel_ = true;
}

void SweepRunner::start(const formation::Scenario& scenario, std::vector<formation::SweepAxis> axes, bool run) {
    if (running_) {  // the old one ends (cancelled) first; its result is dropped
        cancel_ = true;
        watcher_.waitForFinished();
    }
    cancel_ = false;
    done_ = 0;
    total_ = 1;
    for (const auto& a : axes) total_ *= static_cast<int>(a.values.size());
    running_ = true;
    poll_->start();
    watcher_.setFuture(QtConcurrent::run([this, scenario, axes = std::move(axes), run] {
        SweepOutcome out;
        out.scenario = scenario;
        try {
            formation::SweepOptions o;
            o.run = run;
            o.cancel = &cancel_;
            o.progress = [this](int d, int) { done_ = d; };
            out.result = std::make_shared<const formation::SweepResult>(formation::sweep(scenario, axes, o));
            formation::quickStage(scenario, -1, out.current);
            formation::PipelineHooks hooks;
            hooks.cancel = &cancel_;
            formation::denseStage(scenario, out.current, hooks);
        } catch (const formation::Cancelled&) {
            out.result.reset();
            out.cancelled = true;
        } catch (const std::exception& e) {
            out.result.reset();
            out.error = QString::fromStdString(formation::escapeControlCharacters(e.what(), "\\x"));
        }
        return out;
    }));
}

}  // namespace fd
