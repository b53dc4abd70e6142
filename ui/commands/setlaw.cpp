#include "commands/setlaw.h"

#include "document.h"

namespace fd {

SetLaw::SetLaw(Document* doc, formation::Law law)
    : Command(doc, QObject::tr("Use %1 law %2")
                       .arg(QString::fromUtf8(formation::lawOf(law).key()),
                            QString::fromUtf8(formation::lawOf(law).equation()))),
      old_(doc->scenario().controller.law), new_(law) {}

void SetLaw::redo() {
    doc_->mutableScenario().controller.law = new_;
    doc_->notify(Document::Parameters);
}

void SetLaw::undo() {
    doc_->mutableScenario().controller.law = old_;
    doc_->notify(Document::Parameters);
}

}  // namespace fd
