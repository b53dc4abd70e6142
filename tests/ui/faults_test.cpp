// A full disk, injected by lowering the file-size limit (RLIMIT_FSIZE, the
// `ulimit -f` of the shell) with SIGXFSZ ignored, so that write() fails with
// EFBIG: Save, Save As, autosave and every export fail with a clear message
// naming the file, keep the previous file as it was and keep the document
// modified.
#include "canvas/formationscene.h"
#include "document.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "playback/simexport.h"
#include "plots/plotpanel.h"
#include "recovery/autosaver.h"
#include "sim/simmodel.h"
#include "simdocks.h"

#include "formation/scenario.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <csignal>
#include <sys/resource.h>

using fd::MainWindow;

namespace {

/// The file-size limit lowered to `bytes` for this scope.
class FullDisk {
public:
    explicit FullDisk(rlim_t bytes) {
        getrlimit(RLIMIT_FSIZE, &old_);
        previous_ = std::signal(SIGXFSZ, SIG_IGN);
        const rlimit low{bytes, old_.rlim_max};
        ok_ = setrlimit(RLIMIT_FSIZE, &low) == 0;
    }
    ~FullDisk() {
        setrlimit(RLIMIT_FSIZE, &old_);
        std::signal(SIGXFSZ, previous_);
    }
    bool ok() const { return ok_; }

private:
    rlimit old_{};
    void (*previous_)(int) = nullptr;
    bool ok_ = false;
};

const QByteArray kPrevious = "previous content\n";

QString writePrevious(const QTemporaryDir& dir, const QString& name) {
    const QString path = dir.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly)) f.write(kPrevious);
    return path;
}

QByteArray contents(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<missing>");
}

/// No temporary file of QSaveFile is left in the folder.
bool onlyFiles(const QTemporaryDir& dir, int count) { return QDir(dir.path()).entryList(QDir::Files).size() == count; }

}  // namespace

class FaultsTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void fullDiskKeepsEveryPreviousFile() {
        MainWindow w(false);
        auto* sim = new fd::SimDocks(&w);
        w.files()->setQuiet(true);
        w.resize(1200, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        fd::Document* doc = w.document();
        QTemporaryDir dir;
        // A saved document, then an edit: modified.
        const QString saved = dir.filePath("design.json");
        doc->reset(formation::paperExample());
        QVERIFY(w.files()->saveTo(saved));
        const QByteArray savedBytes = contents(saved);
        doc->addRobot({1.0, 1.0});
        QVERIFY(doc->isModified());
        for (int k = 0;
             k < 400 && (sim->model()->isStale() || !sim->model()->result() || !sim->model()->result()->complete); ++k)
            QTest::qWait(50);
        QVERIFY(sim->model()->result());

        const QString saveAs = writePrevious(dir, "other.json");
        QStringList outputs;
        for (const char* name : {"canvas.png", "canvas.svg", "canvas.pdf", "plot.png", "plot.svg", "plot.pdf",
                                 "trajectories.csv", "frame.png"})
            outputs << writePrevious(dir, name);
        fd::AutoSaver saver(doc);
        saver.setDirectory(dir.filePath("recovery"));
        QVERIFY(saver.saveNow());  // a first recovery file, written without a limit
        const QByteArray recoveryBytes = contents(saver.recoveryFilePath());
        doc->addRobot({1.5, 1.0});  // the next autosave has something new to write

        FullDisk full(300);  // smaller than every output (a PNG of the canvas, the scenario JSON, ...)
        QVERIFY(full.ok());
        // Save and Save As.
        QVERIFY(!w.files()->save());
        QVERIFY2(w.files()->lastError().contains(saved) && w.files()->lastError().contains("cannot write"),
                 qPrintable(w.files()->lastError()));
        QCOMPARE(contents(saved), savedBytes);
        QVERIFY(doc->isModified());
        QVERIFY(!w.files()->saveTo(saveAs));
        QVERIFY(w.files()->lastError().contains(saveAs));
        QCOMPARE(contents(saveAs), kPrevious);
        QCOMPARE(doc->fileName(), saved);  // Save As did not take the new name
        QVERIFY(doc->isModified());
        // Autosave.
        QVERIFY(!saver.saveNow());
        QVERIFY2(saver.lastError().contains(saver.recoveryFilePath()), qPrintable(saver.lastError()));
        QCOMPARE(contents(saver.recoveryFilePath()), recoveryBytes);
        // Canvas exports.
        for (int k = 0; k < 3; ++k) {
            QVERIFY2(!w.files()->exportCanvas(outputs[k]), qPrintable(outputs[k]));
            QVERIFY2(w.files()->lastError().contains(outputs[k]) &&
                         w.files()->lastError().contains("previous file is unchanged"),
                     qPrintable(w.files()->lastError()));
            QCOMPARE(contents(outputs[k]), kPrevious);
        }
        // Plot exports.
        fd::SimPlot* plot = sim->analysisPlots()->plots().front();
        for (int k = 3; k < 6; ++k) {
            QString error;
            QVERIFY2(!plot->exportTo(outputs[k], &error), qPrintable(outputs[k]));
            QVERIFY2(error.contains(outputs[k]), qPrintable(error));
            QCOMPARE(contents(outputs[k]), kPrevious);
        }
        // Trajectories CSV and a frame.
        QString error;
        QVERIFY(!fd::writeTrajectoryCsv(doc->scenario(), outputs[6], false, &error));
        QVERIFY2(error.contains(outputs[6]), qPrintable(error));
        QCOMPARE(contents(outputs[6]), kPrevious);
        error.clear();
        QVERIFY(!fd::exportFramePng(w.scene(), outputs[7], &error));
        QVERIFY2(error.contains(outputs[7]), qPrintable(error));
        QCOMPARE(contents(outputs[7]), kPrevious);
        QVERIFY(doc->isModified());
        QVERIFY2(onlyFiles(dir, 2 + outputs.size()), qPrintable(QDir(dir.path()).entryList(QDir::Files).join(" ")));
    }
};

QTEST_MAIN(FaultsTest)
#include "faults_test.moc"
