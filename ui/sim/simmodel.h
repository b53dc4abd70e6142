#pragma once
// The simulation state the views share: the latest result (immutable, shared),
// the current time t in 0..N, and play/pause/step/reset at a speed in steps
// per second. setScenario() resets to t = 0 and recomputes in the worker.

#include "sim/simworker.h"

#include <QObject>
#include <QTimer>

namespace fd {

class SimModel : public QObject {
    Q_OBJECT
public:
    explicit SimModel(QObject* parent = nullptr);

    SimWorker* worker() { return &worker_; }
    /// The latest finished result (null before the first one).
    SimResultPtr result() const { return result_; }
    /// The quick result ((C1), (C2) before the run) of the scenario being computed, while
    /// result() is stale; null otherwise. See SimResult::simulating.
    SimResultPtr quickResult() const { return quick_; }
    /// True while a newer scenario than result()'s is being computed.
    bool isStale() const { return stale_; }
    int time() const { return t_; }
    /// N of the current result (0 without a simulated history).
    int steps() const { return result_ ? result_->steps() : 0; }
    bool isPlaying() const { return timer_.isActive(); }
    double speed() const { return speed_; }
    /// What is wrong with the current result ("" when fine): the input
    /// error or the simulation's numerical fault.
    QString errorText() const;

public slots:
    /// New snapshot of the design: pause, t = 0, recompute off the UI thread.
    void setScenario(const formation::Scenario& scenario);
    void setTime(int t);
    void step();
    void stepBack();
    void play();
    void pause();
    void togglePlay();
    void reset();
    void setSpeed(double stepsPerSecond);

signals:
    void resultChanged(fd::SimResultPtr result);
    void quickResultChanged(fd::SimResultPtr quick);
    void timeChanged(int t);
    void playingChanged(bool playing);
    void staleChanged(bool stale);
    void speedChanged(double stepsPerSecond);
    void progress(int percent, const QString& what);

private:
    void onFinished(SimResultPtr result);

    SimWorker worker_;
    SimResultPtr result_;
    SimResultPtr quick_;
    QTimer timer_;
    int t_ = 0;
    double speed_ = 20.0;
    bool stale_ = false;
};

}  // namespace fd
