#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

#include <QList>
#include <vector>

namespace fd {

/// Removes robots (and every edge touching them) plus the given edges, then
/// renumbers the remaining robots. Undo restores the exact previous lists.
class RemoveRobots : public Command {
public:
    RemoveRobots(Document* doc, const QList<int>& robots, const QList<int>& edges);
    void redo() override;
    void undo() override;

private:
    void apply(const std::vector<formation::RobotPose>& r, const std::vector<formation::Vec2>& f,
               const std::vector<formation::Edge>& e);
    std::vector<formation::RobotPose> oldRobots_, newRobots_;
    std::vector<formation::Vec2> oldFormation_, newFormation_;
    std::vector<formation::Edge> oldEdges_, newEdges_;
};

}  // namespace fd
