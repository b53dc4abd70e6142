#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

namespace fd {

/// Adds the directed edge j -> i (robot i observes robot j, j in N_i).
/// The caller (Document::connectRobots) refuses self-loops and duplicates.
class ConnectRobots : public Command {
public:
    ConnectRobots(Document* doc, formation::Edge edge);
    void redo() override;
    void undo() override;

private:
    formation::Edge edge_;
};

}  // namespace fd
