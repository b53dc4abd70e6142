#include "commands/setvelocitybound.h"

#include "document.h"

namespace fd {

SetVelocityBound::SetVelocityBound(Document* doc, std::optional<double> bound)
    : Command(doc, bound ? QObject::tr("Declare d\u0304\u2081 = %1").arg(*bound)
                         : QObject::tr("Clear the declared d\u0304\u2081")),
      old_(doc->scenario().leaderVelocity.bound), new_(bound) {}

void SetVelocityBound::apply(std::optional<double> bound) {
    doc_->mutableScenario().leaderVelocity.bound = bound;
    doc_->notify(Document::LeaderVelocity);
}

void SetVelocityBound::redo() { apply(new_); }
void SetVelocityBound::undo() { apply(old_); }

}  // namespace fd
