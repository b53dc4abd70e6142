#pragma once
// The live checks of a result as plain items (id, pass/fail, one-line text,
// formula tooltip with the paper's equation numbers). The checks panel shows
// them; tests read them directly.

#include "sim/simresult.h"

#include <QString>
#include <QVector>

namespace fd {

enum class CheckId { Input, C1, C2, Lemma1, Lemma2, Theorem1, Saturation, Collisions };

struct CheckItem {
    enum class State { Pass, Fail, Unknown };
    CheckId id = CheckId::Input;
    State state = State::Unknown;
    QString title;    ///< e.g. "(C2) gain"
    QString text;     ///< one-line explanation with the numbers
    QString tooltip;  ///< the formula with its equation number
    QString details;  ///< optional multi-line details (eigenvalues, eps_i)
    QVector<int> robots;  ///< 0-based robots the item is about (e.g. unreachable followers)
};

/// Builds the items for a result (an "Input" item only, when it has none).
QVector<CheckItem> buildChecks(const SimResult& result);

/// Number formatting the checks and plots share (finite numbers only; "—" otherwise).
QString formatNumber(double v, int precision = 4);

} // namespace fd
