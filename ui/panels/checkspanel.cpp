#include "panels/checkspanel.h"

#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QScrollArea>
#include <QToolButton>
#include <QVBoxLayout>

namespace fd {

ChecksPanel::ChecksPanel(SimModel* model, QWidget* parent) : QWidget(parent), model_(model) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    status_ = new QLabel(tr("No result yet"), this);
    status_->setWordWrap(true);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 100);
    progress_->setMaximumHeight(10);
    progress_->setTextVisible(false);
    progress_->hide();
    rows_ = new QWidget;
    rowsLayout_ = new QVBoxLayout(rows_);
    rowsLayout_->setContentsMargins(0, 0, 0, 0);
    rowsLayout_->addStretch(1);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(rows_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    layout->addWidget(status_);
    layout->addWidget(progress_);
    layout->addWidget(scroll, 1);

    connect(model_, &SimModel::resultChanged, this, &ChecksPanel::showResult);
    // A large run: (C1), (C2) of the edited design at once, the run's rows when it is done.
    connect(model_, &SimModel::quickResultChanged, this, [this](const SimResultPtr& quick) {
        if (quick && model_->isStale()) showResult(quick);
    });
    connect(model_, &SimModel::staleChanged, this, &ChecksPanel::showStatus);
    connect(model_, &SimModel::progress, this, [this](int pct, const QString& what) {
        // A fraction where one is known (the run's t of N); an indeterminate bar for the bounds' series.
        if (pct < 0) {
            progress_->setRange(0, 0);
        } else {
            if (progress_->maximum() != 100) progress_->setRange(0, 100);
            if (progress_->value() != pct) progress_->setValue(pct);  // setValue repaints at once
        }
        const bool busy = model_->isStale() || (model_->result() && !model_->result()->complete);
        progress_->setVisible(busy);
        if (busy) status_->setText(tr("Computing… %1").arg(what));
    });
    if (model_->result()) showResult(model_->result());
}

CheckItem::State ChecksPanel::state(CheckId id) const {
    for (const CheckItem& it : items_)
        if (it.id == id) return it.state;
    return CheckItem::State::Unknown;
}

QString ChecksPanel::text(CheckId id) const {
    for (const CheckItem& it : items_)
        if (it.id == id) return it.text;
    return {};
}

void ChecksPanel::setRepairAction(QAction* action) {
    repair_ = action;
    if (model_->result()) showResult(model_->result());
}

void ChecksPanel::showStatus() {
    const SimResultPtr r = model_->result();
    progress_->setVisible(model_->isStale() || (r && !r->complete));
    if (model_->isStale() && model_->quickResult()) {
        status_->setText(tr("%1 robots, N = %2: (C1) and (C2) checked; simulating…")
                             .arg(model_->quickResult()->scenario.robotCount())
                             .arg(model_->quickResult()->report.steps));
    } else if (model_->isStale()) {
        status_->setText(tr("Computing…"));
    } else if (r && !r->complete) {
        status_->setText(tr("%1 robots, N = %2: simulated; computing the bounds…")
                             .arg(r->scenario.robotCount())
                             .arg(r->report.steps));
    } else if (r) {
        status_->setText(tr("%1 robots, N = %2, computed in %3 ms")
                             .arg(r->scenario.robotCount())
                             .arg(r->report.steps)
                             .arg(r->elapsedMs, 0, 'f', 0));
    }
}

void ChecksPanel::showResult(const SimResultPtr& result) {
    items_ = result ? buildChecks(*result) : QVector<CheckItem>{};
    // Replace the rows (a handful of labels: cheap).
    while (rowsLayout_->count() > 1) {
        QLayoutItem* li = rowsLayout_->takeAt(0);
        delete li->widget();
        delete li;
    }
    QVector<int> highlight;
    repairButton_ = nullptr;
    int at = 0;
    for (const CheckItem& it : items_) {
        auto* row = new QWidget(rows_);
        auto* grid = new QGridLayout(row);
        grid->setContentsMargins(2, 2, 2, 2);
        grid->setHorizontalSpacing(6);
        grid->setVerticalSpacing(0);
        auto* dot = new QLabel(checkMarkHtml(it.state), row);
        dot->setAlignment(Qt::AlignTop | Qt::AlignHCenter);
        dot->setFixedWidth(18);
        auto* title = new QLabel(QStringLiteral("<b>%1</b>").arg(it.title.toHtmlEscaped()), row);
        auto* text = new QLabel(it.text, row);
        text->setWordWrap(true);
        text->setTextInteractionFlags(Qt::TextSelectableByMouse);
        grid->addWidget(dot, 0, 0, 2, 1);
        grid->addWidget(title, 0, 1);
        grid->addWidget(text, 1, 1);
        if (!it.details.isEmpty()) {
            auto* details = new QLabel(it.details, row);
            details->setStyleSheet(QStringLiteral("color: #555; font-size: small"));
            grid->addWidget(details, 2, 1);
        }
        if (repair_ && it.id == CheckId::C1 && it.state == CheckItem::State::Fail) {
            repairButton_ = new QToolButton(row);
            repairButton_->setObjectName("repairC1Button");
            repairButton_->setDefaultAction(repair_);
            repairButton_->setToolButtonStyle(Qt::ToolButtonTextOnly);
            grid->addWidget(repairButton_, 3, 1, Qt::AlignLeft);
        }
        grid->setColumnStretch(1, 1);
        row->setToolTip(it.tooltip);
        row->setObjectName(QStringLiteral("check%1").arg(static_cast<int>(it.id)));
        rowsLayout_->insertWidget(at++, row);
        if (it.state == CheckItem::State::Fail && it.id == CheckId::C1) highlight += it.robots;
    }
    showStatus();
    emit highlightRobots(highlight);
}

}  // namespace fd
