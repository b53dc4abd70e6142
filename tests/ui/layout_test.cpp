// Room to work, with real mouse and key events: the canvas gets at least half
// of the window at 1600x1000 and grows when the separator is dragged; at
// 1280x720 the docks fit without overlapping and every Parameters control can
// be reached; View > Layout switches Design / Analysis; a saved geometry fits
// the screen and round-trips; Fit to View (F, Ctrl+0, the button) frames the
// trajectories. The screen is 1280x720 (main() below).
#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "panels/parameterpanel.h"
#include "window_fixture.h"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QToolBar>
#include <QWindow>

using Window = fdtest::Window;

namespace {

/// The docks one sees (a dock tabbed behind another has no visible region).
QList<QDockWidget*> shownDocks(QMainWindow* w) {
    QList<QDockWidget*> out;
    for (QDockWidget* d : w->findChildren<QDockWidget*>())
        if (d->isVisible() && !d->visibleRegion().isEmpty()) out.push_back(d);
    return out;
}

QRect inWindow(QWidget* widget, QWidget* window) { return QRect(widget->mapTo(window, QPoint(0, 0)), widget->size()); }

/// The docks and the canvas lie inside the window and do not overlap.
void checkNothingOverlaps(fd::MainWindow* w) {
    QList<QWidget*> parts{w->view()};
    for (QDockWidget* d : shownDocks(w)) parts.push_back(d);
    for (QWidget* a : parts) {
        const QRect ra = inWindow(a, w);
        QVERIFY2(w->rect().contains(ra), qPrintable(a->objectName() + " leaves the window"));
        for (QWidget* b : parts)
            if (a != b)
                QVERIFY2(!ra.intersects(inWindow(b, w)), qPrintable(a->objectName() + " overlaps " + b->objectName()));
    }
}

/// The scene rect the canvas shows.
QRectF shown(fd::canvas::CanvasView* view) { return view->mapToScene(view->viewport()->rect()).boundingRect(); }

}  // namespace

class LayoutTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { QSettings().clear(); }
    void cleanup() { QSettings().clear(); }

    void theCanvasGetsHalfTheWindowAndGrows() {
        Window t(QSize(1600, 1000), false, true);
        QVERIFY(t.open("fig07-proposed.json"));
        QWidget* canvas = t.w.view();
        QVERIFY2(canvas->height() >= 500, qPrintable(QString::number(canvas->height())));
        QVERIFY2(canvas->width() >= 800, qPrintable(QString::number(canvas->width())));
        checkNothingOverlaps(&t.w);
        // Drag the separator between the canvas and the plots down, then up past where it was.
        const QRect c = inWindow(canvas, &t.w);
        const int before = canvas->height();
        QPoint sep(c.center().x(), c.bottom() + 3);
        QWindow* win = t.w.windowHandle();  // through the window system: a drag carries its button
        QTest::mousePress(win, Qt::LeftButton, {}, sep);
        QTest::mouseMove(win, sep + QPoint(0, 60));
        QTest::mouseMove(win, sep + QPoint(0, 120));
        QTest::mouseRelease(win, Qt::LeftButton, {}, sep + QPoint(0, 120));
        QTRY_VERIFY2(canvas->height() >= before + 80, qPrintable(QString::number(canvas->height())));
        sep = QPoint(c.center().x(), inWindow(canvas, &t.w).bottom() + 3);
        QTest::mousePress(win, Qt::LeftButton, {}, sep);
        QTest::mouseMove(win, sep - QPoint(0, 150));
        QTest::mouseMove(win, sep - QPoint(0, 300));
        QTest::mouseRelease(win, Qt::LeftButton, {}, sep - QPoint(0, 300));
        QTRY_VERIFY2(canvas->height() <= before - 100, qPrintable(QString::number(canvas->height())));
    }

    void everythingFitsAt1280x720() {
        Window t(QSize(1280, 720), false, true);
        QVERIFY(t.open("fig07-proposed.json"));
        QVERIFY(t.w.minimumSizeHint().width() <= 1280 && t.w.minimumSizeHint().height() <= 720);
        QCOMPARE(t.w.size(), QSize(1280, 720));
        QVERIFY2(t.w.view()->height() >= 330, qPrintable(QString::number(t.w.view()->height())));
        checkNothingOverlaps(&t.w);
        // Every control of the Parameters dock can be scrolled into sight, inside the dock.
        auto* dock = t.w.findChild<QDockWidget*>("parametersDock");
        QVERIFY(dock && dock->isVisible());
        auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
        QVERIFY(scroll);
        int controls = 0;
        for (QWidget* c : t.w.parameterPanel()->findChildren<QWidget*>()) {
            const bool control = qobject_cast<QAbstractSpinBox*>(c) || qobject_cast<QComboBox*>(c) ||
                                 (qobject_cast<QLineEdit*>(c) && !qobject_cast<QAbstractSpinBox*>(c->parent())) ||
                                 qobject_cast<QAbstractButton*>(c);
            if (!control || !c->isVisibleTo(t.w.parameterPanel())) continue;
            ++controls;
            scroll->ensureWidgetVisible(c, 0, 0);
            QApplication::processEvents();
            QVERIFY2(!c->visibleRegion().isEmpty(), qPrintable(c->objectName() + c->toolTip().left(40)));
            QVERIFY2(inWindow(dock, &t.w).contains(inWindow(c, &t.w).center()), qPrintable(c->toolTip().left(60)));
        }
        QVERIFY(controls >= 10);
        // The Analysis layout fits too.
        t.w.findChild<QAction*>("analysisLayoutAction")->trigger();
        QApplication::processEvents();
        QCOMPARE(t.w.size(), QSize(1280, 720));
        QVERIFY(t.w.minimumSizeHint().width() <= 1280);
        checkNothingOverlaps(&t.w);
    }

    void viewLayoutSwitchesDesignAndAnalysis() {
        Window t(QSize(1600, 1000), false, true);
        QCOMPARE(t.w.dockLayout(), fd::DockLayout::Design);
        auto* inputs = t.w.findChild<QDockWidget*>("inputsPlotDock");
        auto* analysis = t.w.findChild<QDockWidget*>("analysisPlotsDock");
        QVERIFY(inputs && analysis);
        QVERIFY(t.w.tabifiedDockWidgets(analysis).contains(inputs));  // Design: one row of tabs
        QMenu* menu = t.w.findChild<QMenu*>("layoutMenu");
        QVERIFY(menu);
        menu->popup(t.w.mapToGlobal(QPoint(60, 60)));
        QTRY_VERIFY(menu->isVisible());
        QAction* a = t.w.findChild<QAction*>("analysisLayoutAction");
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(a).center());
        QCOMPARE(t.w.dockLayout(), fd::DockLayout::Analysis);
        QTRY_VERIFY(!inputs->visibleRegion().isEmpty() && !analysis->visibleRegion().isEmpty());
        QVERIFY(inWindow(inputs, &t.w).right() < inWindow(analysis, &t.w).left());  // side by side
        checkNothingOverlaps(&t.w);
        t.w.findChild<QAction*>("designLayoutAction")->trigger();
        QTRY_VERIFY(t.w.view()->height() >= 500);
        QVERIFY(t.w.tabifiedDockWidgets(analysis).contains(inputs));
    }

    void aSavedGeometryFitsTheScreenAndRoundTrips() {
        const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
        // Saved on a larger screen, further down and right than this one reaches.
        QSettings().setValue("window/rect", QRect(available.right() - 100, available.bottom() - 100,
                                                  available.width() + 800, available.height() + 600));
        QRect first;
        {
            Window t(QSize(), true, true);
            first = t.w.geometry();
            QVERIFY2(available.contains(t.w.frameGeometry()),
                     qPrintable(
                         QString("%1,%2 %3x%4").arg(first.x()).arg(first.y()).arg(first.width()).arg(first.height())));
            QVERIFY(t.w.close());
        }
        QCOMPARE(QSettings().value("window/rect").toRect(), first);
        {
            Window t(QSize(), true, true);  // the next start: the same place, no creeping
            QCOMPARE(t.w.geometry(), first);
            QVERIFY(t.w.close());
        }
        QSettings().clear();
        {
            Window t(QSize(), true, true);  // a fresh start fits the screen too
            QVERIFY(available.contains(t.w.frameGeometry()));
        }
    }

    void fitToViewFramesTheTrajectories() {
        Window t(QSize(1600, 1000), false, true);
        QVERIFY(t.open("fig07-proposed.json"));
        fd::canvas::CanvasView* view = t.w.view();
        // Every trajectory of fig07 lies in x -1.15..2.40 m, y -0.77..1.85 m.
        const QRectF box = QRectF(fd::canvas::toScene(-1.15, 1.85), fd::canvas::toScene(2.40, -0.77)).normalized();
        auto check = [&](const char* how) {
            const QRectF s = shown(view);
            QVERIFY2(s.contains(box), how);
            // A small margin: the box fills the view in one direction (within 30 %: robot bodies, margin).
            QVERIFY2(box.width() / s.width() > 0.7 || box.height() / s.height() > 0.7,
                     qPrintable(QString("%1: %2 x %3 m shown").arg(how).arg(s.width() / 100).arg(s.height() / 100)));
        };
        auto zoomOut = [&] {
            view->resetTransform();
            view->scale(0.2, 0.2);
            view->centerOn(0, 0);
        };
        zoomOut();
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, QPoint(5, 5));
        QTest::keyClick(view->viewport(), Qt::Key_F);
        check("F");
        zoomOut();
        QTest::keyClick(view->viewport(), Qt::Key_0, Qt::ControlModifier);
        check("Ctrl+0");
        zoomOut();
        QAction* fit = nullptr;
        for (QAction* a : t.w.findChildren<QAction*>())
            if (a->text().remove('&') == "Fit to View") fit = a;
        QVERIFY(fit);
        auto* bar = t.w.findChild<QToolBar*>("mainToolBar");
        QWidget* button = bar->widgetForAction(fit);
        QVERIFY(button);
        QTest::mouseClick(button, Qt::LeftButton);
        check("the button");
    }
};

int main(int argc, char** argv) {
    // A 1280x720 screen, the smallest the designer is made for, with window frames (the offscreen
    // platform's own screen is 800x800).
    const QString config = QDir::temp().filePath("fd-layout-test-screen.json");
    QFile f(config);
    if (!f.open(QIODevice::WriteOnly)) return 2;
    f.write(R"({"windowFrameMargins": true, "screens": [{"name": "fd", "x": 0, "y": 0, "width": 1280,
               "height": 720, "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]})");
    f.close();
    qputenv("QT_QPA_PLATFORM", "offscreen:configfile=" + QFile::encodeName(config));
    QApplication app(argc, argv);
    LayoutTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "layout_test.moc"
