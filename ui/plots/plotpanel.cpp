#include "plots/plotpanel.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QSpinBox>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>

namespace fd {

PlotPanel::PlotPanel(SimModel* model, const QList<SimPlot::Kind>& kinds, QWidget* parent)
    : QWidget(parent), model_(model) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* bar = new QHBoxLayout;
    layout->addLayout(bar);
    // One plot fills the panel; several share it as tabs.
    tabs_ = kinds.size() > 1 ? new QTabWidget(this) : nullptr;
    if (tabs_) layout->addWidget(tabs_, 1);
    for (SimPlot::Kind k : kinds) {
        auto* p = new SimPlot(k, this);
        p->setToolTip(tr("Wheel: zoom, drag: pan, click: go to t, double-click: full range, right click: "
                         "log scale, export, copy data"));
        if (tabs_)
            tabs_->addTab(p, plotDef(k).tab);
        else
            layout->addWidget(p, 1);
        plots_ << p;
        connect(p, &SimPlot::timeClicked, model_, &SimModel::setTime);
        connect(model_, &SimModel::timeChanged, p, &SimPlot::setTime);
        connect(p, &SimPlot::logScaleChanged, this, [this] { syncLogButton(); });
        connect(model_, &SimModel::staleChanged, p, [this, p] { p->setBoundsStale(model_->isStale()); });
        if (plotDef(k).perRobot && !robot_) {
            robot_ = new QSpinBox(this);
            robot_->setPrefix(tr("robot "));
            robot_->setRange(1, 1);
            robot_->setToolTip(tr("Robot i whose inputs u_i1, u_i2, u_i3 of eq. (8) are plotted"));
            bar->addWidget(new QLabel(tr("Inputs of"), this));
            bar->addWidget(robot_);
            connect(robot_, &QSpinBox::valueChanged, this, [this](int v) {
                for (SimPlot* q : plots_)
                    if (plotDef(q->kind()).perRobot) q->setRobot(v - 1);
            });
        }
    }
    if (robot_) setRobot(1);  // robot 2, as in Fig. 8
    bar->addStretch(1);
    log_ = new QToolButton(this);
    log_->setText(tr("Log"));
    log_->setCheckable(true);
    log_->setToolTip(tr("Logarithmic y axis for the plot shown (also in its context menu)"));
    bar->addWidget(log_);
    connect(log_, &QToolButton::toggled, this, [this](bool on) {
        if (SimPlot* p = currentPlot()) p->setLogScale(on);
    });
    if (tabs_) connect(tabs_, &QTabWidget::currentChanged, this, [this] { syncLogButton(); });
    auto* exportButton = new QToolButton(this);
    exportButton->setText(tr("Export…"));
    exportButton->setToolTip(tr("Save the plot as PNG, SVG or PDF"));
    bar->addWidget(exportButton);
    connect(exportButton, &QToolButton::clicked, this, &PlotPanel::exportPlot);
    connect(model_, &SimModel::resultChanged, this, &PlotPanel::onResult);
    if (model_->result()) onResult(model_->result());
    syncLogButton();
}

void PlotPanel::setCompareModel(CompareModel* compare) {
    for (SimPlot* p : plots_) {
        connect(compare, &CompareModel::resultChanged, p, &SimPlot::setCompareResult);
        p->setCompareResult(compare->result());
    }
}

SimPlot* PlotPanel::plot(SimPlot::Kind kind) const {
    for (SimPlot* p : plots_)
        if (p->kind() == kind) return p;
    return nullptr;
}

void PlotPanel::setRobot(int robot) {
    if (robot_) {
        robot_->setMaximum(std::max(robot_->maximum(), robot + 1));
        robot_->setValue(robot + 1);
    }
    for (SimPlot* p : plots_)
        if (plotDef(p->kind()).perRobot) p->setRobot(robot);
}

SimPlot* PlotPanel::currentPlot() const {
    return tabs_ ? qobject_cast<SimPlot*>(tabs_->currentWidget()) : plots_.value(0);
}

void PlotPanel::syncLogButton() {
    const SimPlot* p = currentPlot();
    const QSignalBlocker block(log_);
    log_->setChecked(p && p->logScale());
    log_->setEnabled(p && p->logScaleAllowed());
    log_->setToolTip(!p || p->logScaleAllowed()
                         ? tr("Logarithmic y axis for the plot shown (also in its context menu)")
                         : tr("No log scale for the inputs: they take negative values and zero"));
}

void PlotPanel::onResult(const SimResultPtr& result) {
    if (robot_) {
        const int n = result ? std::max(1, result->scenario.robotCount()) : 1;
        QSignalBlocker block(robot_);
        robot_->setMaximum(n);
        for (SimPlot* p : plots_)
            if (plotDef(p->kind()).perRobot) {
                robot_->setValue(std::min(p->robot() + 1, n));
                p->setRobot(robot_->value() - 1);
            }
    }
    for (SimPlot* p : plots_) {
        p->setResult(result);
        p->setTime(model_->time());
    }
}

void PlotPanel::exportPlot() {
    SimPlot* p = currentPlot();
    if (!p) return;
    const QString file = QFileDialog::getSaveFileName(this, tr("Export plot"), QStringLiteral("plot.png"),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF (*.pdf)"));
    if (file.isEmpty()) return;
    QString error;
    if (!p->exportTo(file, &error)) QMessageBox::warning(this, tr("Export plot"), error);
}

}  // namespace fd
