// The designer and the CLI print the same figures: computeSimulation() (the
// worker's computation), formation::analyze() and `formation-cli analyze`
// give the same report, to the last bit, on every scenario in examples/.
#include "sim/simcompute.h"

#include "formation/analysis.h"
#include "formation/scenario_io.h"

#include <QDir>
#include <QProcess>
#include <QTest>

using namespace fd;

class SimPipelineTest : public QObject {
    Q_OBJECT
private slots:
    void guiAnalyzeAndCliAgreeOnEveryExample() {
        const QStringList files = QDir(QStringLiteral(FD_EXAMPLES)).entryList({QStringLiteral("*.json")}, QDir::Files);
        QVERIFY(files.size() >= 5);
        for (const QString& name : files) {
            const QString path = QStringLiteral(FD_EXAMPLES "/") + name;
            const formation::Scenario sc = formation::loadScenarioFile(path.toStdString()).scenario;

            const SimResultPtr gui = computeSimulation(sc, 1);
            QVERIFY2(gui->error.isEmpty() && gui->simError.isEmpty(), qPrintable(name + ": " + gui->error));
            QVERIFY(gui->complete && gui->report.simulated);
            const std::string fromGui = formation::reportToJson(gui->report);
            const std::string fromCore = formation::reportToJson(formation::analyze(sc));
            QCOMPARE(QString::fromStdString(fromGui), QString::fromStdString(fromCore));

            QProcess cli;
            cli.start(QStringLiteral(FD_CLI), {QStringLiteral("analyze"), path});
            QVERIFY(cli.waitForFinished(60000));
            QCOMPARE(cli.exitCode(), 0);
            QCOMPARE(QString::fromUtf8(cli.readAllStandardOutput()), QString::fromStdString(fromGui));
        }
    }
};

QTEST_GUILESS_MAIN(SimPipelineTest)
#include "sim_pipeline_test.moc"
