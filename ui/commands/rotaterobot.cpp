#include "commands/rotaterobot.h"

#include "document.h"

namespace fd {

RotateRobot::RotateRobot(Document* doc, int robot, double theta, int dragId)
    : DragCommand(doc, QObject::tr("Rotate robot %1").arg(robot + 1), MergeId::RotateRobot, robot,
                  doc->scenario().robots[robot].theta, theta, dragId) {}

void RotateRobot::apply(const double& theta) {
    doc_->mutableScenario().robots[key_].theta = theta;
    doc_->notify(Document::RobotPoses);
}

}  // namespace fd
