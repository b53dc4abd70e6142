#include "playback/videoexport.h"

#include "playback/simexport.h"
#include "sim/simmodel.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QProcess>
#include <qcustomplot.h>

#include <filesystem>

namespace fd {

namespace {

QStringList ffmpegArguments(const QString& path, const QString& partial, const VideoOptions& o) {
    const bool webm = QFileInfo(path).suffix().toLower() == "webm";
    QStringList args{"-hide_banner", "-loglevel",
                     "error",        "-y",
                     "-f",           "rawvideo",
                     "-pix_fmt",     "bgra",
                     "-s",           QStringLiteral("%1x%2").arg(o.size.width()).arg(o.size.height()),
                     "-r",           QString::number(o.fps),
                     "-i",           "-"};
    if (webm)
        args << "-c:v"
             << "libvpx-vp9"
             << "-b:v"
             << "0"
             << "-crf"
             << "34"
             << "-deadline"
             << "realtime"
             << "-cpu-used"
             << "8"
             << "-row-mt"
             << "1"
             << "-pix_fmt"
             << "yuv420p"
             << "-f"
             << "webm";
    else
        args << "-c:v"
             << "libx264"
             << "-preset"
             << "veryfast"
             << "-crf"
             << "20"
             << "-pix_fmt"
             << "yuv420p"
             << "-movflags"
             << "+faststart"
             << "-f"
             << "mp4";
    args << partial;
    return args;
}

/// One frame: white, the canvas area fitted into its part, the plot on the right third, the time on top.
QImage frame(QGraphicsScene* scene, const QRectF& area, const VideoOptions& o, int t, int steps) {
    QImage img(o.size, QImage::Format_RGB32);  // bytes B, G, R, 0xff: ffmpeg's bgra
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    const int plotWidth = o.plot ? o.size.width() / 3 : 0;
    const QRectF canvas(0, 28, o.size.width() - plotWidth, o.size.height() - 28);
    scene->render(&p, canvas, area, Qt::KeepAspectRatio);
    if (o.plot) {
        const QPixmap pm = o.plot->toPixmap(plotWidth, o.size.height(), 1.0);
        p.drawPixmap(o.size.width() - plotWidth, 0, pm);
    }
    QFont f = p.font();
    f.setPixelSize(18);
    p.setFont(f);
    p.setPen(Qt::black);
    p.drawText(QRectF(10, 4, o.size.width() - plotWidth - 20, 24), Qt::AlignLeft | Qt::AlignVCenter,
               QStringLiteral("t = %1 / %2").arg(t).arg(steps));
    return img;
}

}  // namespace

QString checkVideoOptions(const VideoOptions& o) {
    if (o.fps < 1 || o.fps > 240) return QStringLiteral("--fps: must be in 1..240, got %1").arg(o.fps);
    const int w = o.size.width(), h = o.size.height();
    if (w < 64 || h < 64 || w > 7680 || h > 4320 || w % 2 || h % 2)
        return QStringLiteral("--size: WxH with even W in 64..7680 and even H in 64..4320, got %1x%2").arg(w).arg(h);
    return {};
}

bool exportVideo(SimModel* model, QGraphicsScene* scene, const QString& path, const VideoOptions& o, QString* error,
                 const std::function<bool(int, int)>& progress) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (const QString bad = checkVideoOptions(o); !bad.isEmpty()) return fail(bad);
    if (!model->result() || !model->result()->complete) return fail(QStringLiteral("no finished simulation to record"));
    const QString partial = path + QStringLiteral(".partial-%1").arg(QCoreApplication::applicationPid());
    QProcess ffmpeg;
    ffmpeg.setProcessChannelMode(QProcess::SeparateChannels);
    ffmpeg.start(QStringLiteral("ffmpeg"), ffmpegArguments(path, partial, o));
    if (!ffmpeg.waitForStarted(10000))
        return fail(
            QStringLiteral("%1: cannot run ffmpeg (Debian package ffmpeg): %2").arg(path, ffmpeg.errorString()));
    auto abandon = [&](const QString& why) {
        ffmpeg.kill();
        ffmpeg.waitForFinished(10000);
        QFile::remove(partial);
        return fail(why);
    };

    const int keep = model->time(), steps = model->steps();
    model->pause();
    model->setTime(steps);  // one area for every frame (all trails drawn): the picture does not jump
    const QRectF area = scene->itemsBoundingRect().adjusted(-20, -20, 20, 20);
    bool ok = true;
    QString why;
    for (int t = 0; t <= steps && ok; ++t) {
        if (progress && !progress(t, steps)) {
            ok = false;
            why = QStringLiteral("%1: cancelled; nothing written").arg(path);
            break;
        }
        model->setTime(t);
        if (o.plot) o.plot->replot(QCustomPlot::rpImmediateRefresh);
        const QImage img = frame(scene, area, o, t, steps);
        const auto bytes = static_cast<qint64>(img.sizeInBytes());
        if (ffmpeg.write(reinterpret_cast<const char*>(img.constBits()), bytes) != bytes) ok = false;
        while (ok && ffmpeg.bytesToWrite() > 0)
            if (!ffmpeg.waitForBytesWritten(30000)) ok = false;
        if (!ok && why.isEmpty())
            why = QStringLiteral("%1: ffmpeg stopped: %2")
                      .arg(path, QString::fromLocal8Bit(ffmpeg.readAllStandardError()).trimmed());
    }
    model->setTime(keep);
    if (!ok) return abandon(why);
    ffmpeg.closeWriteChannel();
    if (!ffmpeg.waitForFinished(600000) || ffmpeg.exitStatus() != QProcess::NormalExit || ffmpeg.exitCode() != 0)
        return abandon(
            QStringLiteral("%1: ffmpeg failed: %2")
                .arg(path, QString::fromLocal8Bit(ffmpeg.readAllStandardError()).trimmed().section('\n', 0, 0)));
    std::error_code ec;
    std::filesystem::rename(partial.toStdString(), path.toStdString(), ec);
    if (ec) {
        QFile::remove(partial);
        return fail(QStringLiteral("%1: cannot replace the file: %2").arg(path, QString::fromStdString(ec.message())));
    }
    return true;
}

}  // namespace fd
