#include "sim/checks.h"

#include <QStringList>

#include <cmath>

namespace fd {

QString formatNumber(double v, int precision) {
    if (!std::isfinite(v)) return QStringLiteral("—");
    return QString::number(v, 'g', precision);
}

QString checkMark(CheckItem::State s) {
    using S = CheckItem::State;
    return s == S::Pass            ? QStringLiteral("✔")
           : s == S::Fail          ? QStringLiteral("✖")
           : s == S::NotApplicable ? QStringLiteral("–")
           : s == S::Figure        ? QStringLiteral("•")
                                   : QStringLiteral("…");
}

QString checkMarkColor(CheckItem::State s) {
    using S = CheckItem::State;
    return s == S::Pass     ? QStringLiteral("#1a9641")
           : s == S::Fail   ? QStringLiteral("#d7191c")
           : s == S::Figure ? QStringLiteral("#2f6fb5")
                            : QStringLiteral("#999999");
}

QString checkMarkHtml(CheckItem::State s) {
    return QStringLiteral("<span style='color:%1; font-size:large'>%2</span>").arg(checkMarkColor(s), checkMark(s));
}

namespace {

using State = CheckItem::State;
const QString kNoRun = QStringLiteral("no simulation: ");
const QString kBeingSimulated = QStringLiteral("being simulated…");

QString robotList(const std::vector<int>& robots) {
    QStringList names;
    for (int i : robots) names << QString::number(i + 1);
    return names.join(QStringLiteral(", "));
}

QString complexText(std::complex<double> l) {
    if (std::abs(l.imag()) < 1e-12) return formatNumber(l.real(), 5);
    return QStringLiteral("%1 %2 %3i")
        .arg(formatNumber(l.real(), 5), l.imag() < 0 ? "−" : "+", formatNumber(std::abs(l.imag()), 5));
}

CheckItem c1Item(const formation::Report& r) {
    CheckItem it{CheckId::C1, r.c1.holds ? State::Pass : State::Fail, QStringLiteral("(C1) graph"), {}, {}, {}, {}};
    if (r.c1.holds) {
        it.text = QStringLiteral("every follower is reachable from robot 1");
    } else {
        const bool one = r.c1.unreachable.size() == 1;
        it.text = QStringLiteral("robot%1 %2 cannot be reached from robot 1: add an edge to %3")
                      .arg(one ? "" : "s", robotList(r.c1.unreachable), one ? "it" : "them");
        for (int i : r.c1.unreachable) it.robots << i;
    }
    it.tooltip = QStringLiteral("(C1), Sect. 4.2: on the graph G there exists a directed path from the "
                                "leader (robot 1) to every other robot (edge j → i: robot i observes robot j).");
    return it;
}

CheckItem c2Item(const formation::Scenario& sc, const formation::Report& r) {
    const formation::C2Result& c = r.c2;
    const bool existing = sc.controller.law == formation::Law::Existing;
    CheckItem it{CheckId::C2,
                 State::Unknown,
                 existing ? QStringLiteral("(C2), law (9) only") : QStringLiteral("(C2) gain κ"),
                 {},
                 {},
                 {},
                 {}};
    const double kappa = sc.controller.kappa;
    if (!c.closedGroups.empty()) {
        it.state = State::Fail;
        std::vector<int> g = c.closedGroups.front();
        it.text = QStringLiteral("κ_max = 0: followers %1 form a closed group (no edge into it from outside), "
                                 "so D_f A_f has the eigenvalue 1 and ε = 0; add an edge from the leader's side")
                      .arg(robotList(g));
        for (int i : g) it.robots << i;
    } else if (!c.computed) {
        it.state = State::NotApplicable;
        it.text = QStringLiteral("not computed: ") + QString::fromStdString(c.note);
    } else if (c.kappaMax) {
        it.state = c.holds ? State::Pass : State::Fail;
        it.text = c.holds ? QStringLiteral("κ = %1 < κ_max = %2").arg(formatNumber(kappa), formatNumber(*c.kappaMax))
                          : QStringLiteral("κ = %1 ≥ κ_max = %2: lower κ below %2")
                                .arg(formatNumber(kappa), formatNumber(*c.kappaMax));
    } else {
        // (C2) is a condition of the proposed law (9); for the existing law (5)
        // only its fixed-formation analogue is shown, for information.
        it.state = State::NotApplicable;
        it.text = QStringLiteral("not applicable: (C2) is about the proposed law (9); analogue %1 (%2)")
                      .arg(QString::fromStdString(c.note), c.holds ? QStringLiteral("< 1") : QStringLiteral("≥ 1"));
    }
    QStringList lines;
    for (std::size_t k = 0; k < c.eigenvalues.size() && k < 12; ++k) {
        QString line = QStringLiteral("λ%1 = %2").arg(k + 1).arg(complexText(c.eigenvalues[k]));
        if (k < c.epsilon.size()) line += QStringLiteral(",  ε%1 = %2").arg(k + 1).arg(formatNumber(c.epsilon[k], 5));
        lines << line;
    }
    if (c.eigenvalues.size() > 12) lines << QStringLiteral("… %1 eigenvalues in all").arg(c.eigenvalues.size());
    it.details = lines.join('\n');
    it.tooltip = QStringLiteral("(C2), eq. (14): κ < κ_max = min{1, ε_1, …, ε_{n−1}},\n"
                                "eq. (15): ε_i = 2|1−λ_i|² (2(1−Re λ_i) − |1−λ_i|²) / (|1−λ_i|⁴ + 4 Im(λ_i)²),\n"
                                "λ_i the eigenvalues of D_f A_f.");
    if (existing)
        it.tooltip = QStringLiteral("The existing law (5) has the gain k and no κ: (C2) is a condition of the "
                                    "proposed law (9).\nIts analogue, ρ(I − k L_ff) < 1, is shown for "
                                    "information.\n\n") +
                     it.tooltip;
    if (!it.details.isEmpty()) it.tooltip += QStringLiteral("\n\n") + it.details;
    return it;
}

CheckItem settlingItem(const formation::Scenario& sc, const formation::Report& r) {
    CheckItem it{CheckId::Settling, State::Figure, QStringLiteral("Settling"), {}, {}, {}, {}};
    // The existing law (5) has no memory term: its error recursion is I − k L_ff, its gain k.
    const bool existing = sc.controller.law == formation::Law::Existing;
    const QString rho = existing ? QStringLiteral("ρ(I − k L_ff)") : QStringLiteral("ρ(M)");
    it.tooltip = existing ? QStringLiteral("The existing law (5): the unquantized twin's tracking error obeys "
                                           "ξ(t+1) = (I − k L_ff) ξ(t) + … (Remark 1). Worst case (certified): the "
                                           "first t after which ‖(I − k L_ff)^t‖∞ ≤ 0.01 for all later t,\nfrom any "
                                           "start; rate: ⌈ln 0.01 / ln ρ(I − k L_ff)⌉, the asymptotic speed only.\n"
                                           "A larger k settles faster and raises the Theorem 1 bound.")
                          : QStringLiteral("The unquantized twin's tracking error obeys eq. (12), ξ(t+1) = M ξ(t) + …\n"
                                           "Worst case (certified): the first t after which ‖M^t‖∞ ≤ 0.01 for all "
                                           "later t,\nfrom any start; rate: ⌈ln 0.01 / ln ρ(M)⌉, the asymptotic "
                                           "speed only. Transient: max_t ‖M^t‖∞.\n"
                                           "A larger κ settles faster and raises the Theorem 1 bound.");
    if (!r.rhoM) {
        it.state = State::NotApplicable;
        it.text = QStringLiteral("not computed: %1 needs the eigenvalues of (C2)").arg(rho);
    } else if (r.settlingSteps) {
        it.text = QStringLiteral("settles in %1 step%2 worst case (rate: %3; transient %4×; %5 = %6)")
                      .arg(*r.settlingSteps)
                      .arg(*r.settlingSteps == 1 ? "" : "s")
                      .arg(r.rateSteps ? QString::number(*r.rateSteps) : QStringLiteral("–"))
                      .arg(r.transientPeak ? formatNumber(*r.transientPeak) : QStringLiteral("–"))
                      .arg(rho, formatNumber(*r.rhoM));
    } else if (*r.rhoM < 1.0) {
        it.state = State::NotApplicable;
        it.text = QStringLiteral("worst case not certified: %1 (rate: %2 steps, %3 = %4)")
                      .arg(QString::fromStdString(r.settlingNote))
                      .arg(r.rateSteps ? QString::number(*r.rateSteps) : QStringLiteral("–"))
                      .arg(rho, formatNumber(*r.rhoM));
    } else {
        it.text = QStringLiteral("does not settle (%1 = %2 ≥ 1)").arg(rho, formatNumber(*r.rhoM));
    }
    return it;
}

QString horizonText(const formation::Report& r) {
    return QStringLiteral("d̄_1 = %1 over t = 0..%2").arg(formatNumber(r.d1Bar)).arg(r.d1Horizon - 1);
}

CheckItem lemma1Item(const SimResult& res) {
    const formation::Report& r = res.report;
    CheckItem it{CheckId::Lemma1, State::Unknown, QStringLiteral("Lemma 1 bound"), {}, {}, {}, {}};
    it.tooltip =
        QStringLiteral(
            "Lemma 1, certified (docs/analysis.md): for the unquantized system (the twin x*), under\n"
            "(C1), (C2), sat never acting and ‖d_1(t)‖ ≤ d̄_1 for all t ≥ 0, as t → ∞\n"
            "‖x*_i(t) − x*_1(t) − r_i1‖ ≤ d̄_1 Σ_{ℓ≥0} |h_i(ℓ) − h_i(ℓ−1)|, h_i(ℓ) = row_i(M^ℓ)[1; 0], M of eq. (12).\n"
            "The paper's (13), 2 d̄_1 ‖(I_{2(n−1)} − M)^{-1}‖, is shown beside it: it is not a bound\n"
            "when the impulse response h oscillates (docs/paper-notes.md).\n"
            "d̄_1 is the max over t = 0..%1 (10 N samples).")
            .arg(r.d1Horizon - 1);
    if (!res.complete) {
        it.text = QStringLiteral("being computed…");
        return it;
    }
    if (!r.lemma1Bound) {
        const QString note = QString::fromStdString(r.lemma1Note);
        it.state = note.startsWith(QStringLiteral("not finite")) ? State::Fail : State::NotApplicable;
        it.text = note;
        return it;
    }
    it.state = State::Pass;
    QString text = QStringLiteral("twin ‖x*_i − x*_1 − r_i1‖ → ≤ %1 (certified; the paper's (13): %2; %3)")
                       .arg(formatNumber(*r.lemma1Bound),
                            r.lemma1Paper ? formatNumber(*r.lemma1Paper) : QStringLiteral("—"), horizonText(r));
    if (!res.series.maxTwinFormationError.empty())
        text +=
            QStringLiteral("; twin at t = %1: %2, quantized: %3")
                .arg(r.steps)
                .arg(formatNumber(res.series.maxTwinFormationError.back()), formatNumber(r.run.finalFormationError));
    it.text = text;
    return it;
}

CheckItem lemma2Item(const SimResult& res) {
    const formation::Report& r = res.report;
    CheckItem it{CheckId::Lemma2, State::Unknown, QStringLiteral("Lemma 2 bound ē"), {}, {}, {}, {}};
    const int divisions = res.scenario.controller.rotationDivisions;
    it.tooltip = QStringLiteral("Lemma 2, eq. (20) for the rotation step π/m (docs/rotation-step.md):\n"
                                "‖e_i(t)‖ ≤ ē = sqrt((s/2)² + (1 − cos(π/(2m)))(4 v̄² + √2 s v̄)), "
                                "here m = %1: cos(π/%2),\n"
                                "e_i(t) = g(θ_i(t), u_i(t)) − v_i(t), the quantization error.")
                     .arg(divisions)
                     .arg(2 * divisions);
    const QString bound = QStringLiteral("ē = %1").arg(formatNumber(r.quantizationErrorBound));
    if (res.simulating) {
        it.text = bound + QStringLiteral("; the measured max is being computed…");
        return it;
    }
    if (!r.simulated) {
        it.text = bound + QStringLiteral(" (") + kNoRun + res.simError + QStringLiteral(")");
        return it;
    }
    const double m = res.series.maxQuantizationError;
    const bool ok = m <= r.quantizationErrorBound * (1.0 + 1e-12);
    it.state = ok ? State::Pass : State::Fail;
    it.text = QStringLiteral("measured max ‖e_i(t)‖ = %1 %2 %3").arg(formatNumber(m), ok ? "≤" : ">", bound);
    return it;
}

CheckItem theorem1Item(const SimResult& res) {
    const formation::Report& r = res.report;
    CheckItem it{CheckId::Theorem1, State::Fail, QStringLiteral("Theorem 1 bound"), {}, {}, {}, {}};
    it.tooltip = QStringLiteral("Theorem 1, eqs. (21)–(22): under (C1), (C2), sat never acting and the avoidance off,\n"
                                "E ≤ (1 + Σ_{ℓ≥0} ‖F*^{ℓ+1} − F*^ℓ‖) · ē,\n"
                                "E = sup_τ ‖x(τ) − x*(τ)‖ the performance index (19), x* the unquantized twin.");
    if (!res.complete) {
        it.state = State::Unknown;
        it.text = QStringLiteral("being computed…");
        return it;
    }
    const QString note = QString::fromStdString(r.theorem1Note);
    if (!r.theorem1Bound) {
        const QString reason = QString::fromStdString(r.theorem1.reason);
        if (reason.startsWith(QStringLiteral("not computed"))) {
            it.state = State::NotApplicable;
            it.text = reason;
        } else if (!note.isEmpty()) {  // a premise fails: the series need not converge
            it.state = State::NotApplicable;
            it.text = note + QStringLiteral("; the series: ") + reason;
        } else {
            it.text = QStringLiteral("not finite: ") + reason;
        }
        return it;
    }
    QString text = QStringLiteral("E ≤ %1 (Σ = %2, %3 terms)")
                       .arg(formatNumber(*r.theorem1Bound), formatNumber(r.theorem1.sum))
                       .arg(r.theorem1.terms);
    if (r.simulated)
        text += QStringLiteral("; measured sup ‖x − x*‖ = %1 at t = %2")
                    .arg(formatNumber(r.run.performanceIndex))
                    .arg(r.run.performanceIndexTime);
    if (!r.theorem1Guaranteed) {  // never green without its premises
        it.state = State::NotApplicable;
        it.text = note + QStringLiteral("; ") + text;
        return it;
    }
    it.state = r.run.performanceIndex <= *r.theorem1Bound ? State::Pass : State::Fail;
    it.text = text;
    return it;
}

/// The sharp Theorem 1 (docs/analysis.md): E <= (1 + S_B) e-bar_inf, with (21) beside it.
CheckItem theorem1SharpItem(const SimResult& res) {
    const formation::Report& r = res.report;
    CheckItem it{CheckId::Theorem1Sharp, State::Fail, QStringLiteral("Theorem 1, sharp"), {}, {}, {}, {}};
    it.tooltip = QStringLiteral("The sharp form of Theorem 1 (same premises):\n"
                                "E ≤ (1 + S_B) · ē∞, S_B = max_r Σ_{ℓ≥1} ‖row_r((G^ℓ − G^{ℓ−1}) B)‖₁, B = [I; 0],\n"
                                "ē∞ = sup ‖g − v‖∞ over the quantizer's errors (docs/analysis.md).");
    if (!res.complete) {
        it.state = State::Unknown;
        it.text = QStringLiteral("being computed…");
        return it;
    }
    if (!r.theorem1Sharp) {
        it.state = State::NotApplicable;
        it.text = QString::fromStdString(r.theorem1SharpSeries.reason);
        return it;
    }
    QString text = QStringLiteral("E ≤ %1 (sharp; (21): %2)")
                       .arg(formatNumber(*r.theorem1Sharp, 3),
                            r.theorem1Bound ? formatNumber(*r.theorem1Bound, 3) : QStringLiteral("—"));
    text += QStringLiteral(", ē∞ = %1").arg(formatNumber(r.quantizationErrorInf));
    if (r.simulated) text += QStringLiteral("; measured %1").arg(formatNumber(r.run.performanceIndex));
    if (!r.theorem1Guaranteed) {  // never green without its premises
        it.state = State::NotApplicable;
        it.text = QString::fromStdString(r.theorem1Note) + QStringLiteral("; ") + text;
        return it;
    }
    it.state = r.run.performanceIndex <= *r.theorem1Sharp ? State::Pass : State::Fail;
    it.text = text;
    return it;
}

CheckItem saturationItem(const SimResult& res) {
    const formation::Report& r = res.report;
    CheckItem it{CheckId::Saturation, State::Unknown, QStringLiteral("Saturation (Sect. 4)"), {}, {}, {}, {}};
    it.tooltip = QStringLiteral("Sect. 4 assumes sat_v̄ in eq. (6) never acts: every element of its input\n"
                                "stays within [−v̄, v̄] for all t (and that the avoidance (10)–(11) is off).");
    if (res.simulating) {
        it.text = kBeingSimulated;
        return it;
    }
    if (!r.simulated) {
        it.text = kNoRun + res.simError;
        return it;
    }
    it.state = r.run.saturated ? State::Fail : State::Pass;
    it.text = r.run.saturated
                  ? QStringLiteral("sat_v̄ acted first at t = %1 (v̄ = %2): the bounds assume it does not")
                        .arg(r.run.firstSaturationTime)
                        .arg(formatNumber(res.scenario.controller.vbar))
                  : QStringLiteral("sat_v̄ never acted (v̄ = %1)").arg(formatNumber(res.scenario.controller.vbar));
    if (res.scenario.avoidance.enabled)
        it.text += QStringLiteral("; avoidance (11) is on, the analysis assumes it off");
    return it;
}

CheckItem collisionItem(const SimResult& res) {
    const formation::Report& r = res.report;
    CheckItem it{CheckId::Collisions, State::Unknown, QStringLiteral("Collisions"), {}, {}, {}, {}};
    it.tooltip = QStringLiteral("min over t and i ≠ j of ‖x_i(t) − x_j(t)‖₂; a collision is a distance below\n"
                                "the body width w = %1 m. The avoidance of eqs. (10)–(11) acts within radius r.")
                     .arg(formatNumber(kRobotBodyWidth));
    if (res.simulating) {
        it.text = kBeingSimulated;
        return it;
    }
    if (!r.simulated) {
        it.text = kNoRun + res.simError;
        return it;
    }
    if (res.scenario.robotCount() < 2) {
        it.state = State::Pass;
        it.text = QStringLiteral("a single robot cannot collide");
        return it;
    }
    const double d = r.run.minDistance;
    const int a = r.run.minDistancePair[0] + 1, b = r.run.minDistancePair[1] + 1;
    const QString where = QStringLiteral("robots %1 and %2 at t = %3").arg(a).arg(b).arg(r.run.minDistanceTime);
    const double radius = res.scenario.avoidance.radius;
    if (res.series.collisionTimes.empty()) {
        it.state = State::Pass;
        it.text = QStringLiteral("min distance %1 m (%2) ≥ w = %3 m; r = %4 m")
                      .arg(formatNumber(d), where, formatNumber(kRobotBodyWidth), formatNumber(radius));
    } else {
        it.state = State::Fail;
        // One statement: the closest approach; the first contact (maybe another pair) is named as such.
        const int first = res.series.collisionTimes.front();
        it.text = QStringLiteral("collision: min distance %1 m < w = %2 m (%3)")
                      .arg(formatNumber(d), formatNumber(kRobotBodyWidth), where);
        if (first != r.run.minDistanceTime) it.text += QStringLiteral("; first contact at t = %1").arg(first);
        it.robots = {a - 1, b - 1};
    }
    return it;
}

}  // namespace

QVector<CheckItem> buildChecks(const SimResult& res) {
    QVector<CheckItem> items;
    if (!res.ok() || !res.hasReport) {
        items.push_back({CheckId::Input,
                         State::Fail,
                         QStringLiteral("Scenario"),
                         res.error.isEmpty() ? QStringLiteral("not analysed") : res.error,
                         QStringLiteral("The scenario must be valid before it can be analysed."),
                         {},
                         {}});
        return items;
    }
    const formation::Report& r = res.report;
    items << c1Item(r) << c2Item(res.scenario, r) << settlingItem(res.scenario, r) << lemma1Item(res) << lemma2Item(res)
          << theorem1Item(res) << theorem1SharpItem(res) << saturationItem(res) << collisionItem(res);
    if (!res.simError.isEmpty())
        items.push_front({CheckId::Input,
                          State::Fail,
                          QStringLiteral("Simulation"),
                          res.simError,
                          QStringLiteral("The simulation stopped: a state became non-finite or the input is bad."),
                          {},
                          {}});
    return items;
}

}  // namespace fd
