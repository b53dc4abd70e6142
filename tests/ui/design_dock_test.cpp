// The Design dock: a sweep run with real clicks shows what formation::sweep
// computes, clicking a point sets the parameter in one undo step, a 2-D sweep
// shows a heatmap whose cells set both parameters in one step, and an edit
// cancels a running sweep. With FD_SHOT_DIR set, the views are saved as PNG.
#include "canvas/canvasview.h"
#include "design/designdock.h"
#include "design/sweepplot.h"
#include "design/sweeprunner.h"
#include "document.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "simdocks.h"

#include "formation/sweep.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTest>
#include <QToolTip>
#include <QUndoStack>
#include <qcustomplot.h>

#include <cmath>

namespace {

void shot(QWidget* w, const char* name) {
    const QByteArray dir = qgetenv("FD_SHOT_DIR");
    if (!dir.isEmpty()) w->grab().save(QString::fromLocal8Bit(dir) + "/" + name);
}

struct Setup {
    fd::MainWindow window{false};
    fd::SimDocks* sim = new fd::SimDocks(&window);
    fd::DesignDock* dock = fd::installDesignDock(&window);
    Setup() {
        window.files()->setQuiet(true);
        window.resize(1440, 900);
        QVERIFY(window.openFile(FD_EXAMPLES_DIR "/fig07-proposed.json"));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.view()->fitDesign();
    }
    bool run() {
        QSignalSpy done(dock->runner(), &fd::SweepRunner::finished);
        QTest::mouseClick(dock->runButton(), Qt::LeftButton);
        return done.wait(60000);
    }
    void choose(int axis, const char* key) {
        QComboBox* c = dock->axis(axis).parameter;
        c->setCurrentIndex(c->findData(QString(key)));
    }
};

}  // namespace

class DesignDockTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void kappaSweepShowsTheCoreAndAClickSetsKappaInOneStep() {
        Setup s;
        QVERIFY(!s.dock->isVisible() || s.dock->visibleRegion().isEmpty());  // a tab behind the analysis plots
        QTest::keyClick(&s.window, Qt::Key_W, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(s.dock->isVisible());
        s.choose(0, "kappa");
        s.dock->axis(0).from->setValue(0.005);
        s.dock->axis(0).to->setValue(0.5);
        s.dock->axis(0).count->setValue(12);
        s.dock->axis(0).log->setChecked(true);
        QVERIFY(s.run());
        const formation::SweepResult* r = s.dock->sweepPlot()->result();
        QVERIFY(r);
        QCOMPARE(static_cast<int>(r->points.size()), 12);
        QCOMPARE(s.dock->progressBar()->value(), 12);

        // The same as the core on the same scenario, and drawn as computed.
        const formation::SweepResult core =
            formation::sweep(s.window.document()->scenario(),
                             {{formation::findSweepParameter("kappa"), formation::sweepRange(0.005, 0.5, 12, true)}});
        QCOMPARE(formation::sweepToJson(*r), formation::sweepToJson(core));
        // Guaranteed points on the solid curve, the others (sat acts at large kappa) on a dashed one.
        QCPGraph* bound = s.dock->sweepPlot()->graphNamed("theorem1");
        QCPGraph* unguaranteed = s.dock->sweepPlot()->graphNamed("theorem1_unguaranteed");
        QVERIFY(bound && unguaranteed);
        QCOMPARE(bound->dataCount(), 12);
        int notGuaranteed = 0;
        for (int k = 0; k < 12; ++k) {
            const bool g = core.points[k].report.theorem1Guaranteed;
            notGuaranteed += !g;
            QCPGraph* on = g ? bound : unguaranteed;
            QCOMPARE(on->data()->at(k)->key, core.points[k].values[0]);
            QCOMPARE(on->data()->at(k)->value, *core.points[k].report.theorem1Bound);
            if (!g) QVERIFY(std::isnan(bound->data()->at(k)->value));  // never on the solid curve
            if (k > 0) QVERIFY(*core.points[k].report.theorem1Bound > *core.points[k - 1].report.theorem1Bound);
        }
        QVERIFY(notGuaranteed > 0 && notGuaranteed < 12);
        // Lemma 1 stops where sat acts: the legend says so.
        QVERIFY2(s.dock->sweepPlot()->graphNamed("lemma1")->name().contains("if applicable"),
                 qPrintable(s.dock->sweepPlot()->graphNamed("lemma1")->name()));
        // A hover gives the point's values and whether the figure is guaranteed.
        const QString last = s.dock->sweepPlot()->pointText(11);
        QVERIFY2(last.contains("not guaranteed") && last.contains("0.5"), qPrintable(last));
        QVERIFY2(s.dock->sweepPlot()->pointText(0).contains("guaranteed") &&
                     !s.dock->sweepPlot()->pointText(0).contains("not guaranteed"),
                 qPrintable(s.dock->sweepPlot()->pointText(0)));
        const auto hover = s.dock->sweepPlot()->pixelOf(11);
        QVERIFY(hover);
        QMouseEvent move(QEvent::MouseMove, *hover, s.dock->sweepPlot()->mapToGlobal(*hover), Qt::NoButton,
                         Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(s.dock->sweepPlot(), &move);
        QTRY_COMPARE(s.dock->sweepPlot()->hoverText(), last);
        if (QToolTip::isVisible()) QCOMPARE(QToolTip::text(), last);  // not shown for an inactive window
        QVERIFY(s.dock->sweepPlot()->graphNamed("best"));
        QVERIFY(s.dock->statusText().contains("Best"));
        shot(&s.window, "design-1d.png");

        // A click on point 7 sets kappa to its value: one undo step.
        QUndoStack* undo = s.window.document()->undoStack();
        const int before = undo->index();
        const auto px = s.dock->sweepPlot()->pixelOf(7);
        QVERIFY(px);
        QTest::mouseClick(s.dock->sweepPlot(), Qt::LeftButton, {}, px->toPoint());
        QCOMPARE(s.window.document()->scenario().controller.kappa, core.points[7].values[0]);
        QCOMPARE(undo->index(), before + 1);
        QVERIFY(!s.dock->isStale());  // only the swept parameter changed
        undo->undo();
        QCOMPARE(s.window.document()->scenario().controller.kappa, 0.05);

        // The trade-off view: settling steps fall as the bound rises.
        s.dock->tabs()->setCurrentIndex(1);
        auto* curve = s.dock->tradeOffPlot()->findChild<QCPCurve*>("theorem1");
        QVERIFY(curve);
        QVERIFY(curve->dataCount() >= 10);
        for (int k = 1; k < curve->dataCount(); ++k) {
            QVERIFY(curve->data()->at(k)->key <= curve->data()->at(k - 1)->key);
            QVERIFY(curve->data()->at(k)->value >= curve->data()->at(k - 1)->value);
        }
        shot(&s.window, "design-tradeoff.png");

        // Another edit marks the sweep stale.
        s.window.document()->setParameter(fd::Param::VBar, 0.2);
        QVERIFY(s.dock->isStale());
    }

    void twoParametersGiveAHeatmapAndACellSetsBoth() {
        Setup s;
        s.dock->show();
        s.dock->raise();
        s.choose(0, "kappa");
        s.dock->axis(0).from->setValue(0.01);
        s.dock->axis(0).to->setValue(0.3);
        s.dock->axis(0).count->setValue(6);
        s.choose(1, "step");
        s.dock->axis(1).from->setValue(0.02);
        s.dock->axis(1).to->setValue(0.1);
        s.dock->axis(1).count->setValue(5);
        s.dock->simulateBox()->setChecked(false);
        QVERIFY(s.run());
        const formation::SweepResult* r = s.dock->sweepPlot()->result();
        QVERIFY(r);
        QCOMPARE(static_cast<int>(r->points.size()), 30);
        QCPColorMap* heat = nullptr;
        for (int i = 0; i < s.dock->sweepPlot()->plottableCount(); ++i)
            if (auto* m = qobject_cast<QCPColorMap*>(s.dock->sweepPlot()->plottable(i))) heat = m;
        QVERIFY(heat);
        QCOMPARE(heat->data()->cell(2, 3), std::log10(*r->points[2 * 5 + 3].report.theorem1Bound));
        shot(&s.window, "design-heatmap.png");

        QUndoStack* undo = s.window.document()->undoStack();
        const int before = undo->index();
        const auto px = s.dock->sweepPlot()->pixelOf(2 * 5 + 3);
        QVERIFY(px);
        QTest::mouseClick(s.dock->sweepPlot(), Qt::LeftButton, {}, px->toPoint());
        QCOMPARE(s.window.document()->scenario().controller.kappa, r->points[13].values[0]);
        QCOMPARE(s.window.document()->scenario().controller.step, r->points[13].values[1]);
        QCOMPARE(undo->index(), before + 1);  // both in one step
        undo->undo();
        QCOMPARE(s.window.document()->scenario().controller.kappa, 0.05);
        QCOMPARE(s.window.document()->scenario().controller.step, 0.05);
    }

    void anEditCancelsARunningSweep() {
        Setup s;
        s.choose(0, "kappa");
        s.dock->axis(0).count->setValue(400);
        QSignalSpy done(s.dock->runner(), &fd::SweepRunner::finished);
        QTest::mouseClick(s.dock->runButton(), Qt::LeftButton);
        QVERIFY(s.dock->runner()->isRunning());
        QVERIFY(s.dock->cancelButton()->isEnabled());
        s.window.document()->setParameter(fd::Param::VBar, 0.2);
        QVERIFY(done.wait(60000));
        QVERIFY(s.dock->runner()->outcome().cancelled);
        QVERIFY(s.dock->statusText().contains("design changed"));
        QVERIFY(s.dock->runButton()->isEnabled());
    }
};

QTEST_MAIN(DesignDockTest)
#include "design_dock_test.moc"
