#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

namespace fd {

/// Makes robot i the leader: robots 1 and i swap numbers (poses, desired
/// positions and edge ends), and edges into the new leader are dropped (the
/// leader follows d_1(t) and observes no robot, eq. (9)).
class SetLeader : public Command {
public:
    SetLeader(Document* doc, int robot);
    void redo() override;
    void undo() override;
    int droppedEdges() const { return dropped_; }

private:
    void apply(const formation::Scenario& from);
    formation::Scenario old_, new_;
    int dropped_ = 0;
};

}  // namespace fd
