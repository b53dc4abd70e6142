#include "report/reportwriter.h"

#include "atomicwrite.h"
#include "canvas/formationscene.h"
#include "design/designdock.h"
#include "design/sweepplot.h"
#include "document.h"
#include "estimate/estimatedialog.h"
#include "mainwindow.h"
#include "plots/plotpanel.h"
#include "plots/simplot.h"
#include "sim/checks.h"
#include "sim/simmodel.h"
#include "simdocks.h"

#include "formation/estimate.h"
#include "formation/laws.h"
#include "formation/provenance.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QPainter>
#include <QPdfWriter>
#include <QStringList>
#include <QTextDocument>
#include <QThread>
#include <qcustomplot.h>

namespace fd {

namespace {

constexpr double kPageW = 595, kPageH = 842, kMargin = 40;  // A4 in points (72 per inch)

QString esc(const QString& s) { return s.toHtmlEscaped(); }
QString num(double v) { return formatNumber(v, 6); }

/// Where the report came from (docs/cli.md, "Provenance"): version, commit,
/// scenario SHA-256, command line, threads, the estimate's seed, date (UTC).
QString provenanceHtml(const formation::Provenance& p) {
    QStringList command;
    for (const std::string& a : p.command) command << QString::fromStdString(a);
    return "<p><small>Formation Designer " + esc(QString::fromStdString(p.version)) + " (commit " +
           esc(QString::fromStdString(p.commit)) + "). Scenario SHA-256 " +
           esc(QString::fromStdString(p.scenarioSha256)) + ". Command line: " + esc(command.join(' ')) +
           ". Threads: " + QString::number(p.threads) +
           ". Seed: " + (p.seed ? QString::number(*p.seed) : QString("none (no estimate of E)")) + ". " +
           esc(QString::fromStdString(p.date)) + ".</small></p>";
}

/// Draws HTML into the rectangle; returns its height.
double drawHtml(QPainter& p, const QString& html, QRectF r) {
    QTextDocument doc;
    doc.setDefaultFont(QFont("DejaVu Sans", 9));
    doc.setHtml(html);
    doc.setTextWidth(r.width());
    p.save();
    p.translate(r.topLeft());
    doc.drawContents(&p, QRectF(0, 0, r.width(), r.height()));
    p.restore();
    return doc.size().height();
}

QString parametersHtml(const formation::Scenario& sc) {
    const formation::ControlLaw& law = formation::lawOf(sc.controller);
    QStringList cells;  // key, value pairs laid out two pairs a row
    auto add = [&cells](const QString& k, const QString& v) { cells << k << v; };
    add("robots n", QString::number(sc.robotCount()));
    add("law", esc(QString::fromUtf8(law.title())));
    for (const formation::ParameterSpec* p : law.parameters())
        add(QString::fromUtf8(p->symbol) + " (" + p->key + ")", num(p->get(sc)));
    for (const formation::ParameterSpec* p : formation::sharedParameters())
        add(QString::fromUtf8(p->symbol) + " (" + p->key + ")", num(p->get(sc)));
    add("rotation step", QStringLiteral("\u03c0/%1").arg(sc.controller.rotationDivisions));
    add("avoidance (10)\u2013(11)", sc.avoidance.enabled ? "on" : "off");
    add("d\u2081(t)", esc(QString::fromStdString("[" + sc.leaderVelocity.x + ", " + sc.leaderVelocity.y + "]")));
    add("horizon N", QString::number(sc.steps));
    QString h = "<h3>Parameters</h3><table cellspacing='0' cellpadding='2' border='1' width='100%'>";
    for (int k = 0; k < cells.size(); k += 4) {
        h += "<tr>";
        for (int c = k; c < k + 4; ++c) h += "<td>" + (c < cells.size() ? cells[c] : QString()) + "</td>";
        h += "</tr>";
    }
    h += "</table><h3>Graph</h3><p>Edge j \u2192 i: robot i observes robot j. ";
    QStringList edges;
    for (const auto& e : sc.edges) edges << QStringLiteral("%1\u2192%2").arg(e.from + 1).arg(e.to + 1);
    h += edges.isEmpty() ? QString("No edges.") : edges.join(", ");
    return h + "</p>";
}

QString checksHtml(const SimResult& r) {
    QString h = "<h2>Checks</h2>";
    for (const CheckItem& c : buildChecks(r)) {
        const char* state = c.state == CheckItem::State::Pass            ? "holds"
                            : c.state == CheckItem::State::Fail          ? "fails"
                            : c.state == CheckItem::State::NotApplicable ? "not applicable / not computed"
                                                                         : "not known";
        h += QStringLiteral("<p><span style='color:%1'>%2</span> <b>%3</b> \u2014 %4<br>%5")
                 .arg(checkMarkColor(c.state), checkMark(c.state), esc(c.title), state, esc(c.text));
        if (!c.tooltip.isEmpty()) h += "<br><i>" + esc(c.tooltip) + "</i>";
        if (!c.details.isEmpty()) h += "<br><small>" + esc(c.details).replace('\n', "<br>") + "</small>";
        h += "</p>";
    }
    const formation::Report& rep = r.report;
    h += "<p><b>Settling</b> \u2014 \u03c1(M) of (12) = " + (rep.rhoM ? num(*rep.rhoM) : QString("not computed")) +
         "; from the worst start the twin's tracking error stays 100-fold smaller after " +
         (rep.settlingSteps ? QString::number(*rep.settlingSteps) + " steps" : QString("no certified time")) +
         " (certified: \u2016M<sup>t</sup>\u2016\u221e \u2264 0.01 for every later t; transient peak " +
         (rep.transientPeak ? num(*rep.transientPeak) : QString("\u2013")) + "); rate " +
         (rep.rateSteps ? QString::number(*rep.rateSteps) + " steps" : QString("never (\u03c1(M) \u2265 1)")) +
         " (\u2308ln 0.01 / ln \u03c1(M)\u2309).</p>";
    if (rep.simulated)
        h += "<p><b>Measured</b> \u2014 performance index (19) max\u209c \u2016x \u2212 x*\u2016\u221e = " +
             num(rep.run.performanceIndex) + "; final formation error " + num(rep.run.finalFormationError) +
             "; minimum distance " + num(rep.run.minDistance) + "; sat " +
             (rep.run.saturated ? "acted" : "never acted") + ".</p>";
    return h;
}

}  // namespace

bool writeReport(MainWindow* window, SimDocks* sim, const QString& path, QString* error) {
    const SimResultPtr result = sim->model()->result();
    if (!result || !result->complete || !result->hasReport) {
        if (error) *error = QStringLiteral("%1: no finished analysis to report").arg(path);
        return false;
    }
    const formation::Scenario& sc = window->document()->scenario();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QPdfWriter pdf(&buffer);
    pdf.setResolution(72);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageMargins(QMarginsF());
    pdf.setTitle(QStringLiteral("Formation Designer report: %1").arg(QString::fromStdString(sc.name)));
    std::vector<std::string> command;
    for (const QString& a : QCoreApplication::arguments()) command.push_back(a.toStdString());
    const auto* estimateDialog = window->findChild<EstimateDialog*>();
    const formation::Provenance provenance = formation::makeProvenance(
        sc, command, QThread::idealThreadCount(),
        estimateDialog && estimateDialog->isCurrent() ? std::optional<std::uint64_t>(estimateDialog->result()->seed)
                                                      : std::nullopt);
    pdf.setCreator(QStringLiteral("Formation Designer %1 (commit %2)")
                       .arg(QString::fromStdString(provenance.version), QString::fromStdString(provenance.commit)));
    QCPPainter p(&pdf);
    if (!p.isActive()) {
        if (error) *error = QStringLiteral("%1: cannot render the PDF").arg(path);
        return false;
    }
    p.setMode(QCPPainter::pmVectorized);
    p.setMode(QCPPainter::pmNoCaching);
    p.setRenderHint(QPainter::Antialiasing);
    const double w = kPageW - 2 * kMargin;

    auto plotAt = [&p](QCustomPlot* plot, QRectF r) {
        if (!plot) return;
        plot->replot(QCustomPlot::rpImmediateRefresh);
        p.save();
        p.translate(r.topLeft());
        plot->toPainter(&p, static_cast<int>(r.width()), static_cast<int>(r.height()));
        p.restore();
    };

    // 1. The scenario.
    double y = kMargin;
    y += drawHtml(
        p,
        "<h2>Formation Designer report</h2><p><b>" +
            esc(QString::fromStdString(sc.name.empty() ? std::string("Untitled design") : sc.name)) + "</b></p><p>" +
            QDateTime::currentDateTime().toString(Qt::ISODate) + ". File: " +
            esc(window->document()->fileName().isEmpty() ? QString("(unsaved)") : window->document()->fileName()) +
            ".</p>" + provenanceHtml(provenance),
        QRectF(kMargin, y, w, 220));
    const QRectF canvas(kMargin, y + 4, w, 280);
    const int keep = sim->model()->time();  // restored at the end: exporting does not move the playback
    sim->model()->setTime(sim->model()->steps());
    window->scene()->render(&p, canvas, window->scene()->itemsBoundingRect().adjusted(-20, -20, 20, 20),
                            Qt::KeepAspectRatio);
    p.setPen(QPen(Qt::lightGray, 0.5));
    p.drawRect(canvas);
    drawHtml(p,
             "<p><small>The canvas at t = N: robots (the leader in amber), desired positions (dashed rings), "
             "edges j \u2192 i, trails.</small></p>" +
                 parametersHtml(sc),
             QRectF(kMargin, canvas.bottom() + 6, w, kPageH - canvas.bottom() - 2 * kMargin));

    // 2. The checks.
    pdf.newPage();
    drawHtml(p, checksHtml(*result), QRectF(kMargin, kMargin, w, kPageH - 2 * kMargin));

    // 3. The plots, two a page.
    pdf.newPage();
    const double ph = (kPageH - 3 * kMargin) / 2;
    plotAt(sim->inputsPlot()->plot(PlotKind::Inputs), QRectF(kMargin, kMargin, w, ph));
    plotAt(sim->analysisPlots()->plot(PlotKind::TwinDeviation), QRectF(kMargin, 2 * kMargin + ph, w, ph));
    pdf.newPage();
    plotAt(sim->analysisPlots()->plot(PlotKind::FormationError), QRectF(kMargin, kMargin, w, ph));
    plotAt(sim->analysisPlots()->plot(PlotKind::MinDistance), QRectF(kMargin, 2 * kMargin + ph, w, ph));

    // 4. The design assistant, when it has something to show.
    auto* design = window->findChild<DesignDock*>();
    auto* estimate = window->findChild<EstimateDialog*>();
    // Results belong to the design they were computed for: one of another document or of an earlier
    // version of this one is left out, with a line saying so.
    const bool sweep = design && design->isCurrent();
    const bool estimated = estimate && estimate->isCurrent();
    QStringList left;
    if (design && design->sweepPlot()->result() && !sweep) left << QStringLiteral("the sweep of the Design dock");
    if (estimate && estimate->result() && !estimated) left << QStringLiteral("the estimate of E");
    if (sweep || estimated || !left.isEmpty()) {
        pdf.newPage();
        double top = kMargin;
        if (!left.isEmpty())
            top += drawHtml(p,
                            "<p><i>Not included: " + esc(left.join(" and ")) +
                                ", computed for another design or an earlier version of this one.</i></p>",
                            QRectF(kMargin, top, w, 60));
        if (sweep) {
            top += drawHtml(p, "<h2>Sweep</h2><p>" + esc(design->statusText()) + "</p>", QRectF(kMargin, top, w, 80));
            plotAt(design->sweepPlot(), QRectF(kMargin, top, w, 260));
            plotAt(design->tradeOffPlot(), QRectF(kMargin, top + 270, w, 220));
            top += 500;
        }
        if (estimated) {
            top += drawHtml(p, "<h2>Estimate of E</h2><p>" + esc(estimate->statusText()) + "</p>",
                            QRectF(kMargin, top, w, 80));
            plotAt(estimate->plot(), QRectF(kMargin, top, w, std::min(240.0, kPageH - top - kMargin)));
        }
    }
    p.end();
    buffer.close();
    sim->model()->setTime(keep);
    QString why;
    if (!writeFileAtomically(path, bytes, &why)) {
        if (error)
            *error = QStringLiteral("%1: cannot write the report: %2 (the previous file is unchanged)").arg(path, why);
        return false;
    }
    return true;
}

}  // namespace fd
