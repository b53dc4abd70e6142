#pragma once
// Help > Keyboard Shortcuts: every action of the window that has a key,
// listed from the actions themselves (so the list cannot go stale), with the
// canvas gestures that are not actions.

#include <QDialog>

class QTableWidget;

namespace fd {

class ShortcutsDialog : public QDialog {
    Q_OBJECT
public:
    explicit ShortcutsDialog(QWidget* window);
    QTableWidget* table() const { return table_; }

private:
    QTableWidget* table_;
};

}  // namespace fd
