#pragma once
// One QCustomPlot view of a simulation result: the inputs of a robot (Fig. 8
// style, three stacked step plots), the formation errors with the Lemma 1
// bound, ||x - x*|| with the Theorem 1 bound and e-bar, or the minimum
// inter-robot distance with the radius r. A vertical cursor marks the current
// t; a click (without dragging) asks for a new t; wheel/drag zoom and pan,
// double-click restores the full range.

#include "sim/simresult.h"

#include <qcustomplot.h>

namespace fd {

class SimPlot : public QCustomPlot {
    Q_OBJECT
public:
    enum class Kind { Inputs, FormationError, TwinDeviation, MinDistance };
    explicit SimPlot(Kind kind, QWidget* parent = nullptr);

    Kind kind() const { return kind_; }
    static QString title(Kind kind);
    /// Robot (0-based) whose inputs the Inputs plot shows.
    int robot() const { return robot_; }
    /// The graph with this name (e.g. "u_21", "||x − x*||∞"), or null.
    QCPGraph* graphNamed(const QString& name) const;
    /// Saves PNG or PDF by the file name's suffix.
    bool exportTo(const QString& fileName);

public slots:
    void setResult(const fd::SimResultPtr& result);
    void setTime(int t);
    void setRobot(int robot);
    void resetRange();

signals:
    void timeClicked(int t);

protected:
    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void showEvent(QShowEvent* e) override;

private:
    void rebuild();
    QCPGraph* addLine(QCPAxisRect* rect, const QString& name, const QVector<double>& t,
                      const QVector<double>& v, const QPen& pen);
    QCPGraph* addLevel(QCPAxisRect* rect, const QString& name, double level, const QPen& pen);
    void addCursor(QCPAxisRect* rect);

    Kind kind_;
    SimResultPtr result_;
    int robot_ = 1;
    int t_ = 0;
    QPoint pressPos_;
    bool fullReplotDue_ = false;  ///< graphs changed: one full replot is queued or waits for show
    QList<QCPItemStraightLine*> cursors_;
    QList<QCPAxisRect*> rects_;
    QCPTextElement* heading_ = nullptr;
};

} // namespace fd
