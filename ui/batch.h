#pragma once
// The designer's headless outputs (formation-designer --video / --report):
// wait for the finished analysis of the open document, then write the video
// (playback/videoexport.h) and/or the PDF report (report/reportwriter.h).
// One line on stderr and exit 2 for bad options or a failed output.

#include <QString>

namespace fd {

class MainWindow;
class SimDocks;

struct BatchOptions {
    QString video;  ///< OUT.mp4 / OUT.webm, or empty
    QString report;  ///< OUT.pdf, or empty
    QString fps = "20";
    QString size = "1280x720";
    bool videoPlots = false;
};

/// The process exit code.
int runBatch(MainWindow* window, SimDocks* sim, const BatchOptions& options);

}  // namespace fd
