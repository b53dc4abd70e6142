#include "commands/changeparameter.h"

namespace fd {

namespace {
QString paramName(Param p) {
    const formation::ParameterSpec* spec = Document::spec(p);
    if (spec) return QString::fromUtf8(spec->symbol);
    return p == Param::RotationDivisions ? QObject::tr("rotation divisions m") : QObject::tr("horizon");
}
}  // namespace

ChangeParameter::ChangeParameter(Document* doc, Param param, double value)
    : Command(doc, QObject::tr("Set %1 = %2").arg(paramName(param)).arg(value)), param_(param),
      old_(Document::parameter(doc->scenario(), param)), new_(value) {}

void ChangeParameter::redo() {
    Document::setParameter(doc_->mutableScenario(), param_, new_);
    doc_->notify(Document::Parameters);
}

void ChangeParameter::undo() {
    Document::setParameter(doc_->mutableScenario(), param_, old_);
    doc_->notify(Document::Parameters);
}

}  // namespace fd
