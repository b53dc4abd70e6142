#include "batch.h"

#include "canvas/formationscene.h"
#include "mainwindow.h"
#include "playback/videoexport.h"
#include "plots/plotpanel.h"
#include "report/reportwriter.h"
#include "sim/simmodel.h"
#include "simdocks.h"

#include <QRegularExpression>

#include <cstdio>

namespace fd {

int runBatch(MainWindow* window, SimDocks* sim, const BatchOptions& o) {
    auto fail = [](const QString& why) {
        std::fprintf(stderr, "formation-designer: %s\n", qPrintable(why));
        return 2;
    };
    VideoOptions video;
    if (!o.video.isEmpty()) {
        bool ok = false;
        video.fps = o.fps.toInt(&ok);
        if (!ok) return fail(QStringLiteral("--fps: expected an integer, got '%1'").arg(o.fps));
        const auto m = QRegularExpression("^(\\d{1,5})x(\\d{1,5})$").match(o.size);
        if (!m.hasMatch()) return fail(QStringLiteral("--size: expected WxH, got '%1'").arg(o.size));
        video.size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
        if (const QString bad = checkVideoOptions(video); !bad.isEmpty()) return fail(bad);
        if (o.videoPlots) video.plot = sim->analysisPlots()->currentPlot();
    }
    if (!sim->showTime(0, 600000) || !sim->model()->result() || !sim->model()->result()->complete)
        return fail(QStringLiteral("the analysis did not finish"));
    if (!o.video.isEmpty()) {
        QString error;
        if (!exportVideo(sim->model(), window->scene(), o.video, video, &error)) return fail(error);
    }
    if (!o.report.isEmpty()) {
        QString error;
        if (!writeReport(window, sim, o.report, &error)) return fail(error);
    }
    return 0;
}

}  // namespace fd
