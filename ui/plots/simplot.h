#pragma once
// One QCustomPlot view of a simulation result, described by a PlotDef
// (plots/plotcontent.h): the inputs of a robot (Fig. 8 style, three stacked
// step plots), the formation errors with the Lemma 1 bound, ||x - x*|| with
// the Theorem 1 bound and e-bar, or the minimum inter-robot distance. The
// curves are added generically. A vertical cursor marks the current t; a click
// (without dragging) asks for a new t; wheel/drag zoom and pan, double-click
// restores the full range. The legend sits below the axes (it never covers
// data). The context menu offers a log scale, reset view, export (PNG, SVG,
// PDF, written atomically) and the data as CSV on the clipboard.

#include "plots/plotcontent.h"
#include "sim/simresult.h"

#include <qcustomplot.h>

class QMenu;

namespace fd {

class SimPlot : public QCustomPlot {
    Q_OBJECT
public:
    using Kind = PlotKind;
    explicit SimPlot(Kind kind, QWidget* parent = nullptr);

    Kind kind() const { return kind_; }
    static QString title(Kind kind);
    /// Robot (0-based) whose inputs the Inputs plot shows.
    int robot() const { return robot_; }
    /// The graph with this name (e.g. "u_21", "theorem1"), or null.
    QCPGraph* graphNamed(const QString& name) const;
    /// The legend below the axes (null for the Inputs plot).
    QCPLegend* plotLegend() const { return legend_; }
    QCPAxisRect* axisRectAt(int row) const { return rects_.value(row); }
    /// Saves PNG, SVG (vector) or PDF (vector) by the suffix, through QSaveFile.
    bool exportTo(const QString& fileName, QString* error = nullptr);
    bool logScale() const { return log_; }
    /// Whether the y axis is logarithmic by the plot's own choice: until the user sets the scale, a
    /// plot whose bound lines reach more than kAutoLogRatio times its data's peak shows a log axis
    /// (a bound of 551 would flatten a measured curve of 1.9 to a line).
    bool autoLogScale() const { return !userLog_; }
    static constexpr double kAutoLogRatio = 20.0;
    /// The bound lines belong to the previous design while it is recomputed: drawn grey, named so.
    bool boundsStale() const { return stale_; }
    /// False for the Inputs plot: its panes hold signed values (u_i1 < 0, u_i2 and u_i3 around 0) that a
    /// log axis would hide, so the toggle is disabled there.
    bool logScaleAllowed() const { return kind_ != Kind::Inputs; }
    /// The plotted series as CSV: t, then one column per curve on the time grid.
    QString csvText() const;
    /// The context menu (the caller owns it).
    QMenu* createContextMenu();

    /// The other law's run shown with the result ("Compare laws"), or null.
    const SimResultPtr& compareResult() const { return compare_; }

public slots:
    void setResult(const fd::SimResultPtr& result);
    /// The other law's run to compare with (null: none); its curves come from PlotDef::compared.
    void setCompareResult(const fd::SimResultPtr& result);
    void setTime(int t);
    void setRobot(int robot);
    void resetRange();
    /// The user's choice of scale (the Log button, the context menu): kept from then on.
    void setLogScale(bool on);
    void setBoundsStale(bool stale);

signals:
    void timeClicked(int t);
    void logScaleChanged(bool on);

protected:
    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void contextMenuEvent(QContextMenuEvent* e) override;
    void showEvent(QShowEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;

public:
    /// Room for the heading and the axes: the legend wraps into as many columns as fit (fitLegend), so a long legend
    /// never widens the dock or the window.
    QSize minimumSizeHint() const override;

private:
    void fitLegend();

private:
    void rebuild();
    void applyYRanges();
    void addCurve(const Curve& c);
    void addCursor(QCPAxisRect* rect);
    void exportDialog(const QString& suffix);

    Kind kind_;
    SimResultPtr result_;
    SimResultPtr compare_;
    PlotContent content_;
    int robot_ = 1;
    int t_ = 0;
    bool log_ = false;
    bool userLog_ = false;  ///< the user chose the scale (no automatic log any more)
    bool stale_ = false;
    QPoint pressPos_;
    bool fullReplotDue_ = false;  ///< graphs changed: one full replot is queued or waits for show
    QList<QCPItemStraightLine*> cursors_;
    QList<QCPAxisRect*> rects_;
    QCPLegend* legend_ = nullptr;
    QCPTextElement* heading_ = nullptr;
};

}  // namespace fd
