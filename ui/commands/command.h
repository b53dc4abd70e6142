#pragma once
// Base of the designer's undo commands: one small verb-named class per edit,
// each in its own file. A command changes Document::mutableScenario() in
// redo()/undo() and then calls Document::notify() with what it touched.

#include <QUndoCommand>

namespace fd {

class Document;

/// QUndoCommand::id() values of the mergeable commands (one drag = one step).
enum class MergeId { MoveRobots = 1, RotateRobot, MoveTargets };

class Command : public QUndoCommand {
public:
    Command(Document* doc, const QString& text) : QUndoCommand(text), doc_(doc) {}

protected:
    Document* doc_;
};

} // namespace fd
