// "Compare laws" driven by real key and mouse events on the Fig. 7 example:
// Ctrl+L runs the same scenario under the existing law (5) too; its ghosts,
// its curves on the analysis plots and its figures in the Checks dock equal
// formation::analyze() of that scenario; an edit re-runs it, play/step move
// the ghosts with the main run's t, and a click on the toolbar button drops
// it all. The toggle is a view setting: no undo step, no [*], remembered in
// QSettings.
#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "document.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "panels/comparepanel.h"
#include "playback/compareoverlay.h"
#include "playback/simoverlayitems.h"
#include "plots/plotpanel.h"
#include "sim/comparemodel.h"
#include "sim/simmodel.h"
#include "simdocks.h"

#include "formation/analysis.h"
#include "formation/history.h"
#include "formation/laws.h"
#include "formation/simulator.h"

#include <QAction>
#include <QApplication>
#include <QGraphicsView>
#include <QLabel>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QToolBar>
#include <QUndoStack>
#include <qcustomplot.h>

#include <algorithm>

using fd::MainWindow;

namespace {

struct Window {
    MainWindow w;
    fd::SimDocks* sim;
    explicit Window(bool settings = false) : w(settings), sim(new fd::SimDocks(&w)) {
        w.files()->setQuiet(true);
        w.resize(1300, 900);
        w.show();
        QApplication::setActiveWindow(&w);
        QVERIFY(QTest::qWaitForWindowExposed(&w));
    }
    fd::Document* doc() { return w.document(); }
    bool open() { return w.openFile(QStringLiteral(FD_EXAMPLES_DIR "/fig07-proposed.json")) && waitForMain(); }
    bool waitForMain() {
        fd::SimModel* m = sim->model();
        for (int k = 0; k < 600 && (m->isStale() || !m->result() || !m->result()->complete); ++k) QTest::qWait(50);
        return m->result() && m->result()->complete;
    }
    /// Waits for the other law's final run of the document's current design.
    bool waitForCompare() {
        fd::CompareModel* c = sim->compareModel();
        auto done = [&] {
            const fd::SimResultPtr r = c->result();
            return r && r->complete && !c->isStale() && r->scenario == fd::withOtherLaw(doc()->scenario());
        };
        for (int k = 0; k < 600 && !done(); ++k) QTest::qWait(50);
        return done();
    }
    QWidget* compareButton() { return toolBar()->widgetForAction(sim->compareAction()); }
    QToolBar* toolBar() { return w.findChild<QToolBar*>(QStringLiteral("simulationToolBar")); }
    fd::SimPlot* plot(fd::PlotKind kind) { return sim->analysisPlots()->plot(kind); }
};

QVector<double> values(const QCPGraph* g) {
    QVector<double> v;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) v << it->value;
    return v;
}

/// The existing-law scenario written independently of withOtherLaw().
formation::Scenario existingLaw(formation::Scenario sc) {
    sc.controller.law = formation::Law::Existing;
    return sc;
}

}  // namespace

class CompareTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().remove("simulation/compare");
    }

    void compareShowsTheOtherLawAndFollowsEdits() {
        Window t;
        QVERIFY(t.open());
        fd::CompareOverlay* overlay = t.sim->compareOverlay();
        QVERIFY(!t.sim->compareAction()->isChecked());
        QVERIFY(!overlay->root()->isVisible());
        QVERIFY(!t.plot(fd::PlotKind::FormationError)->graphNamed("compare_e_max"));

        QTest::keyClick(t.w.view()->viewport(), Qt::Key_L, Qt::ControlModifier);  // Compare on
        QVERIFY(t.sim->compareAction()->isChecked());
        QVERIFY(t.waitForCompare());
        const formation::Scenario sc = existingLaw(t.doc()->scenario());
        const fd::SimResultPtr other = t.sim->compareModel()->result();
        QCOMPARE(other->scenario.controller.law, formation::Law::Existing);
        const formation::Report ref = formation::analyze(sc);
        const formation::Report mine = formation::analyze(t.doc()->scenario());
        // The paper's point (Fig. 7 vs Fig. 11): the existing law lags behind the moving leader.
        QVERIFY2(
            ref.run.finalFormationError > 0.7 && mine.run.finalFormationError < 0.06,
            qPrintable(QStringLiteral("%1 vs %2").arg(ref.run.finalFormationError).arg(mine.run.finalFormationError)));

        // Ghosts on the canvas at the main run's t, in the scene with the design.
        QVERIFY(overlay->root()->scene() == static_cast<QGraphicsScene*>(t.w.scene()));
        QVERIFY(overlay->root()->isVisible() && overlay->ghosts()->isVisible() && overlay->trails()->isVisible());
        formation::History h;
        formation::simulate(sc, {}, {&h});
        QCOMPARE(overlay->ghosts()->times(), QVector<int>{0});
        QTest::keyClick(t.w.view()->viewport(), Qt::Key_Right);  // step: t = 1
        QTest::keyClick(t.w.view()->viewport(), Qt::Key_Right);  // t = 2
        QCOMPARE(t.sim->model()->time(), 2);
        QCOMPARE(overlay->ghosts()->times(), QVector<int>{2});
        for (int i = 0; i < h.robotCount(); ++i)
            QCOMPARE(overlay->ghostScenePos(i), fd::canvas::toScene(h.position(2, i)));
        t.sim->model()->setTime(h.steps());  // scrub to the end
        QCOMPARE(overlay->ghosts()->times(), QVector<int>{h.steps()});
        QVERIFY(overlay->legend()->isVisible());
        QVERIFY(overlay->legend()->text().contains("existing (5)"));
        QVERIFY(overlay->legend()->text().contains("proposed (9)"));
        // In the bottom-right corner of the canvas, also after the window grows.
        auto cornered = [&] {
            const QRect vp = t.w.view()->viewport()->geometry(), legend = overlay->legend()->geometry();
            return vp.contains(legend) && vp.right() - legend.right() < 20 && vp.bottom() - legend.bottom() < 20;
        };
        QVERIFY(cornered());
        t.w.resize(1500, 1000);
        QTest::qWait(50);
        QVERIFY(cornered());

        // The other law's curves on the analysis plots, with its figures.
        const QCPGraph* e = t.plot(fd::PlotKind::FormationError)->graphNamed("compare_e_max");
        QVERIFY(e);
        QVERIFY(e->name().startsWith("existing (5): "));
        QCOMPARE(values(e).size(), sc.steps + 1);
        QCOMPARE(values(e).back(), ref.run.finalFormationError);
        const QCPGraph* mainMax = t.plot(fd::PlotKind::FormationError)->graphNamed("e_max");
        QVERIFY(mainMax && mainMax->name().startsWith("proposed (9): "));
        QCOMPARE(values(mainMax).back(), mine.run.finalFormationError);
        const QCPGraph* d = t.plot(fd::PlotKind::TwinDeviation)->graphNamed("compare_deviation");
        QVERIFY(d);
        const QVector<double> dv = values(d);
        QCOMPARE(*std::max_element(dv.begin(), dv.end()), ref.run.performanceIndex);
        QVERIFY(t.plot(fd::PlotKind::TwinDeviation)->graphNamed("deviation")->name().startsWith("proposed (9): "));
        const QCPGraph* m = t.plot(fd::PlotKind::MinDistance)->graphNamed("compare_mindist");
        QVERIFY(m);
        const QVector<double> mv = values(m);
        QCOMPARE(*std::min_element(mv.begin(), mv.end()), ref.run.minDistance);
        // Law (5)'s collisions are marked on the Min distance plot (fig07: 0.0484 m < the body width).
        QVERIFY(ref.run.minDistance < fd::kRobotBodyWidth);
        const QCPGraph* hits = t.plot(fd::PlotKind::MinDistance)->graphNamed("compare_collisions");
        QVERIFY(hits && hits->dataCount() > 0);
        QCOMPARE(hits->lineStyle(), QCPGraph::lsNone);
        // Law (5)'s own Theorem 1 figure (Remark 1) is drawn beside (9)'s.
        const QCPGraph* t1 = t.plot(fd::PlotKind::TwinDeviation)->graphNamed("compare_theorem1");
        QVERIFY(t1 && ref.theorem1Bound);
        QCOMPARE(values(t1).front(), *ref.theorem1Bound);

        // Both laws' figures in the Checks dock; what the theory does not cover is never a pass.
        fd::ComparePanel* panel = t.sim->comparePanel();
        QVERIFY(panel->isVisible());
        auto cell = [&](const char* id, int k) { return panel->row(QString::fromLatin1(id))->cells[k]; };
        QCOMPARE(cell("final_formation_error", 1).text, fd::formatNumber(ref.run.finalFormationError) + " m");
        QCOMPARE(cell("final_formation_error", 0).text, fd::formatNumber(mine.run.finalFormationError) + " m");
        QCOMPARE(cell("performance_index", 1).text, fd::formatNumber(ref.run.performanceIndex) + " m");
        QCOMPARE(cell("min_distance", 1).text, fd::formatNumber(ref.run.minDistance) + " m");
        // Each law's settling figure names its own recursion: M of (12) for (9), I - k L_ff for (5).
        QVERIFY2(cell("check_8", 0).text.contains("ρ(M)"), qPrintable(cell("check_8", 0).text));  // Settling
        QVERIFY2(cell("check_8", 1).text.contains("ρ(I − k L_ff)") && !cell("check_8", 1).text.contains("ρ(M)"),
                 qPrintable(cell("check_8", 1).text));
        const fd::CompareCell lemma1 = cell("check_3", 1);  // CheckId::Lemma1
        QCOMPARE(lemma1.state, fd::CheckItem::State::NotApplicable);
        QCOMPARE(lemma1.text,
                 QStringLiteral("not applicable: ") + QString::fromUtf8(formation::laws::existing().lemma1().reason));
        QCOMPARE(cell("check_3", 0).state, fd::CheckItem::State::Pass);
        QCOMPARE(cell("check_5", 0).state, fd::CheckItem::State::Pass);  // Theorem 1, proposed law
        QCOMPARE(cell("check_5", 1).state, fd::CheckItem::State::NotApplicable);  // sat acts under law (5)
        QVERIFY(cell("check_5", 1).text.startsWith("not guaranteed"));

        // An edit re-runs the comparison (k is the existing law's gain): the stale run is replaced.
        const quint64 before = t.sim->compareModel()->worker()->generation();
        t.doc()->setParameter(fd::Param::K, 0.1);
        t.doc()->setParameter(fd::Param::K, 0.12);  // the run for 0.1 is cancelled or dropped
        QVERIFY(t.waitForCompare());
        QVERIFY(t.sim->compareModel()->worker()->generation() > before);
        const fd::SimResultPtr edited = t.sim->compareModel()->result();
        QCOMPARE(edited->scenario.controller.k, 0.12);
        const formation::Report ref2 = formation::analyze(existingLaw(t.doc()->scenario()));
        QVERIFY(ref2.run.finalFormationError != ref.run.finalFormationError);
        QVERIFY(t.waitForMain());
        const QCPGraph* e2 = t.plot(fd::PlotKind::FormationError)->graphNamed("compare_e_max");
        QVERIFY(e2);
        QCOMPARE(values(e2).back(), ref2.run.finalFormationError);
        QCOMPARE(cell("final_formation_error", 1).text, fd::formatNumber(ref2.run.finalFormationError) + " m");

        // A click on the toolbar button turns it off and removes everything.
        QTest::mouseClick(t.compareButton(), Qt::LeftButton);
        QVERIFY(!t.sim->compareAction()->isChecked());
        QVERIFY(!t.sim->compareModel()->result());
        QVERIFY(!overlay->root()->isVisible());
        QVERIFY(!overlay->legend()->isVisible());
        QVERIFY(!panel->isVisible());
        for (const char* id : {"compare_e_max", "e_max"})
            QVERIFY2(!t.plot(fd::PlotKind::FormationError)->graphNamed(id), id);
        QVERIFY(!t.plot(fd::PlotKind::TwinDeviation)->graphNamed("compare_deviation"));
        QVERIFY(!t.plot(fd::PlotKind::MinDistance)->graphNamed("compare_mindist"));
        QCOMPARE(t.plot(fd::PlotKind::TwinDeviation)->graphNamed("deviation")->name(), QStringLiteral("‖x − x*‖∞"));
        // Edits while off start no other-law run.
        const quint64 off = t.sim->compareModel()->worker()->generation();
        t.doc()->setParameter(fd::Param::K, 0.2);
        QVERIFY(t.waitForMain());
        QCOMPARE(t.sim->compareModel()->worker()->generation(), off);
    }

    void toggleIsNotAnEdit() {
        Window t;
        QVERIFY(t.open());
        QUndoStack* stack = t.doc()->undoStack();
        t.doc()->setParameter(fd::Param::Kappa, 0.04);  // one real edit, then saved state
        stack->setClean();
        const int count = stack->count(), index = stack->index();
        for (int k = 0; k < 3; ++k) {
            QTest::mouseClick(t.compareButton(), Qt::LeftButton);
            QVERIFY(t.waitForMain());
        }
        QVERIFY(t.sim->compareAction()->isChecked());
        QVERIFY(t.waitForCompare());
        QTest::keyClick(t.w.view()->viewport(), Qt::Key_L, Qt::ControlModifier);
        QVERIFY(!t.sim->compareAction()->isChecked());
        QCOMPARE(stack->count(), count);
        QCOMPARE(stack->index(), index);
        QVERIFY(stack->isClean());
        QVERIFY(!t.doc()->isModified());
        QVERIFY(!t.w.isWindowModified());
    }

    void toggleIsRemembered() {
        {
            Window t(true);
            QVERIFY(!t.sim->compareAction()->isChecked());
            QTest::mouseClick(t.compareButton(), Qt::LeftButton);
            QVERIFY(t.sim->compareAction()->isChecked());
        }
        {
            Window t(true);
            QVERIFY(t.sim->compareAction()->isChecked());
            QVERIFY(t.sim->compareModel()->isEnabled());
            QVERIFY(t.open());
            QVERIFY(t.waitForCompare());  // on from the start: the first design is compared too
            QTest::mouseClick(t.compareButton(), Qt::LeftButton);
        }
        Window t(true);
        QVERIFY(!t.sim->compareAction()->isChecked());
        Window shot(false);  // screenshots and tests read no settings
        QVERIFY(!shot.sim->compareAction()->isChecked());
    }
};

QTEST_MAIN(CompareTest)
#include "compare_test.moc"
