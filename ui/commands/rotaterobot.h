#pragma once
#include "commands/command.h"

namespace fd {

/// Sets robot i's heading theta_i; consecutive rotations of one gesture merge.
class RotateRobot : public Command {
public:
    RotateRobot(Document* doc, int robot, double theta, int dragId);
    void redo() override;
    void undo() override;
    int id() const override { return dragId_ < 0 ? -1 : static_cast<int>(MergeId::RotateRobot); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(double theta);
    int robot_;
    double old_, new_;
    int dragId_;
};

} // namespace fd
