// Analysis > Estimate E...: the dialog runs the estimate off the UI thread
// (real clicks), shows what the core computes, cancels, and opens the worst
// start as a new document whose index is the estimate.
#include "document.h"
#include "estimate/estimatedialog.h"
#include "filecontroller.h"
#include "mainwindow.h"

#include "formation/analysis.h"
#include "formation/estimate.h"
#include "formation/scenario_io.h"

#include <QAction>
#include <QDoubleSpinBox>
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

        QVERIFY(dialog->openWorstButton()->isEnabled());
        const QString shots = qEnvironmentVariable("FD_SHOTS_DIR");  // optional: where to save what was shown
        if (!shots.isEmpty()) {
            dialog->resize(760, 640);
            QTest::qWait(50);
            dialog->grab().save(shots + "/estimate-dialog.png");
        }
        QTest::mouseClick(dialog->openWorstButton(), Qt::LeftButton);
        if (!shots.isEmpty()) {
            window.resize(1440, 900);
            QTest::qWait(100);
            window.grab().save(shots + "/worst-start-opened.png");
        }
        const formation::Scenario& opened = window.document()->scenario();
        QCOMPARE(opened.robots, core.start);
        QVERIFY(window.document()->isModified());  // a new, unsaved document
        QVERIFY(window.document()->fileName().isEmpty());
        const formation::Report again = formation::analyze(opened);
        QCOMPARE(again.run.performanceIndex, *core.estimate);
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
