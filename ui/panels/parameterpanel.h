#pragma once
// The parameter dock: scenario name, leader velocity d_1(t) (two validated
// expression fields and a preview plot), the law and the numeric parameters
// (kappa, k, v-bar, s, kappa_phi, r: their ranges and tooltips come from
// formation/laws.h) and the horizon. Every edit pushes one
// undoable command; syncWithModel() mirrors the document.

#include "document.h"

#include <QMap>
#include <QWidget>

class QAbstractSpinBox;
class QCheckBox;
class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QLineEdit;
class QLabel;
class QSpinBox;

namespace fd {

class ExpressionField;
class KappaAdvicePanel;

class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(Document* doc, QWidget* parent = nullptr);
    ExpressionField* expressionField(int axis) const { return axis == 0 ? exprX_ : exprY_; }
    QDoubleSpinBox* spinBox(Param p) const { return spins_.value(p, nullptr); }
    QSpinBox* horizonBox() const { return steps_; }
    QSpinBox* rotationBox() const { return rotation_; }
    QComboBox* lawBox() const { return law_; }
    QCheckBox* avoidanceBox() const { return avoidance_; }
    QCustomPlot* previewPlot() const { return plot_; }
    /// leader_velocity.bound: empty = not declared (d-bar_1 from the samples).
    QLineEdit* velocityBoundField() const { return bound_; }
    KappaAdvicePanel* kappaAdvice() const { return advice_; }

public slots:
    void syncWithModel(fd::Document::Changes what = fd::Document::Everything);

private:
    QDoubleSpinBox* addSpin(Param p, const formation::ParameterSpec& spec);
    void updatePreview();
    Document* doc_;
    QLineEdit* name_;
    ExpressionField* exprX_;
    ExpressionField* exprY_;
    QLineEdit* bound_;
    QCustomPlot* plot_;
    QComboBox* law_;
    QCheckBox* avoidance_;
    QSpinBox* steps_;
    QSpinBox* rotation_;  ///< m of the rotation step pi/m (docs/rotation-step.md)
    QLabel* rotationNote_;  ///< why an odd m was not taken
    QMap<Param, QDoubleSpinBox*> spins_;
    KappaAdvicePanel* advice_ = nullptr;  ///< under the kappa field
};

}  // namespace fd
