#pragma once
// The live checks dock: (C1), (C2), Lemma 1, Lemma 2, Theorem 1, the
// saturation assumption and collisions, each green/red with a one-line
// explanation and a tooltip quoting the formula. It mirrors the model's
// latest result, and shows progress while a newer one is computed.

#include "sim/checks.h"
#include "sim/simmodel.h"

#include <QWidget>

class QAction;
class QLabel;
class QToolButton;
class QProgressBar;
class QVBoxLayout;

namespace fd {

class ChecksPanel : public QWidget {
    Q_OBJECT
public:
    explicit ChecksPanel(SimModel* model, QWidget* parent = nullptr);

    const QVector<CheckItem>& items() const { return items_; }
    /// State of one check (Unknown when it is not shown).
    CheckItem::State state(CheckId id) const;
    /// The one-line text of one check ("" when not shown).
    QString text(CheckId id) const;
    /// An action shown as a button in the (C1) row while (C1) fails (the repair; the panel does not own it).
    void setRepairAction(QAction* action);
    /// The (C1) row's repair button (nullptr when not shown).
    QToolButton* repairButton() const { return repairButton_; }

signals:
    /// Robots to mark on the canvas: the followers (C1) finds unreachable, 0-based.
    void highlightRobots(const QVector<int>& robots);

private:
    void showResult(const SimResultPtr& result);
    void showStatus();

    SimModel* model_;
    QVector<CheckItem> items_;
    QLabel* status_;
    QProgressBar* progress_;
    QWidget* rows_;
    QVBoxLayout* rowsLayout_;
    QAction* repair_ = nullptr;
    QToolButton* repairButton_ = nullptr;
};

}  // namespace fd
