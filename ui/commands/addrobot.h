#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

namespace fd {

/// Appends robot n+1 with pose `pose` and desired position `target`.
class AddRobot : public Command {
public:
    AddRobot(Document* doc, formation::RobotPose pose, formation::Vec2 target);
    void redo() override;
    void undo() override;

private:
    formation::RobotPose pose_;
    formation::Vec2 target_;
};

}  // namespace fd
