#include "commands/changeexpression.h"

#include "document.h"

namespace fd {

ChangeExpression::ChangeExpression(Document* doc, int axis, std::string text)
    : Command(doc, QObject::tr("Set d_1%1(t) = %2").arg(axis + 1).arg(QString::fromStdString(text))), axis_(axis),
      old_(axis == 0 ? doc->scenario().leaderVelocity.x : doc->scenario().leaderVelocity.y), new_(std::move(text)) {}

void ChangeExpression::apply(const std::string& text) {
    auto& v = doc_->mutableScenario().leaderVelocity;
    (axis_ == 0 ? v.x : v.y) = text;
    doc_->notify(Document::LeaderVelocity);
}

void ChangeExpression::redo() { apply(new_); }
void ChangeExpression::undo() { apply(old_); }

}  // namespace fd
