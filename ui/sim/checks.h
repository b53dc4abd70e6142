#pragma once
// The live checks of a result as plain items (id, pass/fail, one-line text,
// formula tooltip with the paper's equation numbers). The checks panel shows
// them; tests read them directly.

#include "sim/simresult.h"

#include <QString>
#include <QVector>

namespace fd {

/// Settling is last so that the values of the others (compareRowId) stay; it is shown after (C2).
/// Theorem1Sharp (the sharp bound, docs/analysis.md) is shown right after Theorem1.
enum class CheckId { Input, C1, C2, Lemma1, Lemma2, Theorem1, Saturation, Collisions, Settling, Theorem1Sharp };

struct CheckItem {
    /// Pass: holds (green). Fail: fails (red). NotApplicable: the theory does
    /// not cover this case, or the figure was not computed; the text says why
    /// (grey). Unknown: not known yet (being computed, no simulation).
    /// Figure: a number to read, neither a pass nor a fail (blue dot).
    enum class State { Pass, Fail, NotApplicable, Unknown, Figure };
    CheckId id = CheckId::Input;
    State state = State::Unknown;
    QString title;  ///< e.g. "(C2) gain"
    QString text;  ///< one-line explanation with the numbers
    QString tooltip;  ///< the formula with its equation number
    QString details;  ///< optional multi-line details (eigenvalues, eps_i)
    QVector<int> robots;  ///< 0-based robots the item is about (e.g. unreachable followers)
};

/// Builds the items for a result (an "Input" item only, when it has none).
QVector<CheckItem> buildChecks(const SimResult& result);

/// The mark of a state, the same everywhere: ✔ green (holds), ✖ red (fails),
/// – grey (not applicable / not computed), … grey (not known yet), • blue (a figure).
QString checkMark(CheckItem::State state);
QString checkMarkColor(CheckItem::State state);  ///< "#rrggbb"
QString checkMarkHtml(CheckItem::State state);

/// Number formatting the checks and plots share (finite numbers only; "—" otherwise).
QString formatNumber(double v, int precision = 4);

}  // namespace fd
