#include "sim/comparemodel.h"

#include "formation/laws.h"

namespace fd {

formation::Law otherLaw(formation::Law law) {
    for (const formation::ControlLaw* l : formation::allLaws())
        if (l->id() != law) return l->id();
    return law;
}

formation::Scenario withOtherLaw(const formation::Scenario& scenario) {
    formation::Scenario other = scenario;
    other.controller.law = otherLaw(scenario.controller.law);
    return other;
}

QString lawLabel(formation::Law law) {
    const formation::ControlLaw& l = formation::lawOf(law);
    return QStringLiteral("%1 %2").arg(QString::fromUtf8(l.key()), QString::fromUtf8(l.equation()));
}

QColor compareColor() { return QColor(196, 30, 110); }

CompareModel::CompareModel(QObject* parent) : QObject(parent) {
    connect(&worker_, &SimWorker::resultReady, this, [this](const SimResultPtr& r) {
        if (!enabled_) return;  // a result queued before the toggle went off
        result_ = r;
        emit resultChanged(result_);
        if (r->complete) setStale(false);
    });
}

void CompareModel::setEnabled(bool on) {
    if (on == enabled_) return;
    enabled_ = on;
    if (on) {
        if (hasScenario_) request();
    } else {
        worker_.cancel();
        result_.reset();
        setStale(false);
        emit resultChanged(nullptr);
    }
    emit enabledChanged(on);
}

void CompareModel::setScenario(const formation::Scenario& scenario) {
    scenario_ = scenario;
    hasScenario_ = true;
    if (enabled_) request();
}

void CompareModel::request() {
    worker_.request(withOtherLaw(scenario_));  // cancels the stale run
    setStale(true);
}

void CompareModel::setStale(bool stale) {
    if (stale == stale_) return;
    stale_ = stale;
    emit staleChanged(stale);
}

}  // namespace fd
