#pragma once
// The core's one thread pool: every parallel part runs on oneTBB. A study
// (sweep, estimate, edge ranking) runs its loop inside an arena of the
// threads it was given; the parallel loops nested in it (the rows of the
// Theorem 1 series, core/src/theorem1_rows.cpp) run in that same arena, so a
// caller's thread count bounds every level (docs/architecture.md, "Threads").

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <utility>

namespace formation::detail {

/// The threads a study runs on: `requested` when > 0, else every core; never
/// more than the cores (the results never depend on it).
inline int threadCount(int requested) {
    const int cores = std::max(1, tbb::info::default_concurrency());
    return requested > 0 ? std::min(requested, cores) : cores;
}

/// Runs `body` in an arena of threadCount(requested) threads.
template <class F>
void onThreads(int requested, F&& body) {
    tbb::task_arena arena(threadCount(requested));
    arena.execute(std::forward<F>(body));
}

}  // namespace formation::detail
