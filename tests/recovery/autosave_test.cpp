// Autosave and recovery: modify -> the timer writes the recovery file ->
// crash (objects dropped without a clean close, and a real child process that
// aborts) -> the file is offered -> restore gives the same scenario, modified,
// with the original file name. Clean save / clean close remove the file.
#include "document.h"
#include "recovery/autosaver.h"
#include "recovery/recoveryfile.h"
#include "recovery/recoveryprompt.h"

#include "formation/scenario_io.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <cstdlib>
#include <memory>

#include <sys/resource.h>

using fd::AutoSaver;
using fd::Document;
using formation::Scenario;

namespace {

// Edits with values that are not round in binary, so a lossy write would show.
bool edit(Document& doc) {
    doc.addRobot({0.1234567890123, -1.0 / 3.0}, 0.7);
    doc.addRobot({-0.45, 0.3 + 1e-13}, -2.9);
    const bool connected = doc.connectRobots(0, 1);
    doc.setParameter(fd::Param::Kappa, 0.0731);
    doc.setExpression(1, "0.03*cos(0.05*t)");
    return connected && doc.isModified();
}

QStringList recoveryFiles(const QString& dir) {
    return QDir(dir).entryList({QStringLiteral("*") + fd::recovery::kFileSuffix}, QDir::Files);
}

// Child process: autosave a modified document, then crash (no destructors run).
int crashChild(const QString& dir, const QString& original) {
    Document doc;
    doc.reset(fd::emptyScenario(), original);
    if (!edit(doc)) return 4;
    AutoSaver saver(&doc);
    saver.setDirectory(dir);
    if (!saver.saveNow()) return 3;
    const rlimit noCore{0, 0};
    setrlimit(RLIMIT_CORE, &noCore);  // crash without leaving a core file
    std::abort();
}

}  // namespace

class AutosaveTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void defaultDirectoryIsAppDataRecovery() {
        QVERIFY(AutoSaver::defaultDirectory().endsWith("/recovery"));
        QVERIFY(AutoSaver::defaultDirectory().startsWith(
            QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)));
    }

    void roundTripAfterDroppedObjects() {
        QTemporaryDir tmp;
        const QString dir = tmp.filePath("recovery"), original = tmp.filePath("design.json");
        auto doc = std::make_unique<Document>();
        doc->addRobot({0.2, 0.1});
        QString err;
        QVERIFY2(doc->save(original, &err), qPrintable(err));
        const Scenario onDisk = doc->scenario();
        auto saver = std::make_unique<AutoSaver>(doc.get());
        saver->setDirectory(dir);
        saver->setInterval(50);
        QSignalSpy saved(saver.get(), &AutoSaver::saved);

        QTest::qWait(200);  // clean document: nothing is written
        QCOMPARE(saved.count(), 0);
        QVERIFY(!QFile::exists(saver->recoveryFilePath()));

        QVERIFY(edit(*doc));
        QVERIFY(doc->isModified());
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(saver->recoveryFilePath()), 3000);  // the timer fired
        QVERIFY(saved.count() >= 1);
        fd::recovery::Envelope env;
        QVERIFY2(fd::recovery::readEnvelope(saver->recoveryFilePath(), &env, &err), qPrintable(err));
        QVERIFY(env.scenario == doc->scenario());
        QCOMPARE(env.originalFile, QFileInfo(original).absoluteFilePath());
        QVERIFY(qAbs(env.savedAt.secsTo(QDateTime::currentDateTimeUtc())) < 60);
        QVERIFY(fd::findRecoveryCandidates(dir).isEmpty());  // a running instance's file is not offered

        QTest::qWait(200);  // unchanged since the last write: no rewrite
        const int writes = saved.count();
        QTest::qWait(200);
        QCOMPARE(saved.count(), writes);

        const Scenario expected = doc->scenario();
        QVERIFY(!(expected == onDisk));
        saver.reset();  // "crash": no closeCleanly(), no save
        doc.reset();
        QCOMPARE(recoveryFiles(dir).size(), 1);

        const QList<fd::RecoveryCandidate> found = fd::findRecoveryCandidates(dir);
        QCOMPARE(found.size(), 1);
        QVERIFY(!found[0].isDamaged());
        QCOMPARE(found[0].originalFile, QFileInfo(original).absoluteFilePath());
        QCOMPARE(found[0].displayName(), QString("design.json"));

        Document restored;
        AutoSaver saver2(&restored);
        saver2.setDirectory(dir);
        QVERIFY2(fd::restoreRecovery(found[0], &restored, &saver2, &err), qPrintable(err));
        QVERIFY(restored.scenario() == expected);
        QVERIFY(restored.isModified());
        QCOMPARE(restored.fileName(), QFileInfo(original).absoluteFilePath());
        QVERIFY(!QFile::exists(found[0].path));  // the old file is gone ...
        QVERIFY(QFile::exists(saver2.recoveryFilePath()));  // ... and this instance protects the work
        QCOMPARE(recoveryFiles(dir).size(), 1);
        restored.undoStack()->undo();  // one step back: the file on disk
        QVERIFY(restored.scenario() == onDisk);
        restored.undoStack()->redo();
        QVERIFY(restored.scenario() == expected);

        QVERIFY2(restored.save(restored.fileName(), &err), qPrintable(err));  // Save writes back where it came from
        QVERIFY(formation::loadScenarioFile(original.toStdString()).scenario == expected);
        QVERIFY(!restored.isModified());
        QVERIFY(recoveryFiles(dir).isEmpty());  // clean save removes it
    }

    void realCrashOfAnotherProcessIsOffered() {
        QTemporaryDir tmp;
        const QString dir = tmp.filePath("recovery");
        QProcess child;
        child.start(QCoreApplication::applicationFilePath(), {"--crash-child", dir, tmp.filePath("x.json")});
        QVERIFY(child.waitForFinished(30000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        QCOMPARE(recoveryFiles(dir).size(), 1);
        QVERIFY(QDir(dir).entryList({"*.lock"}).size() == 1);  // a stale lock of a dead process
        const auto found = fd::findRecoveryCandidates(dir);
        QCOMPARE(found.size(), 1);
        Document expected;
        QVERIFY(edit(expected));
        QVERIFY(found[0].scenario && *found[0].scenario == expected.scenario());
        QCOMPARE(found[0].originalFile, tmp.filePath("x.json"));
    }

    void removedAfterCleanSaveAndUndoToClean() {
        QTemporaryDir tmp;
        Document doc;
        AutoSaver saver(&doc);
        saver.setDirectory(tmp.filePath("rec"));
        QVERIFY(edit(doc));
        QVERIFY(saver.saveNow());
        QVERIFY(QFile::exists(saver.recoveryFilePath()));
        QString err;
        QVERIFY2(doc.save(tmp.filePath("a.json"), &err), qPrintable(err));
        QVERIFY(!QFile::exists(saver.recoveryFilePath()));
        QVERIFY(QDir(tmp.filePath("rec")).entryList(QDir::Files).isEmpty());  // lock file too

        doc.setName("changed");
        QVERIFY(saver.saveNow());
        QVERIFY(QFile::exists(saver.recoveryFilePath()));
        doc.undoStack()->undo();  // back at the saved state
        QVERIFY(!doc.isModified());
        QVERIFY(!QFile::exists(saver.recoveryFilePath()));
    }

    void removedAfterCleanClose() {
        QTemporaryDir tmp;
        Document doc;
        AutoSaver saver(&doc);
        saver.setDirectory(tmp.filePath("rec"));
        saver.setInterval(20);
        QVERIFY(edit(doc));
        QVERIFY(saver.saveNow());
        QVERIFY(QFile::exists(saver.recoveryFilePath()));
        saver.closeCleanly();
        QVERIFY(!QFile::exists(saver.recoveryFilePath()));
        QVERIFY(QDir(tmp.filePath("rec")).entryList(QDir::Files).isEmpty());
        doc.setName("after close");
        QTest::qWait(150);
        QVERIFY(QDir(tmp.filePath("rec")).entryList(QDir::Files).isEmpty());
    }

    void unwritableDirectoryOnlyReports() {
        // The tests run as root, so a read-only folder would not stop a write:
        // use a path below a regular file, which no one can create.
        QTemporaryDir tmp;
        QFile plain(tmp.filePath("plain"));
        QVERIFY(plain.open(QIODevice::WriteOnly));
        plain.close();
        Document doc;
        AutoSaver saver(&doc);
        saver.setDirectory(tmp.filePath("plain/rec"));
        saver.setInterval(20);
        QSignalSpy messages(&saver, &AutoSaver::message);
        QVERIFY(edit(doc));
        QVERIFY(!saver.saveNow());
        QVERIFY(saver.lastError().contains("plain/rec"));
        QTest::qWait(150);  // the timer keeps failing quietly: one message, not one per attempt
        QCOMPARE(messages.count(), 1);
        QVERIFY(messages[0][0].toString().startsWith("Autosave failed"));
        QVERIFY(doc.isModified());  // the document itself is not disturbed
        saver.setDirectory(tmp.filePath("ok"));
        QVERIFY(saver.saveNow());
        QCOMPARE(messages.count(), 2);
        QVERIFY(saver.lastError().isEmpty());
    }
};

int main(int argc, char** argv) {
    if (argc == 4 && QByteArray(argv[1]) == "--crash-child") {
        QCoreApplication app(argc, argv);
        QStandardPaths::setTestModeEnabled(true);
        return crashChild(QString::fromLocal8Bit(argv[2]), QString::fromLocal8Bit(argv[3]));
    }
    QCoreApplication app(argc, argv);
    AutosaveTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "autosave_test.moc"
