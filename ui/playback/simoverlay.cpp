#include "playback/simoverlay.h"

#include "canvas/canvas.h"
#include "playback/designbackdrop.h"
#include "playback/simoverlayitems.h"

#include <QEvent>
#include <QGraphicsScene>
#include <QGraphicsView>

namespace fd {

namespace {
constexpr double kDimmed = 0.3;  ///< the design's opacity while the run is shown past t = 0
}  // namespace

SimOverlay::SimOverlay(SimModel* model, QGraphicsScene* scene, QObject* parent)
    : QObject(parent), model_(model), root_(new OverlayRoot) {
    desiredPath_ = new SimPathItem(root_);
    trailsItem_ = new SimTrailsItem(root_);
    snapshotItem_ = new SimRobotsItem(SimRobotsItem::Mode::Snapshots, root_);
    twinItem_ = new SimRobotsItem(SimRobotsItem::Mode::Twin, root_);
    robotsItem_ = new SimRobotsItem(SimRobotsItem::Mode::Robots, root_);
    desiredItem_ = new SimRobotsItem(SimRobotsItem::Mode::Desired, root_);
    marks_ = new SimMarksItem(root_);
    backdrop_ = new DesignBackdrop(kDimmed);
    backdrop_->setParentItem(root_);
    backdrop_->setZValue(0);  // under every overlay item, above the design (the root's z)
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
    if (root_ && root_->scene() && (t > 0) != designDimmed_) dimDesign(t > 0);
    // After a press gave a large design's items back, the next t draws them as one image again.
    else if (root_ && root_->scene() && designDimmed_ && releasedAt_ >= 0 && t != releasedAt_)
        dimDesign(true);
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

void SimOverlay::dimDesign(bool dim) {
    designDimmed_ = dim;
    releasedAt_ = -1;
    backdrop_->release();
    QList<QGraphicsItem*> design;
    for (QGraphicsItem* it : root_->scene()->items())
        if (it->type() == canvas::RobotType || it->type() == canvas::TargetType || it->type() == canvas::EdgeType)
            design.push_back(it);
    if (dim && design.size() > DesignBackdrop::kMinItems) {
        for (QGraphicsItem* it : design) it->setOpacity(1.0);  // captured plain, drawn dimmed
        const QList<QGraphicsView*> views = root_->scene()->views();
        backdrop_->capture(design, views.isEmpty() ? nullptr : views.front());
        for (QGraphicsView* v : views) v->viewport()->installEventFilter(this);
        return;
    }
    for (QGraphicsItem* it : design) it->setOpacity(dim ? kDimmed : 1.0);
}

bool SimOverlay::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::MouseButtonPress && backdrop_ && backdrop_->isActive()) {
        backdrop_->release();
        releasedAt_ = model_->time();
        if (root_ && root_->scene())
            for (QGraphicsItem* it : root_->scene()->items())
                if (it->type() == canvas::RobotType || it->type() == canvas::TargetType ||
                    it->type() == canvas::EdgeType)
                    it->setOpacity(kDimmed);
    }
    return QObject::eventFilter(watched, event);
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
