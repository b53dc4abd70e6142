#include "commands/setavoidance.h"

#include "document.h"

namespace fd {

SetAvoidance::SetAvoidance(Document* doc, bool enabled)
    : Command(doc, enabled ? QObject::tr("Enable collision avoidance") : QObject::tr("Disable collision avoidance")),
      old_(doc->scenario().avoidance.enabled), new_(enabled) {}

void SetAvoidance::apply(bool on) {
    doc_->mutableScenario().avoidance.enabled = on;
    doc_->notify(Document::Parameters);
}

void SetAvoidance::redo() { apply(new_); }
void SetAvoidance::undo() { apply(old_); }

}  // namespace fd
