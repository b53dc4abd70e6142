#include "commands/movetargets.h"

#include "document.h"

namespace fd {

MoveTargets::MoveTargets(Document* doc, const QList<int>& robots, const QList<formation::Vec2>& targets,
                         int dragId)
    : Command(doc, robots.size() == 1 ? QObject::tr("Move target of robot %1").arg(robots.front() + 1)
                                      : QObject::tr("Move %1 targets").arg(robots.size())),
      robots_(robots), new_(targets), dragId_(dragId) {
    for (int i : robots) old_.push_back(doc->scenario().formation[i]);
}

void MoveTargets::apply(const QList<formation::Vec2>& p) {
    auto& f = doc_->mutableScenario().formation;
    for (int k = 0; k < robots_.size(); ++k) f[robots_[k]] = p[k];
    doc_->notify(Document::Formation);
}

void MoveTargets::redo() { apply(new_); }
void MoveTargets::undo() { apply(old_); }

bool MoveTargets::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const MoveTargets*>(other);
    if (!o || o->dragId_ != dragId_ || o->robots_ != robots_) return false;
    new_ = o->new_;
    return true;
}

} // namespace fd
