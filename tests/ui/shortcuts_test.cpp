// Keyboard shortcuts of the whole designer window (with the simulation docks),
// sent as real key events: redo by Ctrl+Shift+Z and Ctrl+Y, no key bound
// twice, and window shortcuts that still work while a parameter field has focus.
#include "canvas/canvasview.h"
#include "document.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "panels/expressionfield.h"
#include "panels/parameterpanel.h"
#include "simdocks.h"
#include "window_fixture.h"

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMap>
#include <QMenu>
#include <QSet>
#include <QShortcut>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

using fd::MainWindow;

namespace {

using Window = fdtest::Window;

/// Every action reachable from the window, with the window's own and its menus' actions.
QList<QAction*> allActions(QWidget* w) {
    QList<QAction*> out = w->findChildren<QAction*>();
    for (QWidget* c : w->findChildren<QWidget*>())
        for (QAction* a : c->actions())
            if (!out.contains(a)) out << a;
    return out;
}

}  // namespace

class ShortcutsTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void ctrlShiftZAndCtrlYRedo() {
        Window t;
        t.doc()->addRobot({0.0, 0.0});
        t.doc()->addRobot({0.5, 0.0});
        QCOMPARE(t.doc()->scenario().robotCount(), 2);
        t.w.view()->setFocus();
        QTest::keyClick(&t.w, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(t.doc()->scenario().robotCount(), 1);
        QTest::keyClick(&t.w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(t.doc()->scenario().robotCount(), 2);
        QTest::keyClick(&t.w, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(t.doc()->scenario().robotCount(), 1);
        QTest::keyClick(&t.w, Qt::Key_Y, Qt::ControlModifier);
        QCOMPARE(t.doc()->scenario().robotCount(), 2);
    }

    void windowShortcutsWorkWhileAFieldHasFocus() {
        Window t;
        t.doc()->addRobot({0.0, 0.0});
        t.doc()->addRobot({0.5, 0.2});
        t.doc()->moveTargets({1}, {QPointF(-0.4, 0.3)});
        fd::ParameterPanel* panel = t.w.parameterPanel();
        QLineEdit* expr = panel->expressionField(0)->lineEdit();
        QTest::mouseClick(expr, Qt::LeftButton);
        QVERIFY(expr->hasFocus());
        // Ctrl+E (end of line for a line edit on X11) opens the export dialog of the window.
        bool dialogSeen = false;
        QTimer::singleShot(300, [&] {
            if (QWidget* d = QApplication::activeModalWidget()) {
                dialogSeen = d->windowTitle().contains("Export");
                d->close();
            }
        });
        QTest::keyClick(expr, Qt::Key_E, Qt::ControlModifier);
        QTRY_VERIFY_WITH_TIMEOUT(dialogSeen, 3000);
        QApplication::setActiveWindow(&t.w);  // back from the closed dialog
        QVERIFY(QTest::qWaitForWindowActive(&t.w));
        // Ctrl+Shift+F from inside a spin box: formation from current positions.
        QDoubleSpinBox* kappa = panel->spinBox(fd::Param::Kappa);
        kappa->setFocus(Qt::TabFocusReason);
        QTRY_VERIFY(QApplication::focusWidget() == kappa ||
                    QApplication::focusWidget() == kappa->findChild<QLineEdit*>());
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_F, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(t.doc()->scenario().formation[1].x, 0.5);
        // Ctrl+Z undoes the document when the field has nothing of its own to undo.
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(t.doc()->scenario().formation[1].x, -0.4);
        // Typing still types: Delete and Backspace edit the text, not the design.
        QTest::mouseClick(expr, Qt::LeftButton);
        expr->end(false);
        QTest::keyClick(expr, Qt::Key_Backspace);
        QCOMPARE(expr->text(), QString("0.0"));
        QCOMPARE(t.doc()->scenario().robotCount(), 2);
        // Ctrl+A selects the field's text.
        QTest::keyClick(expr, Qt::Key_A, Qt::ControlModifier);
        QCOMPARE(expr->selectedText(), QString("0.0"));
    }

    void noKeyIsBoundTwice() {
        Window t;
        QMap<QKeySequence, QString> owner;
        for (QAction* a : allActions(&t.w)) {
            for (const QKeySequence& k : a->shortcuts()) {
                if (k.isEmpty()) continue;
                const QString name = a->text().remove('&');
                QVERIFY2(
                    !owner.contains(k) || owner.value(k) == name,
                    qPrintable(QString("%1 is bound to \"%2\" and \"%3\"").arg(k.toString(), owner.value(k), name)));
                owner.insert(k, name);
            }
            // One action listing the same key twice is ambiguous too.
            QSet<QKeySequence> own;
            for (const QKeySequence& k : a->shortcuts()) {
                QVERIFY2(!own.contains(k), qPrintable(a->text() + " lists " + k.toString() + " twice"));
                own.insert(k);
            }
        }
        for (QShortcut* s : t.w.findChildren<QShortcut*>()) {
            QVERIFY2(!owner.contains(s->key()), qPrintable(s->key().toString() + " is also a QShortcut"));
            owner.insert(s->key(), "shortcut");
        }
        QVERIFY(owner.contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
    }
};

QTEST_MAIN(ShortcutsTest)
#include "shortcuts_test.moc"
