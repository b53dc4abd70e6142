#pragma once
#include "commands/command.h"

namespace fd {

/// Sets robot i's heading theta_i; consecutive rotations of one gesture merge.
class RotateRobot : public DragCommand<int, double> {
public:
    RotateRobot(Document* doc, int robot, double theta, int dragId);

private:
    void apply(const double& theta) override;
};

}  // namespace fd
