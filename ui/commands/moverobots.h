#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

#include <QList>

namespace fd {

/// Moves robots to new positions; consecutive moves of one drag (same drag
/// id, same robots) merge into one undo step.
class MoveRobots : public DragCommand<QList<int>, QList<formation::Vec2>> {
public:
    MoveRobots(Document* doc, const QList<int>& robots, const QList<formation::Vec2>& positions, int dragId);

private:
    void apply(const QList<formation::Vec2>& p) override;
};

}  // namespace fd
