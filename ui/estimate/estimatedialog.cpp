#include "estimate/estimatedialog.h"

#include "designerwindow.h"
#include "document.h"
#include "filecontroller.h"
#include "mainwindow.h"

#include "formation/error.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <qcustomplot.h>

namespace fd {

namespace {

/// A vertical dashed line with a label at the top; `row` staggers the labels.
void marker(QCustomPlot* plot, const QColor& color, const QString& name, const QString& label, int row,
            bool leftOfLine = false) {
    auto* line = new QCPItemStraightLine(plot);
    line->setPen(QPen(color, 2, Qt::DashLine));
    line->setObjectName(name);
    line->setVisible(false);
    auto* text = new QCPItemText(plot);
    text->setObjectName(name);
    text->setText(label);
    text->setColor(color);
    text->setPositionAlignment((leftOfLine ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignTop);
    text->position->setTypeX(QCPItemPosition::ptPlotCoords);
    text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    text->setPadding(leftOfLine ? QMargins(0, 2 + 16 * row, 4, 0) : QMargins(4, 2 + 16 * row, 0, 0));
    text->setVisible(false);
}

void placeMarker(QCustomPlot* plot, const QString& name, std::optional<double> x) {
    for (int i = 0; i < plot->itemCount(); ++i) {
        QCPAbstractItem* item = plot->item(i);
        if (item->objectName() != name) continue;
        item->setVisible(x.has_value());
        if (!x) continue;
        if (auto* line = qobject_cast<QCPItemStraightLine*>(item)) {
            line->point1->setCoords(*x, 0.0);
            line->point2->setCoords(*x, 1.0);
        } else if (auto* text = qobject_cast<QCPItemText*>(item)) {
            text->position->setCoords(*x, 0.0);
        }
    }
}

QString number(double v) { return QString::number(v, 'g', 6); }

}  // namespace

EstimateDialog::EstimateDialog(Document* doc, FileController* files, QWidget* parent)
    : QDialog(parent), doc_(doc), files_(files) {
    setWindowTitle(tr("Estimate E from below"));
    setObjectName("estimateDialog");

    samples_ = new QSpinBox;
    samples_->setRange(10, 10000000);
    samples_->setSingleStep(1000);
    samples_->setValue(10000);
    samples_->setGroupSeparatorShown(true);
    samples_->setToolTip(tr("Runs in all: 90 % random starts, 10 % local search from the best of them"));
    spread_ = new QDoubleSpinBox;
    spread_->setRange(0.0, 100.0);
    spread_->setDecimals(3);
    spread_->setSingleStep(0.1);
    spread_->setValue(1.0);
    spread_->setSuffix(tr(" m"));
    spread_->setToolTip(tr("R: follower i starts at x_1(0) + r_i1 + an offset uniform in [-R, R]^2; "
                           "headings are uniform in (-pi, pi]"));
    seed_ = new QSpinBox;
    seed_->setRange(0, 2147483647);
    seed_->setValue(1);
    seed_->setToolTip(tr("Seed of the random stream: the same seed gives the same estimate"));

    run_ = new QPushButton(tr("&Run"));
    run_->setToolTip(tr("Estimate E for the current design on every core (the design is copied at the start)"));
    cancel_ = new QPushButton(tr("&Cancel"));
    cancel_->setToolTip(tr("Stop the running estimate (nothing is kept)"));
    cancel_->setEnabled(false);
    openWorst_ = new QPushButton(tr("&Open Worst Start"));
    openWorst_->setToolTip(tr("Open the design with the worst valid start in a new window, as an untitled "
                              "document (the current one stays open)"));
    openWorst_->setEnabled(false);
    toBound_ = new QCheckBox(tr("Axis up to the &bound"));
    toBound_->setChecked(false);  // the bound is often far above the samples: the bars would be a sliver
    toBound_->setToolTip(tr("Show the horizontal axis up to the Theorem 1 bound (off: up to the samples only)"));
    progress_ = new QProgressBar;
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    progress_->setToolTip(tr("Runs done of the budget"));
    summary_ = new QLabel(tr("Press Run to estimate E over random starts."));
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    summary_->setToolTip(tr("The estimate (largest index of a valid run), the Theorem 1 bound and their ratio; "
                            "runs where sat acted do not count"));
    status_ = new QLabel;
    status_->setWordWrap(true);
    status_->setToolTip(tr("State of the last run"));
    stale_ = new QLabel;
    stale_->setObjectName("estimateStale");
    stale_->setWordWrap(true);
    stale_->setStyleSheet(QStringLiteral("color: #b3261e"));
    stale_->setToolTip(tr("An estimate belongs to the design it was run on"));
    stale_->hide();

    plot_ = new QCustomPlot;
    plot_->setMinimumSize(520, 280);
    plot_->setToolTip(tr("Histogram of the index maxₜ ‖x − x*‖∞ over the valid runs; blue: random starts, "
                         "orange: local search; red line: Theorem 1 bound; green line: the design's own start"));
    plot_->xAxis->setLabel(tr("maxₜ ‖x(t) − x*(t)‖∞"));
    plot_->yAxis->setLabel(tr("runs"));
    randomBars_ = new QCPBars(plot_->xAxis, plot_->yAxis);
    randomBars_->setName(tr("random starts"));
    randomBars_->setBrush(QColor(70, 120, 200, 200));
    randomBars_->setPen(Qt::NoPen);
    localBars_ = new QCPBars(plot_->xAxis, plot_->yAxis);
    localBars_->setName(tr("local search"));
    localBars_->setBrush(QColor(240, 150, 40, 220));
    localBars_->setPen(Qt::NoPen);
    localBars_->moveAbove(randomBars_);
    marker(plot_, QColor(200, 30, 30), "bound", tr("Theorem 1 bound"), 3, true);
    marker(plot_, QColor(30, 150, 60), "file", tr("this start"), 1);
    marker(plot_, QColor(90, 90, 90), "estimate", tr("estimate"), 2, true);  // the largest sample: text on its left
    // The legend in a row of its own below the axes: never over the bars.
    plot_->legend->setVisible(true);
    plot_->axisRect()->insetLayout()->take(plot_->legend);
    plot_->plotLayout()->addElement(1, 0, plot_->legend);
    plot_->plotLayout()->setRowStretchFactor(1, 0.001);
    plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    plot_->legend->setBorderPen(Qt::NoPen);
    plot_->legend->setMargins(QMargins(4, 0, 4, 2));

    auto* form = new QFormLayout;
    form->addRow(tr("&Samples:"), samples_);
    form->addRow(tr("S&pread:"), spread_);
    form->addRow(tr("S&eed:"), seed_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    buttons->addWidget(progress_, 1);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(toBound_);
    bottom->addStretch(1);
    bottom->addWidget(openWorst_);
    auto* close = new QPushButton(tr("Close"));
    close->setToolTip(tr("Close the dialog (a running estimate is cancelled)"));
    connect(close, &QPushButton::clicked, this, &QDialog::reject);
    bottom->addWidget(close);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(stale_);
    layout->addWidget(summary_);
    layout->addWidget(plot_, 1);
    layout->addWidget(status_);
    layout->addLayout(bottom);

    poll_ = new QTimer(this);
    poll_->setInterval(100);
    connect(poll_, &QTimer::timeout, this, [this] {
        if (total_ > 0) progress_->setValue(static_cast<int>(1000 * done_.load() / total_));
    });
    connect(run_, &QPushButton::clicked, this, &EstimateDialog::start);
    connect(cancel_, &QPushButton::clicked, this, &EstimateDialog::cancel);
    connect(openWorst_, &QPushButton::clicked, this, &EstimateDialog::openWorstStart);
    connect(toBound_, &QCheckBox::toggled, this, [this] {
        updatePlotRange();
        plot_->replot();
    });
    connect(&watcher_, &QFutureWatcherBase::finished, this, &EstimateDialog::done);
    connect(this, &QDialog::rejected, this, &EstimateDialog::cancel);
    connect(doc_, &Document::changed, this, &EstimateDialog::documentChanged);
    connect(doc_, &Document::replaced, this, &EstimateDialog::documentChanged);
}

bool EstimateDialog::isCurrent() const {
    if (!result_) return false;
    formation::Scenario now = doc_->scenario(), then = scenario_;
    now.name.clear();
    then.name.clear();
    return now == then;
}

void EstimateDialog::documentChanged() {
    const bool stale = result_ && !running_ && !isCurrent();
    stale_->setVisible(stale);
    if (stale)
        stale_->setText(tr("<b>Stale:</b> this estimate is of “%1” as it was when Run was pressed, not of "
                           "the design now open (%2). Run again to estimate this one.")
                            .arg(scenario_.name.empty() ? tr("untitled") : QString::fromStdString(scenario_.name),
                                 doc_->displayName()));
}

EstimateDialog::~EstimateDialog() {
    cancelFlag_ = true;
    watcher_.waitForFinished();
}

QString EstimateDialog::statusText() const { return status_->text(); }

void EstimateDialog::start() {
    if (running_) return;
    scenario_ = doc_->scenario();
    runFile_ = doc_->displayName();
    formation::EstimateOptions o;
    o.samples = samples_->value();
    o.spread = spread_->value();
    o.seed = static_cast<std::uint64_t>(seed_->value());
    o.cancel = &cancelFlag_;
    o.progress = &done_;
    cancelFlag_ = false;
    done_ = 0;
    total_ = o.samples;
    running_ = true;
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setValue(0);
    status_->setText(tr("Running %L1 samples…").arg(o.samples));
    poll_->start();
    const formation::Scenario sc = scenario_;
    watcher_.setFuture(QtConcurrent::run([sc, o]() -> Outcome {
        Outcome out;
        try {
            out.result = std::make_shared<formation::EstimateResult>(formation::estimateE(sc, o));
        } catch (const formation::Cancelled&) {
            out.cancelled = true;
        } catch (const std::exception& e) {  // InputError, NumericalError, bad_alloc: shown, never fatal
            out.error = QString::fromStdString(e.what());
        }
        return out;
    }));
}

void EstimateDialog::cancel() {
    if (running_) cancelFlag_ = true;
}

void EstimateDialog::done() {
    poll_->stop();
    running_ = false;
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    const Outcome out = watcher_.result();
    if (out.cancelled) {
        status_->setText(tr("Cancelled."));
        progress_->setValue(0);
        emit finished(false);
        return;
    }
    if (!out.result) {
        result_.reset();
        openWorst_->setEnabled(false);
        summary_->setText(tr("No estimate."));
        status_->setText(tr("Cannot estimate: %1").arg(out.error));
        emit finished(false);
        return;
    }
    result_ = out.result;
    progress_->setValue(1000);
    showResult();
    documentChanged();  // an edit while it ran: the result is of the snapshot, marked stale
    emit finished(true);
}

void EstimateDialog::showResult() {
    const formation::EstimateResult& r = *result_;
    QString text;
    if (r.estimate) {
        text = tr("<b>E ≥ %1</b> (estimate over %L2 valid of %L3 runs)")
                   .arg(number(*r.estimate))
                   .arg(r.valid())
                   .arg(r.samples());
        if (r.theorem1Bound)
            text += tr("; Theorem 1 bound %1, <b>ratio bound / estimate = %2</b>")
                        .arg(number(*r.theorem1Bound), number(*r.theorem1Bound / *r.estimate));
        else
            text += tr("; Theorem 1 bound: not finite (not applicable)");
    } else {
        text =
            tr("<b>No valid run</b>: sat acted in every one of the %L1 runs (try a smaller spread).").arg(r.samples());
    }
    text += tr("<br>This design's own start: %1%2. Saturated runs (not counted): %L3%4.")
                .arg(number(r.fileIndex), r.fileSaturated ? tr(" (sat acted)") : QString())
                .arg(r.random.saturated + r.local.saturated)
                .arg(r.random.failed + r.local.failed ? tr(", non-finite: %L1").arg(r.random.failed + r.local.failed)
                                                      : QString());
    if (r.violations() > 0)
        text += tr("<br><span style='color:#c00000'><b>VIOLATION: %L1 valid runs exceed the bound %2 — a "
                   "counterexample to Theorem 1 or a bug. Open the worst start to inspect it.</b></span>")
                    .arg(r.violations())
                    .arg(number(*r.bound));
    summary_->setText(text);
    status_->setText(
        r.estimate
            ? tr("Worst start: %1.")
                  .arg(r.origin.local
                           ? tr("local search, chain %1, step %L2").arg(r.origin.chain + 1).arg(r.origin.index + 1)
                           : tr("random sample %L1").arg(r.origin.index + 1))
            : tr("Done."));
    openWorst_->setEnabled(r.estimate.has_value());

    const formation::EstimateHistogram h = formation::estimateHistogram(r);
    QVector<double> keys, random, local;
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
        keys.push_back(0.5 * (h.edges[b] + h.edges[b + 1]));
        random.push_back(static_cast<double>(h.counts[b] - h.localCounts[b]));
        local.push_back(static_cast<double>(h.localCounts[b]));
    }
    const double width = h.edges.size() > 1 ? h.edges[1] - h.edges[0] : 1.0;
    randomBars_->setWidth(width);
    localBars_->setWidth(width);
    randomBars_->setData(keys, random, true);
    localBars_->setData(keys, local, true);
    placeMarker(plot_, "bound", r.theorem1Bound);
    placeMarker(plot_, "file", r.fileSaturated ? std::nullopt : std::optional<double>(r.fileIndex));
    placeMarker(plot_, "estimate", r.estimate);
    updatePlotRange();
    plot_->replot();
}

void EstimateDialog::updatePlotRange() {
    if (!result_) return;
    const formation::EstimateHistogram h = formation::estimateHistogram(*result_);
    double top = h.edges.empty() ? 1.0 : h.edges.back();
    top = std::max(top, result_->fileIndex);
    if (toBound_->isChecked() && result_->theorem1Bound) top = std::max(top, *result_->theorem1Bound);
    plot_->xAxis->setRange(0.0, top * 1.05);
    double most = 1.0;
    for (long long c : h.counts) most = std::max(most, static_cast<double>(c));
    plot_->yAxis->setRange(0.0, most * 1.1);
}

bool EstimateDialog::openWorstStart() {
    auto* window = qobject_cast<MainWindow*>(parentWidget());
    if (!window || !result_ || !result_->estimate) return false;
    const QString name = QString::fromStdString(scenario_.name);
    // Named after the document the estimate was run on, whatever is open now.
    MainWindow* w = openInNewWindow(window, formation::withStart(scenario_, result_->start),
                                    tr("%1-worst-start.json").arg(QFileInfo(runFile_).completeBaseName()));
    // A named change makes the new document "modified", so closing it asks to save.
    w->document()->setName(tr("%1 — worst start of the estimate of E (%2)")
                               .arg(name.isEmpty() ? tr("untitled") : name, number(*result_->estimate)));
    return true;
}

}  // namespace fd
