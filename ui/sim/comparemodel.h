#pragma once
// The second run of "Compare laws": the same scenario under the other
// followers' law (proposed (9) <-> existing (5), formation/laws.h), computed
// by a SimWorker of its own through the same pipeline as the main run, off
// the UI thread. A new scenario cancels the stale run; switching Compare off
// cancels it and drops the result. It keeps no time of its own: the views
// show it at the main SimModel's t.

#include "sim/simworker.h"

#include <QColor>
#include <QObject>

namespace fd {

/// The law the comparison runs: the first registered law other than `law`.
formation::Law otherLaw(formation::Law law);
/// `scenario` with the other law (every other field, k and kappa included, as it is).
formation::Scenario withOtherLaw(const formation::Scenario& scenario);
/// "proposed (9)": the law's file key and equation, as the CLI prints them.
QString lawLabel(formation::Law law);
/// The colour of the other law's run in every view (ghosts, curves, checks).
QColor compareColor();

class CompareModel : public QObject {
    Q_OBJECT
public:
    explicit CompareModel(QObject* parent = nullptr);

    bool isEnabled() const { return enabled_; }
    /// The latest other-law result (null while off or before the first one).
    SimResultPtr result() const { return result_; }
    /// True while a newer scenario than result()'s is being computed.
    bool isStale() const { return stale_; }
    SimWorker* worker() { return &worker_; }
    /// The law of the comparison run for the current scenario.
    formation::Law law() const { return otherLaw(scenario_.controller.law); }

public slots:
    /// On: computes the other-law run of the current scenario. Off: cancels it, drops the result.
    void setEnabled(bool on);
    /// New snapshot of the design (the main run's scenario); recomputed when on.
    void setScenario(const formation::Scenario& scenario);

signals:
    /// A new other-law result (early and final ones, as SimWorker sends them), or null when switched off.
    void resultChanged(fd::SimResultPtr result);
    void staleChanged(bool stale);
    void enabledChanged(bool on);

private:
    void request();
    void setStale(bool stale);

    SimWorker worker_;
    formation::Scenario scenario_;
    SimResultPtr result_;
    bool enabled_ = false;
    bool stale_ = false;
    bool hasScenario_ = false;
};

}  // namespace fd
