#include "panels/expressionfield.h"

#include "formation/expression.h"

#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

namespace fd {

ExpressionField::ExpressionField(const QString& name, QWidget* parent)
    : QWidget(parent), name_(name), edit_(new QLineEdit(this)), errorLabel_(new QLabel(this)) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(0, 0, 0, 0);
    lay->setSpacing(2);
    lay->addWidget(edit_);
    lay->addWidget(errorLabel_);
    errorLabel_->setWordWrap(true);
    errorLabel_->setStyleSheet("color: #b3261e; font-size: 11px;");
    errorLabel_->hide();
    edit_->setClearButtonEnabled(false);
    connect(edit_, &QLineEdit::textEdited, this, &ExpressionField::validate);
    connect(edit_, &QLineEdit::editingFinished, this, [this] {
        validate();
        if (!isValid() || text() == documentValue_) return;
        emit committed(text());
        // The document's undo stack owns the committed text now. Left in the field's own history,
        // Ctrl+Z would undo the typing there (the shortcut filter leaves a field its own undo) and
        // commit the old text as a new edit instead of undoing the document's.
        clearHistory();
    });
}

void ExpressionField::clearHistory() {
    const int cursor = edit_->cursorPosition();
    edit_->setText(edit_->text());  // QLineEdit::setText clears the undo/redo history
    edit_->setCursorPosition(cursor);
}

QString ExpressionField::text() const { return edit_->text().trimmed(); }

void ExpressionField::setDocumentValue(const QString& text) {
    documentValue_ = text;
    if (edit_->hasFocus() && !isValid()) return;
    if (edit_->text() != text) edit_->setText(text);
    validate();
}

void ExpressionField::setHorizon(int steps) {
    steps_ = steps;
    validate();
}

void ExpressionField::validate() {
    const std::string err = formation::checkExpression(name_.toStdString(), text().toStdString(), steps_);
    error_ = QString::fromStdString(err);
    if (error_.isEmpty()) {
        edit_->setStyleSheet(QString());
        errorLabel_->hide();
    } else {
        edit_->setStyleSheet("QLineEdit { border: 1px solid #d93025; background: #fdecea; }");
        errorLabel_->setText(tr("%1 \u2014 the scenario keeps \u201c%2\u201d.").arg(error_, documentValue_));
        errorLabel_->show();
    }
    emit previewChanged(text());  // also when invalid: the preview drops the text it showed before
}

}  // namespace fd
