#include "sim/simmodel.h"

#include <algorithm>
#include <cmath>

namespace fd {

SimModel::SimModel(QObject* parent) : QObject(parent) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(static_cast<int>(std::lround(1000.0 / speed_)));
    connect(&timer_, &QTimer::timeout, this, [this] {
        if (t_ >= steps())
            pause();
        else
            setTime(t_ + 1);
        if (t_ >= steps()) pause();
    });
    connect(&worker_, &SimWorker::resultReady, this, &SimModel::onFinished);
    connect(&worker_, &SimWorker::quickReady, this, [this](SimResultPtr quick) {
        quick_ = std::move(quick);
        emit quickResultChanged(quick_);
    });
    connect(&worker_, &SimWorker::progress, this,
            [this](quint64, int pct, const QString& what) { emit progress(pct, what); });
}

QString SimModel::errorText() const {
    if (!result_) return {};
    return result_->ok() ? result_->simError : result_->error;
}

void SimModel::setScenario(const formation::Scenario& scenario) {
    pause();
    setTime(0);
    worker_.request(scenario);
    if (!stale_) {
        stale_ = true;
        emit staleChanged(true);
    }
}

void SimModel::onFinished(SimResultPtr result) {
    result_ = std::move(result);
    quick_.reset();
    t_ = std::clamp(t_, 0, steps());
    const bool wasStale = stale_;
    stale_ = false;
    emit resultChanged(result_);
    if (wasStale) emit staleChanged(false);
    emit timeChanged(t_);
}

void SimModel::setTime(int t) {
    t = std::clamp(t, 0, steps());
    if (t == t_) return;
    t_ = t;
    emit timeChanged(t_);
}

void SimModel::step() { setTime(t_ + 1); }
void SimModel::stepBack() { setTime(t_ - 1); }

void SimModel::play() {
    if (isPlaying() || steps() == 0) return;
    if (t_ >= steps()) setTime(0);
    timer_.start();
    emit playingChanged(true);
}

void SimModel::pause() {
    if (!isPlaying()) return;
    timer_.stop();
    emit playingChanged(false);
}

void SimModel::togglePlay() { isPlaying() ? pause() : play(); }

void SimModel::reset() {
    pause();
    setTime(0);
}

void SimModel::setSpeed(double sps) {
    if (!std::isfinite(sps)) return;
    sps = std::clamp(sps, 0.5, 1000.0);
    speed_ = sps;
    timer_.setInterval(std::max(1, static_cast<int>(std::lround(1000.0 / sps))));
    emit speedChanged(speed_);
}

}  // namespace fd
