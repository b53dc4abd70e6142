// The designer as a new user meets it, driven by real mouse and key events:
// an edge into the leader is refused, the d_1(t) preview shows what the
// scenario holds, every target can be seen and grabbed, the desired positions
// move with the leader during play, the twin is drawn above the robots, and
// the small things (undo text of a delete, the Export entry, Help's shortcuts).
#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "canvas/robotitem.h"
#include "canvas/targetitem.h"
#include "document.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "panels/expressionfield.h"
#include "panels/parameterpanel.h"
#include "playback/simoverlay.h"
#include "playback/simoverlayitems.h"
#include "shortcutsdialog.h"
#include "sim/simmodel.h"
#include "simdocks.h"

#include "formation/scenario_io.h"

#include <QAction>
#include <QApplication>
#include <QContextMenuEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPainter>
#include <QScrollArea>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <qcustomplot.h>

using fd::MainWindow;
namespace cv = fd::canvas;

namespace {

struct Window {
    MainWindow w{false};
    fd::SimDocks* sim = new fd::SimDocks(&w);
    Window() {
        w.files()->setQuiet(true);
        w.resize(1300, 900);
        w.show();
        QApplication::setActiveWindow(&w);
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.view()->resetTransform();
        w.view()->scale(2.0, 2.0);
        w.view()->centerOn(-40, 0);
    }
    fd::Document* doc() { return w.document(); }
    QWidget* vp() { return w.view()->viewport(); }
    QPoint at(double x, double y) { return w.view()->mapFromScene(cv::toScene(x, y)); }
    void click(double x, double y) { QTest::mouseClick(vp(), Qt::LeftButton, {}, at(x, y)); }
    void drag(QPoint from, QPoint to) {
        QTest::mousePress(vp(), Qt::LeftButton, {}, from);
        for (int k = 1; k <= 6; ++k) QTest::mouseMove(vp(), from + (to - from) * k / 6);
        QTest::mouseRelease(vp(), Qt::LeftButton, {}, to);
    }
    bool waitForResult() {
        auto* m = sim->model();
        for (int k = 0; k < 600 && (m->isStale() || !m->result() || !m->result()->complete); ++k) QTest::qWait(50);
        return m->result() && m->result()->complete;
    }
    QImage render(QRectF sceneRect, int px) {
        QImage img(px, px, QImage::Format_ARGB32);
        img.fill(Qt::white);
        QPainter p(&img);
        w.scene()->render(&p, QRectF(0, 0, px, px), sceneRect);
        return img;
    }
};

QVector<double> values(QCPGraph* g) {
    QVector<double> v;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) v << it->value;
    return v;
}

}  // namespace

class DesignerTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void edgeIntoTheLeaderIsRefused() {
        Window t;
        t.w.setTool(1);
        t.click(0, 0);
        t.click(-0.5, 0.5);
        t.w.setTool(2);
        t.drag(t.at(-0.5, 0.5), t.at(0, 0));  // 2 -> 1: robot 1 would observe robot 2
        QVERIFY(t.doc()->scenario().edges.empty());
        const QString msg = t.w.statusBar()->currentMessage();
        QVERIFY2(msg.contains("leader") && msg.contains("d\u2081(t)"), qPrintable(msg));
        t.drag(t.at(0, 0), t.at(-0.5, 0.5));  // 1 -> 2 is fine
        QCOMPARE(t.doc()->scenario().edges.size(), std::size_t(1));
        // A file holding such an edge still opens, with a warning naming it.
        formation::Scenario s = formation::paperExample();
        s.edges.push_back({1, 0});
        QTemporaryDir dir;
        const QString path = dir.filePath("into-leader.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray::fromStdString(formation::toJson(s)));
        f.close();
        QVERIFY(t.w.openFile(path));
        QCOMPARE(t.doc()->scenario().edges.size(), s.edges.size());
        QVERIFY2(t.w.statusBar()->currentMessage().contains("edges[5]: edge 2 -> 1 into the leader"),
                 qPrintable(t.w.statusBar()->currentMessage()));
    }

    void previewShowsWhatTheScenarioHolds() {
        Window t;
        fd::ParameterPanel* panel = t.w.parameterPanel();
        QLineEdit* edit = panel->expressionField(0)->lineEdit();
        QCPGraph* held = panel->previewPlot()->graph(0);
        QCPGraph* typed = panel->previewPlot()->graph(2);
        QCOMPARE(QString::fromStdString(t.doc()->scenario().leaderVelocity.x), QString("0.02"));
        QTest::mouseClick(edit, Qt::LeftButton);
        edit->selectAll();
        QTest::keyClick(edit, Qt::Key_1);  // valid, not applied: dashed
        QCOMPARE(values(typed).value(0), 1.0);
        QCOMPARE(values(held).value(0), 0.02);
        QTest::keyClicks(edit, "/0");  // invalid: nothing but the scenario's curve
        QVERIFY(!panel->expressionField(0)->isValid());
        QVERIFY(values(typed).isEmpty());
        for (double v : values(held)) QCOMPARE(v, 0.02);
        QCOMPARE(QString::fromStdString(t.doc()->scenario().leaderVelocity.x), QString("0.02"));
    }

    void newTargetIsVisibleAndGrabbable() {
        Window t;
        t.w.setTool(1);
        t.click(0, 0);
        t.click(-0.5, 0.5);
        cv::TargetItem* target = t.w.scene()->targetItem(1);
        cv::RobotItem* robot = t.w.scene()->robotItem(1);
        QVERIFY(target->isCovered());
        QVERIFY(target->zValue() > robot->zValue());  // drawn on top of its robot
        // The body is still the robot's, the ring is the target's.
        const QPointF centre = cv::toScene(-0.5, 0.5);
        const QPoint ring = t.w.view()->mapFromScene(centre + QPointF(cv::TargetItem::kRingRadius, 0));
        QCOMPARE(t.w.view()->itemAt(t.at(-0.5, 0.5)), static_cast<QGraphicsItem*>(robot));
        QCOMPARE(t.w.view()->itemAt(ring), static_cast<QGraphicsItem*>(target));
        // The ring is drawn: a render with and without the target differs there.
        const QRectF area(centre - QPointF(25, 25), QSizeF(50, 50));
        const QImage with = t.render(area, 100);
        target->setVisible(false);
        const QImage without = t.render(area, 100);
        target->setVisible(true);
        QVERIFY(with != without);
        t.w.setTool(0);
        t.drag(ring, ring + QPoint(40, 0));
        QCOMPARE(t.doc()->scenario().robots[1].x, -0.5);  // the robot stayed
        QVERIFY(t.doc()->scenario().formation[1].x > -0.5 + 0.1);
        QVERIFY(!target->isCovered());
        // Formation from current positions covers every target again: all rings.
        QTest::keyClick(&t.w, Qt::Key_F, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(t.doc()->scenario().formation[1].x, -0.5);
        QVERIFY(target->isCovered());
    }

    void desiredPositionsMoveWithTheLeaderAndTheTwinIsOnTop() {
        Window t;
        formation::Scenario s = formation::paperExample();
        s.steps = 60;
        t.doc()->reset(s);
        QVERIFY(t.waitForResult());
        fd::SimModel* m = t.sim->model();
        const int tt = 40;
        m->setTime(tt);
        QApplication::processEvents();
        const formation::History& h = *m->result()->history;
        // Robot 4's desired position x_1(t) + r_41 is a dashed green ring of radius 16 there.
        const formation::Vec2 d = h.position(tt, 0) + (s.formation[3] - s.formation[0]);
        const QPointF c = cv::toScene(d);
        const QImage img = t.render(QRectF(c - QPointF(20, 20), QSizeF(40, 40)), 80);  // 2 px per unit
        int green = 0;
        for (int k = 0; k < 64; ++k) {
            const double a = k * 2 * M_PI / 64;
            bool hit = false;
            for (double rad : {30.5, 31.5, 32.0, 32.5, 33.5}) {
                const QColor px =
                    img.pixelColor(QPoint(40 + qRound(rad * std::cos(a)), 40 + qRound(rad * std::sin(a))));
                hit |= px.green() > px.red() + 30 && px.green() > px.blue() + 20;
            }
            green += hit;
        }
        QVERIFY2(green >= 8, qPrintable(QString("%1 green samples on the ring").arg(green)));
        // The twin over robot 2 shows: turning it on changes the pixels of the robot's body.
        const QPointF r2 = cv::toScene(h.twinPosition(tt, 1));
        const QRectF body(r2 - QPointF(6, 6), QSizeF(12, 12));
        const QImage off = t.render(body, 48);
        t.sim->overlay()->setShowTwin(true);
        const QImage on = t.render(body, 48);
        QVERIFY(on != off);
    }

    void rotationStepIsOneUndoStepAndRefusesOddValues() {
        Window t;
        QSpinBox* m = t.w.parameterPanel()->rotationBox();
        QCOMPARE(m->value(), 4);
        QVERIFY(!m->toolTip().isEmpty());
        const int before = t.doc()->undoStack()->count();
        m->setFocus();
        m->selectAll();
        QTest::keyClicks(m, "8");
        QTest::keyClick(m, Qt::Key_Return);
        QCOMPARE(t.doc()->scenario().controller.rotationDivisions, 8);
        QCOMPARE(t.doc()->undoStack()->count(), before + 1);
        m->selectAll();
        QTest::keyClicks(m, "5");  // odd: refused, the box shows what the scenario holds
        QTest::keyClick(m, Qt::Key_Return);
        QCOMPARE(t.doc()->scenario().controller.rotationDivisions, 8);
        QCOMPARE(m->value(), 8);
        QCOMPARE(t.doc()->undoStack()->count(), before + 1);
        t.doc()->undoStack()->undo();
        QCOMPARE(t.doc()->scenario().controller.rotationDivisions, 4);
        QCOMPARE(m->value(), 4);
    }

    void parametersNeedNoScrollingAt1600x1000() {
        Window t;
        t.w.resize(1600, 1000);
        QApplication::processEvents();
        QTest::qWait(50);
        fd::ParameterPanel* panel = t.w.parameterPanel();
        auto* scroll = qobject_cast<QScrollArea*>(panel->parentWidget()->parentWidget());
        QVERIFY(scroll);
        for (QWidget* field :
             {static_cast<QWidget*>(panel->spinBox(fd::Param::VBar)),
              static_cast<QWidget*>(panel->spinBox(fd::Param::Step)), static_cast<QWidget*>(panel->avoidanceBox()),
              static_cast<QWidget*>(panel->horizonBox()), static_cast<QWidget*>(panel->rotationBox())}) {
            const QRect r(field->mapTo(scroll->viewport(), QPoint(0, 0)), field->size());
            QVERIFY2(field->isVisible() && scroll->viewport()->rect().contains(r),
                     qPrintable(QString("%1 at y = %2, viewport height %3")
                                    .arg(field->toolTip().left(20))
                                    .arg(r.bottom())
                                    .arg(scroll->viewport()->height())));
        }
    }

    void followWhilePlayingAndFitIncludesTheTrajectory() {
        Window t;
        formation::Scenario s = formation::paperExample();
        s.steps = 200;
        t.doc()->reset(s);
        QVERIFY(t.waitForResult());
        t.w.view()->resetTransform();
        t.w.view()->scale(4.0, 4.0);
        t.w.view()->centerOn(0, 0);
        auto* m = t.sim->model();
        QVERIFY(t.sim->followAction()->isChecked());
        m->setSpeed(50.0);
        m->play();
        QTRY_VERIFY_WITH_TIMEOUT(m->time() >= 150 || !m->isPlaying(), 20000);
        m->pause();
        const QRectF visible = t.w.view()->mapToScene(t.w.view()->viewport()->rect()).boundingRect();
        for (int i = 0; i < s.robotCount(); ++i)
            QVERIFY2(visible.contains(t.sim->overlay()->robotScenePos(i)), qPrintable(QString("robot %1").arg(i + 1)));
        // Fit (key F) frames the design and the whole trajectory.
        m->setTime(0);
        t.w.view()->resetTransform();
        t.w.view()->scale(8.0, 8.0);
        t.w.view()->setFocus();
        QTest::keyClick(t.vp(), Qt::Key_F);
        const QRectF fitted = t.w.view()->mapToScene(t.w.view()->viewport()->rect()).boundingRect();
        const formation::History& h = *m->result()->history;
        for (int i = 0; i < s.robotCount(); ++i)
            QVERIFY2(fitted.contains(cv::toScene(h.position(h.steps(), i))),
                     qPrintable(QString("robot %1").arg(i + 1)));
    }

    void contextMenusOnRobotsEdgesAndCanvas() {
        Window t;
        t.doc()->reset(formation::paperExample());
        t.w.view()->resetTransform();
        t.w.view()->scale(2.0, 2.0);
        t.w.view()->centerOn(-40, 0);
        auto menuAt = [&](QPoint at) {
            QContextMenuEvent ev(QContextMenuEvent::Mouse, at, t.vp()->mapToGlobal(at));
            QApplication::sendEvent(t.vp(), &ev);
            return qobject_cast<QMenu*>(QApplication::activePopupWidget());
        };
        auto trigger = [](QMenu* menu, const QString& start) {
            for (QAction* a : menu->actions())
                if (a->text().remove('&').startsWith(start)) {
                    a->trigger();
                    menu->close();
                    return true;
                }
            menu->close();
            return false;
        };
        const auto& s0 = formation::paperExample();
        QMenu* robot = menuAt(t.at(s0.robots[3].x, s0.robots[3].y));
        QVERIFY(robot);
        QVERIFY(trigger(robot, "Set robot 4 as leader"));
        QCOMPARE(t.doc()->scenario().robots[0].x, s0.robots[3].x);
        QCOMPARE(t.doc()->scenario().robots[3].x, s0.robots[0].x);
        for (const auto& e : t.doc()->scenario().edges) QVERIFY(e.to != 0);  // none into the new leader
        t.doc()->undoStack()->undo();
        QCOMPARE(t.doc()->scenario().edges, s0.edges);
        // Connect from robot 4, then a click on robot 3: edge 4 -> 3.
        QVERIFY(trigger(menuAt(t.at(s0.robots[3].x, s0.robots[3].y)), "Connect from robot 4"));
        QTest::mouseClick(t.vp(), Qt::LeftButton, {}, t.at(s0.robots[2].x, s0.robots[2].y));
        QVERIFY((t.doc()->scenario().edges.back() == formation::Edge{3, 2}));
        // An edge: reverse 2 -> 4 (edge index 2) into 4 -> 2.
        const QPointF mid =
            (cv::toScene(s0.robots[1].x, s0.robots[1].y) + cv::toScene(s0.robots[3].x, s0.robots[3].y)) / 2;
        QMenu* edge = menuAt(t.w.view()->mapFromScene(mid));
        QVERIFY(edge);
        QVERIFY(trigger(edge, "Reverse to 4 \u2192 2"));
        bool reversed = false;
        for (const auto& e : t.doc()->scenario().edges) reversed |= e == formation::Edge{3, 1};
        QVERIFY(reversed);
        // The empty canvas: add a robot there.
        const int n = t.doc()->scenario().robotCount();
        QVERIFY(trigger(menuAt(t.at(0.6, 0.6)), "Add robot here"));
        QCOMPARE(t.doc()->scenario().robotCount(), n + 1);
        QCOMPARE(t.doc()->scenario().robots.back().x, 0.6);
    }

    void canvasExportFramesEverythingAsVectors() {
        Window t;
        QVERIFY(t.w.openFile(QString(FD_EXAMPLES_DIR) + "/fig07-proposed.json"));
        QVERIFY(t.waitForResult());
        t.sim->model()->setTime(t.sim->model()->steps());
        QApplication::processEvents();
        // The frame holds the design, the trails and the desired leader path.
        const QRectF frame = t.w.files()->exportRect();
        QVERIFY(frame.contains(t.w.scene()->designRect()));
        QVERIFY(frame.contains(fd::trajectoryBounds(*t.sim->model()->result(), 0.0)));
        QTemporaryDir dir;
        const QString shots = qEnvironmentVariable("FD_SHOTS_DIR");  // keep the files to look at them
        for (const char* name : {"fig07.png", "fig07.svg", "fig07.pdf"}) {
            const QString path = (shots.isEmpty() ? dir.path() : shots) + "/" + name;
            QElapsedTimer clock;
            clock.start();
            QVERIFY2(t.w.files()->exportCanvas(path), name);
            qInfo("%s: %lld ms, %lld bytes", name, static_cast<long long>(clock.elapsed()),
                  static_cast<long long>(QFileInfo(path).size()));
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray bytes = f.readAll();
            if (QByteArray(name).endsWith("svg")) {
                QVERIFY2(!bytes.contains("<image"), "the SVG embeds bitmaps");
                QVERIFY(bytes.count("<path") >= 10);
            }
            if (QByteArray(name).endsWith("pdf")) {
                QVERIFY2(!bytes.contains("/Subtype /Image"), "the PDF embeds bitmaps");
                QVERIFY2(bytes.size() < 300000, qPrintable(QString::number(bytes.size())));
            }
        }
        // The on-screen caches are back after an export.
        QCOMPARE(t.w.scene()->robotItem(1)->cacheMode(), QGraphicsItem::DeviceCoordinateCache);
    }

    void deleteUndoTextNamesTheRobots() {
        Window t;
        t.doc()->reset(formation::paperExample());
        t.w.setTool(0);
        t.w.scene()->clearSelection();
        t.w.scene()->robotItem(1)->setSelected(true);
        t.w.scene()->robotItem(3)->setSelected(true);
        t.w.view()->setFocus();
        QTest::keyClick(t.vp(), Qt::Key_Delete);
        QCOMPARE(t.doc()->scenario().robotCount(), 3);
        QCOMPARE(t.doc()->undoStack()->undoText(), QString("Delete robots 2, 4"));
        t.doc()->undoStack()->undo();
        t.w.scene()->robotItem(4)->setSelected(true);
        QTest::keyClick(t.vp(), Qt::Key_Delete);
        QCOMPARE(t.doc()->undoStack()->undoText(), QString("Delete robot 5"));
    }

    void exportIsOneEntryAndHelpListsShortcuts() {
        Window t;
        QMenu* file = nullptr;
        QMenu* help = nullptr;
        for (QAction* a : t.w.menuBar()->actions()) {
            if (a->text() == "&File") file = a->menu();
            if (a->text() == "&Help") help = a->menu();
        }
        QVERIFY(file && help);
        QAction* exportEntry = nullptr;
        for (QAction* a : file->actions())
            if (a->text().contains("Export")) exportEntry = a;
        QVERIFY(exportEntry);
        QVERIFY2(!exportEntry->menu(), "Export Canvas is a submenu");
        QCOMPARE(exportEntry->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_E));
        QAction* keys = nullptr;
        for (QAction* a : help->actions())
            if (a->text().contains("Shortcuts")) keys = a;
        QVERIFY(keys);
        keys->trigger();
        auto* dialog = t.w.findChild<fd::ShortcutsDialog*>();
        QVERIFY(dialog && dialog->isVisible());
        QStringList rows;
        for (int r = 0; r < dialog->table()->rowCount(); ++r)
            rows << dialog->table()->item(r, 0)->text() + " = " + dialog->table()->item(r, 1)->text();
        const QString all = rows.join("\n");
        QVERIFY2(all.contains("Redo = Ctrl+Shift+Z or Ctrl+Y"), qPrintable(all));
        QVERIFY2(all.contains("Export Canvas = Ctrl+E"), qPrintable(all));
        QVERIFY2(all.contains("Play"), qPrintable(all));
        dialog->close();
    }
};

QTEST_MAIN(DesignerTest)
#include "designer_test.moc"
