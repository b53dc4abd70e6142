#include "panels/parameterpanel.h"

#include "panels/expressionfield.h"

#include "formation/expression.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace fd {

ParameterPanel::ParameterPanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(6, 6, 6, 6);

    auto* general = new QFormLayout;
    name_ = new QLineEdit(this);
    name_->setToolTip(tr("A descriptive name stored in the scenario file."));
    general->addRow(tr("Name"), name_);
    outer->addLayout(general);
    connect(name_, &QLineEdit::editingFinished, this, [this] { doc_->setName(name_->text()); });

    // Leader velocity d_1(t) of (9): two expressions in t, previewed over the horizon.
    auto* vel = new QGroupBox(tr("Leader velocity d\u2081(t)"), this);
    auto* vf = new QFormLayout(vel);
    exprX_ = new ExpressionField("leader_velocity.x", vel);
    exprY_ = new ExpressionField("leader_velocity.y", vel);
    exprX_->lineEdit()->setToolTip(tr("d\u2081\u2081(t): x-component of the leader's velocity per step (m), "
                                      "an expression in t, e.g. 0.02 or 0.03*sin(0.05*t). Press Enter to apply."));
    exprY_->lineEdit()->setToolTip(tr("d\u2081\u2082(t): y-component of the leader's velocity per step (m). "
                                      "Press Enter to apply."));
    vf->addRow(tr("d\u2081\u2081(t) ="), exprX_);
    vf->addRow(tr("d\u2081\u2082(t) ="), exprY_);
    plot_ = new QCustomPlot(vel);
    plot_->setMinimumHeight(130);
    plot_->setToolTip(tr("Preview of d\u2081(t) for t = 0 \u2026 N\u22121 (blue: d\u2081\u2081, red: d\u2081\u2082) as the "
                         "scenario holds it; dashed: a valid text typed but not applied yet (Enter applies it)."));
    plot_->addGraph();
    plot_->addGraph();
    plot_->graph(0)->setPen(QPen(QColor(0x2f, 0x6f, 0xb5), 1.6));
    plot_->graph(0)->setName("d\u2081\u2081");
    plot_->graph(1)->setPen(QPen(QColor(0xd9, 0x48, 0x3b), 1.6));
    plot_->graph(1)->setName("d\u2081\u2082");
    // Graphs 2, 3: a valid text typed but not applied yet (dashed); the solid curves are always the scenario's.
    for (int k : {0, 1}) {
        QPen pen = plot_->graph(k)->pen();
        pen.setStyle(Qt::DashLine);
        pen.setWidthF(1.2);
        plot_->addGraph()->setPen(pen);
        plot_->graph(2 + k)->setName(plot_->graph(k)->name() + tr(" (typed, not applied)"));
    }
    plot_->xAxis->setLabel("t");
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    for (QCPAxis* a : {plot_->xAxis, plot_->yAxis}) {
        a->setTickLabelFont(small);
        a->setLabelFont(small);
    }
    plot_->axisRect()->setAutoMargins(QCP::msLeft | QCP::msBottom);
    plot_->axisRect()->setMargins(QMargins(0, 6, 8, 0));
    vf->addRow(plot_);
    auto* key = new QLabel(tr("<span style='color:#2f6fb5'>— d₁₁(t)</span>&nbsp;&nbsp;"
                              "<span style='color:#d9483b'>— d₁₂(t)</span>&nbsp;&nbsp;m/step"),
                           vel);
    key->setAlignment(Qt::AlignCenter);
    vf->addRow(key);
    outer->addWidget(vel);
    for (ExpressionField* f : {exprX_, exprY_}) {
        connect(f, &ExpressionField::previewChanged, this, &ParameterPanel::updatePreview);
        connect(f, &ExpressionField::committed, this,
                [this, f](const QString& t) { doc_->setExpression(f == exprX_ ? 0 : 1, t); });
    }

    auto* ctl = new QGroupBox(tr("Controller"), this);
    auto* cf = new QFormLayout(ctl);
    law_ = new QComboBox(ctl);
    law_->addItem(tr("Proposed K\u2032\u1d62\u2080, eq. (9)"));
    law_->addItem(tr("Existing K\u1d62\u2080, eq. (5)"));
    law_->setToolTip(tr("Followers' position law: the proposed law (9) with gain \u03ba, or the existing "
                        "consensus law (5) with gain k (Fig. 11)."));
    connect(law_, &QComboBox::activated, this, [this](int i) {
        doc_->setLaw(i == 0 ? formation::Law::Proposed : formation::Law::Existing);
    });
    cf->addRow(tr("Law"), law_);
    cf->addRow(tr("\u03ba"), addSpin(Param::Kappa, 0.0001, 10, 0.01, 4, {},
                                    tr("\u03ba: gain of the proposed law (9); (C2) needs \u03ba < \u03ba_max \u2264 1.")));
    cf->addRow(tr("k"), addSpin(Param::K, 0.0001, 10, 0.01, 4, {}, tr("k: gain of the existing law (5).")));
    cf->addRow(tr("v\u0304"), addSpin(Param::VBar, 0.001, 10, 0.01, 3, tr(" m"),
                                    tr("v\u0304: saturation bound of sat_v\u0304 in (6), the largest step length (m).")));
    cf->addRow(tr("s"), addSpin(Param::Step, 0.001, 5, 0.01, 3, tr(" m"),
                                tr("s: step of the quantizer q in (8), the resolution of u_i1 (m).")));
    outer->addWidget(ctl);

    auto* av = new QGroupBox(tr("Collision avoidance (10)\u2013(11)"), this);
    auto* af = new QFormLayout(av);
    avoidance_ = new QCheckBox(tr("Enabled"), av);
    avoidance_->setToolTip(tr("Adds the repulsion term (11) for followers within radius r of any robot."));
    connect(avoidance_, &QCheckBox::clicked, this, [this](bool on) { doc_->setAvoidance(on); });
    af->addRow(avoidance_);
    af->addRow(tr("\u03ba_\u03c6"), addSpin(Param::KappaPhi, 0.0001, 10, 0.005, 4, {},
                                            tr("\u03ba_\u03c6: gain of the avoidance potential in (10).")));
    af->addRow(tr("r"), addSpin(Param::Radius, 0.01, 100, 0.05, 3, tr(" m"),
                                tr("r: radius of the neighbourhood N\u2032_i(x) in (10) (m).")));
    outer->addWidget(av);

    auto* sim = new QGroupBox(tr("Simulation"), this);
    auto* sf = new QFormLayout(sim);
    steps_ = new QSpinBox(sim);
    steps_->setRange(1, formation::Limits::kMaxSteps);
    steps_->setSuffix(tr(" steps"));
    steps_->setKeyboardTracking(false);
    steps_->setToolTip(tr("Horizon N: the simulation runs t = 0 \u2026 N."));
    connect(steps_, &QSpinBox::valueChanged, this, [this](int v) { doc_->setParameter(Param::Steps, v); });
    sf->addRow(tr("Horizon N"), steps_);
    outer->addWidget(sim);
    outer->addStretch(1);

    connect(doc_, &Document::changed, this, &ParameterPanel::syncWithModel);
    syncWithModel();
}

QDoubleSpinBox* ParameterPanel::addSpin(Param p, double min, double max, double step, int decimals,
                                        const QString& suffix, const QString& tip) {
    auto* s = new QDoubleSpinBox(this);
    s->setRange(min, max);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    s->setKeyboardTracking(false);
    s->setToolTip(tip);
    s->setAccelerated(true);
    connect(s, &QDoubleSpinBox::valueChanged, this, [this, p](double v) { doc_->setParameter(p, v); });
    spins_.insert(p, s);
    return s;
}

void ParameterPanel::syncWithModel(Document::Changes what) {
    const auto& s = doc_->scenario();
    if (what & Document::Name) {
        if (name_->text().toStdString() != s.name) {
            name_->setText(QString::fromStdString(s.name));
            name_->setCursorPosition(0);
        }
    }
    if (what & Document::Parameters) {
        for (auto it = spins_.begin(); it != spins_.end(); ++it) {
            const QSignalBlocker block(it.value());
            it.value()->setValue(Document::parameter(s, it.key()));
        }
        const QSignalBlocker b1(steps_), b2(law_), b3(avoidance_);
        steps_->setValue(s.steps);
        law_->setCurrentIndex(s.controller.law == formation::Law::Proposed ? 0 : 1);
        avoidance_->setChecked(s.avoidance.enabled);
        spins_[Param::Kappa]->setEnabled(s.controller.law == formation::Law::Proposed);
        spins_[Param::K]->setEnabled(s.controller.law == formation::Law::Existing);
        spins_[Param::KappaPhi]->setEnabled(s.avoidance.enabled);
        spins_[Param::Radius]->setEnabled(s.avoidance.enabled);
        exprX_->setHorizon(s.steps);
        exprY_->setHorizon(s.steps);
    }
    if (what & Document::LeaderVelocity) {
        exprX_->setDocumentValue(QString::fromStdString(s.leaderVelocity.x));
        exprY_->setDocumentValue(QString::fromStdString(s.leaderVelocity.y));
    }
    if (what & (Document::LeaderVelocity | Document::Parameters)) updatePreview();
}

void ParameterPanel::updatePreview() {
    // Solid: the expressions the scenario holds. Dashed: a valid text typed into a field but not applied
    // (Enter applies it); an invalid text shows nothing but the scenario's curve.
    const auto& s = doc_->scenario();
    const int n = std::clamp(s.steps, 1, 20000);
    auto sample = [n](const formation::LeaderVelocity& v, QVector<double>* t, QVector<double>* a,
                      QVector<double>* b) {
        try {
            const std::vector<formation::Vec2> d = formation::sampleLeaderVelocity(v, n);
            for (int i = 0; i < n; ++i) {
                t->push_back(i);
                a->push_back(d[i].x);
                b->push_back(d[i].y);
            }
        } catch (const std::exception&) {
            t->clear(); a->clear(); b->clear();
        }
    };
    QVector<double> t, a, b;
    sample(s.leaderVelocity, &t, &a, &b);
    plot_->graph(0)->setData(t, a, true);
    plot_->graph(1)->setData(t, b, true);
    for (int axis : {0, 1}) {
        ExpressionField* f = expressionField(axis);
        const std::string held = axis == 0 ? s.leaderVelocity.x : s.leaderVelocity.y;
        QVector<double> tt, ta, tb;
        if (f->isValid() && f->text().toStdString() != held) {
            formation::LeaderVelocity typed = s.leaderVelocity;
            (axis == 0 ? typed.x : typed.y) = f->text().toStdString();
            sample(typed, &tt, &ta, &tb);
        }
        plot_->graph(2 + axis)->setData(tt, axis == 0 ? ta : tb, true);
    }
    plot_->rescaleAxes();
    QCPRange r = plot_->yAxis->range();
    if (r.size() < 1e-6) r = QCPRange(r.center() - 0.01, r.center() + 0.01);
    plot_->yAxis->setRange(r.lower - 0.1 * r.size(), r.upper + 0.1 * r.size());
    plot_->replot();
}

} // namespace fd
