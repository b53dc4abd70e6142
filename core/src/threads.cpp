#include "formation/threads.h"

#include "parallel.h"

namespace formation {

void runOnThreads(int threads, const std::function<void()>& body) { detail::onThreads(threads, body); }

}  // namespace formation
