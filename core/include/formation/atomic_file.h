#pragma once
// The one way the outputs (CSV, HDF5, JSON) reach their file: the bytes go to
// a temporary file in the target's directory that becomes the target in one
// step (rename) once complete, so a failed or stopped run leaves the previous
// file as it was. Where the filesystem allows it the temporary file has no
// name at all (open(O_TMPFILE), named at commit by linkat through
// /proc/self/fd): a run killed by any signal, SIGKILL included, leaves nothing
// visible. Elsewhere (no O_TMPFILE, no /proc), and for HDF5 (which needs a
// name it can resolve: Kind::Named), it is TARGET.partial-XXXXXX,
// removed when not committed and by removeUncommittedFiles() (which a signal
// handler may call). FD_ATOMIC_FILE_NAMED=1 in the environment forces the
// named fallback (its tests; a filesystem whose O_TMPFILE misbehaves).

#include <string>

namespace formation {

class AtomicFile {
public:
    enum class Kind {
        Unnamed,  ///< unnamed where the filesystem allows, else named
        Named,  ///< always TARGET.partial-XXXXXX: for libraries that resolve the name they are given (HDF5
        ///< turns /proc/self/fd/N into its target, which an unnamed file does not have)
    };
    /// Creates the temporary file for `target`; when that fails, ok() is false and error() says why.
    explicit AtomicFile(std::string target, Kind kind = Kind::Unnamed);
    ~AtomicFile();  ///< discards an uncommitted file
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    bool ok() const { return fd_ >= 0; }
    const std::string& error() const { return error_; }
    const std::string& target() const { return target_; }
    /// A name to open the temporary file by for writing (std::ofstream,
    /// H5Fcreate): /proc/self/fd/N of the unnamed file, else the visible
    /// temporary file. Valid until commit() or discard().
    const std::string& writePath() const { return writePath_; }
    /// True when the temporary file has no name (nothing to clean up after a kill).
    bool unnamed() const { return unnamed_; }
    /// Writes all of `text` at the current offset; false when the write fails (e.g. a full disk).
    bool write(const std::string& text);

    /// Makes the temporary file `target` (close your own handles on it first):
    /// "" on success; else why, with the previous target untouched and the
    /// temporary file removed.
    std::string commit();
    /// Removes the temporary file (idempotent).
    void discard() noexcept;

private:
    std::string target_, writePath_, named_, error_;
    int fd_ = -1;
    int slot_ = -1;  // in the table removeUncommittedFiles() reads
    bool unnamed_ = false;
};

/// `text` as the whole content of `target` through an AtomicFile: "" on success, else why.
std::string writeFileAtomically(const std::string& target, const std::string& text);

/// Removes every visible temporary file of an uncommitted AtomicFile of this
/// process. Async-signal-safe (unlink only), for SIGINT/SIGTERM handlers.
void removeUncommittedFiles() noexcept;

}  // namespace formation
