#pragma once
// The designer window the ui tests drive with real key and mouse events: a
// MainWindow without saved settings, its simulation docks, quiet file
// handling (errors to lastError(), no message boxes), shown and active.
#include "canvas/canvasview.h"
#include "designerwindow.h"
#include "document.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "sim/simmodel.h"
#include "sim/simresult.h"
#include "simdocks.h"

#include <QApplication>
#include <QString>
#include <QTest>

namespace fdtest {

struct Window {
    fd::MainWindow w;
    fd::SimDocks* sim;
    /// An invalid `size` keeps the window's own (the default, or the saved one with `settings`).
    /// `assembled`: the whole window of formation-designer (fd::assembleWindow: also the Design dock
    /// and File > Export).
    explicit Window(QSize size = QSize(1300, 900), bool settings = false, bool assembled = false)
        : w(settings), sim(assembled ? fd::assembleWindow(&w) : new fd::SimDocks(&w)) {
        w.files()->setQuiet(true);
        if (size.isValid()) w.resize(size);
        w.show();
        QApplication::setActiveWindow(&w);
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
    }
    fd::Document* doc() { return w.document(); }
    /// Opens examples/NAME and waits for its complete analysis.
    bool open(const QString& name) { return w.openFile(QStringLiteral(FD_EXAMPLES_DIR "/") + name) && waitForResult(); }
    /// Waits for the analysis of the current design (also one queued by an edit this turn).
    bool waitForResult() { return sim->showTime(0) && sim->model()->result()->complete; }
};

}  // namespace fdtest
