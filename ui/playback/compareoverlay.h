#pragma once
// The other law's run of "Compare laws" on the canvas: its robots as
// semi-transparent ghosts in compareColor() just under the robots of the
// main run, its trails dashed in the same colour, both at the main model's
// time t (play, step and scrub move them), and a small legend in the
// bottom-right corner of the view saying which law is which, with each run's final formation
// error. Nothing is shown while Compare is off.

#include "sim/comparemodel.h"
#include "sim/simmodel.h"

#include <QObject>
#include <QPointer>

class QGraphicsItem;
class QGraphicsView;
class QLabel;

namespace fd {

class OverlayRoot;
class SimRobotsItem;
class SimTrailsItem;

class CompareOverlay : public QObject {
    Q_OBJECT
public:
    CompareOverlay(SimModel* model, CompareModel* compare, QGraphicsView* view, QObject* parent = nullptr);
    ~CompareOverlay() override;

    /// The top-level item of the ghosts (for tests and z order).
    QGraphicsItem* root() const;
    /// The ghost bodies and the ghost trails (children of root()).
    SimRobotsItem* ghosts() const { return ghosts_; }
    SimTrailsItem* trails() const { return trails_; }
    /// The legend on the view (hidden while there is nothing to compare).
    QLabel* legend() const { return legend_; }
    /// Scene position of the other law's robot i at the current t (null point without a run).
    QPointF ghostScenePos(int i) const;
    bool eventFilter(QObject* watched, QEvent* event) override;

public slots:
    void setShowTrails(bool on);
    void setVisible(bool on);

private:
    void onResult(const SimResultPtr& result);
    void onTime(int t);
    void updateLegend();
    void placeLegend();

    SimModel* model_;
    CompareModel* compare_;
    QPointer<QGraphicsView> view_;
    OverlayRoot* root_;
    SimTrailsItem* trails_;
    SimRobotsItem* ghosts_;
    QLabel* legend_;
    bool showTrails_ = true;
    bool visible_ = true;
};

}  // namespace fd
