#include "commands/renamescenario.h"

#include "document.h"

namespace fd {

RenameScenario::RenameScenario(Document* doc, std::string name)
    : Command(doc, QObject::tr("Rename scenario")), old_(doc->scenario().name), new_(std::move(name)) {}

void RenameScenario::redo() {
    doc_->mutableScenario().name = new_;
    doc_->notify(Document::Name);
}

void RenameScenario::undo() {
    doc_->mutableScenario().name = old_;
    doc_->notify(Document::Name);
}

}  // namespace fd
