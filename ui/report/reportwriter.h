#pragma once
// File > Export > Report... and `formation-designer --report OUT.pdf FILE`:
// a PDF of the open design and its analysis, all in vector graphics:
//   1. the scenario: the canvas (design, trails), the parameters, the graph;
//   2. every check of the Checks dock with its figures, its state and the
//      equation it comes from; rho(M) and the settling steps;
//   3. the plots: the inputs of the robot the Inputs plot shows (Fig. 8),
//      ||x - x*|| with the Theorem 1 bound, the formation errors with the
//      Lemma 1 bound, the minimum distance;
//   4. the Design dock's sweep and trade-off and the estimate of E, when present.
// Rendered into memory and written atomically (atomicwrite.h).

#include <QString>

namespace fd {

class MainWindow;
class SimDocks;

/// Needs a finished analysis (SimDocks::model()->result()->complete).
bool writeReport(MainWindow* window, SimDocks* sim, const QString& path, QString* error);

}  // namespace fd
