#include "sim/comparechecks.h"

#include "formation/laws.h"

namespace fd {

namespace {

using State = CheckItem::State;

const QString kComputing = QStringLiteral("being computed…");

/// Whether the law's unit says the check covers it (C2, Lemma 1, Theorem 1; the others always apply).
formation::Applicability applicability(CheckId id, const formation::ControlLaw& law) {
    switch (id) {
    case CheckId::C2: return law.c2();
    case CheckId::Lemma1: return law.lemma1();
    case CheckId::Theorem1:
    case CheckId::Theorem1Sharp: return law.theorem1();
    default: return {};
    }
}

/// The measured figures of one run, or why there are none.
CompareCell figure(const SimResult* r, double formation::RunFigures::*value, const QString& unit) {
    if (!r) return {State::Unknown, kComputing};
    if (!r->ok() || !r->hasReport)
        return {State::Unknown, r->error.isEmpty() ? QStringLiteral("not analysed") : r->error};
    if (!r->report.simulated) return {State::Unknown, QStringLiteral("no simulation: ") + r->simError};
    return {State::Unknown, formatNumber(r->report.run.*value) + unit};
}

CompareRow figureRow(QString id, QString title, QString tooltip, const SimResult& main, const SimResult* other,
                     double formation::RunFigures::*value, const QString& unit) {
    CompareRow row{std::move(id), std::move(title), std::move(tooltip), false, {}};
    row.cells[0] = figure(&main, value, unit);
    row.cells[1] = figure(other, value, unit);
    return row;
}

/// The checks of one run by id, with the law's applicability imposed.
QVector<CheckItem> lawChecks(const SimResult& r) {
    QVector<CheckItem> items = buildChecks(r);
    const formation::ControlLaw& law = formation::lawOf(r.scenario.controller);
    for (CheckItem& it : items) {
        const formation::Applicability a = applicability(it.id, law);
        if (a.applies) continue;
        it.state = State::NotApplicable;
        it.text = QStringLiteral("not applicable: ") + QString::fromUtf8(a.reason);
    }
    return items;
}

}  // namespace

QString compareRowId(CheckId id) { return QStringLiteral("check_%1").arg(static_cast<int>(id)); }

QVector<CompareRow> buildComparison(const SimResult& main, const SimResult* other) {
    QVector<CompareRow> rows;
    rows << figureRow("performance_index", QStringLiteral("Performance index E"),
                      QStringLiteral("E = sup_τ ‖x(τ) − x*(τ)‖∞, eq. (19): the measured quantization effect, "
                                     "x* the unquantized twin."),
                      main, other, &formation::RunFigures::performanceIndex, QStringLiteral(" m"))
         << figureRow("final_formation_error", QStringLiteral("Final formation error"),
                      QStringLiteral("max_i ‖x_i(N) − x_1(N) − r_i1‖∞ at the end of the run: how far the followers "
                                     "are from their places next to the moving leader."),
                      main, other, &formation::RunFigures::finalFormationError, QStringLiteral(" m"))
         << figureRow("min_distance", QStringLiteral("Min distance"),
                      QStringLiteral("min over t and i ≠ j of ‖x_i(t) − x_j(t)‖₂."), main, other,
                      &formation::RunFigures::minDistance, QStringLiteral(" m"));
    const QVector<CheckItem> mine = lawChecks(main);
    const QVector<CheckItem> theirs = other ? lawChecks(*other) : QVector<CheckItem>{};
    auto find = [](const QVector<CheckItem>& items, CheckId id) -> const CheckItem* {
        for (const CheckItem& it : items)
            if (it.id == id) return &it;
        return nullptr;
    };
    // The main run's checks in their order, then any the other run has that the main one has not.
    QVector<CheckId> ids;
    for (const CheckItem& it : mine) ids << it.id;
    for (const CheckItem& it : theirs)
        if (!ids.contains(it.id)) ids << it.id;
    for (CheckId id : ids) {
        const CheckItem* a = find(mine, id);
        const CheckItem* b = find(theirs, id);
        const CheckItem* any = a ? a : b;
        CompareRow row{compareRowId(id), any->title, any->tooltip, true, {}};
        row.cells[0] = a ? CompareCell{a->state, a->text} : CompareCell{State::NotApplicable, QStringLiteral("—")};
        if (!other)
            row.cells[1] = {State::Unknown, kComputing};
        else
            row.cells[1] = b ? CompareCell{b->state, b->text} : CompareCell{State::NotApplicable, QStringLiteral("—")};
        rows << row;
    }
    return rows;
}

}  // namespace fd
