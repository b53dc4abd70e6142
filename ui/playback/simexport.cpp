#include "playback/simexport.h"

#include "atomicwrite.h"

#include "formation/commands.h"
#include "formation/history.h"
#include "formation/simulator.h"

#include <QBuffer>
#include <QDir>
#include <QGraphicsScene>
#include <QPainter>
#include <QSaveFile>

#include <cmath>
#include <sstream>

namespace fd {

namespace {

/// `text` into `path` through QSaveFile: the previous file is kept when writing fails.
bool saveText(const QString& path, const std::string& text, QString* error) {
    QSaveFile file(path);
    // flush() before commit(): Qt 6.4's commit() renames the file even when the buffered write fails.
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size()) ||
        !file.flush() || !file.commit()) {
        file.cancelWriting();
        if (error) *error = QStringLiteral("%1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

}  // namespace

bool writeTrajectoryCsv(const formation::Scenario& scenario, const QString& path, bool twin, QString* error) {
    std::ostringstream out;
    try {
        formation::CsvWriter csv(out, twin);
        formation::SimulationOptions so;
        so.twin = twin;
        formation::simulate(scenario, so, {&csv});
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what()).simplified();
        return false;
    }
    return saveText(path, out.str(), error);
}

bool writeRobotCommands(const formation::Scenario& scenario, const QString& path, QString* error) {
    std::ostringstream out;
    const bool json = path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive);
    try {
        formation::writeCommands(scenario, -1, json ? nullptr : &out, json ? &out : nullptr);
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what()).simplified();
        return false;
    }
    return saveText(path, out.str(), error);
}

QImage renderScene(QGraphicsScene* scene, QRectF area, double scale) {
    if (!area.isValid()) area = scene->itemsBoundingRect().adjusted(-20, -20, 20, 20);
    QSize size(std::max(1, static_cast<int>(std::ceil(area.width() * scale))),
               std::max(1, static_cast<int>(std::ceil(area.height() * scale))));
    if (size.width() > 8000 || size.height() > 8000) size.scale(8000, 8000, Qt::KeepAspectRatio);
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    scene->render(&p, QRectF(QPointF(0, 0), QSizeF(size)), area, Qt::KeepAspectRatio);
    return image;
}

bool exportFramePng(QGraphicsScene* scene, const QString& path, QString* error, QRectF area) {
    QByteArray bytes;  // in memory first: a short write of the PNG writer is not reported
    QBuffer buffer(&bytes);
    QString why = QStringLiteral("cannot render");
    if (buffer.open(QIODevice::WriteOnly) && renderScene(scene, area).save(&buffer, "PNG") &&
        writeFileAtomically(path, bytes, &why))
        return true;
    if (error) *error = QStringLiteral("%1: could not write the PNG: %2").arg(path, why);
    return false;
}

int exportFrameSequence(SimModel* model, QGraphicsScene* scene, const QString& dir, const QString& prefix,
                        QString* error, const std::function<bool(int, int)>& progress) {
    if (!QDir().mkpath(dir)) {
        if (error) *error = QStringLiteral("%1: cannot create the folder").arg(dir);
        return 0;
    }
    const int keep = model->time();
    model->pause();
    // One area for all frames, so the video does not jump.
    model->setTime(model->steps());
    const QRectF area = scene->itemsBoundingRect().adjusted(-20, -20, 20, 20);
    int written = 0;
    for (int t = 0; t <= model->steps(); ++t) {
        if (progress && !progress(t, model->steps())) break;
        model->setTime(t);
        const QString file = QDir(dir).filePath(QStringLiteral("%1%2.png").arg(prefix).arg(t, 4, 10, QChar('0')));
        if (!exportFramePng(scene, file, error, area)) break;
        ++written;
    }
    model->setTime(keep);
    return written;
}

}  // namespace fd
