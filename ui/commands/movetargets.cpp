#include "commands/movetargets.h"

#include "document.h"

namespace fd {

namespace {
QList<formation::Vec2> targetsOf(const Document* doc, const QList<int>& robots) {
    QList<formation::Vec2> p;
    for (int i : robots) p.push_back(doc->scenario().formation[i]);
    return p;
}
}  // namespace

MoveTargets::MoveTargets(Document* doc, const QList<int>& robots, const QList<formation::Vec2>& targets, int dragId)
    : DragCommand(doc,
                  robots.size() == 1 ? QObject::tr("Move target of robot %1").arg(robots.front() + 1)
                                     : QObject::tr("Move %1 targets").arg(robots.size()),
                  MergeId::MoveTargets, robots, targetsOf(doc, robots), targets, dragId) {}

void MoveTargets::apply(const QList<formation::Vec2>& p) {
    auto& f = doc_->mutableScenario().formation;
    for (int k = 0; k < key_.size(); ++k) f[key_[k]] = p[k];
    doc_->notify(Document::Formation);
}

}  // namespace fd
