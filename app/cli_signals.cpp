#include "cli_signals.h"

#include "formation/atomic_file.h"

#include <csignal>
#include <cstring>

#include <unistd.h>

namespace cli {

namespace {

Progress theProgress;
const char* theVerb = "";

// Async-signal-safe pieces of the message: write(2) and digits by hand.
void put(char* buf, std::size_t& len, std::size_t cap, const char* s) {
    while (*s && len + 1 < cap) buf[len++] = *s++;
}
void putNumber(char* buf, std::size_t& len, std::size_t cap, long long v) {
    char digits[24];
    int k = 0;
    if (v < 0) v = 0;
    do {
        digits[k++] = static_cast<char>('0' + v % 10);
        v /= 10;
    } while (v > 0 && k < 23);
    while (k > 0 && len + 1 < cap) buf[len++] = digits[--k];
}

extern "C" void onSignal(int sig) {
    formation::removeUncommittedFiles();
    char msg[256];
    std::size_t len = 0;
    put(msg, len, sizeof msg, "formation-cli: ");
    put(msg, len, sizeof msg, *theVerb ? theVerb : "run");
    put(msg, len, sizeof msg, sig == SIGINT ? " stopped by SIGINT" : " stopped by SIGTERM");
    const long long total = theProgress.total.load(), done = theProgress.done.load();
    if (total > 0) {
        put(msg, len, sizeof msg, " after ");
        putNumber(msg, len, sizeof msg, done);
        put(msg, len, sizeof msg, " of ");
        putNumber(msg, len, sizeof msg, total);
        put(msg, len, sizeof msg, " ");
        put(msg, len, sizeof msg, theProgress.unit.load());
    }
    put(msg, len, sizeof msg, "; no output written (previous files unchanged)\n");
    [[maybe_unused]] const ssize_t w = ::write(STDERR_FILENO, msg, len);
    ::_exit(128 + sig);
}

}  // namespace

Progress& progress() { return theProgress; }

void installSignalHandlers(const char* verb) {
    theVerb = verb ? verb : "";
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace cli
