#include "exportactions.h"

#include "canvas/formationscene.h"
#include "mainwindow.h"
#include "playback/videoexport.h"
#include "plots/plotpanel.h"
#include "report/reportwriter.h"
#include "sim/simmodel.h"
#include "simdocks.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStatusBar>

namespace fd {

namespace {

bool finished(MainWindow* window, SimDocks* sim, const QString& what) {
    const SimResultPtr r = sim->model()->result();
    if (r && r->complete && !sim->model()->isStale()) return true;
    QMessageBox::information(window, what,
                             QObject::tr("The analysis is still running (or failed): try again when "
                                         "the Checks dock shows its result."));
    return false;
}

void runVideoExport(MainWindow* window, SimDocks* sim) {
    const QString title = QObject::tr("Export video");
    if (!finished(window, sim, title)) return;
    QString file =
        QFileDialog::getSaveFileName(window, title, "run.mp4", QObject::tr("H.264 video (*.mp4);;WebM video (*.webm)"));
    if (file.isEmpty()) return;
    if (QFileInfo(file).suffix().isEmpty()) file += ".mp4";
    VideoOptions o;
    o.plot = sim->analysisPlots()->currentPlot();
    QProgressDialog progress(QObject::tr("Encoding the video with ffmpeg\u2026"), QObject::tr("Cancel"), 0,
                             sim->model()->steps(), window);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    QString error;
    const bool ok = exportVideo(sim->model(), window->scene(), file, o, &error, [&](int t, int) {
        progress.setValue(t);
        return !progress.wasCanceled();
    });
    progress.reset();
    if (ok)
        window->statusBar()->showMessage(QObject::tr("Wrote %1").arg(file), 5000);
    else if (!error.contains("cancelled"))
        QMessageBox::warning(window, title, error);
    else
        window->statusBar()->showMessage(error, 5000);
}

void exportReport(MainWindow* window, SimDocks* sim) {
    const QString title = QObject::tr("Export report");
    if (!finished(window, sim, title)) return;
    QString file = QFileDialog::getSaveFileName(window, title, "report.pdf", QObject::tr("PDF (*.pdf)"));
    if (file.isEmpty()) return;
    if (QFileInfo(file).suffix().isEmpty()) file += ".pdf";
    QString error;
    if (writeReport(window, sim, file, &error))
        window->statusBar()->showMessage(QObject::tr("Wrote %1").arg(file), 5000);
    else
        QMessageBox::warning(window, title, error);
}

}  // namespace

void installExportActions(MainWindow* window, SimDocks* sim) {
    QMenu* menu = window->exportMenu();
    QAction* video =
        menu->addAction(QObject::tr("&Video\u2026"), window, [window, sim] { runVideoExport(window, sim); });
    video->setObjectName("exportVideoAction");
    video->setStatusTip(QObject::tr("Render every step (canvas, trails, the time and the plot shown) into an MP4 or "
                                    "WebM video with ffmpeg"));
    video->setToolTip(video->statusTip());
    QAction* report =
        menu->addAction(QObject::tr("&Report (PDF)\u2026"), window, [window, sim] { exportReport(window, sim); });
    report->setObjectName("exportReportAction");
    report->setStatusTip(QObject::tr("A PDF of the design, every check with its equation, the plots and the sweep"));
    report->setToolTip(report->statusTip());
}

}  // namespace fd
