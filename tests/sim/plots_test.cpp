// The analysis plots as a user meets them: a log scale from the context menu
// and the panel's toggle, a legend below the axes (never over the data), a
// bounded legend for 500 robots, the data as CSV, and vector SVG/PDF exports.
#include "plots/plotpanel.h"
#include "sim/comparemodel.h"
#include "sim/simcompute.h"

#include "formation/generate.h"
#include "formation/scenario.h"

#include <QApplication>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QFile>
#include <QMenu>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

using namespace fd;

namespace {

bool computeAndWait(SimModel& m, const formation::Scenario& sc) {
    QSignalSpy spy(m.worker(), &SimWorker::finished);
    m.setScenario(sc);
    return spy.wait(120000) && m.result() && m.result()->complete;
}

/// Opens the plot's context menu with a real context-menu event and triggers the entry `text`.
bool triggerMenu(SimPlot* p, const QString& text) {
    const QPoint at = p->axisRectAt(0)->rect().center();
    QContextMenuEvent ev(QContextMenuEvent::Mouse, at, p->mapToGlobal(at));
    QApplication::sendEvent(p, &ev);
    auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
    if (!menu) return false;
    bool found = false;
    for (QAction* a : menu->actions())
        if (a->text().remove('&').startsWith(text)) {
            a->trigger();
            found = true;
        }
    menu->close();
    return found;
}

QStringList legendNames(SimPlot* p) {
    QStringList names;
    QCPLegend* l = p->plotLegend();
    for (int k = 0; l && k < l->itemCount(); ++k)
        if (auto* item = qobject_cast<QCPPlottableLegendItem*>(l->item(k))) names << item->plottable()->name();
    return names;
}

}  // namespace

class PlotsTest : public QObject {
    Q_OBJECT
private slots:
    void logScaleFromTheContextMenuAndTheToggle() {
        SimModel m;
        PlotPanel panel(&m, {SimPlot::Kind::TwinDeviation, SimPlot::Kind::FormationError});
        panel.resize(700, 400);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        // Fig. 7: the bound 1.266 is 17 times the measured peak 0.075, under the automatic log ratio of 20.
        formation::Scenario sc = formation::paperExample();
        QVERIFY(computeAndWait(m, sc));
        SimPlot* dev = panel.plot(SimPlot::Kind::TwinDeviation);
        QCPAxis* y = dev->axisRectAt(0)->axis(QCPAxis::atLeft);
        QCOMPARE(y->scaleType(), QCPAxis::stLinear);
        QVERIFY(triggerMenu(dev, "Log scale"));
        QCOMPARE(y->scaleType(), QCPAxis::stLogarithmic);
        QVERIFY(panel.logButton()->isChecked());
        // The range spans the smallest positive measured value and the largest bound, in decades.
        double lo = INFINITY;
        for (auto it = dev->graphNamed("deviation")->data()->constBegin();
             it != dev->graphNamed("deviation")->data()->constEnd(); ++it)
            if (it->value > 0) lo = std::min(lo, it->value);
        QVERIFY(y->range().lower > 0 && y->range().lower <= lo);
        if (QCPGraph* t1 = dev->graphNamed("theorem1")) QVERIFY(y->range().upper >= t1->data()->constBegin()->value);
        if (const QString shots = qEnvironmentVariable("FD_SHOTS_DIR"); !shots.isEmpty())
            dev->exportTo(shots + "/theorem1-log-kappa1.5.png");  // to look at
        QVERIFY(triggerMenu(dev, "Reset view"));
        QCOMPARE(y->scaleType(), QCPAxis::stLogarithmic);  // reset keeps the scale
        QTest::mouseClick(panel.logButton(), Qt::LeftButton);
        QCOMPARE(y->scaleType(), QCPAxis::stLinear);
        QVERIFY(y->range().lower == 0);
    }

    void aBoundFarAboveTheDataGivesALogAxisUntilTheUserChooses() {
        SimModel m;
        PlotPanel panel(&m, {SimPlot::Kind::TwinDeviation});
        panel.resize(700, 400);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        formation::GenerateOptions g;
        g.robots = 100;
        g.seed = 3;
        formation::Scenario sc = formation::generateScenario(g);
        sc.steps = 200;  // Theorem 1 figure 6.73 against a measured peak of 0.121 (55 times)
        QVERIFY(computeAndWait(m, sc));
        SimPlot* dev = panel.plot(SimPlot::Kind::TwinDeviation);
        QCPAxis* y = dev->axisRectAt(0)->axis(QCPAxis::atLeft);
        QVERIFY(dev->graphNamed("theorem1"));
        const double bound = dev->graphNamed("theorem1")->data()->constBegin()->value;
        const double peak = m.result()->report.run.performanceIndex;
        QVERIFY(bound > SimPlot::kAutoLogRatio * peak);
        QCOMPARE(y->scaleType(), QCPAxis::stLogarithmic);
        QVERIFY(panel.logButton()->isChecked());
        // While the next design computes, the bound line is the old one's: grey and named so.
        QSignalSpy done(m.worker(), &SimWorker::finished);
        sc.controller.kappa = 0.06;
        m.setScenario(sc);
        QVERIFY(m.isStale());
        QVERIFY(dev->boundsStale());
        QCPGraph* old = dev->graphNamed("theorem1");
        QVERIFY(old);
        QCOMPARE(old->pen().color(), QColor(175, 175, 175));
        QVERIFY2(old->name().contains("being recomputed"), qPrintable(old->name()));
        QVERIFY(done.wait(120000));
        QTRY_VERIFY(!dev->boundsStale());
        QVERIFY(!dev->graphNamed("theorem1")->name().contains("being recomputed"));
        // The user's choice stays: linear from the button, also for the next result.
        QTest::mouseClick(panel.logButton(), Qt::LeftButton);
        QCOMPARE(y->scaleType(), QCPAxis::stLinear);
        sc.controller.kappa = 0.05;
        QVERIFY(computeAndWait(m, sc));
        QCOMPARE(dev->axisRectAt(0)->axis(QCPAxis::atLeft)->scaleType(), QCPAxis::stLinear);
    }

    void legendIsBelowTheAxes() {
        SimModel m;
        PlotPanel panel(&m, {SimPlot::Kind::FormationError, SimPlot::Kind::TwinDeviation, SimPlot::Kind::MinDistance});
        panel.resize(600, 380);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVERIFY(computeAndWait(m, formation::paperExample()));
        for (SimPlot* p : panel.plots()) {
            p->replot();
            QVERIFY(p->plotLegend());
            QVERIFY(p->plotLegend()->itemCount() > 0);
            const QRect legend = p->plotLegend()->outerRect();
            QVERIFY2(!legend.intersects(p->axisRectAt(0)->rect()), qPrintable(plotDef(p->kind()).tab));
        }
    }

    void boundedLegendAt500Robots() {
        SimModel m;
        PlotPanel panel(&m, {SimPlot::Kind::FormationError});
        panel.resize(700, 420);
        panel.show();
        formation::GenerateOptions o;
        o.robots = 500;
        o.seed = 3;
        o.steps = 200;
        QVERIFY(computeAndWait(m, formation::generateScenario(o)));
        SimPlot* p = panel.plot(SimPlot::Kind::FormationError);
        const QStringList names = legendNames(p);
        // The worst robots, "other robots", the max, the twin's max and the Lemma 1 bound.
        QVERIFY2(names.size() <= kMaxLegendRobots + 4, qPrintable(names.join(" | ")));
        QVERIFY2(names.filter(QRegularExpression("^max over all 499 followers")).size() == 1,
                 qPrintable(names.join(" | ")));
        // The robots named are the worst ones (largest peak) of those plotted.
        double worstNamed = INFINITY, bestUnnamed = 0;
        for (int k = 0; k < p->graphCount(); ++k) {
            QCPGraph* g = p->graph(k);
            if (!g->objectName().startsWith("e_") || g->objectName() == "e_max" || g->dataCount() == 0) continue;
            double peak = 0;
            for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) peak = std::max(peak, it->value);
            if (g->name().startsWith("robot "))
                worstNamed = std::min(worstNamed, peak);
            else
                bestUnnamed = std::max(bestUnnamed, peak);
        }
        QVERIFY(worstNamed >= bestUnnamed);
        p->replot();
        QVERIFY(!p->plotLegend()->outerRect().intersects(p->axisRectAt(0)->rect()));
        if (const QString shots = qEnvironmentVariable("FD_SHOTS_DIR"); !shots.isEmpty())
            p->exportTo(shots + "/formation-error-500.png");
    }

    void comparisonCurvesComeFromThePlotDefs() {
        // Every plot kind through the same code: the compared curves of both runs, named with their law.
        const formation::Scenario sc = formation::paperExample();
        const SimResultPtr main = computeSimulation(sc, 1), other = computeSimulation(withOtherLaw(sc), 2);
        QCOMPARE(other->scenario.controller.law, formation::Law::Existing);
        int compared = 0;
        for (PlotKind kind :
             {PlotKind::Inputs, PlotKind::FormationError, PlotKind::TwinDeviation, PlotKind::MinDistance}) {
            const PlotDef& def = plotDef(kind);
            const HistorySeries hs(*main), ohs(*other);
            const PlotContent plain = def.build(*main, hs, 1);
            PlotContent c = plain;
            addComparison(c, def, *main, *other);
            if (!def.compared) {
                QCOMPARE(c.curves.size(), plain.curves.size());
                continue;
            }
            for (const Curve& k : def.compared(*other, ohs)) {
                ++compared;
                const auto it = std::find_if(c.curves.begin(), c.curves.end(),
                                             [&](const Curve& e) { return e.id == "compare_" + k.id; });
                QVERIFY(it != c.curves.end());
                QCOMPARE(it->name, "existing (5): " + k.name);
                QCOMPARE(it->v, k.v);
                QCOMPARE(it->pen.color(), compareColor());
                QVERIFY(c.yRanges[it->row].second >= *std::max_element(k.v.begin(), k.v.end()));
            }
            for (const Curve& k : def.compared(*main, hs)) {
                const auto it =
                    std::find_if(c.curves.begin(), c.curves.end(), [&](const Curve& e) { return e.id == k.id; });
                QVERIFY(it != c.curves.end());
                QVERIFY2(it->name.startsWith("proposed (9): "), qPrintable(it->name));
            }
        }
        // e_max, deviation, the other law's own Theorem 1 figure (Remark 1 for (5)), mindist, and its
        // collision markers when it has collisions.
        QCOMPARE(compared, 4 + (other->series.collisionTimes.empty() ? 0 : 1));
        {
            PlotContent c = plotDef(PlotKind::TwinDeviation).build(*main, HistorySeries(*main), 1);
            addComparison(c, plotDef(PlotKind::TwinDeviation), *main, *other);
            const auto t1 = std::find_if(c.curves.begin(), c.curves.end(),
                                         [](const Curve& e) { return e.id == "compare_theorem1"; });
            QVERIFY(t1 != c.curves.end());
            QCOMPARE(t1->v.front(), *other->report.theorem1Bound);  // 0.39777 for law (5) on fig07
            QVERIFY2(t1->name.startsWith("existing (5): Theorem 1"), qPrintable(t1->name));
        }
        // A SimPlot shows them, in its CSV too, and drops them with the other run.
        SimPlot plot(PlotKind::TwinDeviation);
        plot.setResult(main);
        plot.setCompareResult(other);
        QVERIFY(plot.graphNamed("compare_deviation"));
        QVERIFY(plot.csvText().section('\n', 0, 0).contains("existing (5): "));
        plot.setCompareResult(nullptr);
        QVERIFY(!plot.graphNamed("compare_deviation"));
    }

    void legendWrapsToTheWidthAndNeverWidensTheWindow() {
        // The formation-error legend of a comparison has 8 entries: as many columns (up to 3) as the width
        // holds, also for a plot resized while it is a hidden tab; its minimum width is the heading's.
        const formation::Scenario sc = formation::paperExample();
        const SimResultPtr main = computeSimulation(sc, 1), other = computeSimulation(withOtherLaw(sc), 2);
        QTabWidget tabs;
        auto* first = new SimPlot(PlotKind::TwinDeviation);
        auto* plot = new SimPlot(PlotKind::FormationError);
        tabs.addTab(first, "first");
        tabs.addTab(plot, "plot");
        for (SimPlot* p : {first, plot}) {
            p->setResult(main);
            p->setCompareResult(other);
        }
        tabs.resize(1400, 320);
        tabs.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tabs));
        tabs.setCurrentIndex(1);
        QTest::qWait(50);
        int entries = 0;
        for (int i = 0; i < plot->plotLegend()->itemCount(); ++i) entries += plot->plotLegend()->item(i) != nullptr;
        QCOMPARE(entries, 8);
        QCOMPARE(plot->plotLegend()->columnCount(), 3);
        QVERIFY(plot->minimumSizeHint().width() < 430);
        tabs.setCurrentIndex(0);
        tabs.resize(440, 320);  // the hidden tab gets its size when shown
        QTest::qWait(50);
        tabs.setCurrentIndex(1);
        QTest::qWait(50);
        QCOMPARE(plot->plotLegend()->columnCount(), 2);
        // What is drawn is the new layout: the items of the second column start right of the first one's.
        QVERIFY(plot->plotLegend()->item(1)->outerRect().left() > plot->plotLegend()->item(0)->outerRect().left());
        QCOMPARE(plot->plotLegend()->item(2)->outerRect().left(), plot->plotLegend()->item(0)->outerRect().left());
    }

    void inputsTitleHasNoClippedSubscripts() {
        SimModel m;
        PlotPanel panel(&m, {SimPlot::Kind::Inputs});
        QVERIFY(computeAndWait(m, formation::paperExample()));
        auto* heading = qobject_cast<QCPTextElement*>(panel.plots().front()->plotLayout()->element(0, 0));
        QVERIFY(heading);
        QVERIFY2(!heading->text().contains('_'), qPrintable(heading->text()));  // an underscore is clipped
        QVERIFY2(heading->text().contains("u\u2082\u2081"), qPrintable(heading->text()));
    }

    void csvAndVectorExports() {
        SimModel m;
        PlotPanel panel(&m, {SimPlot::Kind::TwinDeviation});
        panel.resize(600, 360);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        formation::Scenario sc = formation::paperExample();
        QVERIFY(computeAndWait(m, sc));
        SimPlot* p = panel.plot(SimPlot::Kind::TwinDeviation);
        QApplication::clipboard()->clear();
        QVERIFY(triggerMenu(p, "Copy data as CSV"));
        const QStringList lines = QApplication::clipboard()->text().split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), sc.steps + 2);  // header and t = 0..N
        QVERIFY2(lines[0].startsWith("t,‖x − x*‖∞,"), qPrintable(lines[0]));
        const double d10 = p->graphNamed("deviation")->data()->at(10)->value;
        QCOMPARE(lines[11].split(',').value(1).toDouble(), d10);
        QTemporaryDir dir;
        for (const char* name : {"plot.png", "plot.svg", "plot.pdf"}) {
            QString error;
            QVERIFY2(p->exportTo(dir.filePath(name), &error), qPrintable(error));
        }
        QFile svg(dir.filePath("plot.svg"));
        QVERIFY(svg.open(QIODevice::ReadOnly));
        const QByteArray s = svg.readAll();
        QVERIFY(s.contains("<path") || s.contains("<polyline"));
        QVERIFY2(!s.contains("<image"), "the SVG embeds bitmaps");
        QFile pdf(dir.filePath("plot.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        QVERIFY2(!pdf.readAll().contains("/Subtype /Image"), "the PDF embeds bitmaps");
        QString error;
        QVERIFY(!p->exportTo("/nonexistent-dir/plot.svg", &error));
        QVERIFY2(error.contains("/nonexistent-dir/plot.svg"), qPrintable(error));
    }
};

QTEST_MAIN(PlotsTest)
#include "plots_test.moc"
