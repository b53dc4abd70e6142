#pragma once
// A line edit for one component of d_1(t), validated as you type with
// formation::checkExpression: an invalid text turns the field red and shows
// the error below it; the document keeps the last valid expression. A committed
// text leaves the field's own undo history: Ctrl+Z then undoes the document.

#include <QWidget>

class QLabel;
class QLineEdit;

namespace fd {

class ExpressionField : public QWidget {
    Q_OBJECT
public:
    /// `name` is the scenario path used in errors ("leader_velocity.x").
    ExpressionField(const QString& name, QWidget* parent = nullptr);
    QLineEdit* lineEdit() const { return edit_; }
    QString text() const;
    /// Shows the document's value (no signal). Keeps the user's text while it is being edited and invalid.
    void setDocumentValue(const QString& text);
    void setHorizon(int steps);
    bool isValid() const { return error_.isEmpty(); }
    QString error() const { return error_; }

signals:
    /// The user finished editing (Enter / focus out) with a valid, new text.
    void committed(const QString& text);
    /// The typed text was validated (valid or not, see isValid()): for a live preview.
    void previewChanged(const QString& text);

private:
    void validate();
    void clearHistory();
    QString name_;
    QLineEdit* edit_;
    QLabel* errorLabel_;
    QString error_;
    QString documentValue_;
    int steps_ = 120;
};

}  // namespace fd
