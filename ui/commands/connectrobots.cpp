#include "commands/connectrobots.h"

#include "document.h"

namespace fd {

ConnectRobots::ConnectRobots(Document* doc, formation::Edge edge)
    : Command(doc, QObject::tr("Connect %1 \u2192 %2").arg(edge.from + 1).arg(edge.to + 1)), edge_(edge) {}

void ConnectRobots::redo() {
    doc_->mutableScenario().edges.push_back(edge_);
    doc_->notify(Document::Edges);
}

void ConnectRobots::undo() {
    doc_->mutableScenario().edges.pop_back();
    doc_->notify(Document::Edges);
}

}  // namespace fd
