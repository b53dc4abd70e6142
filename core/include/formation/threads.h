#pragma once
// The core's one thread pool (oneTBB) for a caller that is not a study with a
// thread count of its own: simulate() and analyze() run their parallel parts
// (the concurrent streams of a large run, the rows of the Theorem 1 series)
// in the caller's arena; this gives them one of a chosen size
// (docs/architecture.md, "Threads").

#include <functional>

namespace formation {

/// Runs `body` on at most `threads` threads (0: every core; never more than
/// the cores). No result depends on it.
void runOnThreads(int threads, const std::function<void()>& body);

}  // namespace formation
