#include "playback/simoverlay.h"

#include "canvas/canvas.h"
#include "playback/simoverlayitems.h"

#include <QGraphicsScene>

namespace fd {

SimOverlay::SimOverlay(SimModel* model, QGraphicsScene* scene, QObject* parent)
    : QObject(parent), model_(model), root_(new OverlayRoot) {
    desiredPath_ = new SimPathItem(root_);
    trailsItem_ = new SimTrailsItem(root_);
    snapshotItem_ = new SimRobotsItem(SimRobotsItem::Mode::Snapshots, root_);
    twinItem_ = new SimRobotsItem(SimRobotsItem::Mode::Twin, root_);
    robotsItem_ = new SimRobotsItem(SimRobotsItem::Mode::Robots, root_);
    desiredItem_ = new SimRobotsItem(SimRobotsItem::Mode::Desired, root_);
    marks_ = new SimMarksItem(root_);
    twinItem_->setVisible(twin_);
    scene->addItem(root_);
    connect(scene, &QObject::destroyed, this, [this] { root_ = nullptr; });  // it deleted our items
    connect(model_, &SimModel::resultChanged, this, &SimOverlay::onResult);
    connect(model_, &SimModel::timeChanged, this, &SimOverlay::onTime);
    connect(model_, &SimModel::staleChanged, this, [this](bool stale) { root_->setOpacity(stale ? 0.35 : 1.0); });
    if (model_->result()) onResult(model_->result());
}

SimOverlay::~SimOverlay() {
    delete root_;  // null when the scene went first
}

QGraphicsItem* SimOverlay::root() const { return root_; }

QPointF SimOverlay::robotScenePos(int i) const {
    const SimResultPtr r = model_->result();
    if (!r || !r->history || i < 0 || i >= r->history->robotCount()) return {};
    return canvas::toScene(r->history->position(model_->time(), i));
}

void SimOverlay::onResult(const SimResultPtr& r) {
    desiredPath_->setResult(r);
    // One pass over the history for the bounds of all items (n x N states).
    const bool states = r && r->history && r->history->robotCount() > 0;
    const QRectF trajectory = states ? trajectoryBounds(*r, 0.0) : QRectF();
    const QRectF* bounds = states ? &trajectory : nullptr;
    trailsItem_->setResult(r, bounds);
    snapshotItem_->setResult(r, bounds);
    twinItem_->setResult(r, bounds);
    robotsItem_->setResult(r, bounds);
    desiredItem_->setResult(r, bounds);
    marks_->setResult(r);
    setHighlightedRobots(highlighted_);
    onTime(model_->time());
}

void SimOverlay::onTime(int t) {
    // Once the run has left t = 0 the design (start poses, graph, targets) is
    // only context: dim it so the simulated robots stand out.
    if (root_ && root_->scene() && (t > 0) != designDimmed_) {
        designDimmed_ = t > 0;
        for (QGraphicsItem* it : root_->scene()->items())
            if (it->type() == canvas::RobotType || it->type() == canvas::TargetType || it->type() == canvas::EdgeType)
                it->setOpacity(designDimmed_ ? 0.3 : 1.0);
    }
    robotsItem_->setTimes({t});
    robotsItem_->update();
    if (desiredPositions_) desiredItem_->setTimes({t});
    if (twin_) {
        twinItem_->setTimes({t});
        twinItem_->update();
    }
    if (trails_) trailsItem_->setTime(t);
    marks_->setTime(t);
    snapshotItem_->setTimes(snapshots_);
}

void SimOverlay::setShowTrails(bool on) {
    trails_ = on;
    trailsItem_->setVisible(on);
    if (on) trailsItem_->setTime(model_->time());
}

void SimOverlay::setShowTwin(bool on) {
    twin_ = on;
    twinItem_->setVisible(on);
    if (on) twinItem_->setTimes({model_->time()});
}

void SimOverlay::setShowDesiredPath(bool on) {
    desired_ = on;
    desiredPath_->setVisible(on);
}

void SimOverlay::setShowDesiredPositions(bool on) {
    desiredPositions_ = on;
    desiredItem_->setVisible(on);
    if (on) desiredItem_->setTimes({model_->time()});
}

void SimOverlay::setVisible(bool on) { root_->setVisible(on); }

void SimOverlay::setSnapshotTimes(const QVector<int>& times) {
    snapshots_ = times;
    std::sort(snapshots_.begin(), snapshots_.end());
    snapshots_.erase(std::unique(snapshots_.begin(), snapshots_.end()), snapshots_.end());
    snapshotItem_->setTimes(snapshots_);
}

void SimOverlay::addSnapshotAtCurrentTime() { setSnapshotTimes(snapshots_ + QVector<int>{model_->time()}); }

void SimOverlay::clearSnapshots() { setSnapshotTimes({}); }

void SimOverlay::setHighlightedRobots(const QVector<int>& robots) {
    highlighted_ = robots;
    QVector<QPointF> points;
    if (const SimResultPtr r = model_->result())
        for (int i : robots)
            if (i >= 0 && i < r->scenario.robotCount())
                points << canvas::toScene(r->scenario.robots[i].x, r->scenario.robots[i].y);
    marks_->setHighlighted(points);
}

}  // namespace fd
