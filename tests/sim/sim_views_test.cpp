// Plots, overlay, controls and exports of the simulation.
#include "panels/checkspanel.h"
#include "playback/simcontrols.h"
#include "playback/simexport.h"
#include "playback/simoverlay.h"
#include "plots/plotpanel.h"

#include "canvas/canvas.h"
#include "mainwindow.h"
#include "simdocks.h"

#include "formation/commands.h"
#include "formation/generate.h"
#include "formation/history.h"
#include "formation/robot_model.h"
#include "formation/scenario_io.h"

#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

#include <sstream>

using namespace fd;

namespace {

formation::History coreHistory(const formation::Scenario& sc) {
    formation::History h;
    formation::simulate(sc, {}, {&h});
    return h;
}

bool computeAndWait(SimModel& m, const formation::Scenario& sc) {
    QSignalSpy spy(m.worker(), &SimWorker::finished);  // the final result
    m.setScenario(sc);
    return spy.wait(60000) && m.result() && m.result()->complete;
}

QVector<double> values(QCPGraph* g) {
    QVector<double> v;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) v << it->value;
    return v;
}

}  // namespace

class SimViewsTest : public QObject {
    Q_OBJECT
private slots:
    void plotDataEqualsCoreSeries() {
        SimModel m;
        PlotPanel panel(&m, {SimPlot::Kind::Inputs, SimPlot::Kind::TwinDeviation, SimPlot::Kind::FormationError,
                             SimPlot::Kind::MinDistance});
        const formation::Scenario sc = formation::paperExample();
        QVERIFY(computeAndWait(m, sc));
        const formation::History ref = coreHistory(sc);
        SimPlot* inputs = panel.plot(SimPlot::Kind::Inputs);
        QCOMPARE(inputs->robot(), 1);  // robot 2, as in Fig. 8
        for (int c = 1; c <= 3; ++c) {
            QCPGraph* g = inputs->graphNamed(QStringLiteral("u_2%1").arg(c));
            QVERIFY(g);
            const QVector<double> v = values(g);
            QCOMPARE(v.size(), sc.steps + 1);
            for (int t = 0; t < sc.steps; ++t) {
                const formation::Input u = ref.input(t, 1);
                // u_i2 is shown in multiples of the rotation step pi/m (here pi/4).
                QCOMPARE(v[t], c == 1 ? u.u1 : c == 2 ? u.u2 / (formation::kPi / 4) : double(u.u3));
                if (c == 2) QVERIFY(v[t] == 0.0 || v[t] == 1.0);
            }
        }
        {  // m = 8: u_i2 in multiples of pi/8, whole numbers 0..3
            SimModel m8;
            PlotPanel panel8(&m8, {SimPlot::Kind::Inputs});
            formation::Scenario sc8 = sc;
            sc8.controller.rotationDivisions = 8;
            QVERIFY(computeAndWait(m8, sc8));
            const formation::History ref8 = coreHistory(sc8);
            const QVector<double> v = values(panel8.plot(SimPlot::Kind::Inputs)->graphNamed("u_22"));
            for (int t = 0; t < sc8.steps; ++t) {
                QVERIFY(std::abs(v[t] * (formation::kPi / 8) - ref8.input(t, 1).u2) < 1e-12);
                QVERIFY(std::abs(v[t] - std::round(v[t])) < 1e-12 && v[t] >= 0 && v[t] <= 3);
            }
        }
        panel.setRobot(3);
        QVERIFY(inputs->graphNamed("u_41"));
        QCOMPARE(values(inputs->graphNamed("u_41"))[7], ref.input(7, 3).u1);

        SimPlot* dev = panel.plot(SimPlot::Kind::TwinDeviation);
        const QVector<double> d = values(dev->graphNamed("deviation"));
        QCOMPARE(d.size(), sc.steps + 1);
        for (int t = 0; t <= sc.steps; ++t) QCOMPARE(d[t], ref.twinDeviation(t));
        QCPGraph* bound = dev->graphNamed("theorem1");
        QVERIFY(bound);
        QVERIFY(std::abs(values(bound)[0] - 1.26597) < 1e-4);  // the paper's E <= 1.266
        QVERIFY(std::abs(values(dev->graphNamed("ebar"))[0] - 0.0910122) < 1e-6);

        const QVector<double> md = values(panel.plot(SimPlot::Kind::MinDistance)->graphNamed("mindist"));
        for (int t = 0; t <= sc.steps; ++t) QCOMPARE(md[t], ref.minDistance(t));
        const QVector<double> e3 = values(panel.plot(SimPlot::Kind::FormationError)->graphNamed("e_3"));
        const formation::Vec2 r31 = sc.formation[2] - sc.formation[0];
        for (int t = 0; t <= sc.steps; t += 17)
            QCOMPARE(e3[t], formation::normInf(ref.position(t, 2) - ref.position(t, 0) - r31));
    }

    void cursorFollowsTimeAndClickSetsTime() {
        SimModel m;
        PlotPanel panel(&m, {SimPlot::Kind::TwinDeviation});
        panel.resize(600, 300);
        panel.show();
        QVERIFY(computeAndWait(m, formation::paperExample()));
        SimPlot* p = panel.plot(SimPlot::Kind::TwinDeviation);
        p->replot();
        QCPAxisRect* rect = p->axisRect(0);
        const int x = int(rect->axis(QCPAxis::atBottom)->coordToPixel(42));
        QTest::mouseClick(p, Qt::LeftButton, {}, QPoint(x, rect->rect().center().y()));
        QCOMPARE(m.time(), 42);
    }

    void controlsAndOverlayFollowTheCore() {
        SimModel m;
        QGraphicsScene scene;
        SimOverlay overlay(&m, &scene);
        SimControls controls(&m);
        const formation::Scenario sc = formation::paperExample();
        QVERIFY(computeAndWait(m, sc));
        const formation::History ref = coreHistory(sc);
        QCOMPARE(controls.slider()->maximum(), sc.steps);
        controls.stepAction()->trigger();
        QCOMPARE(m.time(), 1);
        QCOMPARE(controls.slider()->value(), 1);
        for (int i = 0; i < sc.robotCount(); ++i)
            QCOMPARE(overlay.robotScenePos(i), canvas::toScene(ref.position(1, i)));
        controls.slider()->setValue(60);
        QCOMPARE(m.time(), 60);
        QVERIFY(controls.timeText().contains("60"));
        controls.resetAction()->trigger();
        QCOMPARE(m.time(), 0);
        QVERIFY(overlay.root()->zValue() >= double(canvas::ZOverlay));
        QCOMPARE(overlay.root()->acceptedMouseButtons(), Qt::NoButton);
    }

    void csvHasTheCliColumns() {
        QTemporaryDir dir;
        const formation::Scenario sc = formation::paperExample();
        const QString path = dir.filePath("run.csv");
        QString error;
        QVERIFY2(writeTrajectoryCsv(sc, path, false, &error), qPrintable(error));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QCOMPARE(lines[0], QByteArray("t,robot,x,y,theta,u1,u2,u3"));
        QCOMPARE(lines.size() - 2, (sc.steps + 1) * sc.robotCount());  // header + trailing newline
        QVERIFY(!writeTrajectoryCsv(sc, dir.filePath("no/such/dir/run.csv"), false, &error));
        QVERIFY(!error.isEmpty());
    }

    void robotCommandsAreTheCoresAndInFileExport() {
        QTemporaryDir dir;
        formation::Scenario sc = formation::paperExample();
        sc.controller.rotationDivisions = 8;
        std::ostringstream csv, json;
        formation::writeCommands(sc, -1, &csv, &json);  // what formation-cli commands writes
        QString error;
        for (const auto& [name, want] :
             {std::pair{QString("c.csv"), csv.str()}, std::pair{QString("c.JSON"), json.str()}}) {
            QVERIFY2(writeRobotCommands(sc, dir.filePath(name), &error), qPrintable(error));
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::ReadOnly));
            QCOMPARE(f.readAll().toStdString(), want);
        }
        QVERIFY(csv.str().find("rotate +22.5\u00b0") != std::string::npos);
        // A failed export keeps the previous file; a bad scenario gives its one-line message.
        const QString keep = dir.filePath("c.csv");
        QVERIFY(!writeRobotCommands(sc, dir.filePath("no/such/dir/c.csv"), &error));
        QVERIFY(!error.isEmpty());
        sc.controller.step = -1.0;
        QVERIFY(!writeRobotCommands(sc, keep, &error));
        QVERIFY2(error.contains("controller.step"), qPrintable(error));
        QFile f(keep);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll().toStdString(), csv.str());

        MainWindow window(false);
        new SimDocks(&window);  // as formation-designer assembles it
        QAction* action = window.findChild<QAction*>("exportRobotCommands");
        QVERIFY(action);
        QVERIFY(!action->toolTip().isEmpty());
        QVERIFY(window.exportMenu()->actions().contains(action));  // File > Export
    }

    void framesExport() {
        SimModel m;
        QGraphicsScene scene;
        SimOverlay overlay(&m, &scene);
        formation::Scenario sc = formation::paperExample();
        sc.steps = 4;
        QVERIFY(computeAndWait(m, sc));
        QTemporaryDir dir;
        QString error;
        QCOMPARE(exportFrameSequence(&m, &scene, dir.path(), "f", &error), 5);
        QVERIFY(QFile::exists(dir.filePath("f0004.png")));
        QVERIFY(!QImage(dir.filePath("f0002.png")).isNull());
    }

    /// n = 500: the result arrives off the UI thread and a frame (new t + a
    /// full repaint of the overlay) stays well below the frame budget.
    void fiveHundredRobotsAnimate() {
        formation::GenerateOptions go;
        go.robots = 500;
        go.steps = 300;
        const formation::Scenario sc = formation::generateScenario(go);
        SimModel m;
        QGraphicsScene scene;
        SimOverlay overlay(&m, &scene);
        QElapsedTimer clock;
        clock.start();
        QVERIFY(computeAndWait(m, sc));
        const qint64 compute = clock.elapsed();
        QVERIFY2(m.errorText().isEmpty(), qPrintable(m.errorText()));
        QImage image(1200, 900, QImage::Format_ARGB32_Premultiplied);
        const QRectF area = scene.itemsBoundingRect();
        clock.restart();
        const int frames = 40;
        for (int k = 0; k < frames; ++k) {
            m.setTime(k * 7);
            QPainter p(&image);
            scene.render(&p, QRectF(image.rect()), area);
        }
        const double perFrame = double(clock.elapsed()) / frames;
        qInfo("n = 500, N = 300: computed in %lld ms; %.1f ms per rendered frame", compute, perFrame);
        QVERIFY2(perFrame < 250.0, "frames too slow");
    }

    /// Renders the views for a person to look at (FD_SIM_SHOTS=dir).
    void screenshots() {
        const QByteArray out = qgetenv("FD_SIM_SHOTS");
        if (out.isEmpty()) QSKIP("set FD_SIM_SHOTS to a folder to render the views");
        QMainWindow w;
        SimModel m;
        auto* scene = new QGraphicsScene(&w);
        auto* view = new QGraphicsView(scene);
        view->setRenderHint(QPainter::Antialiasing);
        w.setCentralWidget(view);
        SimOverlay overlay(&m, scene);
        w.addToolBar(Qt::TopToolBarArea, new SimControls(&m));
        auto* checks = new QDockWidget("Checks");
        checks->setWidget(new ChecksPanel(&m));
        w.addDockWidget(Qt::LeftDockWidgetArea, checks);
        auto* plots = new QDockWidget("Plots");
        plots->setWidget(new PlotPanel(&m, {SimPlot::Kind::Inputs, SimPlot::Kind::TwinDeviation}));
        w.addDockWidget(Qt::RightDockWidgetArea, plots);
        w.resize(1600, 950);
        formation::Scenario sc = formation::paperExample();
        const QByteArray file = qgetenv("FD_SIM_FILE");
        if (!file.isEmpty()) sc = formation::loadScenarioFile(file.toStdString()).scenario;
        QVERIFY(computeAndWait(m, sc));
        overlay.setSnapshotTimes({0, 40, 80});
        m.setTime(60);
        w.show();
        view->fitInView(scene->itemsBoundingRect().adjusted(-30, -30, 30, 30), Qt::KeepAspectRatio);
        QTest::qWait(100);
        QVERIFY(w.grab().save(QString::fromUtf8(out) + "/sim-window.png"));
    }
};

QTEST_MAIN(SimViewsTest)
#include "sim_views_test.moc"
