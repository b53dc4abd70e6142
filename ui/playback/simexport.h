#pragma once
// Exports of a simulation: trajectories as CSV (the columns of
// `formation-cli simulate --csv`, written by the core's CsvWriter), the robot
// commands (`formation-cli commands`, the core's CommandsWriter), the
// current frame as PNG, and a PNG per t for making videos.

#include "sim/simmodel.h"

#include <QImage>
#include <QString>

#include <functional>

class QGraphicsScene;

namespace fd {

/// Runs the scenario again and writes `t,robot,x,y,theta,u1,u2,u3` rows
/// (twin = true: the unquantized twin, like --unquantized). Atomic (QSaveFile).
bool writeTrajectoryCsv(const formation::Scenario& scenario, const QString& path, bool twin, QString* error);

/// Runs the scenario again and writes the robot commands of `formation-cli
/// commands` (formation/commands.h): JSON when `path` ends in .json, else CSV.
/// Atomic (QSaveFile).
bool writeRobotCommands(const formation::Scenario& scenario, const QString& path, QString* error);

/// Renders the scene's items (or `area`, when valid) at `scale` pixels per scene unit on white.
QImage renderScene(QGraphicsScene* scene, QRectF area = {}, double scale = 2.0);

bool exportFramePng(QGraphicsScene* scene, const QString& path, QString* error, QRectF area = {});

/// Sets t = 0..N on the model and writes dir/prefix0000.png …; restores t.
/// `progress(t, N)` may return false to stop. Returns the number of frames written.
int exportFrameSequence(SimModel* model, QGraphicsScene* scene, const QString& dir, const QString& prefix,
                        QString* error, const std::function<bool(int, int)>& progress = {});

}  // namespace fd
