#include "commands/moverobots.h"

#include "document.h"

namespace fd {

namespace {
QList<formation::Vec2> positionsOf(const Document* doc, const QList<int>& robots) {
    QList<formation::Vec2> p;
    for (int i : robots) p.push_back({doc->scenario().robots[i].x, doc->scenario().robots[i].y});
    return p;
}
}  // namespace

MoveRobots::MoveRobots(Document* doc, const QList<int>& robots, const QList<formation::Vec2>& positions, int dragId)
    : DragCommand(doc,
                  robots.size() == 1 ? QObject::tr("Move robot %1").arg(robots.front() + 1)
                                     : QObject::tr("Move %1 robots").arg(robots.size()),
                  MergeId::MoveRobots, robots, positionsOf(doc, robots), positions, dragId) {}

void MoveRobots::apply(const QList<formation::Vec2>& p) {
    auto& s = doc_->mutableScenario();
    for (int k = 0; k < key_.size(); ++k) {
        s.robots[key_[k]].x = p[k].x;
        s.robots[key_[k]].y = p[k].y;
    }
    doc_->notify(Document::RobotPoses);
}

}  // namespace fd
