#include "panels/edgesuggestpanel.h"

#include "sim/checks.h"

#include "formation/error.h"

#include <QEvent>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace fd {

namespace {

enum Role { EdgeFrom = Qt::UserRole, EdgeTo, Removal, Why };

QString edgeName(const formation::Edge& e) { return QStringLiteral("%1 → %2").arg(e.from + 1).arg(e.to + 1); }

/// "E ≤ 0.98 (−23 %)" against the design's own bound.
QString effectText(const formation::EdgeEffect& e, std::optional<double> now) {
    QString t = QStringLiteral("E ≤ %1").arg(formatNumber(*e.theorem1Bound));
    if (now && *now > 0) {
        const double pct = 100.0 * (*e.theorem1Bound - *now) / *now;
        const QString size = std::abs(pct) < 0.05 ? QStringLiteral("< 0.1") : QString::number(std::abs(pct), 'f', 1);
        t += QStringLiteral(" (%1%2 %)").arg(pct < 0 ? "−" : "+", size);
    }
    return t;
}

/// Whether the change gives a finite bound below the design's own (as rankEdges keeps additions).
bool lowers(const formation::EdgeEffect& e, std::optional<double> now) {
    return now && e.theorem1Bound && *e.theorem1Bound < *now * (1.0 - formation::kImproveRelative);
}

QString detailText(const formation::EdgeEffect& e) {
    QString t = QStringLiteral("κ_max = %1").arg(e.kappaMax ? formatNumber(*e.kappaMax) : QStringLiteral("—"));
    t += e.settlingSteps ? QStringLiteral(", settles in %1 steps").arg(*e.settlingSteps)
                         : QStringLiteral(", does not settle");
    return t;
}

}  // namespace

EdgeSuggestPanel::EdgeSuggestPanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    status_->setToolTip(tr("Every edge j \u2192 i into a follower not in the graph yet (for n \u2264 %1 all pairs, "
                           "above that the %2 nearest robots in the formation) and every present edge are tried; "
                           "each figure equals the analysis of the changed graph.")
                            .arg(formation::kImproveAllPairsRobots)
                            .arg(formation::kImproveNearest));
    busyBar_ = new QProgressBar(this);
    busyBar_->setRange(0, 0);
    busyBar_->setMaximumHeight(10);
    busyBar_->setTextVisible(false);
    busyBar_->hide();
    list_ = new QListWidget(this);
    list_->setObjectName("edgeSuggestions");
    list_->setMouseTracking(true);
    list_->setWordWrap(true);  // long entries wrap inside the dock instead of running off it
    list_->setTextElideMode(Qt::ElideNone);
    list_->viewport()->installEventFilter(this);  // the mouse leaving the list: back to the selected entry
    list_->setToolTip(tr("Hover or select an entry to see it on the canvas (dashed); double-click or Apply adds "
                         "(or removes) the edge as one undo step."));
    run_ = new QPushButton(tr("Recompute"), this);
    run_->setToolTip(tr("Rank the edges of the current design again (Cancel while it runs)"));
    apply_ = new QPushButton(tr("Apply"), this);
    apply_->setObjectName("edgeSuggestApply");
    apply_->setEnabled(false);
    apply_->setToolTip(tr("Make the selected change to the graph (one undo step)"));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addStretch(1);
    buttons->addWidget(apply_);
    layout->addWidget(status_);
    layout->addWidget(busyBar_);
    layout->addWidget(list_, 1);
    layout->addLayout(buttons);

    delay_.setSingleShot(true);
    delay_.setInterval(300);
    connect(&delay_, &QTimer::timeout, this, &EdgeSuggestPanel::compute);
    connect(run_, &QPushButton::clicked, this, [this] { busy_ ? cancel() : compute(); });
    connect(apply_, &QPushButton::clicked, this, &EdgeSuggestPanel::applySelected);
    connect(list_, &QListWidget::itemDoubleClicked, this, &EdgeSuggestPanel::applySelected);
    connect(list_, &QListWidget::itemEntered, this, &EdgeSuggestPanel::preview);
    connect(list_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        apply_->setEnabled(item && item->data(EdgeFrom).isValid());
        preview(item);
    });
    connect(doc_, &Document::changed, this, [this](Document::Changes what) {
        if (what == Document::Name) return;
        // What is listed belongs to the old graph: withdraw it; recompute when seen.
        if (cancel_) cancel_->store(true);
        ++generation_;
        stale_ = true;
        ranking_.reset();
        list_->clear();
        emit previewChanged(std::nullopt, false, {});
        setBusy(false);
        status_->setText(tr("The design changed."));
        if (isVisible()) delay_.start();
    });
    status_->setText(tr("Not computed yet."));
}

EdgeSuggestPanel::~EdgeSuggestPanel() {
    if (cancel_) cancel_->store(true);
}

void EdgeSuggestPanel::showEvent(QShowEvent* e) {
    QWidget::showEvent(e);
    if (stale_ && !busy_) delay_.start(0);
}

void EdgeSuggestPanel::hideEvent(QHideEvent* e) {
    QWidget::hideEvent(e);
    emit previewChanged(std::nullopt, false, {});
}

bool EdgeSuggestPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == list_->viewport() && event->type() == QEvent::Leave) preview(list_->currentItem());
    return QWidget::eventFilter(watched, event);
}

void EdgeSuggestPanel::setBusy(bool busy) {
    busy_ = busy;
    busyBar_->setVisible(busy);
    run_->setText(busy ? tr("Cancel") : tr("Recompute"));
}

void EdgeSuggestPanel::cancel() {
    if (cancel_) cancel_->store(true);
    ++generation_;
    setBusy(false);
    status_->setText(tr("Cancelled."));
}

void EdgeSuggestPanel::compute() {
    delay_.stop();
    if (cancel_) cancel_->store(true);
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    const std::uint64_t gen = ++generation_;
    stale_ = false;
    ranking_.reset();
    list_->clear();
    emit previewChanged(std::nullopt, false, {});
    const formation::Scenario sc = doc_->scenario();
    const int n = sc.robotCount();
    const long long pairs = n > formation::kImproveAllPairsRobots
                                ? static_cast<long long>(n) * formation::kImproveNearest
                                : static_cast<long long>(n) * (n - 1);
    status_->setText(tr("Ranking up to %1 edges of %2 robots by the Theorem 1 bound\u2026").arg(pairs).arg(n));
    setBusy(true);
    struct Outcome {
        std::optional<formation::EdgeRanking> ranking;
        QString error;
        bool cancelled = false;
    };
    auto flag = cancel_;
    auto* watcher = new QFutureWatcher<Outcome>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, gen] {
        Outcome o = watcher->future().result();
        watcher->deleteLater();
        if (!o.cancelled) show(gen, std::move(o.ranking), o.error);
    });
    watcher->setFuture(QtConcurrent::run([sc, flag]() -> Outcome {
        Outcome o;
        try {
            o.ranking = formation::rankEdges(sc, kTop, 0, flag.get());
        } catch (const formation::Cancelled&) {
            o.cancelled = true;
        } catch (const std::exception& e) {
            o.error = QString::fromStdString(e.what()).simplified();
        }
        return o;
    }));
}

void EdgeSuggestPanel::show(std::uint64_t generation, std::optional<formation::EdgeRanking> r, const QString& error) {
    if (generation != generation_) return;  // superseded
    setBusy(false);
    ranking_ = std::move(r);
    list_->clear();
    if (ranking_ && !ranking_->computed) {
        status_->setText(tr("No edge ranking: %1.").arg(QString::fromStdString(ranking_->note)));
        emit rankingShown();
        return;
    }
    if (!ranking_) {
        status_->setText(tr("No suggestions: %1").arg(error));
        emit rankingShown();
        return;
    }
    const auto now = ranking_->theorem1Bound;
    status_->setText(now ? tr("%1 candidate additions and %2 removals tried; now E \u2264 %3.")
                               .arg(ranking_->candidates)
                               .arg(doc_->scenario().edges.size())
                               .arg(formatNumber(*now))
                         : tr("%1 candidate additions tried; the design has no finite Theorem 1 bound yet: %2.")
                               .arg(ranking_->candidates)
                               .arg(QString::fromStdString(ranking_->boundNote)));
    auto header = [this](const QString& text) {
        auto* h = new QListWidgetItem(text, list_);
        h->setFlags(Qt::ItemIsEnabled);  // a heading: readable, not selectable
        QFont f = h->font();
        f.setBold(true);
        h->setFont(f);
    };
    auto entry = [&](const formation::EdgeEffect& e, bool removal) {
        const QString text = (removal ? (lowers(e, now) ? tr("remove %1: %2, lower without it") : tr("remove %1: %2"))
                                      : tr("add %1: %2"))
                                 .arg(edgeName(e.edge), effectText(e, now));
        auto* it = new QListWidgetItem(text + QStringLiteral("\n    ") + detailText(e), list_);
        it->setData(EdgeFrom, e.edge.from);
        it->setData(EdgeTo, e.edge.to);
        it->setData(Removal, removal);
        const bool helps = removal && lowers(e, now);
        const QString head =
            helps     ? tr("<b>Remove %1</b>: the Theorem 1 bound is lower without this edge").arg(edgeName(e.edge))
            : removal ? tr("<b>Remove %1</b>: of all present edges, its removal raises the Theorem 1 bound least")
                            .arg(edgeName(e.edge))
                      : tr("<b>Add %1</b>: robot %2 also observes robot %3")
                            .arg(edgeName(e.edge))
                            .arg(e.edge.to + 1)
                            .arg(e.edge.from + 1);
        const QString why = head + QStringLiteral("<br>") + effectText(e, now) + QStringLiteral(", ") + detailText(e);
        it->setData(Why, why);
        it->setToolTip(why);
    };
    // One ranking of every change that lowers the bound, additions and
    // removals alike (a removal can help: fewer paths for the quantization
    // error to travel); then the removal that costs least, if none helps.
    std::vector<std::pair<const formation::EdgeEffect*, bool>> better;
    for (const auto& e : ranking_->additions) better.push_back({&e, false});
    for (const auto& e : ranking_->removals)
        if (lowers(e, now)) better.push_back({&e, true});
    std::stable_sort(better.begin(), better.end(),
                     [](const auto& a, const auto& b) { return *a.first->theorem1Bound < *b.first->theorem1Bound; });
    header(tr("Changes that lower the bound, best first"));
    if (better.empty()) {
        auto* none = new QListWidgetItem(tr("no single edge added or removed lowers the bound"), list_);
        none->setFlags(Qt::NoItemFlags);
    }
    for (const auto& [e, removal] : better) entry(*e, removal);
    const auto hurts = std::find_if(ranking_->removals.begin(), ranking_->removals.end(),
                                    [&](const formation::EdgeEffect& e) { return !lowers(e, now); });
    if (hurts != ranking_->removals.end()) {
        header(tr("Remove the edge that hurts least"));
        entry(*hurts, true);
    } else if (ranking_->removals.empty()) {
        header(tr("Remove the edge that hurts least"));
        auto* none = new QListWidgetItem(tr("no edge can go with (C1) and (C2) still holding"), list_);
        none->setFlags(Qt::NoItemFlags);
    }
    emit rankingShown();
}

void EdgeSuggestPanel::preview(QListWidgetItem* item) {
    if (!item || !item->data(EdgeFrom).isValid()) {
        QListWidgetItem* cur = list_->currentItem();
        if (item && cur && cur != item && cur->data(EdgeFrom).isValid()) return preview(cur);
        emit previewChanged(std::nullopt, false, {});
        return;
    }
    emit previewChanged(formation::Edge{item->data(EdgeFrom).toInt(), item->data(EdgeTo).toInt()},
                        item->data(Removal).toBool(), item->data(Why).toString());
}

void EdgeSuggestPanel::applySelected() {
    QListWidgetItem* item = list_->currentItem();
    if (!item || !item->data(EdgeFrom).isValid()) return;
    const formation::Edge e{item->data(EdgeFrom).toInt(), item->data(EdgeTo).toInt()};
    if (item->data(Removal).toBool()) {
        const auto& edges = doc_->scenario().edges;
        for (int k = 0; k < static_cast<int>(edges.size()); ++k)
            if (edges[static_cast<std::size_t>(k)] == e) return doc_->disconnectEdges({k});
        return;
    }
    doc_->addEdges({e}, tr("Add suggested edge %1").arg(edgeName(e)));
}

}  // namespace fd
