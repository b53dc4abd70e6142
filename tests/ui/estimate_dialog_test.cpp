// Analysis > Estimate E...: the dialog runs the estimate off the UI thread
// (real clicks), shows what the core computes, cancels, and opens the worst
// start in a new window as an untitled document whose index is the estimate.
#include "document.h"
#include "estimate/estimatedialog.h"
#include "filecontroller.h"
#include "mainwindow.h"

#include "formation/analysis.h"
#include "formation/estimate.h"
#include "formation/scenario_io.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTest>
#include <qcustomplot.h>

class EstimateDialogTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void runShowsTheCoreResultAndOpensTheWorstStart() {
        fd::MainWindow window(false);
        window.files()->setQuiet(true);
        QVERIFY(window.openFile(FD_EXAMPLES_DIR "/fig07-proposed.json"));
        window.show();
        QAction* action = window.findChild<QAction*>("estimateAction");
        QVERIFY(action);
        action->trigger();
        auto* dialog = window.findChild<fd::EstimateDialog*>();
        QVERIFY(dialog);
        QVERIFY(dialog->isVisible());
        QVERIFY(!dialog->openWorstButton()->isEnabled());
        dialog->samplesBox()->setValue(600);
        dialog->seedBox()->setValue(5);
        QSignalSpy finished(dialog, &fd::EstimateDialog::finished);
        QTest::mouseClick(dialog->runButton(), Qt::LeftButton);
        QVERIFY(dialog->isRunning());
        QVERIFY(dialog->cancelButton()->isEnabled());
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.at(0).at(0).toBool(), true);
        QVERIFY(dialog->result());
        QCOMPARE(dialog->progressBar()->value(), 1000);

        // The same numbers as the core on the same scenario.
        formation::EstimateOptions o;
        o.samples = 600;
        o.seed = 5;
        const formation::Scenario fig07 = window.document()->scenario();
        const formation::EstimateResult core = formation::estimateE(fig07, o);
        QCOMPARE(formation::estimateToJson(*dialog->result()), formation::estimateToJson(core));
        auto* bars = qobject_cast<QCPBars*>(dialog->plot()->plottable(0));
        QVERIFY(bars);
        double shown = 0.0;
        for (auto it = bars->data()->constBegin(); it != bars->data()->constEnd(); ++it) shown += it->value;
        auto* local = qobject_cast<QCPBars*>(dialog->plot()->plottable(1));
        for (auto it = local->data()->constBegin(); it != local->data()->constEnd(); ++it) shown += it->value;
        QCOMPARE(static_cast<long long>(shown), core.valid());
        // The bars take the axis by default (the bound is off it), the legend keeps off them, Unicode label.
        QCustomPlot* plot = dialog->plot();
        const formation::EstimateHistogram h = formation::estimateHistogram(core);
        QVERIFY(plot->xAxis->range().upper <= 1.06 * std::max(h.edges.back(), core.fileIndex));
        plot->replot();
        QVERIFY(!plot->axisRect()->outerRect().intersects(plot->legend->outerRect()));
        QCOMPARE(plot->xAxis->label(), QString("maxₜ ‖x(t) − x*(t)‖∞"));
        auto* toBound = dialog->findChild<QCheckBox*>();
        QVERIFY(toBound && !toBound->isChecked());
        QTest::mouseClick(toBound, Qt::LeftButton);
        QCOMPARE(plot->xAxis->range().upper, 1.05 * std::max({h.edges.back(), core.fileIndex, *core.theorem1Bound}));

        QVERIFY(dialog->openWorstButton()->isEnabled());
        const QString shots = qEnvironmentVariable("FD_SHOTS_DIR");  // optional: where to save what was shown
        if (!shots.isEmpty()) {
            dialog->resize(760, 640);
            QTest::qWait(50);
            dialog->grab().save(shots + "/estimate-dialog.png");
        }
        QTest::mouseClick(dialog->openWorstButton(), Qt::LeftButton);
        // In a new window: the document that was open stays as it was.
        fd::MainWindow* other = nullptr;
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* m = qobject_cast<fd::MainWindow*>(top); m && m != &window) other = m;
        QVERIFY(other);
        QVERIFY(other->isVisible());
        if (!shots.isEmpty()) {
            other->resize(1440, 900);
            QTest::qWait(100);
            other->grab().save(shots + "/worst-start-opened.png");
        }
        QCOMPARE(window.document()->fileName(), QFileInfo(FD_EXAMPLES_DIR "/fig07-proposed.json").absoluteFilePath());
        QVERIFY(!window.document()->isModified());
        QVERIFY(dialog->isCurrent());  // still the estimate of the open document
        const formation::Scenario& opened = other->document()->scenario();
        QCOMPARE(opened.robots, core.start);
        QVERIFY(other->document()->isModified());  // a new, unsaved document named after the estimate
        QVERIFY(other->document()->fileName().isEmpty());
        QCOMPARE(other->document()->displayName(), QString("fig07-proposed-worst-start.json"));
        QVERIFY(other->windowTitle().startsWith("fig07-proposed-worst-start.json"));
        const formation::Report again = formation::analyze(opened);
        QCOMPARE(again.run.performanceIndex, *core.estimate);
        other->close();  // asks nothing (quiet) and deletes itself
        QTRY_VERIFY(!QApplication::topLevelWidgets().contains(other));
    }

    void cancelStopsTheRun() {
        fd::MainWindow window(false);
        window.files()->setQuiet(true);
        QVERIFY(window.openFile(FD_EXAMPLES_DIR "/fig07-proposed.json"));
        fd::EstimateDialog dialog(window.document(), window.files(), &window);
        dialog.show();
        dialog.samplesBox()->setValue(10000000);
        QSignalSpy finished(&dialog, &fd::EstimateDialog::finished);
        QTest::mouseClick(dialog.runButton(), Qt::LeftButton);
        QVERIFY(dialog.isRunning());
        QTest::qWait(200);
        QTest::mouseClick(dialog.cancelButton(), Qt::LeftButton);
        QVERIFY(finished.wait(20000));
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QVERIFY(!dialog.isRunning());
        QVERIFY(dialog.statusText().contains("Cancelled"));
        QVERIFY(dialog.runButton()->isEnabled());
        QVERIFY(!dialog.result());
    }

    void anInvalidDesignGivesAMessageNotACrash() {
        fd::Document doc;  // empty: no robots
        fd::EstimateDialog dialog(&doc, nullptr);
        dialog.show();
        QSignalSpy finished(&dialog, &fd::EstimateDialog::finished);
        QTest::mouseClick(dialog.runButton(), Qt::LeftButton);
        QVERIFY(finished.wait(20000));
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QVERIFY(dialog.statusText().startsWith("Cannot estimate"));
        QVERIFY(!dialog.openWorstButton()->isEnabled());
    }

    void everyControlHasATooltip() {
        fd::Document doc;
        fd::EstimateDialog dialog(&doc, nullptr);
        for (QWidget* w : dialog.findChildren<QWidget*>()) {
            if (qobject_cast<QAbstractButton*>(w) || qobject_cast<QAbstractSpinBox*>(w) ||
                qobject_cast<QProgressBar*>(w) || qobject_cast<QCustomPlot*>(w))
                QVERIFY2(!w->toolTip().isEmpty(), qPrintable(w->metaObject()->className()));
        }
    }
};

QTEST_MAIN(EstimateDialogTest)
#include "estimate_dialog_test.moc"
