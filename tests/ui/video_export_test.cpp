// The video export: a cancelled export leaves no file (and the previous file
// as it was), a finished one replaces it; the frames are those of the run.
#include "canvas/formationscene.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "playback/videoexport.h"
#include "sim/simmodel.h"
#include "simdocks.h"

#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

class VideoExportTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void cancelLeavesNoFileAndAFinishedExportReplacesIt() {
        fd::MainWindow window(false);
        window.files()->setQuiet(true);
        auto* sim = new fd::SimDocks(&window);
        QVERIFY(window.openFile(FD_EXAMPLES_DIR "/fig07-proposed.json"));
        QVERIFY(sim->showTime(0));
        QTemporaryDir dir;
        const QString path = dir.filePath("run.mp4");
        QFile previous(path);
        QVERIFY(previous.open(QIODevice::WriteOnly));
        previous.write("previous");
        previous.close();

        fd::VideoOptions o;
        o.size = QSize(160, 120);
        QString error;
        int last = -1;
        QVERIFY(!fd::exportVideo(sim->model(), window.scene(), path, o, &error, [&](int t, int) {
            last = t;
            return t < 5;  // Cancel at t = 5
        }));
        QCOMPARE(last, 5);
        QVERIFY2(error.contains("cancelled"), qPrintable(error));
        QVERIFY(previous.open(QIODevice::ReadOnly));
        QCOMPARE(previous.readAll(), QByteArray("previous"));
        previous.close();
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"run.mp4"});  // no partial file
        QCOMPARE(sim->model()->time(), 0);  // the time is restored

        int frames = 0;
        QVERIFY2(fd::exportVideo(sim->model(), window.scene(), path, o, &error, [&](int, int) { return ++frames > 0; }),
                 qPrintable(error));
        QCOMPARE(frames, sim->model()->steps() + 1);
        QVERIFY(QFileInfo(path).size() > 1000);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"run.mp4"});

        o.size = QSize(161, 120);  // odd: refused before ffmpeg runs
        QVERIFY(!fd::exportVideo(sim->model(), window.scene(), dir.filePath("odd.mp4"), o, &error));
        QVERIFY(error.startsWith("--size"));
        QVERIFY(!QFile::exists(dir.filePath("odd.mp4")));
    }
};

QTEST_MAIN(VideoExportTest)
#include "video_export_test.moc"
