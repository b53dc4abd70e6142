#include "commands/setleader.h"

#include "document.h"

#include <utility>

namespace fd {

SetLeader::SetLeader(Document* doc, int robot)
    : Command(doc, QObject::tr("Set robot %1 as leader").arg(robot + 1)), old_(doc->scenario()), new_(old_) {
    std::swap(new_.robots[0], new_.robots[robot]);
    std::swap(new_.formation[0], new_.formation[robot]);
    auto swapped = [robot](int v) { return v == robot ? 0 : v == 0 ? robot : v; };
    new_.edges.clear();
    for (const formation::Edge& e : old_.edges) {
        const formation::Edge s{swapped(e.from), swapped(e.to)};
        if (s.to == 0)
            ++dropped_;
        else
            new_.edges.push_back(s);
    }
}

void SetLeader::apply(const formation::Scenario& from) {
    formation::Scenario& s = doc_->mutableScenario();
    s.robots = from.robots;
    s.formation = from.formation;
    s.edges = from.edges;
    doc_->notify(Document::RobotPoses | Document::RobotSet | Document::Formation | Document::Edges);
}

void SetLeader::redo() { apply(new_); }
void SetLeader::undo() { apply(old_); }

}  // namespace fd
