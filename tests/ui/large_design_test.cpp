// The designer with large designs: the quick result ((C1), (C2) before the run) and the
// design drawn as one image while the run is shown past t = 0 (ui/playback/designbackdrop.h).

#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "canvas/robotitem.h"
#include "document.h"
#include "filecontroller.h"
#include "formation/generate.h"
#include "mainwindow.h"
#include "panels/checkspanel.h"
#include "playback/designbackdrop.h"
#include "sim/checks.h"
#include "sim/simcompute.h"
#include "sim/simmodel.h"
#include "simdocks.h"

#include <QElapsedTimer>
#include <QFile>
#include <QGraphicsItem>
#include <QLabel>
#include <QProgressBar>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

namespace {

formation::Scenario generated(int robots, int steps) {
    formation::GenerateOptions g;
    g.robots = robots;
    g.seed = 42;
    g.degree = 2;
    formation::Scenario sc = formation::generateScenario(g);
    sc.steps = steps;
    return sc;
}

struct Window {
    fd::MainWindow w{false};
    fd::SimDocks* sim = new fd::SimDocks(&w);
    Window() {
        w.files()->setQuiet(true);
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
    }
    QList<QGraphicsItem*> designItems() const {
        QList<QGraphicsItem*> out;
        for (QGraphicsItem* it : w.scene()->items())
            if (it->type() == fd::canvas::RobotType || it->type() == fd::canvas::TargetType ||
                it->type() == fd::canvas::EdgeType)
                out.push_back(it);
        return out;
    }
    bool waitForRun() {
        return QTest::qWaitFor([&] { return !sim->model()->isStale() && sim->model()->result(); }, 60000);
    }
};

}  // namespace

class LargeDesignTest : public QObject {
    Q_OBJECT
private slots:
    void quickResultShowsTheGraphChecksBeforeTheRun() {
        Window t;
        QSignalSpy quick(t.sim->model(), &fd::SimModel::quickResultChanged);
        const formation::Scenario sc = generated(300, 1000);  // 3e5 robot-steps >= kQuickResultWork
        QVERIFY(300.0 * 1000 >= fd::kQuickResultWork);
        t.w.document()->reset(sc);
        QVERIFY(quick.wait(30000));
        const fd::SimResultPtr q = t.sim->model()->quickResult();
        QVERIFY(q && q->simulating && !q->complete && !q->history);
        QCOMPARE(q->report.c1.holds, formation::checkC1(sc).holds);
        if (t.sim->model()->isStale()) {  // the run may already be done on a fast machine
            QCOMPARE(t.sim->checks()->state(fd::CheckId::C1),
                     q->report.c1.holds ? fd::CheckItem::State::Pass : fd::CheckItem::State::Fail);
            QCOMPARE(t.sim->checks()->text(fd::CheckId::Collisions), QString("being simulated…"));
            QCOMPARE(t.sim->checks()->state(fd::CheckId::Collisions), fd::CheckItem::State::Unknown);
        }
        QVERIFY(t.waitForRun());
        QVERIFY(!t.sim->model()->quickResult());  // the run's result replaces it
        QVERIFY(t.sim->checks()->text(fd::CheckId::Collisions) != QString("being simulated…"));
        // A small run sends none (no flicker of "being simulated").
        quick.clear();
        t.w.document()->reset(generated(20, 100));
        QVERIFY(t.waitForRun());
        QCOMPARE(quick.count(), 0);
    }

    void progressIsTheRunsFractionThenIndeterminateForTheBounds() {
        Window t;
        QProgressBar* bar = t.sim->checks()->findChild<QProgressBar*>();
        QVERIFY(bar);
        t.w.document()->reset(generated(1500, 150));
        bool fraction = false, indeterminate = false;
        QRegularExpression run(QStringLiteral("simulating: t = (\\d+) of (\\d+)"));
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < 120000 &&
               !(t.sim->model()->result() && t.sim->model()->result()->complete && !t.sim->model()->isStale())) {
            QTest::qWait(2);
            if (!bar->isVisible()) continue;
            QString status;
            for (QLabel* l : t.sim->checks()->findChildren<QLabel*>())
                if (l->text().startsWith(QStringLiteral("Computing"))) status = l->text();
            QVERIFY2(!status.contains(QStringLiteral("tail")), qPrintable(status));
            if (const auto m = run.match(status); m.hasMatch()) {
                fraction = true;
                QCOMPARE(bar->maximum(), 100);
                QCOMPARE(bar->value(), std::min(99, 100 * m.captured(1).toInt() / m.captured(2).toInt()));
            } else if (status.contains(QStringLiteral("the bounds"))) {
                indeterminate = true;
                QCOMPARE(bar->maximum(), 0);  // no made-up fraction while the series converge
            }
        }
        QVERIFY(fraction);
        QVERIFY(indeterminate);
    }

    void largeDesignIsOneImageWhileTheRunIsShown() {
        Window t;
        t.w.document()->reset(generated(800, 60));  // 800 robots, targets, ~1600 edges: > kMinItems
        QVERIFY(t.waitForRun());
        const QList<QGraphicsItem*> design = t.designItems();
        QVERIFY(design.size() > fd::DesignBackdrop::kMinItems);
        t.sim->model()->setTime(10);
        for (QGraphicsItem* it : design) QCOMPARE(it->opacity(), 0.0);  // drawn by the backdrop
        // A press on a robot gives the items back, dimmed, and the select tool picks the robot.
        t.w.setTool(0);
        fd::canvas::CanvasView* view = t.w.view();
        t.w.scene()->clearSelection();
        QGraphicsItem* robot = t.w.scene()->robotItem(400);
        view->centerOn(robot);
        QTest::qWait(50);
        const QPoint at = view->mapFromScene(robot->pos());
        QTest::mousePress(view->viewport(), Qt::LeftButton, Qt::NoModifier, at);
        for (QGraphicsItem* it : design) QCOMPARE(it->opacity(), 0.3);
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::NoModifier, at);
        QVERIFY(!t.w.scene()->selectedItems().isEmpty());
        // The next t draws them as one image again; t = 0 shows them plainly.
        t.sim->model()->setTime(11);
        for (QGraphicsItem* it : design) QCOMPARE(it->opacity(), 0.0);
        // An SVG export meanwhile is vectors: the items themselves, not the image.
        QTemporaryDir dir;
        const QString svg = dir.filePath("large.svg");
        QVERIFY(t.w.files()->exportCanvas(svg));
        QFile f(svg);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(!text.contains("<image"));
        QVERIFY(text.count("<path") > 800);  // the robots' bodies at least
        t.sim->model()->setTime(0);
        for (QGraphicsItem* it : design) QCOMPARE(it->opacity(), 1.0);
        // A small design is dimmed item by item.
        t.w.document()->reset(generated(30, 60));
        QVERIFY(t.waitForRun());
        t.sim->model()->setTime(5);
        for (QGraphicsItem* it : t.designItems()) QCOMPARE(it->opacity(), 0.3);
    }
};

QTEST_MAIN(LargeDesignTest)
#include "large_design_test.moc"
