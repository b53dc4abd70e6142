// formation-designer [FILE]
// formation-designer --screenshot OUT.png [FILE]   (render the window offscreen and exit)
// formation-designer --video OUT.mp4 [--fps F] [--size WxH] [--video-plots] FILE
// formation-designer --report OUT.pdf FILE
#include "batch.h"
#include "canvas/canvasview.h"
#include "designerwindow.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "recovery/recoverysetup.h"
#include "simdocks.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QStyleFactory>
#include <QTimer>
#include <cstdio>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setApplicationName("formation-designer");
    QApplication::setOrganizationName("FormationDesigner");
    QApplication::setApplicationVersion("0.1.0");
    QApplication::setStyle(QStyleFactory::create("Fusion"));

    QCommandLineParser parser;
    parser.setApplicationDescription("Design leader-follower formations of four-legged robots.");
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption shot("screenshot", "Render the main window to OUT.png and exit.", "OUT.png");
    parser.addOption(shot);
    QCommandLineOption timeOpt("time", "With --screenshot: show the simulation at step T.", "T");
    parser.addOption(timeOpt);
    QCommandLineOption compareOpt("compare", "With --screenshot: turn Compare laws on (the other law's run too).");
    parser.addOption(compareOpt);
    QCommandLineOption videoOpt(
        "video", "Render one frame per step to OUT (.mp4: H.264, .webm: VP9) with ffmpeg and exit.", "OUT");
    parser.addOption(videoOpt);
    QCommandLineOption fpsOpt("fps", "With --video: frames per second (default 20).", "F", "20");
    parser.addOption(fpsOpt);
    QCommandLineOption sizeOpt("size", "With --video: frame size (default 1280x720, even numbers).", "WxH", "1280x720");
    parser.addOption(sizeOpt);
    QCommandLineOption plotsOpt("video-plots", "With --video: the ||x - x*|| plot beside the canvas.");
    parser.addOption(plotsOpt);
    QCommandLineOption reportOpt("report", "Write a PDF report of FILE (design, checks, plots) and exit.", "OUT.pdf");
    parser.addOption(reportOpt);
    parser.addPositionalArgument("FILE", "Scenario file to open (format v1 or v2).", "[FILE]");
    parser.process(app);
    const QStringList args = parser.positionalArguments();
    if (args.size() > 1) {
        std::fprintf(stderr, "formation-designer: expected at most one FILE, got %lld\n",
                     static_cast<long long>(args.size()));
        return 2;
    }
    const bool screenshot = parser.isSet(shot) || parser.isSet(videoOpt) || parser.isSet(reportOpt);
    if ((parser.isSet(videoOpt) || parser.isSet(reportOpt)) && args.isEmpty()) {
        std::fprintf(stderr, "formation-designer: --video and --report need a scenario FILE\n");
        return 2;
    }

    fd::MainWindow window(!screenshot);
    fd::SimDocks* simulation = fd::assembleWindow(&window);
    if (screenshot) window.files()->setQuiet(true);
    if (screenshot && parser.isSet(compareOpt)) simulation->compareAction()->setChecked(true);
    if (!args.isEmpty() && !window.openFile(args.front()) && screenshot) return 2;
    if (screenshot) {
        window.resize(1440, 900);
        window.show();
        QApplication::processEvents();
        window.view()->fitDesign();
        QApplication::processEvents();
        if (parser.isSet(videoOpt) || parser.isSet(reportOpt)) {
            fd::BatchOptions batch;
            batch.video = parser.value(videoOpt);
            batch.report = parser.value(reportOpt);
            batch.fps = parser.value(fpsOpt);
            batch.size = parser.value(sizeOpt);
            batch.videoPlots = parser.isSet(plotsOpt);
            return fd::runBatch(&window, simulation, batch);
        }
        bool validTime = true;
        const int t = parser.value(timeOpt).toInt(&validTime);
        if (parser.isSet(timeOpt) && (!validTime || t < 0 || !simulation->showTime(t))) {
            std::fprintf(stderr, "formation-designer: --time %s: not a step of a finished simulation\n",
                         qPrintable(parser.value(timeOpt)));
            return 2;
        }
        const QString out = parser.value(shot);
        if (!window.grab().save(out)) {
            std::fprintf(stderr, "formation-designer: %s: cannot write the screenshot\n", qPrintable(out));
            return 2;
        }
        return 0;
    }
    window.show();
    fd::installRecovery(&window);  // autosave; offers crash recovery (FD_NO_RECOVERY=1: no prompt)
    QTimer::singleShot(0, window.view(), &fd::canvas::CanvasView::fitDesign);
    return QApplication::exec();
}
