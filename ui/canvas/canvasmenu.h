#pragma once
// The canvas's context menu: on a robot (delete, set as leader, connect from
// it), on an edge (delete, reverse) and on the empty canvas (add a robot
// there, fit to view, and the view's context actions such as the
// suggestions). Built for one right click by CanvasView.

class QMenu;
class QPoint;

namespace fd::canvas {

class CanvasView;

/// A menu for a right click at viewport position `at` (the caller owns it).
QMenu* createCanvasMenu(CanvasView* view, QPoint at);

}  // namespace fd::canvas
