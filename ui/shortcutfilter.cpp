#include "shortcutfilter.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QKeyEvent>
#include <QLineEdit>
#include <QWidget>

namespace fd {

namespace {

/// Keys a line edit needs for editing text, whatever the window binds.
bool isEditingKey(QKeyEvent* e, QLineEdit* edit) {
    using K = QKeySequence;
    for (K::StandardKey k : {K::Cut, K::Copy, K::Paste, K::SelectAll, K::DeleteStartOfWord, K::DeleteEndOfWord,
                             K::MoveToNextWord, K::MoveToPreviousWord, K::SelectNextWord, K::SelectPreviousWord})
        if (e->matches(k)) return true;
    if (e->matches(K::Undo)) return edit && edit->isUndoAvailable();
    if (e->matches(K::Redo)) return edit && edit->isRedoAvailable();
    return false;
}

bool windowHasShortcut(QWidget* window, const QKeySequence& key) {
    QList<QAction*> actions = window->findChildren<QAction*>();
    for (QWidget* w : window->findChildren<QWidget*>()) actions += w->actions();
    for (QAction* a : actions)
        if (a->isEnabled() && a->shortcutContext() != Qt::WidgetShortcut && a->shortcuts().contains(key)) return true;
    return false;
}

}  // namespace

ShortcutFilter::ShortcutFilter(QWidget* window) : QObject(window), window_(window) {}

bool ShortcutFilter::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::ShortcutOverride) return false;
    auto* w = qobject_cast<QWidget*>(watched);
    if (!w || w->window() != window_) return false;
    QLineEdit* edit = qobject_cast<QLineEdit*>(w);
    if (auto* spin = qobject_cast<QAbstractSpinBox*>(w)) edit = spin->findChild<QLineEdit*>();
    if (!edit) return false;
    auto* key = static_cast<QKeyEvent*>(event);
    if (!(key->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier))) return false;
    if (isEditingKey(key, edit)) return false;
    if (!windowHasShortcut(window_, QKeySequence(key->keyCombination()))) return false;
    event->ignore();  // not claimed by the field: the shortcut map triggers the window's action
    return true;
}

}  // namespace fd
