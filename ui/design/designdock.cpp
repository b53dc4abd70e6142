#include "design/designdock.h"

#include "design/sweepplot.h"
#include "design/sweeprunner.h"
#include "document.h"
#include "mainwindow.h"

#include "formation/sweep.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTabWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

namespace fd {

namespace {

using formation::SweepParameter;

std::optional<Param> paramOf(const SweepParameter& p) {
    if (std::string_view(p.key) == "rotation_divisions") return Param::RotationDivisions;
    if (const formation::ParameterSpec* s = formation::findParameter(p.key)) return Document::param(*s);
    return std::nullopt;
}

QString labelOf(const SweepParameter& p) {
    if (const formation::ParameterSpec* s = formation::findParameter(p.key))
        return QString::fromUtf8(s->symbol) + "  (" + p.key + ")";
    return QStringLiteral("m  (rotation_divisions)");
}

/// The scenario with the given parameters' values taken from `from` (to compare all else).
formation::Scenario withSwept(formation::Scenario s, const formation::Scenario& from,
                              const std::vector<const SweepParameter*>& swept) {
    for (const SweepParameter* p : swept) p->set(s, p->get(from));
    return s;
}

bool sameScenario(const formation::Scenario& a, const formation::Scenario& b) {
    return a.robots == b.robots && a.formation == b.formation && a.edges == b.edges &&
           a.leaderVelocity == b.leaderVelocity && a.controller == b.controller && a.avoidance == b.avoidance &&
           a.steps == b.steps;
}

}  // namespace

DesignDock::DesignDock(Document* doc, QWidget* parent) : QDockWidget(tr("Design"), parent), doc_(doc) {
    setObjectName("designDock");
    setToolTip(tr("Sweep parameters: every point is the whole analysis (as formation-cli sweep)"));
    auto* body = new QWidget;
    auto* grid = new QGridLayout;
    axes_.push_back(makeAxis(false));
    axes_.push_back(makeAxis(true));
    const QStringList heads{tr("Parameter"), tr("from"), tr("to"), tr("points"), QString()};
    for (int c = 0; c < heads.size(); ++c) grid->addWidget(new QLabel(heads[c]), 0, c);
    for (int k = 0; k < 2; ++k) {
        const AxisForm& a = axes_[static_cast<std::size_t>(k)];
        grid->addWidget(a.parameter, k + 1, 0);
        grid->addWidget(a.from, k + 1, 1);
        grid->addWidget(a.to, k + 1, 2);
        grid->addWidget(a.count, k + 1, 3);
        grid->addWidget(a.log, k + 1, 4);
    }
    simulate_ = new QCheckBox(tr("Simulate each point"));
    simulate_->setChecked(true);
    simulate_->setToolTip(tr("Run every point for the measured performance index and final formation error "
                             "(off: bounds only, faster)"));
    run_ = new QPushButton(tr("&Run sweep"));
    run_->setToolTip(tr("Analyse every point of the grid off the UI thread (all cores)"));
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setToolTip(tr("Stop the running sweep"));
    cancel_->setEnabled(false);
    progress_ = new QProgressBar;
    progress_->setToolTip(tr("Points analysed"));
    progress_->setTextVisible(true);
    status_ = new QLabel;
    status_->setWordWrap(true);
    status_->setObjectName("designStatus");
    status_->setMinimumHeight(2 * status_->fontMetrics().lineSpacing() + 4);  // two lines, never clipped
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(simulate_);
    buttons->addStretch(1);
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);

    plot_ = new SweepPlot(SweepPlot::View::Curves);
    tradeOff_ = new SweepPlot(SweepPlot::View::TradeOff);
    tabs_ = new QTabWidget;
    tabs_->addTab(plot_, tr("Sweep"));
    tabs_->addTab(tradeOff_, tr("\u03ba trade-off"));
    tabs_->setTabToolTip(0, tr("The bounds and measured figures against the parameter (a heatmap for two)"));
    tabs_->setTabToolTip(1, tr("A \u03ba sweep as the Theorem 1 bound against the settling steps: faster costs bound"));

    auto* layout = new QVBoxLayout(body);
    layout->addLayout(grid);
    layout->addLayout(buttons);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    layout->addWidget(tabs_, 1);
    // Scrolled when the row below the canvas is low: the dock never takes the canvas's height.
    auto* scroll = new QScrollArea;
    scroll->setWidget(body);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    setWidget(scroll);

    runner_ = new SweepRunner(this);
    connect(run_, &QPushButton::clicked, this, &DesignDock::start);
    connect(cancel_, &QPushButton::clicked, this, &DesignDock::cancel);
    connect(runner_, &SweepRunner::progress, this, [this](int d, int t) {
        progress_->setMaximum(std::max(t, 1));
        progress_->setValue(d);
    });
    connect(runner_, &SweepRunner::finished, this, &DesignDock::finished);
    connect(plot_, &SweepPlot::pointClicked, this, &DesignDock::applyPoint);
    connect(tradeOff_, &SweepPlot::pointClicked, this, &DesignDock::applyPoint);
    connect(doc_, &Document::changed, this, &DesignDock::documentChanged);
    connect(doc_, &Document::replaced, this, &DesignDock::documentChanged);
    parameterChosen(0);
    parameterChosen(1);
    setStatus(tr("Choose a parameter and a range, then Run sweep."));
}

DesignDock::AxisForm DesignDock::makeAxis(bool optional) {
    AxisForm a{new QComboBox, new QDoubleSpinBox, new QDoubleSpinBox, new QSpinBox, new QCheckBox(tr("log"))};
    if (optional) a.parameter->addItem(tr("(no second parameter)"), QString());
    for (const SweepParameter& p : formation::sweepParameters()) a.parameter->addItem(labelOf(p), QString(p.key));
    a.parameter->setToolTip(optional ? tr("A second parameter makes the sweep a grid, shown as a heatmap")
                                     : tr("The scenario parameter to sweep (its key in files and the CLI)"));
    for (QDoubleSpinBox* s : {a.from, a.to}) {
        s->setDecimals(5);
        s->setRange(1e-6, 1e6);
        s->setToolTip(tr("The range's ends (both included)"));
        s->setMinimumWidth(70);  // the dock shares the bottom with the plots: no range-wide minimum
    }
    a.count->setMinimumWidth(50);
    a.parameter->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    a.parameter->setMinimumContentsLength(8);
    a.count->setRange(1, 400);
    a.count->setValue(optional ? 12 : 30);
    a.count->setToolTip(tr("Points on this axis (for m: the even values in the range)"));
    a.log->setToolTip(tr("Points evenly spaced in ln (geometric)"));
    const int k = static_cast<int>(axes_.size());
    connect(a.parameter, &QComboBox::currentIndexChanged, this, [this, k] { parameterChosen(k); });
    return a;
}

void DesignDock::parameterChosen(int k) {
    if (k >= static_cast<int>(axes_.size())) return;
    const AxisForm& a = axes_[static_cast<std::size_t>(k)];
    const SweepParameter* p = formation::findSweepParameter(a.parameter->currentData().toString().toStdString());
    for (QWidget* w : std::initializer_list<QWidget*>{a.from, a.to, a.count, a.log}) w->setEnabled(p != nullptr);
    if (!p) return;
    const double v = p->get(doc_->scenario());
    if (p->integer) {
        a.from->setDecimals(0), a.to->setDecimals(0), a.from->setValue(2), a.to->setValue(16), a.log->setChecked(false);
    } else {
        a.from->setDecimals(5), a.to->setDecimals(5);
        a.from->setValue(v / 10.0);
        const formation::ParameterSpec* s = formation::findParameter(p->key);
        a.to->setValue(std::min(v * 10.0, s ? s->uiMax : v * 10.0));
        a.log->setChecked(true);
    }
}

void DesignDock::start() {
    std::vector<formation::SweepAxis> axes;
    for (const AxisForm& a : axes_) {
        const SweepParameter* p = formation::findSweepParameter(a.parameter->currentData().toString().toStdString());
        if (!p) continue;
        for (const auto& prior : axes)
            if (prior.parameter == p) return setStatus(tr("Error: %1 is chosen twice").arg(p->key));
        std::vector<double> values;
        if (p->integer) {
            const int lo = static_cast<int>(std::min(a.from->value(), a.to->value()));
            const int hi = static_cast<int>(std::max(a.from->value(), a.to->value()));
            for (int m = lo + (lo % 2); m <= hi; m += 2)
                if (m >= 2) values.push_back(m);
            if (values.empty()) return setStatus(tr("Error: m: no even value from %1 to %2").arg(lo).arg(hi));
        } else {
            values = formation::sweepRange(a.from->value(), a.to->value(), a.count->value(), a.log->isChecked());
        }
        axes.push_back({p, std::move(values)});
    }
    if (axes.empty()) return setStatus(tr("Error: choose a parameter"));
    stale_ = false;
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setValue(0);
    setStatus(tr("Running\u2026"));
    runner_->start(doc_->scenario(), std::move(axes), simulate_->isChecked());
}

void DesignDock::cancel() { runner_->cancel(); }

void DesignDock::finished() {
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    const SweepOutcome& out = runner_->outcome();
    if (out.cancelled) return setStatus(stale_ ? tr("Cancelled: the design changed. Run again.") : tr("Cancelled."));
    if (!out.result) return setStatus(tr("Error: %1").arg(out.error));
    shownParameters_ = out.result->parameters;
    const bool logX = axes_[0].log->isChecked() && out.result->parameters.size() == 1;
    plot_->setResult(out.result, currentValues(), out.current, logX);
    tradeOff_->setResult(out.result, currentValues(), out.current, true);
    int failed = 0;
    for (const auto& p : out.result->points) failed += p.error.empty() ? 0 : 1;
    QString text = tr("%n point(s)", "", static_cast<int>(out.result->points.size()));
    if (failed) text += tr("; %1 failed (see the CSV)").arg(failed);
    if (out.result->best) {
        QStringList v;
        const auto& b = out.result->points[*out.result->best];
        for (std::size_t a = 0; a < shownParameters_.size(); ++a)
            v << QString("%1 = %2").arg(shownParameters_[a]->key).arg(b.values[a], 0, 'g', 5);
        text += tr(". Best: %1 with E \u2264 %2 (smallest Theorem 1 bound where (C1), (C2) hold). Click a point "
                   "to apply it.")
                    .arg(v.join(", "))
                    .arg(*b.report.theorem1Bound, 0, 'g', 5);
    } else {
        text += tr(". No point has a certified bound with (C1) and (C2) holding.");
    }
    setStatus(text);
}

std::vector<double> DesignDock::currentValues() const {
    std::vector<double> v;
    for (const SweepParameter* p : shownParameters_) v.push_back(p->get(doc_->scenario()));
    return v;
}

void DesignDock::applyPoint(int k) {
    const formation::SweepResult* r = plot_->result();
    if (!r || k < 0 || k >= static_cast<int>(r->points.size())) return;
    const auto& values = r->points[static_cast<std::size_t>(k)].values;
    QStringList what;
    for (std::size_t a = 0; a < r->parameters.size(); ++a) what << r->parameters[a]->key;
    doc_->undoStack()->beginMacro(tr("Set %1 from the sweep").arg(what.join(", ")));
    for (std::size_t a = 0; a < r->parameters.size(); ++a)
        if (const auto p = paramOf(*r->parameters[a])) doc_->setParameter(*p, values[a]);
    doc_->undoStack()->endMacro();
}

void DesignDock::documentChanged() {
    const SweepOutcome& out = runner_->outcome();
    if (runner_->isRunning()) {  // whatever the edit, the snapshot is no longer the document
        stale_ = true;
        runner_->cancel();
        return;
    }
    if (!out.result) return;
    // Only the swept parameters changed (e.g. a click on a point): the sweep still holds.
    if (sameScenario(withSwept(doc_->scenario(), out.scenario, shownParameters_), out.scenario)) {
        plot_->setCurrent(currentValues());
        tradeOff_->setCurrent(currentValues());
        return;
    }
    if (!stale_) setStatus(tr("The design changed since this sweep: Run again to update it."));
    stale_ = true;
}

bool DesignDock::isCurrent() const {
    const SweepOutcome& out = runner_->outcome();
    return !runner_->isRunning() && out.result && plot_->result() == out.result.get() &&
           sameScenario(withSwept(doc_->scenario(), out.scenario, shownParameters_), out.scenario);
}

void DesignDock::setStatus(const QString& text) { status_->setText(text); }
QString DesignDock::statusText() const { return status_->text(); }

DesignDock* installDesignDock(MainWindow* window) {
    auto* dock = new DesignDock(window->document(), window);
    window->addDock(dock, Qt::BottomDockWidgetArea);
    if (auto* plots = window->findChild<QDockWidget*>("analysisPlotsDock")) {
        window->tabifyDockWidget(plots, dock);
        plots->raise();
    }
    QAction* show = window->analysisMenu()->addAction(DesignDock::tr("&Sweep Parameters…"), dock, [dock] {
        dock->show();
        dock->raise();
        dock->runButton()->setFocus();
    });
    show->setObjectName("sweepAction");
    show->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W));
    show->setStatusTip(DesignDock::tr("Open the Design dock: sweep one or two parameters and compare the bounds"));
    show->setToolTip(show->statusTip());
    return dock;
}

}  // namespace fd
