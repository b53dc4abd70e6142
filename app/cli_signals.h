#pragma once
// SIGINT and SIGTERM (Ctrl+C; Slurm's time limit and scancel) stop
// formation-cli at once: the visible temporary files of its outputs are
// removed (formation::removeUncommittedFiles(); the unnamed ones vanish with
// the process), one line on stderr says what was stopped and how far it got,
// and the exit status is 128 + the signal number (130, 143). The previous
// output files are untouched.

#include <atomic>

namespace cli {

/// How far a long verb got (estimate: samples evaluated; sweep: points done).
struct Progress {
    std::atomic<long long> done{0};
    std::atomic<long long> total{0};  ///< 0: not known, the message gives no count
    std::atomic<const char*> unit{"samples"};  ///< a string literal
};
Progress& progress();

/// Installs the handlers; `verb` (argv[1], kept by pointer) names the run in the message.
void installSignalHandlers(const char* verb);

}  // namespace cli
