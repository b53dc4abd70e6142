#pragma once
// A dock body with one SimPlot or several as tabs, a robot selector for the
// plots of one robot, a log-scale toggle and PNG/SVG/PDF export of the plot shown. Mirrors a SimModel:
// result -> data, time -> cursor; a click in a plot sets the model's t.

#include "plots/simplot.h"
#include "sim/comparemodel.h"
#include "sim/simmodel.h"

#include <QWidget>

class QTabWidget;
class QSpinBox;
class QToolButton;

namespace fd {

class PlotPanel : public QWidget {
    Q_OBJECT
public:
    PlotPanel(SimModel* model, const QList<SimPlot::Kind>& kinds, QWidget* parent = nullptr);

    SimPlot* plot(SimPlot::Kind kind) const;
    const QList<SimPlot*>& plots() const { return plots_; }
    /// Robot (0-based) of the inputs plot.
    void setRobot(int robot);
    /// The plot shown (the current tab).
    SimPlot* currentPlot() const;
    QToolButton* logButton() const { return log_; }
    /// Shows the other law's run of `compare` in the plots that compare runs ("Compare laws").
    void setCompareModel(CompareModel* compare);

public slots:
    /// Asks for a file and exports the chosen plot (PNG or PDF).
    void exportPlot();

private:
    void onResult(const SimResultPtr& result);
    void syncLogButton();

    SimModel* model_;
    QList<SimPlot*> plots_;
    QSpinBox* robot_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    QToolButton* log_ = nullptr;
};

}  // namespace fd
