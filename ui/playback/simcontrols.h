#pragma once
// The simulation toolbar: Reset (Home), Step back (Left), Step (Right),
// Play/Pause (Space), a time slider 0..N with the current t, and the speed in
// steps per second. Mirrors a SimModel.

#include "sim/simmodel.h"

#include <QToolBar>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace fd {

class SimControls : public QToolBar {
    Q_OBJECT
public:
    explicit SimControls(SimModel* model, QWidget* parent = nullptr);

    QAction* playAction() const { return play_; }
    QAction* stepAction() const { return step_; }
    QAction* stepBackAction() const { return back_; }
    QAction* resetAction() const { return reset_; }
    QSlider* slider() const { return slider_; }
    QString timeText() const;

private:
    void sync();

    SimModel* model_;
    QAction *play_, *step_, *back_, *reset_;
    QSlider* slider_;
    QLabel* time_;
    QDoubleSpinBox* speed_;
};

}  // namespace fd
