#include "commands/addedges.h"

#include "document.h"

namespace fd {

AddEdges::AddEdges(Document* doc, std::vector<formation::Edge> edges, const QString& text)
    : Command(doc, text), edges_(std::move(edges)) {}

void AddEdges::redo() {
    auto& e = doc_->mutableScenario().edges;
    e.insert(e.end(), edges_.begin(), edges_.end());
    doc_->notify(Document::Edges);
}

void AddEdges::undo() {
    auto& e = doc_->mutableScenario().edges;
    e.resize(e.size() - edges_.size());  // redo appended them last
    doc_->notify(Document::Edges);
}

}  // namespace fd
