#include "commands/removerobots.h"

#include "document.h"

#include <QStringList>
#include <algorithm>

namespace fd {

namespace {
/// "Delete robot 3", "Delete robots 2, 4, 5", "Delete robots 1, 2, 3 … (12 robots)" (1-based, sorted).
QString deleteText(QList<int> robots, int edges) {
    if (robots.isEmpty()) return QObject::tr("Delete %n edge(s)", nullptr, edges);
    std::sort(robots.begin(), robots.end());
    QStringList names;
    for (int k = 0; k < std::min<qsizetype>(robots.size(), 6); ++k) names << QString::number(robots[k] + 1);
    QString list = names.join(", ");
    if (robots.size() > 6) list += QObject::tr(" \u2026 (%1 robots)").arg(robots.size());
    return robots.size() == 1 ? QObject::tr("Delete robot %1").arg(list) : QObject::tr("Delete robots %1").arg(list);
}
}  // namespace

RemoveRobots::RemoveRobots(Document* doc, const QList<int>& robots, const QList<int>& edges)
    : Command(doc, deleteText(robots, static_cast<int>(edges.size()))) {
    const auto& s = doc->scenario();
    oldRobots_ = s.robots;
    oldFormation_ = s.formation;
    oldEdges_ = s.edges;
    const int n = s.robotCount();
    std::vector<int> newIndex(n, -1);
    for (int i = 0, k = 0; i < n; ++i)
        if (!robots.contains(i)) {
            newIndex[i] = k++;
            newRobots_.push_back(s.robots[i]);
            if (i < static_cast<int>(s.formation.size())) newFormation_.push_back(s.formation[i]);
        }
    for (int e = 0; e < static_cast<int>(s.edges.size()); ++e) {
        const formation::Edge& ed = s.edges[e];
        if (edges.contains(e) || ed.from < 0 || ed.to < 0 || ed.from >= n || ed.to >= n) continue;
        if (newIndex[ed.from] < 0 || newIndex[ed.to] < 0) continue;
        newEdges_.push_back({newIndex[ed.from], newIndex[ed.to]});
    }
}

void RemoveRobots::apply(const std::vector<formation::RobotPose>& r, const std::vector<formation::Vec2>& f,
                         const std::vector<formation::Edge>& e) {
    auto& s = doc_->mutableScenario();
    const bool countChanged = r.size() != s.robots.size();
    s.robots = r;
    s.formation = f;
    s.edges = e;
    Document::Changes what = Document::Edges;
    if (countChanged) what |= Document::RobotSet | Document::RobotPoses | Document::Formation;
    doc_->notify(what);
}

void RemoveRobots::redo() { apply(newRobots_, newFormation_, newEdges_); }
void RemoveRobots::undo() { apply(oldRobots_, oldFormation_, oldEdges_); }

}  // namespace fd
