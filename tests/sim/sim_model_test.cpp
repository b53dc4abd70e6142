// Simulation model, worker and checks.
#include "panels/checkspanel.h"
#include "sim/simcompute.h"
#include "sim/simmodel.h"

#include "formation/history.h"
#include "formation/simulator.h"

#include <QSignalSpy>
#include <QTest>

using namespace fd;

namespace {

formation::History coreHistory(const formation::Scenario& sc) {
    formation::History h;
    formation::SimulationOptions so;
    formation::simulate(sc, so, {&h});
    return h;
}

/// Sets the scenario and waits for the worker's result.
bool computeAndWait(SimModel& m, const formation::Scenario& sc) {
    QSignalSpy spy(m.worker(), &SimWorker::finished);  // the final result
    m.setScenario(sc);
    return spy.wait(60000) && m.result() && m.result()->complete;
}

}  // namespace

class SimModelTest : public QObject {
    Q_OBJECT
private slots:
    void stepAdvancesOneAndMatchesCore() {
        SimModel m;
        const formation::Scenario sc = formation::paperExample();
        QVERIFY(computeAndWait(m, sc));
        QVERIFY(m.errorText().isEmpty());
        QCOMPARE(m.steps(), sc.steps);
        QCOMPARE(m.time(), 0);
        const formation::History ref = coreHistory(sc);
        for (int k = 1; k <= 5; ++k) {
            m.step();
            QCOMPARE(m.time(), k);
            for (int i = 0; i < sc.robotCount(); ++i) {
                QCOMPARE(m.result()->history->x(k, i), ref.x(k, i));
                QCOMPARE(m.result()->history->y(k, i), ref.y(k, i));
                QCOMPARE(m.result()->history->theta(k, i), ref.theta(k, i));
            }
        }
        m.reset();
        QCOMPARE(m.time(), 0);
        m.setTime(100000);
        QCOMPARE(m.time(), sc.steps);  // clamped to N
        m.step();
        QCOMPARE(m.time(), sc.steps);
    }

    void scrubEqualsStepping() {
        SimModel a, b;
        const formation::Scenario sc = formation::paperExample();
        QVERIFY(computeAndWait(a, sc));
        QVERIFY(computeAndWait(b, sc));
        for (int k = 0; k < 37; ++k) a.step();
        QSignalSpy spy(&b, &SimModel::timeChanged);
        b.setTime(37);
        QCOMPARE(spy.count(), 1);
        QCOMPARE(a.time(), b.time());
        for (int i = 0; i < sc.robotCount(); ++i)
            QCOMPARE(a.result()->history->position(a.time(), i), b.result()->history->position(b.time(), i));
    }

    void playAdvancesAndStopsAtEnd() {
        SimModel m;
        formation::Scenario sc = formation::paperExample();
        sc.steps = 10;
        QVERIFY(computeAndWait(m, sc));
        m.setSpeed(500);
        QSignalSpy spy(&m, &SimModel::playingChanged);
        m.play();
        QVERIFY(m.isPlaying());
        QTRY_COMPARE_WITH_TIMEOUT(m.time(), 10, 5000);
        QTRY_VERIFY(!m.isPlaying());
    }

    void kappaAboveMaxTurnsC2Red() {
        SimModel m;
        ChecksPanel panel(&m);
        formation::Scenario sc = formation::paperExample();
        QVERIFY(computeAndWait(m, sc));
        QCOMPARE(panel.state(CheckId::C2), CheckItem::State::Pass);
        QCOMPARE(panel.state(CheckId::C1), CheckItem::State::Pass);
        QCOMPARE(panel.state(CheckId::Theorem1), CheckItem::State::Pass);
        sc.edges.push_back({3, 1});  // 4 -> 2 closes the cycle 2 -> 4 -> 2: kappa_max < 1
        QVERIFY(computeAndWait(m, sc));
        QCOMPARE(panel.state(CheckId::C2), CheckItem::State::Pass);
        sc.controller.kappa = 0.99;  // above kappa_max of that graph
        QSignalSpy done(m.worker(), &SimWorker::finished);
        m.setScenario(sc);
        QVERIFY(done.wait(20000));
        // The panel is updated in the same turn as the worker's finished().
        QCOMPARE(panel.state(CheckId::C2), CheckItem::State::Fail);
        QVERIFY2(panel.text(CheckId::C2).contains("κ_max"), qPrintable(panel.text(CheckId::C2)));
    }

    void missingEdgeTurnsC1RedAndNamesIt() {
        SimModel m;
        ChecksPanel panel(&m);
        formation::Scenario sc = formation::paperExample();
        // Remove every edge into robot 3 (0-based 2): 1->3.
        std::erase_if(sc.edges, [](const formation::Edge& e) { return e.to == 2; });
        QSignalSpy hl(&panel, &ChecksPanel::highlightRobots);
        QVERIFY(computeAndWait(m, sc));
        QCOMPARE(panel.state(CheckId::C1), CheckItem::State::Fail);
        QVERIFY2(panel.text(CheckId::C1).contains("robots 3, 5"), qPrintable(panel.text(CheckId::C1)));
        QVERIFY(!hl.isEmpty());
        const auto robots = hl.last().at(0).value<QVector<int>>();
        QVERIFY(robots.contains(2) && robots.contains(4));
    }

    void newerRequestSupersedesOlder() {
        SimModel m;
        QSignalSpy spy(m.worker(), &SimWorker::finished);
        formation::Scenario sc = formation::paperExample();
        sc.steps = 200000;  // long: will be cancelled
        m.setScenario(sc);
        sc.steps = 20;
        m.setScenario(sc);
        QVERIFY(spy.wait(20000));
        m.worker()->waitForDone();
        QCoreApplication::processEvents();
        QCOMPARE(spy.count(), 1);
        QCOMPARE(m.steps(), 20);
        QCOMPARE(m.result()->generation, m.worker()->generation());
    }

    void badScenarioGivesErrorNotCrash() {
        SimModel m;
        ChecksPanel panel(&m);
        formation::Scenario sc = formation::paperExample();
        sc.leaderVelocity.x = "1/(t-3)";  // infinite at t = 3
        QVERIFY(computeAndWait(m, sc));
        QVERIFY(!m.errorText().isEmpty());
        QCOMPARE(panel.state(CheckId::Input), CheckItem::State::Fail);
        sc = formation::paperExample();
        sc.controller.kappa = 1e8;  // far outside (C2): sat keeps the states bounded
        sc.steps = 2000;
        QVERIFY(computeAndWait(m, sc));
        QCOMPARE(panel.state(CheckId::C2), CheckItem::State::Fail);
        for (const CheckItem& it : panel.items()) {
            QVERIFY2(!it.text.contains("nan", Qt::CaseInsensitive), qPrintable(it.text));
            QVERIFY2(!it.text.contains("inf", Qt::CaseInsensitive), qPrintable(it.text));
        }
    }
};

QTEST_MAIN(SimModelTest)
#include "sim_model_test.moc"
