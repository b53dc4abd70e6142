// Recovery in the window: damaged recovery files are reported and discarded;
// the prompt's choices (also through the real message box); a failed save
// shows the error and keeps the document modified; a failed open leaves the
// document untouched; a normal quit removes the recovery file.
#include "document.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "recovery/autosaver.h"
#include "recovery/recoveryfile.h"
#include "recovery/recoveryprompt.h"
#include "recovery/recoverysetup.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QMessageBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

using fd::Document;
using fd::RecoveryChoice;
using formation::Scenario;

namespace {

Scenario twoRobots(double x) {
    Scenario s = fd::emptyScenario();
    s.robots = {{x, 0.1, 0.2}, {-0.3, 0.25, -1.0}};
    s.formation = {{0.0, 0.0}, {-0.3, 0.2}};
    s.edges = {{0, 1}};
    return s;
}

QString writeRecovery(const QString& dir, const QString& id, const Scenario& s, const QString& original,
                      const QDateTime& at = QDateTime::currentDateTimeUtc()) {
    QDir().mkpath(dir);
    const QString path = dir + "/" + id + fd::recovery::kFileSuffix;
    QString err;
    if (!fd::recovery::writeEnvelope(path, {s, original, at}, &err)) qWarning("%s", qPrintable(err));
    return path;
}

void writeBytes(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    if (f.open(QIODevice::WriteOnly)) f.write(bytes);
}

// Clicks the button whose text contains `label` on the first message box shown.
void answerNextMessageBox(const QString& label, QString* seenText) {
    auto* poll = new QTimer(qApp);
    QObject::connect(poll, &QTimer::timeout, poll, [poll, label, seenText] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box) return;
        if (seenText) *seenText = box->text() + "\n" + box->informativeText();
        for (QAbstractButton* b : box->buttons())
            if (b->text().remove('&').contains(label)) {
                b->click();
                poll->deleteLater();
                return;
            }
        box->reject();
        poll->deleteLater();
    });
    poll->start(20);
}

}  // namespace

class RecoveryTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void damagedRecoveryFilesAreReportedAndDiscarded() {
        QTemporaryDir tmp;
        const QString dir = tmp.filePath("rec");
        const QString good = writeRecovery(dir, "good", twoRobots(0.5), "");
        QFile gf(good);
        QVERIFY(gf.open(QIODevice::ReadOnly));
        const QByteArray valid = gf.readAll();
        gf.close();
        QJsonObject root = QJsonDocument::fromJson(valid).object();
        const auto variant = [&](const char* key, const QJsonValue& v) {
            QJsonObject o = root;
            if (v.isUndefined())
                o.remove(key);
            else
                o[key] = v;
            return QJsonDocument(o).toJson();
        };
        QJsonObject badScenario = root["scenario"].toObject();
        QJsonArray robots = badScenario["robots"].toArray();
        QJsonObject r0 = robots[0].toObject();
        r0["theta"] = "north";
        robots[0] = r0;
        badScenario["robots"] = robots;
        const QList<QPair<QString, QByteArray>> damaged{
            {"empty", ""},
            {"truncated", valid.left(valid.size() / 2)},
            {"garbage", QByteArray("\x00\xff\xfe{\"format", 10)},
            {"array", "[1, 2, 3]"},
            {"other_format", variant("format", "formation-designer-scenario")},
            {"newer_version", variant("version", 2)},
            {"no_original", variant("original_file", QJsonValue::Undefined)},
            {"bad_time", variant("saved_at", "yesterday")},
            {"no_scenario", variant("scenario", QJsonValue::Undefined)},
            {"bad_scenario", variant("scenario", badScenario)},
        };
        for (const auto& [id, bytes] : damaged) writeBytes(dir + "/" + id + fd::recovery::kFileSuffix, bytes);

        const auto found = fd::findRecoveryCandidates(dir);
        QCOMPARE(found.size(), damaged.size() + 1);
        for (const auto& c : found) {
            QCOMPARE(c.isDamaged(), c.path != QFileInfo(good).absoluteFilePath());
            if (c.isDamaged()) QVERIFY2(c.error.startsWith(c.path + ": "), qPrintable(c.error));
            if (c.path.contains("bad_scenario")) QVERIFY2(c.error.contains("robots[0].theta"), qPrintable(c.error));
        }
        for (const auto& c : found) c.lock->unlock();

        Document doc;
        const Scenario before = doc.scenario();
        QStringList reports;
        int asked = 0;
        const fd::RecoveryOutcome out = fd::offerRecovery(
            &doc, nullptr, dir,
            [&](const fd::RecoveryCandidate&) {
                ++asked;
                return RecoveryChoice::Later;
            },
            [&](const QString& text) { reports << text; });
        QCOMPARE(out.damaged, int(damaged.size()));
        QCOMPARE(reports.size(), int(damaged.size()));
        QCOMPARE(asked, 1);  // only the good one is offered
        QCOMPARE(out.kept, 1);
        QVERIFY(doc.scenario() == before && !doc.isModified());
        QCOMPARE(QDir(dir).entryList(QDir::Files), QStringList{"good.recovery.json"});  // locks released too
    }

    void restoringADamagedCandidateDiscardsIt() {
        QTemporaryDir tmp;
        writeBytes(tmp.filePath("x.recovery.json"), "{\"format\": ");
        auto found = fd::findRecoveryCandidates(tmp.path());
        QCOMPARE(found.size(), 1);
        Document doc;
        QString err;
        QVERIFY(!fd::restoreRecovery(found[0], &doc, nullptr, &err));
        QVERIFY(err.contains("x.recovery.json"));
        QVERIFY(!doc.isModified());
        QVERIFY(!QFile::exists(tmp.filePath("x.recovery.json")));
    }

    void choicesRestoreNewestAndKeepTheRest() {
        QTemporaryDir tmp;
        const QDateTime t0 = QDateTime::currentDateTimeUtc();
        const QString old = writeRecovery(tmp.path(), "old", twoRobots(1.0), "", t0.addSecs(-60));
        const QString neu = writeRecovery(tmp.path(), "new", twoRobots(2.0), tmp.filePath("n.json"), t0);
        Document doc;
        QStringList offered;
        auto ask = [&](RecoveryChoice choice) {
            return [&offered, choice](const fd::RecoveryCandidate& c) {
                offered << c.path;
                return choice;
            };
        };
        fd::RecoveryOutcome out = fd::offerRecovery(&doc, nullptr, tmp.path(), ask(RecoveryChoice::Restore), {});
        QCOMPARE(out.restored, 1);
        QCOMPARE(out.kept, 1);
        QCOMPARE(offered, QStringList{neu});
        QVERIFY(doc.scenario() == twoRobots(2.0) && doc.isModified());
        QCOMPARE(doc.fileName(), tmp.filePath("n.json"));
        QVERIFY(!QFile::exists(neu) && QFile::exists(old));

        Document other;
        out = fd::offerRecovery(&other, nullptr, tmp.path(), ask(RecoveryChoice::Discard), {});
        QCOMPARE(out.discarded, 1);
        QVERIFY(!QFile::exists(old));
        QVERIFY(!other.isModified());
    }

    void promptDialogRestores() {
        QTemporaryDir tmp;
        writeRecovery(tmp.path(), "crashed", twoRobots(0.75), tmp.filePath("orig.json"));
        qputenv("FD_RECOVERY_DIR", tmp.path().toLocal8Bit());
        qunsetenv("FD_NO_RECOVERY");
        fd::MainWindow w(false);
        w.files()->setQuiet(true);
        fd::AutoSaver* saver = fd::installRecovery(&w);
        QCOMPARE(saver->directory(), tmp.path());
        QString text;
        answerNextMessageBox("Restore", &text);
        w.show();
        QTRY_VERIFY_WITH_TIMEOUT(w.document()->isModified(), 5000);
        QVERIFY2(text.contains("orig.json"), qPrintable(text));
        QVERIFY(w.document()->scenario() == twoRobots(0.75));
        QCOMPARE(w.document()->fileName(), tmp.filePath("orig.json"));
        QVERIFY(w.isWindowModified());
        QVERIFY(QFile::exists(saver->recoveryFilePath()));  // protected again by this instance
        QCOMPARE(QDir(tmp.path()).entryList({"*.recovery.json"}).size(), 1);
        saver->closeCleanly();
        qunsetenv("FD_RECOVERY_DIR");
    }

    void failedSaveShowsErrorAndKeepsModified() {
        // Runs as root: a chmod read-only folder would not stop the write, so
        // the failures come from paths nobody can write.
        QTemporaryDir tmp;
        QVERIFY(QDir().mkpath(tmp.filePath("a_folder")));
        fd::MainWindow w(false);
        w.files()->setQuiet(true);
        Document* doc = w.document();
        doc->addRobot({0.1, 0.2});
        const QString name = doc->fileName();
        const QByteArray hostname = [] {
            QFile f("/etc/hostname");
            f.open(QIODevice::ReadOnly);
            return f.readAll();
        }();
        for (const QString& path : {tmp.filePath("no/such/folder/x.json"), tmp.filePath("a_folder"),
                                    QStringLiteral("/etc/hostname/x.json")}) {
            QVERIFY2(!w.files()->saveTo(path), qPrintable(path));
            QVERIFY(doc->isModified());
            QVERIFY(w.isWindowModified());
            QCOMPARE(doc->fileName(), name);
            QVERIFY2(w.files()->lastError().contains(path), qPrintable(w.files()->lastError()));
            QVERIFY(w.statusBar()->currentMessage().contains(path));
        }
        QVERIFY(QFileInfo(tmp.filePath("a_folder")).isDir());
        QFile h("/etc/hostname");
        if (h.open(QIODevice::ReadOnly)) QCOMPARE(h.readAll(), hostname);
        // Not quiet: the error is shown in a message box.
        w.files()->setQuiet(false);
        QString shown;
        answerNextMessageBox("OK", &shown);
        QVERIFY(!w.files()->saveTo(tmp.filePath("missing/y.json")));
        QVERIFY2(shown.contains("missing/y.json"), qPrintable(shown));
        QVERIFY(doc->isModified());
    }

    void badOpenLeavesDocumentUnchanged() {
        QTemporaryDir tmp;
        fd::MainWindow w(false);
        w.files()->setQuiet(true);
        Document* doc = w.document();
        QString err;
        doc->addRobot({0.0, 0.0});
        QVERIFY(doc->save(tmp.filePath("mine.json"), &err));
        doc->addRobot({-0.3, 0.4});  // unsaved work
        const Scenario before = doc->scenario();
        const int steps = doc->undoStack()->count();

        QStringList bad{tmp.filePath("missing.json"), tmp.filePath("text.json")};
        writeBytes(bad[1], "this is not JSON");
        for (const QFileInfo& f : QDir(FD_TEST_DATA "/bad").entryInfoList({"*.json"}, QDir::Files, QDir::Name)) {
            QFile expected(f.path() + "/" + f.completeBaseName() + ".expected");
            if (expected.open(QIODevice::ReadOnly) && expected.readAll().contains("exit 0")) continue;  // warnings only
            bad << f.absoluteFilePath();
        }
        for (const QString& path : bad) {
            QVERIFY2(!w.files()->openPath(path), qPrintable(path));
            QVERIFY2(w.files()->lastError().contains(QFileInfo(path).fileName()), qPrintable(w.files()->lastError()));
            QVERIFY(doc->scenario() == before);
            QVERIFY(doc->isModified());
            QCOMPARE(doc->fileName(), tmp.filePath("mine.json"));
            QCOMPARE(doc->undoStack()->count(), steps);
        }
        qInfo("bad files opened: %lld, document unchanged after each", static_cast<long long>(bad.size()));
    }

    // Last: it runs the application's event loop to its normal end.
    void normalQuitRemovesRecoveryFile() {
        QTemporaryDir tmp;
        const QString leftover = writeRecovery(tmp.path(), "leftover", twoRobots(3.0), "");
        qputenv("FD_RECOVERY_DIR", tmp.path().toLocal8Bit());
        qputenv("FD_NO_RECOVERY", "1");  // no prompt: the leftover stays
        fd::MainWindow w(false);
        w.files()->setQuiet(true);
        fd::AutoSaver* saver = fd::installRecovery(&w);
        w.document()->addRobot({0.4, 0.4});
        QVERIFY(saver->saveNow());
        const QString mine = saver->recoveryFilePath();
        QVERIFY(QFile::exists(mine));
        w.show();
        QTimer::singleShot(100, &w, &QWidget::close);
        QTimer safety;  // if the close did not end the loop, fail instead of hanging
        safety.setSingleShot(true);
        connect(&safety, &QTimer::timeout, qApp, [] { QCoreApplication::exit(7); });
        safety.start(10000);
        QCOMPARE(QApplication::exec(), 0);
        QVERIFY(!QFile::exists(mine));
        QVERIFY(QFile::exists(leftover));
        qunsetenv("FD_RECOVERY_DIR");
        qunsetenv("FD_NO_RECOVERY");
    }
};

QTEST_MAIN(RecoveryTest)
#include "recovery_test.moc"
