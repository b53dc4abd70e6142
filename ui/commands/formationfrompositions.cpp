#include "commands/formationfrompositions.h"

#include "document.h"

namespace fd {

FormationFromPositions::FormationFromPositions(Document* doc)
    : Command(doc, QObject::tr("Formation from current positions")), old_(doc->scenario().formation) {
    const auto& r = doc->scenario().robots;
    for (const auto& p : r) new_.push_back({p.x - r.front().x, p.y - r.front().y});
}

void FormationFromPositions::redo() {
    doc_->mutableScenario().formation = new_;
    doc_->notify(Document::Formation);
}

void FormationFromPositions::undo() {
    doc_->mutableScenario().formation = old_;
    doc_->notify(Document::Formation);
}

}  // namespace fd
