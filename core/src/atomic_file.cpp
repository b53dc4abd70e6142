#include "formation/atomic_file.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace formation {

namespace {

// The visible temporary files of this process, readable from a signal handler:
// a slot is 0 free, 1 being filled or emptied, 2 holding a path to remove.
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
std::array<std::atomic<int>, kSlots> slotState{};
char slotPath[kSlots][kPathBytes];

int registerPath(const std::string& path) {
    if (path.size() + 1 > kPathBytes) return -1;
    for (int i = 0; i < kSlots; ++i) {
        int expected = 0;
        if (!slotState[i].compare_exchange_strong(expected, 1)) continue;
        std::memcpy(slotPath[i], path.c_str(), path.size() + 1);
        slotState[i].store(2);
        return i;
    }
    return -1;  // more than kSlots at once: still removed by discard(), not by a signal handler
}

void unregisterPath(int& slot) {
    if (slot >= 0) slotState[slot].store(0);
    slot = -1;
}

std::string reason(const char* what, const std::string& where) {
    return std::string(what) + " " + where + " (" + std::strerror(errno) + ")";
}

std::string directoryOf(const std::string& target) {
    const std::filesystem::path dir = std::filesystem::path(target).parent_path();
    return dir.empty() ? std::string(".") : dir.string();
}

}  // namespace

void removeUncommittedFiles() noexcept {
    for (int i = 0; i < kSlots; ++i)
        if (slotState[i].load() == 2) ::unlink(slotPath[i]);
}

AtomicFile::AtomicFile(std::string target, Kind kind) : target_(std::move(target)) {
    const std::string dir = directoryOf(target_);
#ifdef O_TMPFILE
    // Mode 0666 less the umask, as open(O_CREAT) would give the target.
    if (kind == Kind::Unnamed && !std::getenv("FD_ATOMIC_FILE_NAMED"))
        fd_ = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
    if (fd_ >= 0) {
        writePath_ = "/proc/self/fd/" + std::to_string(fd_);
        if (::access(writePath_.c_str(), W_OK) == 0) {
            unnamed_ = true;
            return;
        }
        ::close(fd_);  // no /proc: the file could never be linked in
        fd_ = -1;
    }
#endif
    std::vector<char> name(target_.begin(), target_.end());
    const char suffix[] = ".partial-XXXXXX";
    name.insert(name.end(), suffix, suffix + sizeof suffix);
    fd_ = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd_ < 0) {
        error_ = reason("cannot create a temporary file in", dir);
        return;
    }
    named_ = writePath_ = name.data();
    slot_ = registerPath(named_);
    const mode_t mask = ::umask(0);  // mkstemp gives 0600; the output gets the usual mode
    ::umask(mask);
    ::fchmod(fd_, 0666 & ~mask);
}

AtomicFile::~AtomicFile() { discard(); }

bool AtomicFile::write(const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t w = ::write(fd_, text.data() + done, text.size() - done);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return false;
        done += static_cast<std::size_t>(w);
    }
    return true;
}

void AtomicFile::discard() noexcept {
    if (!named_.empty()) ::unlink(named_.c_str());
    unregisterPath(slot_);
    named_.clear();
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

std::string AtomicFile::commit() {
    if (fd_ < 0) return error_.empty() ? "not open" : error_;
    if (unnamed_) {
        // linkat() cannot replace a file: link under a fresh name, then rename that over the target.
        for (int attempt = 0; named_.empty(); ++attempt) {
            const std::string name = target_ + ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(attempt);
            slot_ = registerPath(name);
            if (::linkat(AT_FDCWD, writePath_.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
                named_ = name;
                break;
            }
            unregisterPath(slot_);
            if (errno != EEXIST || attempt > 100) {
                const std::string why = reason("cannot link the file in", directoryOf(target_));
                discard();
                return why;
            }
        }
    }
    if (::rename(named_.c_str(), target_.c_str()) != 0) {
        const std::string why = std::string("cannot replace the file (") + std::strerror(errno) + ")";
        discard();
        return why;
    }
    named_.clear();  // it is the target now
    discard();
    return "";
}

std::string writeFileAtomically(const std::string& target, const std::string& text) {
    AtomicFile file(target);
    if (!file.ok()) return file.error();
    if (!file.write(text)) return std::string("writing failed (") + std::strerror(errno) + ")";
    return file.commit();
}

}  // namespace formation
