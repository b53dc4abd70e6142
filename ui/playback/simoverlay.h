#pragma once
// Canvas overlay of a simulation at time t, added to the designer's scene
// above its own items (z band 50..99 of canvas/canvas.h): the robots at t with
// their headings, trails (one QPainterPath per robot, extended incrementally),
// the desired leader trajectory as a red thick line, the followers' desired
// positions x_1(t) + r_i1 moving with the leader, optional ghosts of the
// unquantized twin (above the robots), optional snapshots at chosen times (Fig. 7 style),
// collision markers and rings around robots the checks point at.
// A handful of items, built once per result; a new t only updates them.

#include "sim/simmodel.h"

#include <QObject>
#include <QVector>

class QGraphicsScene;
class QGraphicsItem;

namespace fd {

class OverlayRoot;
class SimRobotsItem;
class SimTrailsItem;
class SimPathItem;
class SimMarksItem;
class DesignBackdrop;

class SimOverlay : public QObject {
    Q_OBJECT
public:
    SimOverlay(SimModel* model, QGraphicsScene* scene, QObject* parent = nullptr);
    ~SimOverlay() override;

    bool showTrails() const { return trails_; }
    bool showTwin() const { return twin_; }
    bool showDesiredPath() const { return desired_; }
    bool showDesiredPositions() const { return desiredPositions_; }
    const QVector<int>& snapshotTimes() const { return snapshots_; }
    /// The top-level overlay item (for tests and z order).
    QGraphicsItem* root() const;
    /// Scene position of robot i's overlay body at the current t (tests).
    QPointF robotScenePos(int i) const;

public slots:
    void setShowTrails(bool on);
    void setShowTwin(bool on);
    void setShowDesiredPath(bool on);
    /// Dashed rings at x_1(t) + r_i1 (i >= 2): where the followers should be at t.
    void setShowDesiredPositions(bool on);
    void setVisible(bool on);
    /// Snapshots of the formation at these times (Fig. 7).
    void setSnapshotTimes(const QVector<int>& times);
    void addSnapshotAtCurrentTime();
    void clearSnapshots();
    /// Rings around these robots (0-based) at their design positions.
    void setHighlightedRobots(const QVector<int>& robots);

protected:
    /// A press on a view while the design is an image gives the items back first.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void onResult(const SimResultPtr& result);
    void onTime(int t);
    /// Dims the design items (t > 0) or shows them plainly; large designs as one image while playing.
    void dimDesign(bool dim);

    SimModel* model_;
    OverlayRoot* root_;
    bool designDimmed_ = false;  ///< design items shown at low opacity (t > 0)
    SimPathItem* desiredPath_;
    SimTrailsItem* trailsItem_;
    SimRobotsItem* twinItem_;
    SimRobotsItem* snapshotItem_;
    SimRobotsItem* robotsItem_;
    SimRobotsItem* desiredItem_;
    SimMarksItem* marks_;
    DesignBackdrop* backdrop_;
    int releasedAt_ = -1;  ///< t at which a press gave the backdrop's items back (-1: none)
    QVector<int> snapshots_;
    QVector<int> highlighted_;
    bool trails_ = true, twin_ = false, desired_ = true, desiredPositions_ = true;
};

}  // namespace fd
