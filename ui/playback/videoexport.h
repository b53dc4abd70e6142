#pragma once
// A video of a run: one frame per step t = 0..N, rendered offscreen (the canvas
// with trails and the time, optionally beside the analysis plot) and piped as
// raw BGRA frames to Debian's ffmpeg, which encodes H.264 MP4 or (by the
// suffix .webm) VP9 WebM. ffmpeg writes OUT.partial-PID next to OUT, renamed
// over OUT once complete: a cancelled or failed export leaves no file and any
// previous OUT as it was.

#include <QSize>
#include <QString>

#include <functional>

class QGraphicsScene;
class QCustomPlot;

namespace fd {

class SimModel;

struct VideoOptions {
    int fps = 20;
    QSize size{1280, 720};  ///< even width and height, 64..7680 x 64..4320
    QCustomPlot* plot = nullptr;  ///< drawn on the right third when set
};

/// Empty when the options are allowed, else the one-line reason (naming --fps / --size).
QString checkVideoOptions(const VideoOptions& options);

/// Renders every frame of the model's (complete) result and encodes it into
/// `path`. `progress(t, N)` may return false to cancel (then no file is left).
/// Restores the model's time. False with a one-line `error` on failure or cancel.
bool exportVideo(SimModel* model, QGraphicsScene* scene, const QString& path, const VideoOptions& options,
                 QString* error, const std::function<bool(int, int)>& progress = {});

}  // namespace fd
