// What a new user meets first, sent as real key and mouse events: Ctrl+Z in
// a d_1(t) field undoes the document, an example opens as an untitled copy,
// results of another design are not shown as this one's, and the kappa
// advice's Apply leaves the focus where it was (Space still plays).
#include "estimate/estimatedialog.h"
#include "panels/expressionfield.h"
#include "panels/kappaadvice.h"
#include "panels/parameterpanel.h"
#include "playback/simcontrols.h"
#include "plots/plotpanel.h"
#include "plots/simplot.h"
#include "report/reportwriter.h"
#include "window_fixture.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <qcustomplot.h>

using Window = fdtest::Window;

class FirstUseTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void ctrlZInAnExpressionFieldUndoesTheLastEdit() {
        Window t;
        QVERIFY(t.open("fig07-proposed.json"));
        QUndoStack* stack = t.doc()->undoStack();
        QLineEdit* d11 = t.w.parameterPanel()->expressionField(0)->lineEdit();
        QCOMPARE(d11->text(), QString("0.02"));
        QTest::mouseClick(d11, Qt::LeftButton);
        QTest::keyClick(d11, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(d11, "0.03");
        QTest::keyClick(d11, Qt::Key_Return);
        QCOMPARE(QString::fromStdString(t.doc()->scenario().leaderVelocity.x), QString("0.03"));
        QCOMPARE(stack->count(), 1);
        QVERIFY(t.doc()->isModified());
        // The cursor is still in the field: Ctrl+Z undoes the document's edit.
        QVERIFY(d11->hasFocus());
        QTest::keyClick(d11, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(QString::fromStdString(t.doc()->scenario().leaderVelocity.x), QString("0.02"));
        QCOMPARE(d11->text(), QString("0.02"));
        QCOMPARE(stack->index(), 0);
        QCOMPARE(stack->count(), 1);
        QVERIFY(stack->canRedo());
        QVERIFY(!t.doc()->isModified());
        // Leaving the field commits nothing: the document stays clean.
        QTest::mouseClick(t.w.view()->viewport(), Qt::LeftButton, {}, QPoint(10, 10));
        QVERIFY(!d11->hasFocus());
        QCOMPARE(stack->count(), 1);
        QVERIFY(!t.doc()->isModified());
        // And Ctrl+Shift+Z redoes it.
        QTest::mouseClick(d11, Qt::LeftButton);
        QTest::keyClick(d11, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(d11->text(), QString("0.03"));
        QCOMPARE(stack->index(), 1);
    }

    void anExampleOpensAsAnUntitledCopy() {
        Window t;
        const QString example = QStringLiteral(FD_EXAMPLES_DIR "/fig09-proposed.json");
        QFile f(example);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        // File > Examples > fig09-proposed, clicked.
        QMenu* examples = t.w.files()->examplesMenu();
        examples->popup(t.w.mapToGlobal(QPoint(40, 40)));
        QTRY_VERIFY(examples->isVisible());
        QAction* fig09 = nullptr;
        for (QAction* a : examples->actions())
            if (a->text() == "fig09-proposed") fig09 = a;
        QVERIFY(fig09);
        QTest::mouseClick(examples, Qt::LeftButton, {}, examples->actionGeometry(fig09).center());
        QTRY_COMPARE(t.doc()->scenario().robotCount(), 5);
        QVERIFY(t.doc()->fileName().isEmpty());  // untitled: autosave's recovery never names the example
        QCOMPARE(t.doc()->displayName(), QString("fig09-proposed-copy.json"));
        QVERIFY(!t.doc()->isModified());
        QVERIFY(t.w.windowTitle().startsWith("fig09-proposed-copy.json"));
        // Ctrl+S asks for a file name (Save As) rather than writing over the example.
        QString offered;
        QTimer::singleShot(500, [&] {
            if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
                offered = dialog->selectedFiles().value(0);
                dialog->reject();
            }
        });
        t.w.view()->setFocus();
        QTest::keyClick(&t.w, Qt::Key_S, Qt::ControlModifier);
        QTRY_VERIFY_WITH_TIMEOUT(!offered.isEmpty(), 5000);
        QVERIFY2(!offered.startsWith(QStringLiteral(FD_EXAMPLES_DIR)), qPrintable(offered));
        QVERIFY(offered.endsWith("fig09-proposed-copy.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
        QVERIFY(t.doc()->fileName().isEmpty());
    }

    void resultsOfAnotherDesignAreLeftOut() {
        Window t;
        QVERIFY(t.open("fig07-proposed.json"));
        QAction* estimate = t.w.findChild<QAction*>("estimateAction");
        QVERIFY(estimate);
        estimate->trigger();
        auto* dialog = t.w.findChild<fd::EstimateDialog*>();
        QVERIFY(dialog);
        dialog->samplesBox()->setValue(200);
        QSignalSpy finished(dialog, &fd::EstimateDialog::finished);
        QTest::mouseClick(dialog->runButton(), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QVERIFY(dialog->isCurrent());
        auto* stale = dialog->findChild<QLabel*>("estimateStale");
        QVERIFY(stale);
        QVERIFY(!stale->isVisible());
        const QString dir = QDir::tempPath();
        const QString mine = dir + "/fd-first-use-fig07.pdf", other = dir + "/fd-first-use-fig09.pdf";
        QString error;
        QVERIFY2(fd::writeReport(&t.w, t.sim, mine, &error), qPrintable(error));
        // Another document in the same window: the estimate is not its own.
        QVERIFY(t.open("fig09-proposed.json"));
        QVERIFY(!dialog->isCurrent());
        QVERIFY(stale->isVisible());
        QVERIFY(stale->text().contains("Stale"));
        QVERIFY2(fd::writeReport(&t.w, t.sim, other, &error), qPrintable(error));
        const QString pdftotext = QStandardPaths::findExecutable("pdftotext");
        if (pdftotext.isEmpty()) QSKIP("pdftotext (poppler) is not installed");
        auto text = [&](const QString& pdf) {
            QProcess p;
            p.start(pdftotext, {pdf, "-"});
            p.waitForFinished(30000);
            return QString::fromUtf8(p.readAllStandardOutput()).simplified();
        };
        const QString a = text(mine), b = text(other);
        QVERIFY2(a.contains("Estimate of E") && a.contains("Worst start"), qPrintable(a.right(400)));
        QVERIFY2(!b.contains("Estimate of E") && !b.contains("Worst start"), qPrintable(b.right(400)));
        QVERIFY2(b.contains("Not included: the estimate of E"), qPrintable(b.right(400)));
        QVERIFY(b.contains("Seed: none"));
        // The same design again: the estimate is the document's again.
        QVERIFY(t.open("fig07-proposed.json"));
        QVERIFY(dialog->isCurrent());
        QVERIFY(!stale->isVisible());
    }

    void applyingTheKappaAdviceLeavesSpaceToPlay() {
        Window t;
        QVERIFY(t.open("fig07-proposed.json"));
        auto* apply = t.w.findChild<QPushButton*>("kappaAdviceApply");
        QVERIFY(apply);
        // 80 worst-case steps: a guaranteed kappa meets it on fig07 (60 are met only where sat acts).
        fd::KappaAdvicePanel* adv = t.w.parameterPanel()->kappaAdvice();
        adv->stepsBox()->setFocus();
        adv->stepsBox()->selectAll();
        QTest::keyClicks(adv->stepsBox(), "80");
        QTest::keyClick(adv->stepsBox(), Qt::Key_Return);
        QTRY_VERIFY_WITH_TIMEOUT(apply->isEnabled(), 60000);
        QTest::mouseClick(t.w.view()->viewport(), Qt::LeftButton, {}, QPoint(8, 8));  // empty canvas
        const double before = t.doc()->scenario().controller.kappa;
        QTest::mouseClick(apply, Qt::LeftButton);
        QVERIFY(t.doc()->scenario().controller.kappa != before);
        QVERIFY(t.waitForResult());
        QWidget* focus = QApplication::focusWidget();
        QVERIFY(focus);
        QVERIFY2(!qobject_cast<QAbstractSpinBox*>(focus) && !qobject_cast<QLineEdit*>(focus),
                 focus->metaObject()->className());
        QAction* play = t.w.findChild<fd::SimControls*>()->playAction();
        QVERIFY(play->isEnabled());
        QVERIFY(!play->isChecked());
        QTest::keyClick(focus, Qt::Key_Space);
        QVERIFY(play->isChecked());
        QTest::keyClick(focus, Qt::Key_Space);
        QVERIFY(!play->isChecked());
    }

    void theInputsPlotHasNoLogScale() {
        Window t;
        QVERIFY(t.open("fig07-proposed.json"));
        fd::PlotPanel* inputs = t.sim->inputsPlot();
        fd::SimPlot* plot = inputs->plot(fd::PlotKind::Inputs);
        QVERIFY(plot);
        QToolButton* log = inputs->logButton();
        QVERIFY(!log->isEnabled());  // its panes hold u_21 < 0 and u_22, u_23 around 0
        QTest::mouseClick(log, Qt::LeftButton);
        QVERIFY(!plot->logScale());
        for (int r = 0; r < 3; ++r)
            QCOMPARE(plot->axisRectAt(r)->axis(QCPAxis::atLeft)->scaleType(), QCPAxis::stLinear);
        // The others keep theirs.
        QVERIFY(t.sim->analysisPlots()->logButton()->isEnabled());
    }

    void anOddRotationStepSaysWhy() {
        Window t;
        QVERIFY(t.open("fig07-proposed.json"));
        QSpinBox* m = t.w.parameterPanel()->rotationBox();
        auto* note = t.w.findChild<QLabel*>("rotationNote");
        QVERIFY(note);
        m->setFocus(Qt::TabFocusReason);
        QTest::keyClick(m, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(m, "5");
        QTest::keyClick(m, Qt::Key_Return);
        QCOMPARE(t.doc()->scenario().controller.rotationDivisions, 4);
        QCOMPARE(m->value(), 4);
        QVERIFY(note->isVisibleTo(t.w.parameterPanel()));
        QVERIFY2(note->text().contains("even") && note->text().contains("kept \u03c0/4"), qPrintable(note->text()));
        QTest::keyClick(m, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(m, "6");
        QTest::keyClick(m, Qt::Key_Return);
        QCOMPARE(t.doc()->scenario().controller.rotationDivisions, 6);
        QVERIFY(!note->isVisibleTo(t.w.parameterPanel()));
    }

    void openRecentTellsFilesApartAndOpensThemThemselves() {
        const QString example = QFileInfo(FD_EXAMPLES_DIR "/fig07-proposed.json").absoluteFilePath();
        QSettings().setValue("recentFiles", QStringList{example, "/elsewhere/fig07-proposed.json"});
        Window t;
        QMenu* recent = t.w.files()->recentMenu();
        recent->popup(t.w.mapToGlobal(QPoint(40, 40)));
        QTRY_VERIFY(recent->isVisible());
        const QList<QAction*> items = recent->actions();
        QVERIFY(items.size() >= 2);
        QCOMPARE(items[0]->text(), "fig07-proposed.json \u2014 " + QDir::toNativeSeparators(QFileInfo(example).path()));
        QCOMPARE(items[1]->text(), QString("fig07-proposed.json \u2014 /elsewhere"));
        QTest::mouseClick(recent, Qt::LeftButton, {}, recent->actionGeometry(items[0]).center());
        QTRY_COMPARE(t.doc()->fileName(), example);  // the file itself, not a copy
        QSettings().remove("recentFiles");
    }
};

QTEST_MAIN(FirstUseTest)
#include "first_use_test.moc"
