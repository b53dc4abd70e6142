#include "commands/setlaw.h"

#include "document.h"

namespace fd {

SetLaw::SetLaw(Document* doc, formation::Law law)
    : Command(doc, law == formation::Law::Proposed ? QObject::tr("Use proposed law (9)")
                                                   : QObject::tr("Use existing law (5)")),
      old_(doc->scenario().controller.law), new_(law) {}

void SetLaw::redo() {
    doc_->mutableScenario().controller.law = new_;
    doc_->notify(Document::Parameters);
}

void SetLaw::undo() {
    doc_->mutableScenario().controller.law = old_;
    doc_->notify(Document::Parameters);
}

} // namespace fd
