#include "panels/kappaadvice.h"

#include "sim/checks.h"

#include "formation/error.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFutureWatcher>
#include <QGridLayout>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QtConcurrent/QtConcurrentRun>

namespace fd {

namespace {

/// The core's notes speak ASCII ("kappa"); the panel writes the symbol.
QString symbols(const std::string& note) {
    return QString::fromStdString(note)
        .replace(QStringLiteral("kappa_max"), QStringLiteral("κ_max"))
        .replace(QStringLiteral("kappa"), QStringLiteral("κ"));
}

QString stepsText(std::optional<int> steps) {
    return steps ? QStringLiteral("%1 step%2").arg(*steps).arg(*steps == 1 ? "" : "s")
                 : QStringLiteral("does not settle");
}

QString boundText(std::optional<double> bound) {
    return bound ? QStringLiteral("E ≤ %1").arg(formatNumber(*bound)) : QStringLiteral("no finite E bound");
}

}  // namespace

KappaAdvicePanel::KappaAdvicePanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 4);
    grid->setHorizontalSpacing(4);
    grid->setVerticalSpacing(2);
    target_ = new QComboBox(this);
    target_->addItem(tr("settle within"));
    target_->addItem(tr("E \u2264"));
    target_->setItemData(0,
                         tr("The \u03ba with the smallest Theorem 1 bound among those whose twin settles "
                            "(tracking error 100-fold smaller, eq. (12)) within T steps"),
                         Qt::ToolTipRole);
    target_->setItemData(1, tr("The \u03ba that settles fastest among those with a Theorem 1 bound E \u2264 X"),
                         Qt::ToolTipRole);
    target_->setToolTip(tr("A target for \u03ba: a larger \u03ba settles faster but raises the Theorem 1 bound "
                           "(21)\u2013(22). The advice finds the best \u03ba in (0, \u03ba_max) for the target."));
    steps_ = new QSpinBox(this);
    steps_->setRange(1, 1000000);
    steps_->setValue(60);
    steps_->setSuffix(tr(" steps"));
    steps_->setKeyboardTracking(false);
    steps_->setToolTip(tr("T: from the worst start the twin's tracking error stays 100-fold smaller after T "
                          "steps (the certified worst case, not the rate \u2308ln 0.01 / ln \u03c1(M)\u2309); "
                          "only \u03ba where Theorem 1 is guaranteed (sat never acts) are advised"));
    bound_ = new QDoubleSpinBox(this);
    bound_->setRange(0.001, 1e6);
    bound_->setDecimals(3);
    bound_->setSingleStep(0.01);
    bound_->setValue(1.3);
    bound_->setKeyboardTracking(false);
    bound_->setToolTip(tr("X: the largest acceptable Theorem 1 bound on the performance index E (19)"));
    bound_->hide();
    apply_ = new QPushButton(tr("Apply"), this);
    apply_->setObjectName("kappaAdviceApply");
    apply_->setEnabled(false);
    apply_->setToolTip(tr("Set \u03ba to the advised value (one undo step)"));
    // A click applies without taking the focus: the button is disabled at once (the advice is recomputed),
    // and Qt would then pass the focus on to the next field (Rotation step), where Space types instead of
    // playing. Tab still reaches it.
    apply_->setFocusPolicy(Qt::TabFocus);
    text_ = new QLabel(this);
    text_->setObjectName("kappaAdvice");
    text_->setWordWrap(true);
    text_->setTextFormat(Qt::RichText);
    text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    text_->setStyleSheet(QStringLiteral("color: #333"));
    text_->setToolTip(tr("\u03ba advice for the target on the left, computed from the Theorem 1 bound and \u03c1(M) "
                         "of eq. (12) by a bracketing search to 1e-4 relative; it is recomputed after every edit."));
    // Two compact rows (the dock is narrow): the target, then the advice with its Apply.
    grid->addWidget(target_, 0, 0);
    grid->addWidget(steps_, 0, 1, 1, 2);
    grid->addWidget(bound_, 0, 1, 1, 2);
    grid->addWidget(text_, 1, 0, 1, 2);
    grid->addWidget(apply_, 1, 2, Qt::AlignTop);
    grid->setColumnStretch(0, 1);
    grid->setColumnStretch(1, 1);
    // The dock is narrow: these fields take what the row has, not the width of their longest text.
    for (QWidget* w : {static_cast<QWidget*>(target_), static_cast<QWidget*>(steps_), static_cast<QWidget*>(bound_)})
        w->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    target_->setMinimumWidth(110);
    steps_->setMinimumWidth(70);
    bound_->setMinimumWidth(70);
    text_->setMinimumWidth(120);

    delay_.setSingleShot(true);
    delay_.setInterval(150);  // a burst of edits (a drag) gives one computation
    connect(&delay_, &QTimer::timeout, this, &KappaAdvicePanel::start);
    connect(target_, &QComboBox::currentIndexChanged, this, [this](int i) {
        steps_->setVisible(i == 0);
        bound_->setVisible(i == 1);
        schedule();
    });
    connect(steps_, &QSpinBox::valueChanged, this, [this] { schedule(); });
    connect(bound_, &QDoubleSpinBox::valueChanged, this, [this] { schedule(); });
    connect(apply_, &QPushButton::clicked, this, [this] {
        if (awaitingRequest_) return schedule(true);  // large design: computed when asked
        if (advice_ && advice_->best) doc_->setParameter(Param::Kappa, *advice_->best);
    });
    connect(doc_, &Document::changed, this, [this](Document::Changes what) {
        if (what != Document::Name) schedule();
    });
    schedule();
}

KappaAdvicePanel::~KappaAdvicePanel() {
    if (cancel_) cancel_->store(true);
}

formation::KappaTarget KappaAdvicePanel::currentTarget() const {
    formation::KappaTarget t;
    if (target_->currentIndex() == 0)
        t.maxSettling = steps_->value();
    else
        t.maxBound = bound_->value();
    return t;
}

void KappaAdvicePanel::schedule(bool requested) {
    // The advice on screen belongs to the old design: withdraw it at once, recompute shortly.
    if (cancel_) cancel_->store(true);
    ++generation_;
    advice_.reset();
    apply_->setText(tr("Apply"));
    awaitingRequest_ = false;
    const int n = doc_->scenario().robotCount();
    if (!requested && n > kAutoAdviceRobots) {
        // Some 50 Theorem 1 sums: at this size they would compete with the checks after every edit.
        delay_.stop();  // a computation scheduled for the smaller design before (e.g. the empty window's)
        busy_ = false;
        awaitingRequest_ = true;
        apply_->setText(tr("Advise"));
        apply_->setEnabled(true);
        apply_->setToolTip(tr("Compute the \u03ba advice for this target (about 50 Theorem 1 sums)"));
        text_->setText(
            tr("<span style='color:#888'>%1 robots: the \u03ba advice is computed on request</span>").arg(n));
        emit adviceShown();
        return;
    }
    busy_ = true;
    apply_->setEnabled(false);
    text_->setText(tr("<span style='color:#888'>computing the \u03ba advice\u2026</span>"));
    delay_.start();
}

void KappaAdvicePanel::start() {
    if (cancel_) cancel_->store(true);
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    const std::uint64_t gen = ++generation_;
    const formation::Scenario sc = doc_->scenario();
    const formation::KappaTarget target = currentTarget();
    auto flag = cancel_;
    struct Outcome {
        std::optional<formation::KappaAdvice> advice;
        QString error;
        bool cancelled = false;
    };
    auto* watcher = new QFutureWatcher<Outcome>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, gen] {
        const Outcome o = watcher->future().result();
        watcher->deleteLater();
        if (!o.cancelled) show(gen, o.advice, o.error);
    });
    watcher->setFuture(QtConcurrent::run([sc, target, flag]() -> Outcome {
        Outcome o;
        try {
            o.advice = formation::adviseKappa(sc, target, flag.get());
        } catch (const formation::Cancelled&) {
            o.cancelled = true;
        } catch (const std::exception& e) {  // an invalid scenario (no robots, ...): say so, never crash
            o.error = QString::fromStdString(e.what()).simplified();
        }
        return o;
    }));
}

void KappaAdvicePanel::show(std::uint64_t generation, const std::optional<formation::KappaAdvice>& a,
                            const QString& error) {
    if (generation != generation_) return;  // superseded
    busy_ = false;
    advice_ = a;
    const QString grey = QStringLiteral("<span style='color:#888'>%1</span>");
    if (!a) {
        text_->setText(grey.arg(tr("no \u03ba advice: %1").arg(error.toHtmlEscaped())));
    } else if (!a->applicable) {
        text_->setText(grey.arg(tr("not applicable: %1").arg(symbols(a->note).toHtmlEscaped())));
    } else {
        const QString now = tr("now %1, %2").arg(stepsText(a->currentSettling), boundText(a->currentBound));
        const formation::KappaTarget t = currentTarget();
        QString line;
        if (!a->best) {
            line = symbols(a->note);
            // "... has Theorem 1 guaranteed": the target is met, but only where sat acts; say so.
            if (a->kappaMax && *a->kappaMax > 0 && a->note.find("guaranteed") == std::string::npos)
                line = t.maxSettling ? tr("no \u03ba in (0, \u03ba_max = %1) settles within %2 steps")
                                           .arg(formatNumber(*a->kappaMax))
                                           .arg(*t.maxSettling)
                                     : tr("no \u03ba in (0, \u03ba_max = %1) gives E \u2264 %2")
                                           .arg(formatNumber(*a->kappaMax), formatNumber(*t.maxBound));
        } else if (t.maxSettling) {
            line = tr("settles within %1 steps at \u03ba = %2 with %3")
                       .arg(*t.maxSettling)
                       .arg(formatNumber(*a->best), boundText(a->theorem1Bound));
        } else {
            line = tr("E \u2264 %1 settles fastest at \u03ba = %2: %3, %4")
                       .arg(formatNumber(*t.maxBound), formatNumber(*a->best), stepsText(a->settlingSteps),
                            boundText(a->theorem1Bound));
        }
        text_->setText((line + QStringLiteral("; ") + now).toHtmlEscaped());
        apply_->setEnabled(a->best && *a->best != doc_->scenario().controller.kappa);
        apply_->setToolTip(a->best ? tr("Set \u03ba = %1 (one undo step)").arg(*a->best, 0, 'g', 10)
                                   : tr("No \u03ba meets the target"));
    }
    emit adviceShown();
}

}  // namespace fd
