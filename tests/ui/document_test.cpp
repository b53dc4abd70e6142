// Document and undo commands: every edit is undoable and undo/redo restores
// the scenario exactly; files round-trip; a bad file keeps the document.
#include "document.h"
#include "filecontroller.h"

#include "formation/scenario_io.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <algorithm>

using fd::Document;
using fd::Param;
using formation::Scenario;

class DocumentTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void everyEditUndoesAndRedoesExactly() {
        Document doc;
        std::vector<Scenario> states{doc.scenario()};
        auto record = [&] { states.push_back(doc.scenario()); };
        doc.addRobot({0.0, 0.0});
        record();
        doc.addRobot({-0.4, 0.3}, 0.5);
        record();
        doc.addRobot({-0.4, -0.3});
        record();
        doc.moveRobots({1, 2}, {{-0.3, 0.9}, {0.4, -0.5}});
        record();
        doc.rotateRobot(2, -2.0);
        record();
        doc.moveTargets({1}, {{-0.5, 0.25}});
        record();
        QVERIFY(doc.connectRobots(0, 1));
        record();
        QVERIFY(doc.connectRobots(0, 2));
        record();
        doc.disconnectEdges({0});
        record();
        doc.setParameter(Param::Kappa, 0.1);
        record();
        doc.setParameter(Param::Steps, 70);
        record();
        doc.setExpression(1, "0.02");
        record();
        doc.setLaw(formation::Law::Existing);
        record();
        doc.setAvoidance(true);
        record();
        doc.formationFromCurrentPositions();
        record();
        doc.setName("edited");
        record();
        doc.removeItems({0}, {});
        record();
        QCOMPARE(doc.undoStack()->count(), static_cast<int>(states.size()) - 1);
        for (int i = static_cast<int>(states.size()) - 2; i >= 0; --i) {
            doc.undoStack()->undo();
            QVERIFY2(doc.scenario() == states[i], qPrintable(QString("after undo to state %1").arg(i)));
        }
        QVERIFY(!doc.isModified());
        for (std::size_t i = 1; i < states.size(); ++i) {
            doc.undoStack()->redo();
            QVERIFY2(doc.scenario() == states[i], qPrintable(QString("after redo to state %1").arg(i)));
        }
    }

    void removeRobotRenumbersEdgesAndUndoRestores() {
        Document doc;
        doc.reset(formation::paperExample());
        const Scenario before = doc.scenario();
        doc.removeItems({1}, {});
        const auto& s = doc.scenario();
        QCOMPARE(s.robotCount(), 4);
        QCOMPARE(s.formation.size(), std::size_t(4));
        // 1->2, 1->3, 2->4, 5->4, 3->5 without robot 2: 1->2, 4->3, 2->4 (renumbered).
        const std::vector<formation::Edge> expected{{0, 1}, {3, 2}, {1, 3}};
        QVERIFY(s.edges == expected);
        QVERIFY(doc.isModified());
        doc.undoStack()->undo();
        QVERIFY(doc.scenario() == before);
        QVERIFY(!doc.isModified());
    }

    void reversesAnEdgeInOneUndoStepUnderTheSameRules() {
        Document doc;
        doc.reset(formation::paperExample());
        const auto before = doc.scenario().edges;
        QString why;
        QVERIFY(!doc.reverseEdge(0, &why));  // 1 -> 2 would become 2 -> 1, into the leader
        QVERIFY2(why.contains("leader"), qPrintable(why));
        QCOMPARE(doc.undoStack()->count(), 0);
        int k = -1;  // an edge between two followers whose reverse is not there yet
        for (int e = 0; e < static_cast<int>(before.size()) && k < 0; ++e) {
            const formation::Edge ed = before[e];
            if (ed.from == 0) continue;
            const formation::Edge rev{ed.to, ed.from};
            if (std::find(before.begin(), before.end(), rev) == before.end()) k = e;
        }
        QVERIFY(k >= 0);
        QVERIFY(doc.reverseEdge(k, &why));
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.scenario().edges.size(), before.size());
        QVERIFY(std::find(doc.scenario().edges.begin(), doc.scenario().edges.end(),
                          formation::Edge{before[k].to, before[k].from}) != doc.scenario().edges.end());
        doc.undoStack()->undo();
        QVERIFY(doc.scenario().edges == before);
    }

    void refusesSelfLoopsAndDuplicates() {
        Document doc;
        doc.reset(formation::paperExample());
        QString why;
        QVERIFY(!doc.connectRobots(2, 2, &why));
        QVERIFY(why.contains("self-loop"));
        QVERIFY(!doc.connectRobots(0, 1, &why));
        QVERIFY(why.contains("already exists"));
        QVERIFY(!doc.connectRobots(0, 7, &why));
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(!doc.connectRobots(1, 0, &why));  // into the leader: it follows d_1(t)
        QVERIFY2(why.contains("leader"), qPrintable(why));
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(doc.connectRobots(4, 2, &why));  // the reverse of 3 -> 5 is a different edge
        QCOMPARE(doc.undoStack()->count(), 1);
    }

    void mergedMovesAreOneStep() {
        Document doc;
        doc.addRobot({0, 0});
        const Scenario start = doc.scenario();
        const int drag = Document::newDragId();
        for (int k = 1; k <= 10; ++k) doc.moveRobots({0}, {{0.1 * k, 0.0}}, drag);
        QCOMPARE(doc.undoStack()->count(), 2);
        QCOMPARE(doc.scenario().robots[0].x, 1.0);
        doc.undoStack()->undo();
        QVERIFY(doc.scenario() == start);
        doc.moveRobots({0}, {{0.2, 0.0}}, Document::newDragId());
        doc.moveRobots({0}, {{0.3, 0.0}}, Document::newDragId());
        QCOMPARE(doc.undoStack()->count(), 3);  // two drags, two steps
    }

    void parameterEditMarksModifiedAndSignals() {
        Document doc;
        QSignalSpy spy(&doc, &Document::changed);
        QVERIFY(!doc.isModified());
        doc.setParameter(Param::VBar, 0.2);
        QVERIFY(doc.isModified());
        QCOMPARE(doc.scenario().controller.vbar, 0.2);
        QCOMPARE(spy.count(), 1);
        QVERIFY(spy.front().front().value<Document::Changes>() & Document::Parameters);
        doc.setParameter(Param::VBar, 0.2);  // no change, no command
        QCOMPARE(doc.undoStack()->count(), 1);
    }

    void saveLoadRoundTrip() {
        QTemporaryDir dir;
        Document doc;
        doc.reset(formation::paperExample());
        doc.setParameter(Param::Radius, 0.25);
        doc.setAvoidance(true);
        const QString path = dir.filePath("paper.json");
        QString err;
        QVERIFY2(doc.save(path, &err), qPrintable(err));
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.fileName(), path);
        Document other;
        QVERIFY2(other.load(path, &err), qPrintable(err));
        QVERIFY(other.scenario() == doc.scenario());
        QCOMPARE(other.undoStack()->count(), 0);
    }

    void badFileKeepsTheDocument() {
        QTemporaryDir dir;
        Document doc;
        doc.reset(formation::paperExample(), "/some/where.json");
        doc.setParameter(Param::Kappa, 0.07);
        const Scenario before = doc.scenario();
        const QString bad = dir.filePath("bad.json");
        std::string text = formation::toJson(formation::paperExample());
        text.replace(text.find("\"theta\": 1.2"), 12, "\"theta\": \"x\"");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(text.data(), static_cast<qint64>(text.size()));
        f.close();
        QString err;
        QVERIFY(!doc.load(bad, &err));
        QVERIFY2(err.contains("bad.json") && err.contains("robots[1].theta"), qPrintable(err));
        QVERIFY(doc.scenario() == before);
        QCOMPARE(doc.fileName(), QString("/some/where.json"));
        QVERIFY(doc.isModified());
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(!doc.load(dir.filePath("missing.json"), &err));
        QVERIFY(!err.isEmpty());
        QVERIFY(doc.scenario() == before);
    }

    void examplesAreFoundAndOpen() {
        const QStringList dirs = fd::FileController::exampleDirectories();
        QVERIFY(!dirs.isEmpty());
        int opened = 0;
        for (const QString& d : dirs)
            for (const QFileInfo& f : QDir(d).entryInfoList({"*.json"}, QDir::Files)) {
                Document doc;
                QString err;
                QVERIFY2(doc.load(f.absoluteFilePath(), &err), qPrintable(err));
                QVERIFY(doc.scenario().robotCount() > 0);
                ++opened;
            }
        QVERIFY(opened > 0);
    }

    void saveToUnwritablePlaceFails() {
        Document doc;
        doc.addRobot({0, 0});
        QString err;
        QVERIFY(!doc.save("/nonexistent-dir/x/y.json", &err));
        QVERIFY(err.contains("y.json"));
        QVERIFY(doc.isModified());
    }
};

QTEST_MAIN(DocumentTest)
#include "document_test.moc"
