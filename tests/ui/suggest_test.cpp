// The design assistant in the designer, driven with real mouse and key
// events: the (C1) repair shown on the canvas and applied as one undo step,
// the edge suggestions (each figure equal to analyze() of the changed graph),
// the kappa advice and its Apply, and the settling figure in the checks.
// FD_SHOTS_DIR=DIR keeps screenshots of the three views there.
#include "canvas/canvas.h"
#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "canvas/proposededges.h"
#include "document.h"
#include "filecontroller.h"
#include "mainwindow.h"
#include "panels/checkspanel.h"
#include "panels/edgesuggestpanel.h"
#include "panels/kappaadvice.h"
#include "panels/parameterpanel.h"
#include "sim/checks.h"
#include "simdocks.h"
#include "suggestions.h"

#include "formation/analysis.h"
#include "formation/generate.h"
#include "formation/suggest.h"

#include <QApplication>
#include <QComboBox>
#include <QContextMenuEvent>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <cmath>

using fd::MainWindow;
using formation::Edge;
namespace cv = fd::canvas;

namespace {

struct Window {
    MainWindow w{false};
    fd::SimDocks* sim = new fd::SimDocks(&w);
    Window() {
        w.files()->setQuiet(true);
        w.resize(1440, 900);
        w.show();
        QApplication::setActiveWindow(&w);
        QVERIFY(QTest::qWaitForWindowExposed(&w));
    }
    fd::Document* doc() { return w.document(); }
    fd::Suggestions* suggestions() { return w.findChild<fd::Suggestions*>(); }
    /// Waits for the result of the current design (also one queued by an edit this turn).
    bool waitForResult() { return sim->showTime(0) && sim->model()->result()->complete; }
    void shot(QWidget* widget, const char* name) {
        const QString dir = qEnvironmentVariable("FD_SHOTS_DIR");
        if (dir.isEmpty()) return;
        for (int k = 0; k < 3; ++k) QApplication::processEvents();
        QVERIFY(widget->grab().save(dir + "/" + name));
    }
};

QList<cv::ProposedEdgeItem*> proposedOnCanvas(cv::FormationScene* scene) {
    QList<cv::ProposedEdgeItem*> out;
    for (QGraphicsItem* it : scene->items())
        if (it->type() == cv::ProposedEdgeType && it->isVisible()) out << static_cast<cv::ProposedEdgeItem*>(it);
    return out;
}

/// The fig07 robots with two unreachable groups: edges 1 -> 2, 4 -> 3, 3 -> 4 ({3, 4} and {5}).
formation::Scenario twoUnreachableGroups() {
    formation::Scenario sc = formation::paperExample();
    sc.edges = {{0, 1}, {3, 2}, {2, 3}};
    return sc;
}

}  // namespace

class SuggestTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void repairShowsTwoProposedEdgesAndAppliesThemInOneStep() {
        Window t;
        t.doc()->reset(twoUnreachableGroups());
        const std::vector<Edge> expected = formation::c1Repair(t.doc()->scenario());
        QCOMPARE(expected.size(), std::size_t{2});
        const QList<cv::ProposedEdgeItem*> items = proposedOnCanvas(t.w.scene());
        QCOMPARE(items.size(), 2);
        for (std::size_t k = 0; k < expected.size(); ++k) {
            bool shown = false;
            for (auto* it : items)
                shown |= it->from() == expected[k].from && it->to() == expected[k].to &&
                         it->kind() == cv::ProposedEdgeItem::Kind::Add && it->toolTip().contains("(C1) repair");
            QVERIFY2(shown, qPrintable(QString("%1 -> %2").arg(expected[k].from + 1).arg(expected[k].to + 1)));
        }
        QVERIFY(t.waitForResult());
        QCOMPARE(t.sim->checks()->state(fd::CheckId::C1), fd::CheckItem::State::Fail);
        QTRY_VERIFY_WITH_TIMEOUT(!t.w.parameterPanel()->kappaAdvice()->isBusy(), 30000);  // for the screenshot
        t.w.view()->fitInView(t.w.scene()->designRect().adjusted(-80, -80, 80, 80), Qt::KeepAspectRatio);
        t.shot(&t.w, "suggest-repair.png");
        // The empty canvas's context menu offers it too.
        const QPoint corner(8, 8);
        QContextMenuEvent ev(QContextMenuEvent::Mouse, corner, t.w.view()->viewport()->mapToGlobal(corner));
        QApplication::sendEvent(t.w.view()->viewport(), &ev);
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        QVERIFY(menu);
        QVERIFY(menu->actions().contains(t.suggestions()->repairAction()));
        QCOMPARE(t.suggestions()->repairAction()->text().remove('&'), QString("Repair (C1): add 2 edges"));
        menu->close();
        // The checks dock's button next to (C1): one click, one undo step.
        QToolButton* button = t.sim->checks()->repairButton();
        QVERIFY(button);
        const auto before = t.doc()->scenario().edges;
        const int steps = t.doc()->undoStack()->count();
        QTest::mouseClick(button, Qt::LeftButton);
        QCOMPARE(t.doc()->undoStack()->count(), steps + 1);
        QCOMPARE(t.doc()->scenario().edges.size(), before.size() + 2);
        QVERIFY(formation::checkC1(t.doc()->scenario()).holds);
        QVERIFY(proposedOnCanvas(t.w.scene()).isEmpty());
        QVERIFY(!t.suggestions()->repairAction()->isEnabled());
        QVERIFY(t.waitForResult());
        QCOMPARE(t.sim->checks()->state(fd::CheckId::C1), fd::CheckItem::State::Pass);
        QVERIFY(!t.sim->checks()->repairButton());
        t.doc()->undoStack()->undo();
        QCOMPARE(t.doc()->scenario().edges, before);
        QCOMPARE(proposedOnCanvas(t.w.scene()).size(), 2);
        // The shortcut works from the canvas as well.
        QApplication::setActiveWindow(&t.w);  // back from the closed context menu
        t.w.view()->setFocus();
        QTest::keyClick(t.w.view(), Qt::Key_R, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(formation::checkC1(t.doc()->scenario()).holds);
    }

    void improveListsOneToFourFirstAndAppliesIt() {
        Window t;
        t.doc()->reset(formation::paperExample());
        fd::Suggestions* s = t.suggestions();
        QVERIFY(s);
        QVERIFY(!s->dock()->isVisible());
        t.w.view()->setFocus();
        QTest::keyClick(t.w.view(), Qt::Key_G, Qt::ControlModifier | Qt::ShiftModifier);  // Suggest Edges…
        QVERIFY(s->dock()->isVisible());
        fd::EdgeSuggestPanel* panel = s->panel();
        QElapsedTimer clock;
        clock.start();
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy() && panel->ranking(), 60000);
        qInfo("ranking on screen after %lld ms", static_cast<long long>(clock.elapsed()));
        QTRY_VERIFY_WITH_TIMEOUT(!t.w.parameterPanel()->kappaAdvice()->isBusy(), 30000);  // for the screenshot
        const formation::EdgeRanking& r = *panel->ranking();
        QVERIFY(!r.additions.empty());
        QCOMPARE(r.additions.front().edge, (Edge{0, 3}));
        formation::Scenario changed = t.doc()->scenario();
        changed.edges.push_back({0, 3});
        const formation::Report a = formation::analyze(changed);
        QCOMPARE(r.additions.front().theorem1Bound, a.theorem1Bound);  // exactly
        QCOMPARE(r.theorem1Bound, formation::analyze(t.doc()->scenario()).theorem1Bound);
        // Row 0 is the header. Removing 5 -> 4 lowers the bound more than any addition (1.066 against
        // 1.133), so it comes first, said to help; then the best addition names the edge and the figure.
        QListWidget* list = panel->list();
        QVERIFY(list->item(0)->text().contains("lower the bound"));
        QListWidgetItem* removal = list->item(1);
        QVERIFY(removal);
        QVERIFY2(removal->text().startsWith("remove 5 → 4: E ≤ 1.066 (−15.8 %), lower without it"),
                 qPrintable(removal->text()));
        QVERIFY2(removal->toolTip().contains("lower without this edge"), qPrintable(removal->toolTip()));
        QVERIFY(list->wordWrap());  // long entries wrap inside the dock
        QListWidgetItem* first = list->item(2);
        QVERIFY(first);
        QVERIFY2(first->text().startsWith("add 1 → 4: E ≤ " + fd::formatNumber(*a.theorem1Bound) + " (−"),
                 qPrintable(first->text()));
        bool hasRemoval = false;
        for (int k = 0; k < list->count(); ++k) hasRemoval |= list->item(k)->text().startsWith("remove ");
        QCOMPARE(hasRemoval, !r.removals.empty());
        // A click selects it: previewed on the canvas as a proposed edge.
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(first).center());
        QCOMPARE(list->currentItem(), first);
        cv::ProposedEdgeItem* preview = s->proposed()->previewItem();
        QVERIFY(preview);
        QCOMPARE(preview->from(), 0);
        QCOMPARE(preview->to(), 3);
        QVERIFY(preview->isVisible());
        // Hovering another entry previews that one; leaving the list goes back to the selected one.
        QListWidgetItem* second = list->item(3);
        QTest::mouseMove(list->viewport(), list->visualItemRect(second).center());
        QTRY_VERIFY(s->proposed()->previewItem() && s->proposed()->previewItem()->to() == 4);  // 1 -> 5
        QEvent leave(QEvent::Leave);
        QApplication::sendEvent(list->viewport(), &leave);
        QTRY_VERIFY(s->proposed()->previewItem() && s->proposed()->previewItem()->to() == 3);
        t.w.view()->fitInView(t.w.scene()->designRect().adjusted(-80, -80, 80, 80), Qt::KeepAspectRatio);
        t.shot(&t.w, "suggest-improve.png");
        // Apply: one undo step that adds exactly that edge.
        const auto before = t.doc()->scenario().edges;
        const int steps = t.doc()->undoStack()->count();
        QTest::mouseClick(panel->applyButton(), Qt::LeftButton);
        QCOMPARE(t.doc()->undoStack()->count(), steps + 1);
        QCOMPARE(t.doc()->scenario().edges.size(), before.size() + 1);
        QCOMPARE(t.doc()->scenario().edges.back(), (Edge{0, 3}));
        QVERIFY(!s->proposed()->previewItem());  // the old list is withdrawn
        t.doc()->undoStack()->undo();
        QCOMPARE(t.doc()->scenario().edges, before);
        // An edit supersedes the list: withdrawn at once, then ranked again for the new graph.
        QVERIFY(t.doc()->connectRobots(2, 3));
        QVERIFY(!panel->ranking());
        QVERIFY(!s->proposed()->previewItem());
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy() && panel->ranking(), 60000);
        QCOMPARE(panel->ranking()->theorem1Bound, formation::analyze(t.doc()->scenario()).theorem1Bound);
        t.doc()->undoStack()->undo();
        // The menu entry is there for a new user to find, with a status tip.
        QVERIFY(t.w.editMenu()->findChild<QMenu*>("suggestionsMenu"));
        QVERIFY(!s->suggestAction()->statusTip().isEmpty());
    }

    void withoutABoundTheStatusSaysWhichPremiseFails() {
        Window t;
        t.doc()->reset(twoUnreachableGroups());
        fd::Suggestions* s = t.suggestions();
        t.w.view()->setFocus();
        QTest::keyClick(t.w.view(), Qt::Key_G, Qt::ControlModifier | Qt::ShiftModifier);  // Suggest Edges…
        fd::EdgeSuggestPanel* panel = s->panel();
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy() && panel->ranking(), 60000);
        QVERIFY(!panel->ranking()->theorem1Bound);
        const QString status = panel->findChild<QLabel*>()->text();
        QVERIFY2(status.contains("(C1)") && !status.contains("?"), qPrintable(status));
    }

    void kappaAdviceForSixtyStepsAndApply() {
        Window t;
        t.doc()->reset(formation::paperExample());
        fd::KappaAdvicePanel* adv = t.w.parameterPanel()->kappaAdvice();
        QVERIFY(adv);
        QCOMPARE(adv->targetBox()->currentIndex(), 0);  // settle within
        // Type the target as a user would: 80 steps in the worst case (fig07's kappa = 0.05 needs 116).
        adv->stepsBox()->setFocus();
        adv->stepsBox()->selectAll();
        QTest::keyClicks(adv->stepsBox(), "80");
        QElapsedTimer clock;
        clock.start();
        QTest::keyClick(adv->stepsBox(), Qt::Key_Return);
        QTRY_VERIFY_WITH_TIMEOUT(!adv->isBusy() && adv->advice(), 60000);
        qInfo("kappa advice on screen after %lld ms (150 ms of it the edit delay), %d Theorem 1 sums",
              static_cast<long long>(clock.elapsed()), adv->advice()->evaluations);
        const formation::KappaAdvice& a = *adv->advice();
        QVERIFY(a.best);
        QVERIFY(a.settlingSteps && *a.settlingSteps <= 80);
        QVERIFY(a.guaranteed);
        const double rate = 1.0 - std::pow(0.01, 1.0 / 80);  // the rate's answer: too small in the worst case
        QVERIFY2(*a.best > rate, qPrintable(QString::number(*a.best, 'g', 10)));
        const QString text = adv->adviceLabel()->text();
        QVERIFY2(text.contains("settles within 80 steps at κ = " + fd::formatNumber(*a.best) + " with E ≤ "),
                 qPrintable(text));
        QVERIFY2(text.contains("now 116 steps, E ≤ 1.266"), qPrintable(text));
        t.shot(t.w.parameterPanel(), "suggest-kappa.png");
        const int steps = t.doc()->undoStack()->count();
        QVERIFY(adv->applyButton()->isEnabled());
        QTest::mouseClick(adv->applyButton(), Qt::LeftButton);
        QCOMPARE(t.doc()->undoStack()->count(), steps + 1);
        QVERIFY(t.doc()->scenario().controller.kappa == *a.best);  // exactly (QCOMPARE of doubles is fuzzy)
        t.doc()->undoStack()->undo();
        QCOMPARE(t.doc()->scenario().controller.kappa, 0.05);
        // The existing law (5) has no kappa: said plainly, nothing to apply.
        t.doc()->setLaw(formation::Law::Existing);
        QTRY_VERIFY_WITH_TIMEOUT(!adv->isBusy() && adv->advice(), 30000);
        QVERIFY(!adv->advice()->applicable);
        QVERIFY2(adv->adviceLabel()->text().contains("not applicable"), qPrintable(adv->adviceLabel()->text()));
        QVERIFY(!adv->applyButton()->isEnabled());
        // "E <= X" below the bound's limit as kappa -> 0 (1.183): no kappa meets it.
        t.doc()->setLaw(formation::Law::Proposed);
        adv->targetBox()->setCurrentIndex(1);
        adv->boundBox()->setValue(1.0);
        QTRY_VERIFY_WITH_TIMEOUT(!adv->isBusy() && adv->advice(), 30000);
        QVERIFY(!adv->advice()->best);
        QVERIFY2(adv->adviceLabel()->text().contains("gives E ≤ 1"), qPrintable(adv->adviceLabel()->text()));
        QVERIFY(!adv->applyButton()->isEnabled());
    }

    void largeDesignsComputeTheKappaAdviceOnRequest() {
        Window t;
        formation::GenerateOptions g;
        g.robots = fd::KappaAdvicePanel::kAutoAdviceRobots + 20;
        g.seed = 3;
        formation::Scenario sc = formation::generateScenario(g);
        sc.steps = 50;
        t.doc()->reset(sc);  // at once: the empty window's advice was still scheduled
        fd::KappaAdvicePanel* adv = t.w.parameterPanel()->kappaAdvice();
        QVERIFY(!adv->isBusy());  // nothing runs behind the checks after an edit
        QVERIFY(!adv->advice());
        QTest::qWait(2000);  // well past the scheduling delay: still nothing computed
        QVERIFY(!adv->advice());
        QVERIFY2(adv->adviceLabel()->text().contains("on request"), qPrintable(adv->adviceLabel()->text()));
        QCOMPARE(adv->applyButton()->text(), QString("Advise"));
        const int steps = t.doc()->undoStack()->count();
        QTest::mouseClick(adv->applyButton(), Qt::LeftButton);  // Advise: computes, changes nothing
        QTRY_VERIFY_WITH_TIMEOUT(!adv->isBusy() && adv->advice(), 120000);
        QCOMPARE(t.doc()->undoStack()->count(), steps);
        QCOMPARE(adv->applyButton()->text(), QString("Apply"));
        QVERIFY(adv->advice()->applicable);
        t.doc()->setParameter(fd::Param::VBar, 0.2);  // an edit: back to on request
        QVERIFY(!adv->advice());
        QCOMPARE(adv->applyButton()->text(), QString("Advise"));
    }

    void settlingFigureInTheChecks() {
        Window t;
        t.doc()->reset(formation::paperExample());
        QVERIFY(t.waitForResult());
        const formation::Report& r = t.sim->model()->result()->report;
        QVERIFY(r.settlingSteps && r.rhoM);
        QCOMPARE(t.sim->checks()->state(fd::CheckId::Settling), fd::CheckItem::State::Figure);
        // The certified worst case first, the rate beside it (docs/analysis.md, "Settling").
        QCOMPARE(t.sim->checks()->text(fd::CheckId::Settling),
                 QString("settles in 116 steps worst case (rate: 90; transient 3.924×; ρ(M) = 0.95)"));
        // A closed group of followers never settles.
        formation::Scenario closed = formation::paperExample();
        closed.edges = {{0, 1}, {2, 3}, {3, 2}, {1, 4}};
        t.doc()->reset(closed);
        QVERIFY(t.waitForResult());
        QVERIFY2(t.sim->checks()->text(fd::CheckId::Settling).startsWith("does not settle"),
                 qPrintable(t.sim->checks()->text(fd::CheckId::Settling)));
    }

    void velocityBoundTypedInTheParametersDock() {
        Window t;
        t.doc()->reset(formation::paperExample());  // d_1 = (0.02, 0.03 sin(0.05 t))
        QLineEdit* field = t.w.parameterPanel()->velocityBoundField();
        QVERIFY(field);
        QVERIFY(field->text().isEmpty());
        const int steps = t.doc()->undoStack()->count();
        field->setFocus();
        QTest::keyClicks(field, "0.035");
        QTest::keyClick(field, Qt::Key_Return);
        QCOMPARE(t.doc()->scenario().leaderVelocity.bound, std::optional<double>(0.035));
        QCOMPARE(t.doc()->undoStack()->count(), steps + 1);
        t.doc()->undoStack()->undo();
        QVERIFY(!t.doc()->scenario().leaderVelocity.bound);
        QVERIFY(field->text().isEmpty());
        t.doc()->undoStack()->redo();
        QCOMPARE(field->text(), QString("0.035"));
        // Below a sample of d_1 (0.03): refused with the field named, the scenario unchanged.
        field->setFocus();
        field->selectAll();
        QTest::keyClicks(field, "0.025");
        QTest::keyClick(field, Qt::Key_Return);
        QCOMPARE(t.doc()->scenario().leaderVelocity.bound, std::optional<double>(0.035));
        QVERIFY2(field->property("refusal").toString().startsWith("leader_velocity.bound: "),
                 qPrintable(field->property("refusal").toString()));
        QCOMPARE(t.doc()->undoStack()->count(), steps + 1);
        // Empty: not declared again.
        field->selectAll();
        QTest::keyClick(field, Qt::Key_Backspace);
        QTest::keyClick(field, Qt::Key_Return);
        QVERIFY(!t.doc()->scenario().leaderVelocity.bound);
    }

    void lemma2TooltipNamesTheFilesRotationStep() {
        Window t;
        t.doc()->reset(formation::paperExample());
        QVERIFY(t.waitForResult());
        auto tip = [&] {
            for (const fd::CheckItem& it : t.sim->checks()->items())
                if (it.id == fd::CheckId::Lemma2) return it.tooltip;
            return QString();
        };
        QVERIFY2(tip().contains("m = 4: cos(π/8)"), qPrintable(tip()));
        QSpinBox* m = t.w.parameterPanel()->rotationBox();
        m->setFocus();
        m->selectAll();
        QTest::keyClicks(m, "6");
        QTest::keyClick(m, Qt::Key_Return);
        QCOMPARE(t.doc()->scenario().controller.rotationDivisions, 6);
        QVERIFY(t.waitForResult());
        QVERIFY2(tip().contains("m = 6: cos(π/12)"), qPrintable(tip()));
        QVERIFY2(!tip().contains("cos(π/8)"), qPrintable(tip()));
    }
};

QTEST_MAIN(SuggestTest)
#include "suggest_test.moc"
