#include "sim/lowpriority.h"

#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <tbb/task_scheduler_observer.h>

#include <algorithm>

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace fd {

namespace {

/// Six slots are kept for external threads (two SimWorkers of three pool
/// threads each), so a new request never waits for a cancelled one to leave;
/// the rest are oneTBB's workers, one fewer than the cores (asking for more
/// prints a warning).
constexpr int kExternalThreads = 6;

struct LowPriorityArena {
    tbb::task_arena arena{std::max(1, tbb::info::default_concurrency() - 1) + kExternalThreads, kExternalThreads};
    struct Observer final : tbb::task_scheduler_observer {
        using tbb::task_scheduler_observer::task_scheduler_observer;
        void on_scheduler_entry(bool) override { lowerThisThread(); }
    } observer{arena};
    LowPriorityArena() { observer.observe(true); }
};

}  // namespace

void lowerThisThread() {
#ifdef __linux__
    thread_local bool done = false;
    if (done) return;
    done = true;
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
#endif
}

void runBelowTheUi(const std::function<void()>& work) {
    static LowPriorityArena* const low = new LowPriorityArena;  // never destroyed: threads may use it at exit
    low->arena.execute(work);
}

}  // namespace fd
