#pragma once
// What a SimPlot shows, as data: each plot kind is one PlotDef whose build
// function turns a SimResult (through HistorySeries) into a list of Curves
// (time series, constant levels such as bounds, markers). SimPlot adds the
// curves generically and knows nothing of the kinds; a new plot is one more
// PlotDef in plotcontent.cpp.

#include "plots/historyseries.h"

#include <QPen>
#include <QString>
#include <QStringList>
#include <QVector>

namespace fd {

enum class PlotKind { Inputs, FormationError, TwinDeviation, MinDistance };

struct Curve {
    enum class Style { Line, Step, Level, Points };
    QString id;  ///< object name of the graph (tests, CSV)
    QString name;  ///< legend text; empty: not in the legend
    QVector<double> t, v;
    QPen pen;
    Style style = Style::Line;
    int row = 0;  ///< stacked axis rect
};

struct PlotContent {
    QString heading;
    QStringList yLabels;  ///< one per row
    QVector<Curve> curves;
    QString note;  ///< shown in the top-left corner when not empty
    QString noteId;  ///< object name of the note item
    QColor noteColor = QColor(200, 0, 0);
    QVector<QPair<double, double>> yRanges;  ///< linear-scale y range per row (lower, upper)
};

struct PlotDef {
    PlotKind kind;
    QString tab;  ///< tab name in a PlotPanel
    QString title;  ///< heading before a result
    int rows;  ///< stacked axis rects sharing the time axis
    bool legend;  ///< show a legend (the Inputs plot names its curves on the axes)
    bool perRobot;  ///< shows one robot, chosen in the panel
    PlotContent (*build)(const SimResult& result, const HistorySeries& series, int robot);
    /// The curves of this plot that compare two runs (the summary curves of a result, e.g. ||x - x*||);
    /// null: the plot compares nothing. addComparison() adds them for both runs.
    QVector<Curve> (*compared)(const SimResult& result, const HistorySeries& series);
};

/// The definition of a plot kind.
const PlotDef& plotDef(PlotKind kind);

/// "Compare laws": adds to `content` (built from `main`) the compared curves of `def` for both runs,
/// named with their law. A curve of the main run already in the content only gets its law in its name; the
/// other run's curves get the id prefix "compare_", compareColor() and widen the y range of their row.
void addComparison(PlotContent& content, const PlotDef& def, const SimResult& main, const SimResult& other);

/// Legend entries of the formation-error plot at most (the worst robots, then the summary).
inline constexpr int kMaxLegendRobots = 5;

}  // namespace fd
