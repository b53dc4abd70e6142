#pragma once
// The window's two dock layouts (View > Layout), each remembered in QSettings:
//   Design   — the canvas first: the Checks on the left, the Parameters (with
//              the Undo History and Edge Suggestions as tabs) on the right, and
//              the plots and the Design dock as tabs of one low row below;
//   Analysis — the Inputs and Analysis plots side by side in a tall row below,
//              the Checks a tab beside the Parameters.
// The side docks take the full height; the canvas keeps at least half of the
// window's height in the Design layout.
// fitToScreen() places a restored (or the default) window geometry on the
// screen it will be shown on.

#include <QRect>
#include <QString>

class QMainWindow;

namespace fd {

enum class DockLayout { Design, Analysis };

/// "design" / "analysis": the key of a layout in QSettings and of its action.
QString layoutKey(DockLayout layout);
/// Arranges the docks of `window` (found by object name; missing ones are skipped) as `layout`, then
/// sizes them (sizeDocks). The window's minimum size is held while the docks move, so that a passing
/// arrangement (two docks side by side before they become tabs) never widens the window.
void arrangeDocks(QMainWindow* window, DockLayout layout);
/// The sizes of the arranged docks: side columns of a fifth of the width, the row below 30 % (Design)
/// or half (Analysis) of the height.
void sizeDocks(QMainWindow* window, DockLayout layout);
/// `wanted` moved and shrunk into `available` (a screen's available geometry, minus `frame`:
/// the title bar and borders a window manager adds around the client area).
QRect fitToScreen(QRect wanted, const QRect& available, const QMargins& frame = {});

}  // namespace fd
