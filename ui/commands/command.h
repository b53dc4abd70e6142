#pragma once
// Base of the designer's undo commands: one small verb-named class per edit,
// each in its own file. A command changes Document::mutableScenario() in
// redo()/undo() and then calls Document::notify() with what it touched.

#include <QUndoCommand>

#include <utility>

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

/// A command that sets one value (of what `Key` names) during a drag: redo
/// applies the new value, undo the old one, and consecutive commands of one
/// drag (same dragId >= 0, same key) merge into one undo step. A subclass
/// only says how a value is written (apply) and which MergeId it uses.
template <class Key, class Value>
class DragCommand : public Command {
public:
    void redo() override { apply(new_); }
    void undo() override { apply(old_); }
    int id() const override { return dragId_ < 0 ? -1 : static_cast<int>(merge_); }
    bool mergeWith(const QUndoCommand* other) override {
        // QUndoStack only offers commands with the same id(), i.e. the same subclass.
        const auto* o = dynamic_cast<const DragCommand*>(other);
        if (!o || o->merge_ != merge_ || o->dragId_ != dragId_ || o->key_ != key_) return false;
        new_ = o->new_;
        return true;
    }

protected:
    DragCommand(Document* doc, const QString& text, MergeId merge, Key key, Value oldValue, Value newValue, int dragId)
        : Command(doc, text), key_(std::move(key)), old_(std::move(oldValue)), new_(std::move(newValue)),
          dragId_(dragId), merge_(merge) {}
    virtual void apply(const Value& v) = 0;

    Key key_;

private:
    Value old_, new_;
    int dragId_;
    MergeId merge_;
};

}  // namespace fd
