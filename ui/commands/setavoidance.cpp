#include "commands/toggleavoidance.h"

#include "document.h"

namespace fd {

ToggleAvoidance::ToggleAvoidance(Document* doc, bool enabled)
    : Command(doc, enabled ? QObject::tr("Enable collision avoidance") : QObject::tr("Disable collision avoidance")),
      enabled_(enabled) {}

void ToggleAvoidance::apply(bool on) {
    doc_->mutableScenario().avoidance.enabled = on;
    doc_->notify(Document::Parameters);
}

void ToggleAvoidance::redo() { apply(enabled_); }
void ToggleAvoidance::undo() { apply(!enabled_); }

} // namespace fd
