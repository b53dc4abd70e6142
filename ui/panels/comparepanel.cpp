#include "panels/comparepanel.h"

#include <QGridLayout>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

namespace fd {

namespace {
const QColor kMainColor(0x2f, 0x6f, 0xb5);  // the followers' colour on the canvas
}  // namespace

ComparePanel::ComparePanel(SimModel* model, CompareModel* compare, QWidget* parent)
    : QWidget(parent), model_(model), compare_(compare) {
    setObjectName(QStringLiteral("comparePanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    heading_ = new QLabel(this);
    heading_->setWordWrap(true);
    heading_->setToolTip(tr("Compare laws (Simulation menu): the same scenario simulated and analysed under the "
                            "other followers' law too. Grey –: the theory does not cover that check for that law."));
    layout->addWidget(heading_);
    body_ = new QWidget;
    bodyLayout_ = new QVBoxLayout(body_);
    bodyLayout_->setContentsMargins(0, 0, 0, 0);
    bodyLayout_->addStretch(1);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(body_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    layout->addWidget(scroll, 1);
    connect(model_, &SimModel::resultChanged, this, &ComparePanel::rebuild);
    connect(compare_, &CompareModel::resultChanged, this, &ComparePanel::rebuild);
    connect(compare_, &CompareModel::staleChanged, this, &ComparePanel::rebuild);
    rebuild();
}

const CompareRow* ComparePanel::row(const QString& id) const {
    for (const CompareRow& r : rows_)
        if (r.id == id) return &r;
    return nullptr;
}

void ComparePanel::rebuild() {
    const SimResultPtr main = model_->result(), other = compare_->result();
    // Only runs of the same design are compared (the two workers finish at different times).
    const bool current = main && other && other->scenario == withOtherLaw(main->scenario);
    rows_ = main ? buildComparison(*main, current ? other.get() : nullptr) : QVector<CompareRow>{};
    while (bodyLayout_->count() > 1) {
        QLayoutItem* li = bodyLayout_->takeAt(0);
        delete li->widget();
        delete li;
    }
    const formation::Law mainLaw = main ? main->scenario.controller.law : formation::Law::Proposed;
    const QString names[2] = {lawLabel(mainLaw), lawLabel(otherLaw(mainLaw))};
    const QColor colors[2] = {kMainColor, compareColor()};
    heading_->setText(tr("<b>Compare laws</b>: <span style='color:%1'>■</span> %2 (robots) and "
                         "<span style='color:%3'>■</span> %4 (ghosts)")
                          .arg(colors[0].name(), names[0], colors[1].name(), names[1]));
    int at = 0;
    for (const CompareRow& r : rows_) {
        auto* w = new QWidget(body_);
        w->setObjectName(QStringLiteral("compare_") + r.id);
        auto* grid = new QGridLayout(w);
        grid->setContentsMargins(2, 2, 2, 4);
        grid->setHorizontalSpacing(6);
        grid->setVerticalSpacing(1);
        grid->addWidget(new QLabel(QStringLiteral("<b>%1</b>").arg(r.title.toHtmlEscaped()), w), 0, 0, 1, 2);
        for (int k = 0; k < 2; ++k) {
            const QString mark = r.check ? checkMarkHtml(r.cells[k].state)
                                         : QStringLiteral("<span style='color:%1'>■</span>").arg(colors[k].name());
            auto* dot = new QLabel(mark, w);
            dot->setAlignment(Qt::AlignTop | Qt::AlignHCenter);
            dot->setFixedWidth(18);
            auto* text = new QLabel(QStringLiteral("<span style='color:%1'>%2</span>: %3")
                                        .arg(colors[k].darker(120).name(), names[k], r.cells[k].text.toHtmlEscaped()),
                                    w);
            text->setWordWrap(true);
            text->setTextInteractionFlags(Qt::TextSelectableByMouse);
            text->setObjectName(QStringLiteral("cell%1").arg(k));
            grid->addWidget(dot, k + 1, 0);
            grid->addWidget(text, k + 1, 1);
        }
        grid->setColumnStretch(1, 1);
        w->setToolTip(r.tooltip);
        bodyLayout_->insertWidget(at++, w);
    }
}

}  // namespace fd
