#include "commands/changeparameter.h"

namespace fd {

namespace {
QString paramName(Param p) {
    switch (p) {
    case Param::Kappa: return QStringLiteral("\u03ba");
    case Param::K: return QStringLiteral("k");
    case Param::VBar: return QStringLiteral("v\u0304");
    case Param::Step: return QStringLiteral("s");
    case Param::KappaPhi: return QStringLiteral("\u03ba_\u03c6");
    case Param::Radius: return QStringLiteral("r");
    case Param::Steps: return QObject::tr("horizon");
    }
    return {};
}
} // namespace

ChangeParameter::ChangeParameter(Document* doc, Param param, double value)
    : Command(doc, QObject::tr("Set %1 = %2").arg(paramName(param)).arg(value)),
      param_(param), old_(Document::parameter(doc->scenario(), param)), new_(value) {}

void ChangeParameter::redo() {
    Document::setParameter(doc_->mutableScenario(), param_, new_);
    doc_->notify(Document::Parameters);
}

void ChangeParameter::undo() {
    Document::setParameter(doc_->mutableScenario(), param_, old_);
    doc_->notify(Document::Parameters);
}

} // namespace fd
