// The check marks at the edges of the theory (docs/analysis.md, "When the
// theory does not apply"): three states used the same way everywhere, and the
// Lemma 1 plot on the unquantized twin.
#include "panels/checkspanel.h"
#include "plots/plotpanel.h"
#include "sim/comparechecks.h"
#include "sim/comparemodel.h"
#include "sim/simcompute.h"
#include "sim/simmodel.h"

#include "formation/generate.h"
#include "formation/history.h"
#include "formation/scenario_io.h"

#include <QLabel>
#include <QSignalSpy>
#include <QTest>

using namespace fd;
using State = CheckItem::State;

namespace {

/// The dense stage sums three series ((21), the sharp Theorem 1 and the
/// certified Lemma 1): a 2100-robot design takes about 25 s of CPU, so allow 180 s.
bool computeAndWait(SimModel& m, const formation::Scenario& sc) {
    QSignalSpy spy(m.worker(), &SimWorker::finished);
    m.setScenario(sc);
    return spy.wait(180000) && m.result() && m.result()->complete;
}

formation::Scenario example(const char* name) {
    return formation::loadScenarioFile(std::string(FD_TEST_DATA) + "/../../examples/" + name).scenario;
}

formation::Scenario withEdges(std::vector<std::pair<int, int>> edges) {
    formation::Scenario s = formation::paperExample();
    s.edges.clear();
    for (auto [j, i] : edges) s.edges.push_back({j - 1, i - 1});
    return s;
}

QVector<double> values(QCPGraph* g) {
    QVector<double> v;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) v << it->value;
    return v;
}

/// The mark label shown in the panel row of a check.
QString markOf(ChecksPanel& panel, CheckId id) {
    QWidget* row = panel.findChild<QWidget*>(QStringLiteral("check%1").arg(static_cast<int>(id)));
    if (!row) return {};
    const auto labels = row->findChildren<QLabel*>();
    return labels.isEmpty() ? QString() : labels.front()->text();
}

}  // namespace

class SimChecksTest : public QObject {
    Q_OBJECT
private slots:
    void marksAreThreeStates() {
        QCOMPARE(checkMark(State::Pass), QStringLiteral("✔"));
        QCOMPARE(checkMark(State::Fail), QStringLiteral("✖"));
        QCOMPARE(checkMark(State::NotApplicable), QStringLiteral("–"));
        QCOMPARE(checkMarkColor(State::NotApplicable), QStringLiteral("#999999"));
        QVERIFY(checkMarkColor(State::Pass) != checkMarkColor(State::Fail));
    }

    void paperExampleHolds() {
        SimModel m;
        ChecksPanel panel(&m);
        QVERIFY(computeAndWait(m, formation::paperExample()));
        QCOMPARE(panel.state(CheckId::Lemma1), State::Pass);
        QCOMPARE(panel.state(CheckId::Theorem1), State::Pass);
        QVERIFY2(panel.text(CheckId::Lemma1).contains("over t = 0..19999"), qPrintable(panel.text(CheckId::Lemma1)));
        QVERIFY(markOf(panel, CheckId::Theorem1).contains("✔"));
    }

    void existingLawIsNotApplicable() {  // Fig. 11
        SimModel m;
        ChecksPanel panel(&m);
        QVERIFY(computeAndWait(m, example("fig11-existing.json")));
        QCOMPARE(panel.state(CheckId::C2), State::NotApplicable);
        QVERIFY2(panel.text(CheckId::C2).contains("proposed law"), qPrintable(panel.text(CheckId::C2)));
        QCOMPARE(panel.state(CheckId::Lemma1), State::NotApplicable);
        QVERIFY2(panel.text(CheckId::Lemma1).contains("proposed law (9)"), qPrintable(panel.text(CheckId::Lemma1)));
        QVERIFY(markOf(panel, CheckId::Lemma1).contains("–"));
        QVERIFY(markOf(panel, CheckId::Lemma1).contains("#999999"));
    }

    void closedGroupFailsC2AndTheoremIsNotGreen() {
        SimModel m;
        ChecksPanel panel(&m);
        QVERIFY(computeAndWait(m, withEdges({{1, 2}, {4, 3}, {5, 3}, {3, 4}, {5, 4}, {3, 5}, {4, 5}})));
        QCOMPARE(panel.state(CheckId::C2), State::Fail);
        QVERIFY2(panel.text(CheckId::C2).contains("closed group"), qPrintable(panel.text(CheckId::C2)));
        QVERIFY2(panel.text(CheckId::C2).contains("κ_max = 0"), qPrintable(panel.text(CheckId::C2)));
        QCOMPARE(panel.state(CheckId::Lemma1), State::NotApplicable);
        QVERIFY(panel.state(CheckId::Theorem1) != State::Pass);
    }

    void theorem1NotGreenWhileC2FailsOrSatActs() {
        SimModel m;
        ChecksPanel panel(&m);
        formation::Scenario sc = formation::paperExample();
        sc.controller.kappa = 1.5;  // kappa_max = 1
        QVERIFY(computeAndWait(m, sc));
        QCOMPARE(panel.state(CheckId::C2), State::Fail);
        QCOMPARE(panel.state(CheckId::Theorem1), State::NotApplicable);
        QVERIFY2(panel.text(CheckId::Theorem1).contains("not guaranteed: (C2) fails"),
                 qPrintable(panel.text(CheckId::Theorem1)));
        QCOMPARE(panel.state(CheckId::Lemma1), State::NotApplicable);

        sc = formation::paperExample();
        sc.controller.vbar = 0.01;  // sat acts
        QVERIFY(computeAndWait(m, sc));
        QCOMPARE(panel.state(CheckId::Saturation), State::Fail);
        QCOMPARE(panel.state(CheckId::Theorem1), State::NotApplicable);
        QVERIFY2(panel.text(CheckId::Theorem1).contains("sat acted"), qPrintable(panel.text(CheckId::Theorem1)));
        QVERIFY2(panel.text(CheckId::Theorem1).contains("E ≤"), qPrintable(panel.text(CheckId::Theorem1)));
        PlotPanel plots(&m, {SimPlot::Kind::TwinDeviation});
        QCPGraph* t1 = plots.plot(SimPlot::Kind::TwinDeviation)->graphNamed("theorem1");
        QVERIFY(t1);
        QVERIFY2(t1->name().contains("not guaranteed"), qPrintable(t1->name()));
    }

    void lemma1IsPlottedAgainstTheTwin() {
        SimModel m;
        PlotPanel panel(&m, {SimPlot::Kind::FormationError});
        const formation::Scenario sc = formation::paperExample();
        QVERIFY(computeAndWait(m, sc));
        SimPlot* plot = panel.plot(SimPlot::Kind::FormationError);
        QCPGraph* twin = plot->graphNamed("twin_max");
        QVERIFY(twin);
        formation::History h;
        formation::SimulationOptions so;
        so.twin = true;
        formation::simulate(sc, so, {&h});
        const QVector<double> v = values(twin);
        QCOMPARE(v.size(), sc.steps + 1);
        for (int t = 0; t <= sc.steps; t += 7) {
            double e = 0.0;
            for (int i = 1; i < sc.robotCount(); ++i)
                e = std::max(e, formation::normInf(h.twinPosition(t, i) - h.twinPosition(t, 0) -
                                                   (sc.formation[i] - sc.formation[0])));
            QCOMPARE(v[t], e);
        }
        QCPGraph* bound = plot->graphNamed("lemma1");
        QVERIFY(bound);
        QVERIFY2(bound->name().contains("twin"), qPrintable(bound->name()));
        QVERIFY2(plot->graphNamed("e_2")->name().contains("quantized"), qPrintable(plot->graphNamed("e_2")->name()));
    }

    void notComputedIsGreyNotRed() {
        // A result whose bounds were not computed (a size or memory limit): grey, "not computed: …".
        SimResult res;
        res.scenario = formation::paperExample();
        res.hasReport = true;
        formation::Report& r = res.report;
        r.c1 = formation::checkC1(res.scenario);
        r.c2 = formation::checkC2(res.scenario);
        r.c2.computed = false;
        r.c2.holds = false;
        r.c2.note = "a strongly connected group of 2500 followers is larger than 2000; eigenvalues not computed";
        r.theorem1.reason = "not computed: the rows of F*^l would need 2.50 GB (limit 2.00 GB)";
        r.lemma1Note = "not applicable: (C2) not computed";
        const QVector<CheckItem> items = buildChecks(res);
        auto find = [&](CheckId id) {
            for (const CheckItem& it : items)
                if (it.id == id) return it;
            return CheckItem{};
        };
        QCOMPARE(find(CheckId::Theorem1).state, State::NotApplicable);
        QVERIFY(find(CheckId::Theorem1).text.startsWith("not computed"));
        QVERIFY(!find(CheckId::Theorem1).text.contains("not finite"));
        QCOMPARE(find(CheckId::C2).state, State::NotApplicable);
        QVERIFY(find(CheckId::C2).text.startsWith("not computed"));
        QCOMPARE(find(CheckId::Lemma1).state, State::NotApplicable);
    }

    void comparisonNeverPassesWhatTheLawIsNotCoveredBy() {
        // The existing law (5): Lemma 1 does not cover it (formation/laws.h). Even a report that carried a
        // Lemma 1 figure for it must not give a pass in the comparison: the law unit's reason is shown.
        const formation::Scenario sc = example("fig07-proposed.json");
        const SimResultPtr main = computeSimulation(sc, 1);
        SimResult other = *computeSimulation(withOtherLaw(sc), 2);
        QCOMPARE(other.scenario.controller.law, formation::Law::Existing);
        other.report.lemma1Bound = 1.0;  // as if a premise check had let it through
        other.report.lemma1Note.clear();
        const QVector<CheckItem> perRun = buildChecks(other);
        const auto own =
            std::find_if(perRun.begin(), perRun.end(), [](const CheckItem& it) { return it.id == CheckId::Lemma1; });
        QVERIFY(own != perRun.end());
        QCOMPARE(own->state, State::Pass);  // what the per-run checks would show
        const QVector<CompareRow> rows = buildComparison(*main, &other);
        const auto lemma1 = std::find_if(rows.begin(), rows.end(),
                                         [](const CompareRow& r) { return r.id == compareRowId(CheckId::Lemma1); });
        QVERIFY(lemma1 != rows.end() && lemma1->check);
        QCOMPARE(lemma1->cells[0].state, State::Pass);
        QCOMPARE(lemma1->cells[1].state, State::NotApplicable);
        QCOMPARE(lemma1->cells[1].text, QStringLiteral("not applicable: Lemma 1 is about the proposed law (9)"));
        // The measured figures of each run, and "being computed" while the other run is not there.
        QCOMPARE(rows[1].id, QStringLiteral("final_formation_error"));
        QCOMPARE(rows[1].cells[0].text, formatNumber(main->report.run.finalFormationError) + " m");
        QCOMPARE(rows[1].cells[1].text, formatNumber(other.report.run.finalFormationError) + " m");
        for (const CompareRow& r : buildComparison(*main, nullptr)) {
            QCOMPARE(r.cells[1].state, State::Unknown);
            QCOMPARE(r.cells[1].text, QStringLiteral("being computed…"));
        }
    }

    void largeScenarioGetsItsBounds() {  // no 2000-robot limit any more
        formation::GenerateOptions g;
        g.robots = 2100;
        g.steps = 3;
        g.seed = 3;
        SimModel m;
        ChecksPanel panel(&m);
        QVERIFY(computeAndWait(m, formation::generateScenario(g)));
        QVERIFY2(m.result()->report.theorem1Bound.has_value(), m.result()->report.theorem1.reason.c_str());
        QVERIFY(panel.state(CheckId::Theorem1) != State::Fail);
        QVERIFY2(!panel.text(CheckId::Theorem1).contains("not finite"), qPrintable(panel.text(CheckId::Theorem1)));
    }
};

QTEST_MAIN(SimChecksTest)
#include "sim_checks_test.moc"
