#pragma once
// Offering recovery files back at start-up (no lost work).
//
// findRecoveryCandidates() lists the recovery files of a directory whose
// writer is gone (its QLockFile is free or stale), taking each one's lock so
// no other instance offers it at the same time. restoreRecovery() loads one
// into the Document as a *modified* document that keeps the original file
// name (Save writes back where it came from; one Undo goes back to the file
// on disk). A damaged file is reported and discarded, never restored.
// offerRecovery() runs the whole dialogue with injectable questions (tests);
// promptForRecovery() is the QMessageBox version (Restore / Discard / Later).

#include "formation/scenario.h"

#include <QDateTime>
#include <QList>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

class QLockFile;
class QWidget;

namespace fd {

class AutoSaver;
class Document;

struct RecoveryCandidate {
    QString path;  ///< the recovery file
    QString originalFile;  ///< where the document came from ("" = never saved)
    QDateTime savedAt;  ///< UTC, from the file (its mtime when damaged)
    std::optional<formation::Scenario> scenario;  ///< empty when damaged
    QString error;  ///< why it is damaged ("" when fine)
    std::shared_ptr<QLockFile> lock;  ///< held while the candidate is considered

    bool isDamaged() const { return !scenario.has_value(); }
    /// "fig7.json" or "an untitled scenario".
    QString displayName() const;
};

/// Recovery files in `dir` left by instances that are no longer running,
/// newest first. Files of a running instance (lock held) are skipped.
QList<RecoveryCandidate> findRecoveryCandidates(const QString& dir);

/// Restores `c` into `doc` (modified, original file name kept). If `saver` is
/// given it writes its own recovery file first; then `c`'s file is removed.
/// A damaged candidate is discarded and false returned with *error set.
bool restoreRecovery(const RecoveryCandidate& c, Document* doc, AutoSaver* saver, QString* error);
/// Deletes the recovery file and its lock.
void discardRecovery(const RecoveryCandidate& c);

enum class RecoveryChoice { Restore, Discard, Later };
struct RecoveryOutcome {
    int restored = 0, discarded = 0, kept = 0, damaged = 0;
};
/// Asks about each candidate (newest first) until one is restored; the rest
/// are kept for the next start. Damaged files go to `report` and are discarded.
RecoveryOutcome offerRecovery(Document* doc, AutoSaver* saver, const QString& dir,
                              const std::function<RecoveryChoice(const RecoveryCandidate&)>& ask,
                              const std::function<void(const QString&)>& report);
/// offerRecovery() with message boxes parented to `parent`.
RecoveryOutcome promptForRecovery(QWidget* parent, Document* doc, AutoSaver* saver, const QString& dir);

}  // namespace fd
