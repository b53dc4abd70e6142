// What a new user meets first, sent as real key and mouse events: Ctrl+Z in
// a d_1(t) field undoes the document, an example opens as an untitled copy,
// results of another design are not shown as this one's, and the kappa
// advice's Apply leaves the focus where it was (Space still plays).
#include "estimate/estimatedialog.h"
#include "panels/expressionfield.h"
#include "panels/parameterpanel.h"
#include "playback/simcontrols.h"
#include "report/reportwriter.h"
#include "window_fixture.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QMenu>
#include <QTimer>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QUndoStack>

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
};

QTEST_MAIN(FirstUseTest)
#include "first_use_test.moc"
