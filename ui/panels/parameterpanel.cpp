#include "panels/parameterpanel.h"

#include "panels/expressionfield.h"
#include "panels/kappaadvice.h"

#include "formation/expression.h"
#include "formation/laws.h"
#include "formation/robot_model.h"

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

#include <algorithm>
#include <string_view>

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
    // The declared d-bar_1 of Lemma 1 (leader_velocity.bound, optional): every sample must respect it.
    bound_ = new QLineEdit(vel);
    bound_->setObjectName(QStringLiteral("velocityBound"));
    bound_->setPlaceholderText(tr("not declared: from the samples"));
    const QString boundTip = tr("Declared d\u0304\u2081 \u2265 \u2016d\u2081(t)\u2016\u221e for every t "
                                "(leader_velocity.bound). Lemma 1 uses it; every sample of d\u2081 must respect "
                                "it. Empty: d\u0304\u2081 is the max of the samples (docs/analysis.md). "
                                "Press Enter to apply.");
    bound_->setToolTip(boundTip);
    vf->addRow(tr("d\u0304\u2081 \u2264"), bound_);
    connect(bound_, &QLineEdit::returnPressed, this, [this, boundTip] {
        const QString t = bound_->text().trimmed();
        bool ok = true;
        const double v = t.toDouble(&ok);
        QString why;
        if (t.isEmpty())
            ok = doc_->setVelocityBound(std::nullopt, &why);
        else if (!ok)
            why = tr("leader_velocity.bound: not a number: %1").arg(t);
        else
            ok = doc_->setVelocityBound(v, &why);
        bound_->setToolTip(ok ? boundTip : why + QStringLiteral("\n\n") + boundTip);
        bound_->setStyleSheet(ok ? QString() : QStringLiteral("QLineEdit { background: #fbe3e1; }"));
        if (!ok)
            bound_->setProperty("refusal", why);
        else
            bound_->setProperty("refusal", QString());
    });
    plot_ = new QCustomPlot(vel);
    plot_->setMinimumHeight(130);
    plot_->setToolTip(
        tr("Preview of d\u2081(t) for t = 0 \u2026 N\u22121 (blue: d\u2081\u2081, red: d\u2081\u2082) as the "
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
    // The laws, their parameters and the shared ones come from the law units (formation/laws.h).
    law_ = new QComboBox(ctl);
    QString lawTips;
    for (const formation::ControlLaw* l : formation::allLaws()) {
        law_->addItem(QString::fromUtf8(l->title()), static_cast<int>(l->id()));
        law_->setItemData(law_->count() - 1, QString::fromUtf8(l->tooltip()), Qt::ToolTipRole);
        lawTips += QStringLiteral("\n\u2022 ") + QString::fromUtf8(l->title());
    }
    law_->setToolTip(tr("Followers' position law:") + lawTips);
    connect(law_, &QComboBox::activated, this,
            [this](int i) { doc_->setLaw(static_cast<formation::Law>(law_->itemData(i).toInt())); });
    cf->addRow(tr("Law"), law_);
    outer->addWidget(ctl);

    auto* av = new QGroupBox(tr("Collision avoidance (10)\u2013(11)"), this);
    auto* af = new QFormLayout(av);
    avoidance_ = new QCheckBox(tr("Enabled"), av);
    avoidance_->setToolTip(tr("Adds the repulsion term (11) for followers within radius r of any robot."));
    connect(avoidance_, &QCheckBox::clicked, this, [this](bool on) { doc_->setAvoidance(on); });
    af->addRow(avoidance_);
    outer->addWidget(av);

    for (const formation::ParameterSpec* spec : formation::allParameters()) {
        const std::optional<Param> p = Document::param(*spec);
        if (!p) continue;
        const bool avoidance = std::string_view(spec->path).starts_with("collision_avoidance.");
        (avoidance ? af : cf)->addRow(QString::fromUtf8(spec->symbol), addSpin(*p, *spec));
    }
    // The kappa advice sits right under kappa (formation/suggest.h).
    advice_ = new KappaAdvicePanel(doc_, ctl);
    int kappaRow = cf->rowCount();
    QFormLayout::ItemRole role{};
    if (spins_.contains(Param::Kappa)) cf->getWidgetPosition(spins_[Param::Kappa], &kappaRow, &role);
    cf->insertRow(kappaRow + 1, advice_);

    rotation_ = new QSpinBox(ctl);
    rotation_->setRange(2, formation::kMaxRotationDivisions);
    rotation_->setSingleStep(2);
    rotation_->setPrefix(tr("\u03c0/"));
    rotation_->setKeyboardTracking(false);
    rotation_->setToolTip(tr("Rotation step \u03c0/m of K_i3: u_i2 takes the values j\u03c0/m (j < m/2) and the robot "
                             "moves along 2m directions. m = 4 is the paper's (8); an even m from 2 to %1. "
                             "Lemma 2's \u0113 and so the Theorem 1 bound shrink with m.")
                              .arg(formation::kMaxRotationDivisions));
    rotationNote_ = new QLabel(ctl);
    rotationNote_->setObjectName("rotationNote");
    rotationNote_->setWordWrap(true);
    rotationNote_->setStyleSheet("color: #b3261e; font-size: 11px;");
    rotationNote_->hide();
    connect(rotation_, &QSpinBox::valueChanged, this, [this](int v) {
        doc_->setParameter(Param::RotationDivisions, v);
        // An odd m is refused by the document: show what the scenario holds, and say why.
        const int kept = doc_->scenario().controller.rotationDivisions;
        rotationNote_->setVisible(kept != v);
        if (kept != v)
            rotationNote_->setText(tr("m = %1 is odd: the rotation step π/m needs an even m (2, 4, …, %2); "
                                      "kept π/%3.")
                                       .arg(v)
                                       .arg(formation::kMaxRotationDivisions)
                                       .arg(kept));
        const QSignalBlocker block(rotation_);
        rotation_->setValue(kept);
    });
    cf->addRow(tr("Rotation step"), rotation_);
    cf->addRow(rotationNote_);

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

QDoubleSpinBox* ParameterPanel::addSpin(Param p, const formation::ParameterSpec& spec) {
    auto* s = new QDoubleSpinBox(this);
    s->setRange(spec.uiMin, spec.uiMax);
    s->setSingleStep(spec.uiStep);
    s->setDecimals(spec.decimals);
    s->setSuffix(QString::fromUtf8(spec.unit));
    s->setKeyboardTracking(false);
    s->setToolTip(QString::fromUtf8(spec.tooltip));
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
        const QSignalBlocker b1(steps_), b2(law_), b3(avoidance_), b4(rotation_);
        steps_->setValue(s.steps);
        rotation_->setValue(s.controller.rotationDivisions);
        law_->setCurrentIndex(law_->findData(static_cast<int>(s.controller.law)));
        avoidance_->setChecked(s.avoidance.enabled);
        // A law's own parameters are editable while it is in force; the avoidance ones while (11) is on.
        const auto own = formation::lawOf(s.controller).parameters();
        for (auto it = spins_.begin(); it != spins_.end(); ++it) {
            const formation::ParameterSpec* spec = Document::spec(it.key());
            bool enabled =
                std::string_view(spec->path).starts_with("collision_avoidance.") ? s.avoidance.enabled : true;
            bool lawSpecific = false;
            for (const formation::ControlLaw* l : formation::allLaws())
                for (const formation::ParameterSpec* q : l->parameters()) lawSpecific |= q == spec;
            if (lawSpecific) enabled = std::find(own.begin(), own.end(), spec) != own.end();
            it.value()->setEnabled(enabled);
        }
        exprX_->setHorizon(s.steps);
        exprY_->setHorizon(s.steps);
    }
    if (what & Document::LeaderVelocity) {
        exprX_->setDocumentValue(QString::fromStdString(s.leaderVelocity.x));
        exprY_->setDocumentValue(QString::fromStdString(s.leaderVelocity.y));
        if (!bound_->hasFocus() || bound_->property("refusal").toString().isEmpty())
            bound_->setText(s.leaderVelocity.bound
                                ? QString::number(*s.leaderVelocity.bound, 'g', QLocale::FloatingPointShortest)
                                : QString());
    }
    if (what & (Document::LeaderVelocity | Document::Parameters)) updatePreview();
}

void ParameterPanel::updatePreview() {
    // Solid: the expressions the scenario holds. Dashed: a valid text typed into a field but not applied
    // (Enter applies it); an invalid text shows nothing but the scenario's curve.
    const auto& s = doc_->scenario();
    const int n = std::clamp(s.steps, 1, 20000);
    auto sample = [n](const formation::LeaderVelocity& v, QVector<double>* t, QVector<double>* a, QVector<double>* b) {
        try {
            const std::vector<formation::Vec2> d = formation::sampleLeaderVelocity(v, n);
            for (int i = 0; i < n; ++i) {
                t->push_back(i);
                a->push_back(d[i].x);
                b->push_back(d[i].y);
            }
        } catch (const std::exception&) {
            t->clear();
            a->clear();
            b->clear();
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

}  // namespace fd
