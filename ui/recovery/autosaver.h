#pragma once
// Autosave of the designer's Document to a recovery file (no lost work).
//
// While the document is modified, every interval() (one minute by default)
// the scenario is written, if it changed since the last write, to
// directory()/<id>.recovery.json (see recoveryfile.h) through QSaveFile. The
// instance holds <id>.lock (QLockFile) while its file exists, so another
// running instance never offers it back; after a crash the lock is stale and
// the next start offers the file (recoveryprompt.h).
//
// The file is removed when the document becomes clean (saved, undone back to
// the saved state, new/opened document) and by closeCleanly() (normal quit).
// Destroying the object keeps the file, as a crash would. A failure (e.g. an
// unwritable directory) only emits message() for the status bar.

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include <memory>

class QLockFile;

namespace fd {

class Document;

class AutoSaver : public QObject {
    Q_OBJECT
public:
    explicit AutoSaver(Document* doc, QObject* parent = nullptr);
    ~AutoSaver() override;

    /// QStandardPaths::AppDataLocation + "/recovery".
    static QString defaultDirectory();
    /// Where recovery files go; changing it drops this instance's current file.
    void setDirectory(const QString& dir);
    QString directory() const { return dir_; }
    /// Autosave period in milliseconds (default 60000).
    void setInterval(int ms);
    int interval() const { return timer_.interval(); }

    /// This instance's recovery file (it exists only while there is unsaved work).
    QString recoveryFilePath() const;
    /// Last failure ("" when the last write worked).
    QString lastError() const { return lastError_; }

public slots:
    /// Writes the recovery file now if the document is modified. Returns
    /// false only when a write was needed and failed.
    bool saveNow();
    /// Normal end of the session: removes the recovery file, stops autosaving.
    void closeCleanly();

signals:
    /// Status-bar text (failures, and when autosave works again).
    void message(const QString& text, int timeoutMs);
    /// A recovery file was written.
    void saved(const QString& path);

private:
    void onChanged();
    void onModifiedChanged(bool modified);
    void onTimeout();
    void removeRecoveryFile();
    bool fail(const QString& why);

    QPointer<Document> doc_;
    QTimer timer_;
    QString dir_;
    QString id_;
    std::unique_ptr<QLockFile> lock_;
    QString lastError_;
    bool dirty_ = false;
    bool closed_ = false;
};

}  // namespace fd
