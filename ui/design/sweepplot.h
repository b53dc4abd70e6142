#pragma once
// The Design dock's plot of a sweep (formation/sweep.h), in one of three views:
//  - Curves: one parameter; the Theorem 1 bound (21), the Lemma 1 bound (13),
//    the measured performance index and the final formation error against it
//    (log y by default), with the kappa_max line, the current value and the
//    best point marked;
//  - Heatmap: two parameters; log10 of the Theorem 1 bound per grid cell
//    (cells by index, ticks labelled with the values), best and current marked;
//  - TradeOff: a kappa sweep as the Theorem 1 bound against settling_steps,
//    next to the measured index and final error of the runs, the current kappa marked.
// A click on a point (without dragging) emits pointClicked(its position in
// result->points). The context menu exports PNG/SVG/PDF and the points as CSV.

#include "formation/sweep.h"

#include <qcustomplot.h>

#include <memory>
#include <optional>

namespace fd {

class SweepPlot : public QCustomPlot {
    Q_OBJECT
public:
    enum class View { Curves, Heatmap, TradeOff };
    explicit SweepPlot(View view, QWidget* parent = nullptr);

    View view() const { return view_; }
    /// Shows a result; `current` holds the document's values of the swept
    /// parameters, `currentReport` its own figures (for the trade-off's mark).
    void setResult(std::shared_ptr<const formation::SweepResult> result, std::vector<double> current,
                   const formation::Report& currentReport, bool logX);
    void clear();
    /// Moves the current-value marks (after an edit that changed only swept parameters).
    void setCurrent(std::vector<double> current);
    const formation::SweepResult* result() const { return result_.get(); }
    QCPGraph* graphNamed(const QString& name) const;
    /// The pixel position of point k (for tests and hover); nullopt when not shown.
    std::optional<QPointF> pixelOf(std::size_t k) const;
    bool logY() const { return logY_; }
    void setLogY(bool on);
    bool exportTo(const QString& fileName, QString* error = nullptr);
    QString csvText() const;
    QString heading() const;
    /// What a hover over point k shows: its parameters, the Theorem 1 figure and whether it is
    /// guaranteed (or why not), Lemma 1, and the run's figures.
    QString pointText(int k) const;
    /// The text of the last hover (what the tooltip shows; empty off the points).
    QString hoverText() const { return hover_; }

signals:
    void pointClicked(int index);

protected:
    void mouseMoveEvent(QMouseEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void contextMenuEvent(QContextMenuEvent* e) override;

private:
    void noteWhereLemma1Stops(QCPGraph* lemma);
    void rebuild();
    void buildCurves();
    void buildHeatmap();
    void buildTradeOff();
    void addMarks();
    std::optional<int> pointAt(QPointF pos) const;
    void exportDialog(const QString& suffix);

    View view_;
    QString hover_;
    std::shared_ptr<const formation::SweepResult> result_;
    std::vector<double> current_;
    formation::Report currentReport_;
    bool logX_ = false;
    bool logY_ = true;
    QPoint pressPos_;
    QCPColorMap* map_ = nullptr;
    QCPColorScale* scale_ = nullptr;
};

}  // namespace fd
