#pragma once
// The compare section of the Checks dock ("Compare laws"): for the main run's
// law and the other law, the measured performance index, final formation
// error and minimum distance, then each check with its mark and one-line text
// (rows of buildComparison(), sim/comparechecks.h). It mirrors the SimModel
// and the CompareModel; SimDocks shows it while Compare is on.

#include "sim/comparechecks.h"
#include "sim/comparemodel.h"
#include "sim/simmodel.h"

#include <QWidget>

class QLabel;
class QVBoxLayout;

namespace fd {

class ComparePanel : public QWidget {
    Q_OBJECT
public:
    ComparePanel(SimModel* model, CompareModel* compare, QWidget* parent = nullptr);

    const QVector<CompareRow>& rows() const { return rows_; }
    /// The row with this id (null when not shown).
    const CompareRow* row(const QString& id) const;

private:
    void rebuild();

    SimModel* model_;
    CompareModel* compare_;
    QVector<CompareRow> rows_;
    QLabel* heading_;
    QWidget* body_;
    QVBoxLayout* bodyLayout_;
};

}  // namespace fd
