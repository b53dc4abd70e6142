// The designer driven with real mouse events on the canvas viewport: click
// to add robots, drag to connect, drag to move (one undo step), parameters,
// and the README walk-through (paper scenario from an empty document, save,
// reopen, undo back to empty).
#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "canvas/edgeitem.h"
#include "canvas/formationscene.h"
#include "canvas/robotitem.h"
#include "document.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "panels/expressionfield.h"
#include "panels/parameterpanel.h"

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QImage>
#include <QLineEdit>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using fd::Document;
using fd::MainWindow;
namespace cv = fd::canvas;

namespace {

struct Window {
    MainWindow w{false};
    Window() {
        w.files()->setQuiet(true);
        w.resize(1300, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // A known view: 2 px per cm, origin at the centre.
        w.view()->resetTransform();
        w.view()->scale(2.0, 2.0);
        w.view()->centerOn(-40, 0);
    }
    Document* doc() { return w.document(); }
    QWidget* vp() { return w.view()->viewport(); }
    QPoint at(double x, double y) { return w.view()->mapFromScene(cv::toScene(x, y)); }
    void click(double x, double y) { QTest::mouseClick(vp(), Qt::LeftButton, {}, at(x, y)); }
    void drag(QPoint from, QPoint to, Qt::KeyboardModifiers mods = {}) {
        QTest::mousePress(vp(), Qt::LeftButton, mods, from);
        const int steps = 6;
        for (int k = 1; k <= steps; ++k) QTest::mouseMove(vp(), from + (to - from) * k / steps);
        QTest::mouseRelease(vp(), Qt::LeftButton, mods, to);
    }
    void drag(double x0, double y0, double x1, double y1) { drag(at(x0, y0), at(x1, y1)); }
};

// The paper's Fig. 7 example (formation::paperExample() without headings).
const double kV[5][2] = {{0, 0}, {-0.4, 0.3}, {-0.4, -0.3}, {-0.8, 0.6}, {-0.8, -0.6}};
const double kStart[5][2] = {{0, 0}, {-0.3, 0.9}, {0.4, -0.5}, {-1.2, -0.2}, {-0.6, -1.1}};
const int kEdges[5][2] = {{1, 2}, {1, 3}, {2, 4}, {5, 4}, {3, 5}};

}  // namespace

class CanvasTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void theScaleBarSaysMetresFromOneMetreUp() {
        Window t;
        QCOMPARE(t.w.view()->scaleBarText(), QString("20 cm grid"));  // 2 px per cm
        for (int k = 0; k < 30 && t.w.view()->gridStepMetres() < 1.0; ++k)
            QTest::keyClick(t.w.view(), Qt::Key_Minus, Qt::ControlModifier);  // zoom out, as a user would
        QVERIFY(t.w.view()->gridStepMetres() >= 1.0);
        const QString label = t.w.view()->scaleBarText();
        QVERIFY2(label.endsWith(" m grid") && !label.contains("cm"), qPrintable(label));
        QCOMPARE(label, QString::number(t.w.view()->gridStepMetres(), 'g', 4) + " m grid");
    }

    void clickAddsRobots() {
        Window t;
        t.w.setTool(1);
        t.click(0.0, 0.0);
        t.click(-0.4, 0.3);
        t.click(0.52, -0.31);  // snaps to the 5 cm grid
        const auto& s = t.doc()->scenario();
        QCOMPARE(s.robotCount(), 3);
        QCOMPARE(s.robots[1].x, -0.4);
        QCOMPARE(s.robots[1].y, 0.3);
        QCOMPARE(s.robots[2].x, 0.5);
        QCOMPARE(s.robots[2].y, -0.3);
        QCOMPARE(s.formation[2].x, 0.5);  // the ghost starts where the robot is
        QCOMPARE(t.doc()->undoStack()->count(), 3);
        t.click(-0.4, 0.3);  // on a robot: nothing added
        QCOMPARE(s.robotCount(), 3);
        QVERIFY(t.w.isWindowModified());
    }

    void dragConnectsAndRefusals() {
        Window t;
        t.w.setTool(1);
        t.click(0, 0);
        t.click(-0.5, 0.5);
        t.w.setTool(2);
        t.drag(0, 0, -0.5, 0.5);
        QCOMPARE(t.doc()->scenario().edges.size(), std::size_t(1));
        QVERIFY(t.doc()->scenario().edges[0] == (formation::Edge{0, 1}));
        t.drag(0, 0, -0.5, 0.5);  // duplicate
        QCOMPARE(t.doc()->scenario().edges.size(), std::size_t(1));
        QVERIFY2(t.w.statusBar()->currentMessage().contains("already exists"),
                 qPrintable(t.w.statusBar()->currentMessage()));
        t.drag(t.at(0, 0), t.at(0, 0) + QPoint(3, 2));  // back onto itself: self-loop
        QVERIFY(t.w.statusBar()->currentMessage().contains("self-loop"));
        t.drag(0, 0, 1.0, 1.0);  // released on empty space
        QCOMPARE(t.doc()->scenario().edges.size(), std::size_t(1));
        // Edges are selectable by clicking on the arrowhead, and Delete removes them.
        t.w.setTool(0);
        const auto& e = t.w.scene()->edgeItems();
        QCOMPARE(e.size(), std::size_t(1));
        // A point inside the arrowhead wing but outside the shaft's stroke.
        const QPointF from = cv::toScene(0, 0), to = cv::toScene(-0.5, 0.5);
        const QPointF u = (to - from) / std::hypot(to.x() - from.x(), to.y() - from.y());
        const QPointF n(-u.y(), u.x());
        const QPointF wing = to - u * (cv::kRobotRadius + 3) - u * 9.5 + n * 4.2;
        QVERIFY(e[0]->shape().contains(e[0]->mapFromScene(wing)));
        QVERIFY(!e[0]->shape().contains(e[0]->mapFromScene((from + to) / 2 + n * 4.2)));
        QTest::mouseClick(t.vp(), Qt::LeftButton, {}, t.w.view()->mapFromScene(cv::toScene(-0.25, 0.25)));
        QCOMPARE(t.w.scene()->selectedEdges(), QList<int>{0});
        QTest::keyClick(t.vp(), Qt::Key_Delete);
        QVERIFY(t.doc()->scenario().edges.empty());
    }

    void dragMovesAsOneUndoStep() {
        Window t;
        t.w.setTool(1);
        t.click(0, 0);
        t.click(-0.4, 0.3);
        const formation::Scenario before = t.doc()->scenario();
        const int count = t.doc()->undoStack()->count();
        t.w.setTool(0);
        t.drag(-0.4, 0.3, -0.3, 0.9);
        const auto& s = t.doc()->scenario();
        QCOMPARE(s.robots[1].x, -0.3);
        QCOMPARE(s.robots[1].y, 0.9);
        QCOMPARE(s.formation[1].x, -0.4);  // the target stays
        QCOMPARE(t.doc()->undoStack()->count(), count + 1);
        t.doc()->undoStack()->undo();
        QVERIFY(t.doc()->scenario() == before);
        t.doc()->undoStack()->redo();
        QCOMPARE(t.doc()->scenario().robots[1].y, 0.9);
        // Dragging the dashed target changes p_2 relative to the leader.
        t.drag(-0.4, 0.3, -0.5, 0.4);
        QCOMPARE(t.doc()->scenario().formation[1].x, -0.5);
        QCOMPARE(t.doc()->scenario().formation[1].y, 0.4);
        QCOMPARE(t.doc()->undoStack()->count(), count + 2);
        // Rubber band selects both robots; Delete removes them in one step.
        t.drag(t.at(0.6, 1.3), t.at(-0.6, -0.3));
        QCOMPARE(t.w.scene()->selectedRobots().size(), 2);
        QTest::keyClick(t.vp(), Qt::Key_Delete);
        QCOMPARE(t.doc()->scenario().robotCount(), 0);
        t.doc()->undoStack()->undo();
        QCOMPARE(t.doc()->scenario().robotCount(), 2);
    }

    void ctrlWheelRotates() {
        Window t;
        t.w.setTool(1);
        t.click(0, 0);
        const QPoint p = t.at(0, 0);
        QWheelEvent we(p, t.vp()->mapToGlobal(p), {}, QPoint(0, 120), Qt::NoButton, Qt::ControlModifier,
                       Qt::NoScrollPhase, false);
        QApplication::sendEvent(t.vp(), &we);
        QVERIFY(std::abs(t.doc()->scenario().robots[0].theta - 5.0 * M_PI / 180.0) < 1e-12);
        QCOMPARE(t.doc()->undoStack()->count(), 2);

        // Select the robot, then drag its round handle to point the nose straight up (+y).
        t.w.setTool(0);
        t.click(0, 0);
        QVERIFY(t.w.scene()->robotItem(0)->isSelected());
        const QPointF handle = t.w.scene()->robotItem(0)->mapToScene(QPointF(cv::RotateHandle::kDistance, 0));
        t.drag(t.w.view()->mapFromScene(handle), t.at(0, 0.5));
        QVERIFY(std::abs(t.doc()->scenario().robots[0].theta - M_PI / 2) < 1e-9);
        QCOMPARE(t.doc()->scenario().robots[0].x, 0.0);  // rotated, not moved
        QCOMPARE(t.doc()->undoStack()->count(), 3);  // the whole drag is one step
    }

    void parameterEditsAreUndoable() {
        Window t;
        fd::ParameterPanel* panel = t.w.parameterPanel();
        QDoubleSpinBox* kappa = panel->spinBox(fd::Param::Kappa);
        QVERIFY(!t.doc()->isModified());
        kappa->setValue(0.08);
        QCOMPARE(t.doc()->scenario().controller.kappa, 0.08);
        QVERIFY(t.doc()->isModified());
        QVERIFY(t.w.isWindowModified());
        t.doc()->undoStack()->undo();
        QCOMPARE(t.doc()->scenario().controller.kappa, 0.05);
        QCOMPARE(kappa->value(), 0.05);  // the panel mirrors the document
        QVERIFY(!t.doc()->isModified());

        // An invalid expression: red field, inline error, document keeps the last valid value.
        QLineEdit* ex = panel->expressionField(0)->lineEdit();
        ex->setFocus();
        ex->selectAll();
        QTest::keyClicks(ex, "0.02*(t");
        QVERIFY(!panel->expressionField(0)->isValid());
        QVERIFY(!panel->expressionField(0)->error().isEmpty());
        QTest::keyClick(ex, Qt::Key_Return);
        QCOMPARE(t.doc()->scenario().leaderVelocity.x, std::string("0.02"));
        QTest::keyClick(ex, Qt::Key_Backspace);
        QTest::keyClicks(ex, "+0.01)");
        QVERIFY(panel->expressionField(0)->isValid());
        QTest::keyClick(ex, Qt::Key_Return);
        QCOMPARE(t.doc()->scenario().leaderVelocity.x, std::string("0.02*(+0.01)"));
    }

    void exportsPngSvgPdf() {
        Window t;
        t.doc()->reset(formation::paperExample());
        QTemporaryDir dir;
        for (const char* name : {"canvas.png", "canvas.svg", "canvas.pdf"}) {
            const QString path = dir.filePath(name);
            QVERIFY2(t.w.files()->exportCanvas(path), name);
            QVERIFY2(QFileInfo(path).size() > 1000, name);
        }
        QImage img(dir.filePath("canvas.png"));
        QVERIFY(img.width() > 300 && img.height() > 300);
        QVERIFY(!t.w.files()->exportCanvas("/nonexistent-dir/x.png"));
    }

    void dockLayoutIsRestored() {
        {
            MainWindow w(true);
            w.files()->setQuiet(true);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            auto* undo = w.findChild<QDockWidget*>("undoHistoryDock");
            QVERIFY(undo && undo->isVisible());
            undo->hide();
            QVERIFY(w.close());
        }
        MainWindow w(true);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(!w.findChild<QDockWidget*>("undoHistoryDock")->isVisible());
        w.findChild<QDockWidget*>("undoHistoryDock")->show();
        w.files()->setQuiet(true);
        QVERIFY(w.close());
    }

    // The README walk-through: from an empty document to the paper's 5-robot
    // scenario with the mouse, save, reopen, undo everything.
    void designPaperScenarioSaveReopenUndo() {
        Window t;
        t.w.setTool(1);
        for (const auto& p : kV) t.click(p[0], p[1]);
        t.w.setTool(0);
        for (int i = 1; i < 5; ++i) t.drag(kV[i][0], kV[i][1], kStart[i][0], kStart[i][1]);
        t.w.setTool(2);
        for (const auto& e : kEdges)
            t.drag(kStart[e[0] - 1][0], kStart[e[0] - 1][1], kStart[e[1] - 1][0], kStart[e[1] - 1][1]);
        formation::Scenario expected = formation::paperExample();
        const auto& s = t.doc()->scenario();
        for (auto& r : expected.robots) r.theta = 0.0;
        expected.name = s.name;
        QVERIFY(s.robots == expected.robots);
        QVERIFY(s.formation == expected.formation);
        QVERIFY(s.edges == expected.edges);
        QVERIFY(s == expected);
        QCOMPARE(t.doc()->undoStack()->count(), 14);

        // FD_SCREENSHOT_DIR=docs/screenshots regenerates the README's pictures.
        const QString shots = qEnvironmentVariable("FD_SCREENSHOT_DIR");
        if (!shots.isEmpty()) {
            t.w.resize(1440, 900);
            QTest::qWait(50);
            t.w.view()->fitDesign();
            t.w.setTool(0);
            t.w.scene()->robotItem(1)->setSelected(true);
            QVERIFY(t.w.grab().save(shots + "/designer-walkthrough.png"));
            QVERIFY(t.w.files()->exportCanvas(shots + "/canvas-paper.png"));
        }

        QTemporaryDir dir;
        const QString path = dir.filePath("paper.json");
        QVERIFY(t.w.files()->saveTo(path));
        QVERIFY(!t.w.isWindowModified());
        Window second;
        QVERIFY(second.w.openFile(path));
        QVERIFY(second.doc()->scenario() == s);

        while (t.doc()->undoStack()->canUndo()) t.doc()->undoStack()->undo();
        QVERIFY(t.doc()->scenario() == fd::emptyScenario());
        QVERIFY(!t.w.scene()->robotItem(0) && !t.w.scene()->targetItem(0) && t.w.scene()->edgeItems().empty());
        QVERIFY(t.w.isWindowModified());
        while (t.doc()->undoStack()->canRedo()) t.doc()->undoStack()->redo();
        QVERIFY(t.doc()->scenario() == second.doc()->scenario());
        QVERIFY(!t.w.isWindowModified());

        // A bad file keeps what is open.
        QVERIFY(!second.w.openFile(dir.filePath("nothing-here.json")));
        QVERIFY(second.w.files()->lastError().contains("nothing-here.json"));
        QVERIFY(second.doc()->scenario() == s);
    }
};

QTEST_MAIN(CanvasTest)
#include "canvas_test.moc"
