#include "recovery/autosaver.h"

#include "document.h"
#include "recovery/recoveryfile.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QLockFile>
#include <QStandardPaths>
#include <QUuid>

namespace fd {

AutoSaver::AutoSaver(Document* doc, QObject* parent)
    : QObject(parent), doc_(doc), dir_(defaultDirectory()),
      id_(QStringLiteral("%1-%2")
              .arg(QCoreApplication::applicationPid())
              .arg(QUuid::createUuid().toString(QUuid::Id128).left(12))) {
    timer_.setInterval(60 * 1000);
    connect(&timer_, &QTimer::timeout, this, &AutoSaver::onTimeout);
    connect(doc, &Document::changed, this, &AutoSaver::onChanged);
    connect(doc, &Document::modifiedChanged, this, &AutoSaver::onModifiedChanged);
    connect(doc, &Document::replaced, this, [this] { onModifiedChanged(doc_ && doc_->isModified()); });
    if (doc->isModified()) onChanged();
}

// Keeps the recovery file on purpose (see the header); the lock is released.
AutoSaver::~AutoSaver() = default;

QString AutoSaver::defaultDirectory() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

void AutoSaver::setDirectory(const QString& dir) {
    if (dir == dir_) return;
    removeRecoveryFile();
    dir_ = dir;
    dirty_ = doc_ && doc_->isModified();
}

void AutoSaver::setInterval(int ms) { timer_.setInterval(ms); }

QString AutoSaver::recoveryFilePath() const {
    return dir_ + QLatin1Char('/') + id_ + QLatin1String(recovery::kFileSuffix);
}

void AutoSaver::onChanged() {
    if (closed_ || !doc_ || !doc_->isModified()) return;
    dirty_ = true;
    if (!timer_.isActive()) timer_.start();
}

void AutoSaver::onModifiedChanged(bool modified) {
    if (modified) {
        onChanged();
        return;
    }
    timer_.stop();
    dirty_ = false;
    removeRecoveryFile();  // saved, or back at the saved state: nothing to recover
}

void AutoSaver::onTimeout() {
    if (!doc_ || !doc_->isModified()) {
        timer_.stop();
        return;
    }
    if (dirty_) saveNow();
}

bool AutoSaver::fail(const QString& why) {
    const bool first = lastError_.isEmpty();
    lastError_ = why;
    if (first) emit message(tr("Autosave failed (your work is not protected): %1").arg(why), 15000);
    return false;
}

bool AutoSaver::saveNow() {
    if (closed_ || !doc_ || !doc_->isModified()) return true;
    if (!QDir().mkpath(dir_)) return fail(tr("%1: cannot create the folder").arg(dir_));
    if (!lock_) {
        auto lock = std::make_unique<QLockFile>(recovery::lockPathFor(recoveryFilePath()));
        lock->setStaleLockTime(0);  // stale only when the owner process is gone
        if (!lock->tryLock(0))
            return fail(tr("%1: cannot lock (error %2)").arg(lock->fileName()).arg(int(lock->error())));
        lock_ = std::move(lock);
    }
    QString error;
    const recovery::Envelope env{doc_->scenario(), doc_->fileName(), QDateTime::currentDateTimeUtc()};
    if (!recovery::writeEnvelope(recoveryFilePath(), env, &error)) return fail(error);
    dirty_ = false;
    if (!lastError_.isEmpty()) {
        lastError_.clear();
        emit message(tr("Autosave works again."), 5000);
    }
    emit saved(recoveryFilePath());
    return true;
}

void AutoSaver::removeRecoveryFile() {
    if (QFile::exists(recoveryFilePath()) && !QFile::remove(recoveryFilePath()))
        emit message(tr("%1: cannot remove the recovery file").arg(recoveryFilePath()), 10000);
    lock_.reset();  // unlocks and removes the lock file
}

void AutoSaver::closeCleanly() {
    closed_ = true;
    timer_.stop();
    removeRecoveryFile();
}

}  // namespace fd
