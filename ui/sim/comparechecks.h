#pragma once
// Both laws' figures side by side for "Compare laws", as plain rows the
// compare section of the Checks dock shows (tests read them directly): the
// measured performance index, final formation error and minimum distance,
// then every check of buildChecks() for each law. A check the theory does not
// cover for a law (ControlLaw::c2(), lemma1(), theorem1() in formation/laws.h)
// is "not applicable" with the law unit's reason, never a pass.

#include "sim/checks.h"

namespace fd {

struct CompareCell {
    CheckItem::State state = CheckItem::State::Unknown;
    QString text;
};

struct CompareRow {
    QString id;  ///< "performance_index", "final_formation_error", "min_distance", or "check_<CheckId>"
    QString title;
    QString tooltip;
    bool check = false;  ///< a check with a mark per law; false: a measured figure (no mark)
    CompareCell cells[2];  ///< [0] the main run's law, [1] the other law's run
};

/// The rows for the main result and the other law's (null: being computed).
QVector<CompareRow> buildComparison(const SimResult& main, const SimResult* other);

/// "check_3" for CheckId 3: the id of a check's row.
QString compareRowId(CheckId id);

}  // namespace fd
