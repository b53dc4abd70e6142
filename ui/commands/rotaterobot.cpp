#include "commands/rotaterobot.h"

#include "document.h"

namespace fd {

RotateRobot::RotateRobot(Document* doc, int robot, double theta, int dragId)
    : Command(doc, QObject::tr("Rotate robot %1").arg(robot + 1)),
      robot_(robot), old_(doc->scenario().robots[robot].theta), new_(theta), dragId_(dragId) {}

void RotateRobot::apply(double theta) {
    doc_->mutableScenario().robots[robot_].theta = theta;
    doc_->notify(Document::RobotPoses);
}

void RotateRobot::redo() { apply(new_); }
void RotateRobot::undo() { apply(old_); }

bool RotateRobot::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const RotateRobot*>(other);
    if (!o || o->dragId_ != dragId_ || o->robot_ != robot_) return false;
    new_ = o->new_;
    return true;
}

} // namespace fd
