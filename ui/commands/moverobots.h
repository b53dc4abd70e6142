#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

#include <QList>

namespace fd {

/// Moves robots to new positions; consecutive moves of one drag (same drag
/// id, same robots) merge into one undo step.
class MoveRobots : public Command {
public:
    MoveRobots(Document* doc, const QList<int>& robots, const QList<formation::Vec2>& positions, int dragId);
    void redo() override;
    void undo() override;
    int id() const override { return dragId_ < 0 ? -1 : static_cast<int>(MergeId::MoveRobots); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const QList<formation::Vec2>& p);
    QList<int> robots_;
    QList<formation::Vec2> old_, new_;
    int dragId_;
};

} // namespace fd
