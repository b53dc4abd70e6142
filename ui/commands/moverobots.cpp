#include "commands/moverobots.h"

#include "document.h"

namespace fd {

MoveRobots::MoveRobots(Document* doc, const QList<int>& robots, const QList<formation::Vec2>& positions,
                       int dragId)
    : Command(doc, robots.size() == 1 ? QObject::tr("Move robot %1").arg(robots.front() + 1)
                                      : QObject::tr("Move %1 robots").arg(robots.size())),
      robots_(robots), new_(positions), dragId_(dragId) {
    for (int i : robots) old_.push_back({doc->scenario().robots[i].x, doc->scenario().robots[i].y});
}

void MoveRobots::apply(const QList<formation::Vec2>& p) {
    auto& s = doc_->mutableScenario();
    for (int k = 0; k < robots_.size(); ++k) {
        s.robots[robots_[k]].x = p[k].x;
        s.robots[robots_[k]].y = p[k].y;
    }
    doc_->notify(Document::RobotPoses);
}

void MoveRobots::redo() { apply(new_); }
void MoveRobots::undo() { apply(old_); }

bool MoveRobots::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const MoveRobots*>(other);
    if (!o || o->dragId_ != dragId_ || o->robots_ != robots_) return false;
    new_ = o->new_;
    return true;
}

} // namespace fd
