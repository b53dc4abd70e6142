#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

#include <QList>
#include <vector>

namespace fd {

/// Removes edges (by index into Scenario::edges); undo restores the order.
class DisconnectRobots : public Command {
public:
    DisconnectRobots(Document* doc, const QList<int>& edges);
    void redo() override;
    void undo() override;

private:
    std::vector<formation::Edge> old_, new_;
};

}  // namespace fd
