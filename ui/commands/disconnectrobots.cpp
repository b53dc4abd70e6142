#include "commands/disconnectrobots.h"

#include "document.h"

namespace fd {

DisconnectRobots::DisconnectRobots(Document* doc, const QList<int>& edges)
    : Command(doc, edges.size() == 1 ? QObject::tr("Disconnect %1 \u2192 %2")
                                           .arg(doc->scenario().edges[edges.front()].from + 1)
                                           .arg(doc->scenario().edges[edges.front()].to + 1)
                                     : QObject::tr("Disconnect %1 edges").arg(edges.size())),
      old_(doc->scenario().edges) {
    for (int e = 0; e < static_cast<int>(old_.size()); ++e)
        if (!edges.contains(e)) new_.push_back(old_[e]);
}

void DisconnectRobots::redo() {
    doc_->mutableScenario().edges = new_;
    doc_->notify(Document::Edges);
}

void DisconnectRobots::undo() {
    doc_->mutableScenario().edges = old_;
    doc_->notify(Document::Edges);
}

}  // namespace fd
