#include "recovery/recoveryprompt.h"

#include "document.h"
#include "recovery/autosaver.h"
#include "recovery/recoveryfile.h"

#include "formation/scenario_io.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QMessageBox>
#include <QPushButton>
#include <QUndoCommand>
#include <QUndoStack>

#include <algorithm>
#include <exception>

namespace fd {

namespace {

/// Replaces the whole scenario with the recovered one; undo goes back to the
/// version on disk.
class RestoreRecoveredChanges : public QUndoCommand {
public:
    RestoreRecoveredChanges(Document* doc, formation::Scenario recovered)
        : QUndoCommand(QObject::tr("Restore unsaved changes")), doc_(doc), old_(doc->scenario()),
          new_(std::move(recovered)) {}
    void redo() override { apply(new_); }
    void undo() override { apply(old_); }

private:
    void apply(const formation::Scenario& s) {
        doc_->mutableScenario() = s;
        doc_->notify(Document::Everything);
    }
    Document* doc_;
    formation::Scenario old_, new_;
};

}  // namespace

QString RecoveryCandidate::displayName() const {
    return originalFile.isEmpty() ? QObject::tr("an untitled scenario") : QFileInfo(originalFile).fileName();
}

QList<RecoveryCandidate> findRecoveryCandidates(const QString& dir) {
    QList<RecoveryCandidate> out;
    const QString pattern = QStringLiteral("*") + QLatin1String(recovery::kFileSuffix);
    for (const QFileInfo& f : QDir(dir).entryInfoList({pattern}, QDir::Files)) {
        auto lock = std::make_shared<QLockFile>(recovery::lockPathFor(f.absoluteFilePath()));
        lock->setStaleLockTime(0);  // a lock is stale only when its process is gone
        if (!lock->tryLock(0)) continue;  // a running instance owns it (or we cannot tell)
        RecoveryCandidate c;
        c.path = f.absoluteFilePath();
        c.lock = lock;
        recovery::Envelope env;
        if (recovery::readEnvelope(c.path, &env, &c.error)) {
            c.scenario = std::move(env.scenario);
            c.originalFile = env.originalFile;
            c.savedAt = env.savedAt;
        } else {
            c.savedAt = f.lastModified().toUTC();
        }
        out.push_back(std::move(c));
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const RecoveryCandidate& a, const RecoveryCandidate& b) { return a.savedAt > b.savedAt; });
    return out;
}

void discardRecovery(const RecoveryCandidate& c) {
    QFile::remove(c.path);
    if (c.lock) c.lock->unlock();  // removes the lock file
}

bool restoreRecovery(const RecoveryCandidate& c, Document* doc, AutoSaver* saver, QString* error) {
    if (c.isDamaged()) {
        if (error) *error = c.error;
        discardRecovery(c);
        return false;
    }
    // Base of the undo stack: the file on disk when it still loads, else the
    // recovered scenario itself (then Undo changes nothing visible).
    formation::Scenario base = *c.scenario;
    if (!c.originalFile.isEmpty()) {
        try {
            base = formation::loadScenarioFile(QFile::encodeName(c.originalFile).toStdString()).scenario;
        } catch (const std::exception&) {}
    }
    doc->reset(base, c.originalFile);
    doc->undoStack()->push(new RestoreRecoveredChanges(doc, *c.scenario));
    // Keep the old file when the new one cannot be written: nothing is lost.
    if (saver && !saver->saveNow()) {
        if (c.lock) c.lock->unlock();
        return true;
    }
    discardRecovery(c);
    return true;
}

RecoveryOutcome offerRecovery(Document* doc, AutoSaver* saver, const QString& dir,
                              const std::function<RecoveryChoice(const RecoveryCandidate&)>& ask,
                              const std::function<void(const QString&)>& report) {
    RecoveryOutcome out;
    const QList<RecoveryCandidate> candidates = findRecoveryCandidates(dir);
    for (const RecoveryCandidate& c : candidates) {
        if (c.isDamaged()) {
            ++out.damaged;
            discardRecovery(c);
            if (report) report(QObject::tr("A damaged recovery file was discarded: %1").arg(c.error));
            continue;
        }
        if (out.restored > 0 || doc->isModified()) {  // one document per window: keep the rest
            ++out.kept;
            c.lock->unlock();
            continue;
        }
        switch (ask(c)) {
        case RecoveryChoice::Restore: {
            QString error;
            if (restoreRecovery(c, doc, saver, &error))
                ++out.restored;
            else if (report)
                report(error);
            break;
        }
        case RecoveryChoice::Discard:
            discardRecovery(c);
            ++out.discarded;
            break;
        case RecoveryChoice::Later:
            c.lock->unlock();
            ++out.kept;
            break;
        }
    }
    return out;
}

RecoveryOutcome promptForRecovery(QWidget* parent, Document* doc, AutoSaver* saver, const QString& dir) {
    const auto ask = [parent](const RecoveryCandidate& c) {
        QMessageBox box(QMessageBox::Question, QObject::tr("Recover unsaved changes"),
                        QObject::tr("Formation Designer did not close cleanly. Unsaved changes to %1 "
                                    "(autosaved %2) can be restored.")
                            .arg(c.displayName(), QLocale().toString(c.savedAt.toLocalTime(), QLocale::ShortFormat)),
                        QMessageBox::NoButton, parent);
        box.setInformativeText(QObject::tr("Restore opens them as unsaved changes (Save writes %1). "
                                           "Discard deletes them. Later keeps them for the next start.")
                                   .arg(c.originalFile.isEmpty() ? QObject::tr("a new file") : c.originalFile));
        QPushButton* restore = box.addButton(QObject::tr("&Restore"), QMessageBox::AcceptRole);
        QPushButton* discard = box.addButton(QObject::tr("&Discard"), QMessageBox::DestructiveRole);
        QPushButton* later = box.addButton(QObject::tr("&Later"), QMessageBox::RejectRole);
        box.setDefaultButton(restore);
        box.setEscapeButton(later);
        box.exec();
        if (box.clickedButton() == restore) return RecoveryChoice::Restore;
        if (box.clickedButton() == discard) return RecoveryChoice::Discard;
        return RecoveryChoice::Later;
    };
    const auto report = [parent](const QString& text) { QMessageBox::warning(parent, QObject::tr("Recovery"), text); };
    return offerRecovery(doc, saver, dir, ask, report);
}

}  // namespace fd
