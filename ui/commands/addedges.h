#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

#include <vector>

namespace fd {

/// Adds several directed edges j -> i in one undo step (a suggestion applied:
/// the (C1) repair, an edge the ranking proposes). The caller
/// (Document::addEdges) refuses self-loops, edges into the leader and duplicates.
class AddEdges : public Command {
public:
    AddEdges(Document* doc, std::vector<formation::Edge> edges, const QString& text);
    void redo() override;
    void undo() override;

private:
    std::vector<formation::Edge> edges_;
};

}  // namespace fd
