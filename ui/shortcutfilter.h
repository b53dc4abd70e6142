#pragma once
// Lets the window's shortcuts work while a text field has focus. A QLineEdit
// (also the one inside a spin box) claims keys such as Ctrl+E (end of line on
// X11), Ctrl+Shift+F or Ctrl+0 through ShortcutOverride, so the window's action
// never fires. This filter, installed on the application by MainWindow, gives
// such a key to the window when one of the window's enabled actions has it,
// except for what text editing needs: keys without Ctrl/Alt/Meta (typing,
// Delete, Backspace, arrows, Space, Home), cut/copy/paste/select-all, word
// deletion and movement, and undo/redo while the field has its own to do.

#include <QObject>

class QWidget;

namespace fd {

class ShortcutFilter : public QObject {
    Q_OBJECT
public:
    /// Acts on key events of text fields inside `window`.
    explicit ShortcutFilter(QWidget* window);
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* window_;
};

}  // namespace fd
