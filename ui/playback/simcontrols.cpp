#include "playback/simcontrols.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSlider>
#include <QStyle>

namespace fd {

SimControls::SimControls(SimModel* model, QWidget* parent) : QToolBar(tr("Simulation"), parent), model_(model) {
    setObjectName(QStringLiteral("simulationToolBar"));
    reset_ = addAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), tr("Reset"));
    reset_->setShortcut(Qt::Key_Home);
    reset_->setToolTip(tr("Reset to t = 0 (Home)"));
    back_ = addAction(style()->standardIcon(QStyle::SP_MediaSeekBackward), tr("Step back"));
    back_->setShortcut(Qt::Key_Left);
    back_->setToolTip(tr("One step back, t − 1 (Left)"));
    play_ = addAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("Play"));
    play_->setShortcut(Qt::Key_Space);
    play_->setCheckable(true);
    play_->setToolTip(tr("Play / pause (Space)"));
    step_ = addAction(style()->standardIcon(QStyle::SP_MediaSeekForward), tr("Step"));
    step_->setShortcut(Qt::Key_Right);
    step_->setToolTip(tr("One step, t + 1 (Right)"));
    for (QAction* a : {reset_, back_, play_, step_}) a->setShortcutContext(Qt::WindowShortcut);

    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setMinimumWidth(220);
    slider_->setToolTip(tr("Scrub the time t in 0..N"));
    slider_->setFocusPolicy(Qt::NoFocus);  // keep Left/Right for the step actions
    addWidget(slider_);
    time_ = new QLabel(this);
    time_->setMinimumWidth(110);
    time_->setAlignment(Qt::AlignCenter);
    addWidget(time_);
    speed_ = new QDoubleSpinBox(this);
    speed_->setRange(0.5, 1000.0);
    speed_->setDecimals(1);
    speed_->setSuffix(tr(" steps/s"));
    speed_->setValue(model_->speed());
    speed_->setToolTip(tr("Playback speed"));
    addWidget(speed_);

    connect(reset_, &QAction::triggered, model_, &SimModel::reset);
    connect(back_, &QAction::triggered, model_, &SimModel::stepBack);
    connect(step_, &QAction::triggered, model_, &SimModel::step);
    connect(play_, &QAction::triggered, model_, &SimModel::togglePlay);
    connect(slider_, &QSlider::valueChanged, model_, &SimModel::setTime);
    connect(speed_, &QDoubleSpinBox::valueChanged, model_, &SimModel::setSpeed);
    connect(model_, &SimModel::timeChanged, this, &SimControls::sync);
    connect(model_, &SimModel::resultChanged, this, &SimControls::sync);
    connect(model_, &SimModel::playingChanged, this, &SimControls::sync);
    connect(model_, &SimModel::staleChanged, this, &SimControls::sync);
    sync();
}

QString SimControls::timeText() const { return time_->text(); }

void SimControls::sync() {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, model_->steps());
    slider_->setValue(model_->time());
    time_->setText(model_->isStale() ? tr("t = %1 (computing)").arg(model_->time())
                                     : tr("t = %1 / %2").arg(model_->time()).arg(model_->steps()));
    play_->setChecked(model_->isPlaying());
    play_->setIcon(style()->standardIcon(model_->isPlaying() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    play_->setText(model_->isPlaying() ? tr("Pause") : tr("Play"));
    const bool has = model_->steps() > 0;
    for (QAction* a : {play_, step_, back_, reset_}) a->setEnabled(has);
}

}  // namespace fd
