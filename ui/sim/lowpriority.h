#pragma once
// The designer's computations run below the UI thread: on a 2-core machine a
// 10 000-robot analysis would otherwise take the cores the canvas needs to
// play and drag. No Qt here (oneTBB's headers and Qt's `emit` do not mix).

#include <functional>

namespace fd {

/// Drops the calling thread to nice +10 (Linux, where the nice value is per
/// thread and threads it starts inherit it); once per thread.
void lowerThisThread();

/// Runs `work` on the calling thread inside the designer's oneTBB arena: the
/// parallel loops in it (the Theorem 1 rows, core/src/parallel.h) run on
/// oneTBB threads that drop to nice +10 as they join.
void runBelowTheUi(const std::function<void()>& work);

}  // namespace fd
