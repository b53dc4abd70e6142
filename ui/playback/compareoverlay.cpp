#include "playback/compareoverlay.h"

#include "canvas/canvas.h"
#include "playback/simoverlayitems.h"
#include "sim/checks.h"

#include <QEvent>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QLabel>

#include <algorithm>

namespace fd {

CompareOverlay::CompareOverlay(SimModel* model, CompareModel* compare, QGraphicsView* view, QObject* parent)
    : QObject(parent), model_(model), compare_(compare), view_(view), root_(new OverlayRoot) {
    trails_ = new SimTrailsItem(root_);
    trails_->setGhostColor(compareColor());
    trails_->setZValue(3);  // above the main trails (2), under every body
    ghosts_ = new SimRobotsItem(SimRobotsItem::Mode::Ghost, root_);
    root_->setVisible(false);
    view->scene()->addItem(root_);
    connect(view->scene(), &QObject::destroyed, this, [this] { root_ = nullptr; });  // it deleted our items

    // A child of the view, not of its viewport: a scrolled viewport would move it.
    legend_ = new QLabel(view);
    legend_->setObjectName(QStringLiteral("compareLegend"));
    legend_->setTextFormat(Qt::RichText);
    legend_->setStyleSheet(QStringLiteral("QLabel { background: rgba(255, 255, 255, 225); border: 1px solid #b0b0b0;"
                                          " border-radius: 3px; padding: 3px 6px; }"));
    legend_->hide();
    view->viewport()->installEventFilter(this);  // its geometry is final when it gets its resize event

    connect(compare_, &CompareModel::resultChanged, this, &CompareOverlay::onResult);
    connect(compare_, &CompareModel::staleChanged, this, [this](bool stale) {
        if (root_) root_->setOpacity(stale ? 0.35 : 1.0);
        updateLegend();
    });
    connect(model_, &SimModel::timeChanged, this, &CompareOverlay::onTime);
    connect(model_, &SimModel::resultChanged, this, &CompareOverlay::updateLegend);
    onResult(compare_->result());
}

CompareOverlay::~CompareOverlay() {
    delete root_;  // null when the scene went first
}

QGraphicsItem* CompareOverlay::root() const { return root_; }

QPointF CompareOverlay::ghostScenePos(int i) const {
    const SimResultPtr r = compare_->result();
    if (!r || !r->history || i < 0 || i >= r->history->robotCount()) return {};
    return canvas::toScene(r->history->position(std::clamp(model_->time(), 0, r->steps()), i));
}

void CompareOverlay::onResult(const SimResultPtr& r) {
    if (!root_) return;
    const bool states = r && r->history && r->history->robotCount() > 0;
    const QRectF trajectory = states ? trajectoryBounds(*r, 0.0) : QRectF();
    trails_->setResult(r, states ? &trajectory : nullptr);
    ghosts_->setResult(r, states ? &trajectory : nullptr);
    root_->setVisible(visible_ && r);
    trails_->setVisible(showTrails_);
    onTime(model_->time());
    updateLegend();
}

void CompareOverlay::onTime(int t) {
    const SimResultPtr r = compare_->result();
    if (!r || !r->history || !root_) return;
    t = std::clamp(t, 0, r->steps());
    ghosts_->setTimes({t});
    ghosts_->update();
    if (showTrails_) trails_->setTime(t);
}

void CompareOverlay::setShowTrails(bool on) {
    showTrails_ = on;
    if (!root_) return;
    trails_->setVisible(on);
    if (on) onTime(model_->time());
}

void CompareOverlay::setVisible(bool on) {
    visible_ = on;
    if (root_) root_->setVisible(on && compare_->result());
    updateLegend();
}

void CompareOverlay::updateLegend() {
    const SimResultPtr other = compare_->result(), main = model_->result();
    if (!compare_->isEnabled() || !visible_ || !main) {
        legend_->hide();
        return;
    }
    auto figure = [](const SimResultPtr& r) {
        if (!r) return tr("computing…");
        if (!r->ok()) return tr("not analysed");
        if (!r->report.simulated) return tr("no simulation");
        return tr("e(N) = %1 m").arg(formatNumber(r->report.run.finalFormationError, 3));
    };
    const QString row = QStringLiteral("<tr><td style='color:%1; font-size:large'>%2</td><td>&nbsp;<b>%3</b>"
                                       "</td><td>&nbsp;%4</td><td>&nbsp;%5</td></tr>");
    QString text = QStringLiteral("<table cellspacing='0'>");
    text += row.arg(QColor(0x2f, 0x6f, 0xb5).name(), QStringLiteral("■"), lawLabel(main->scenario.controller.law),
                    tr("robots"), figure(main));
    text += row.arg(compareColor().name(), QStringLiteral("■"), lawLabel(otherLaw(main->scenario.controller.law)),
                    tr("ghosts"), compare_->isStale() && other ? tr("computing…") : figure(other));
    text += QStringLiteral("</table>");
    legend_->setText(text);
    legend_->setToolTip(tr("Compare laws: the same scenario under the other followers' law. e(N) is the final "
                           "formation error max\u1d62 ‖x\u1d62(N) − x\u2081(N) − r\u1d62\u2081‖∞; the Checks dock "
                           "lists both laws' figures."));
    legend_->adjustSize();
    placeLegend();
    legend_->show();
    legend_->raise();
}

void CompareOverlay::placeLegend() {
    if (!view_) return;
    const QRect vp = view_->viewport()->geometry();
    // The bottom-right corner: the scale bar has the bottom-left one.
    legend_->move(vp.right() - legend_->width() - 8, vp.bottom() - legend_->height() - 8);
}

bool CompareOverlay::eventFilter(QObject* watched, QEvent* event) {
    if (view_ && watched == view_->viewport() && event->type() == QEvent::Resize) placeLegend();
    return QObject::eventFilter(watched, event);
}

}  // namespace fd
