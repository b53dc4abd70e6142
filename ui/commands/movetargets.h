#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

#include <QList>

namespace fd {

/// Moves desired positions p_i of the formation; one drag = one undo step.
class MoveTargets : public Command {
public:
    MoveTargets(Document* doc, const QList<int>& robots, const QList<formation::Vec2>& targets, int dragId);
    void redo() override;
    void undo() override;
    int id() const override { return dragId_ < 0 ? -1 : static_cast<int>(MergeId::MoveTargets); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const QList<formation::Vec2>& p);
    QList<int> robots_;
    QList<formation::Vec2> old_, new_;
    int dragId_;
};

} // namespace fd
