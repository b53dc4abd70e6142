#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

#include <QList>

namespace fd {

/// Moves desired positions p_i of the formation; one drag = one undo step.
class MoveTargets : public DragCommand<QList<int>, QList<formation::Vec2>> {
public:
    MoveTargets(Document* doc, const QList<int>& robots, const QList<formation::Vec2>& targets, int dragId);

private:
    void apply(const QList<formation::Vec2>& p) override;
};

}  // namespace fd
