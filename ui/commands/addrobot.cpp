#include "commands/addrobot.h"

#include "document.h"

namespace fd {

AddRobot::AddRobot(Document* doc, formation::RobotPose pose, formation::Vec2 target)
    : Command(doc, QObject::tr("Add robot")), pose_(pose), target_(target) {}

void AddRobot::redo() {
    auto& s = doc_->mutableScenario();
    s.robots.push_back(pose_);
    s.formation.push_back(target_);
    doc_->notify(Document::RobotSet | Document::RobotPoses | Document::Formation);
}

void AddRobot::undo() {
    auto& s = doc_->mutableScenario();
    s.robots.pop_back();
    s.formation.pop_back();
    doc_->notify(Document::RobotSet | Document::RobotPoses | Document::Formation);
}

}  // namespace fd
