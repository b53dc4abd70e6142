#pragma once
// The edge suggestions dock: formation::rankEdges off the UI thread (busy bar,
// Cancel; an edit supersedes a stale ranking), then the best few additions
// with their effect ("add 2 → 5: E ≤ 0.98 (−23 %)") and the removal that
// hurts least. Hovering or selecting an entry previews it on the canvas
// (previewChanged); Apply or a double click makes it one undo step.

#include "document.h"

#include "formation/suggest.h"

#include <QTimer>
#include <QWidget>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

class QLabel;
class QListWidget;
class QListWidgetItem;
class QProgressBar;
class QPushButton;

namespace fd {

class EdgeSuggestPanel : public QWidget {
    Q_OBJECT
public:
    /// How many additions (and removals) the list shows.
    static constexpr int kTop = 5;

    explicit EdgeSuggestPanel(Document* doc, QWidget* parent = nullptr);
    ~EdgeSuggestPanel() override;

    QListWidget* list() const { return list_; }
    QPushButton* applyButton() const { return apply_; }
    QPushButton* runButton() const { return run_; }
    QLabel* statusLabel() const { return status_; }
    bool isBusy() const { return busy_; }
    /// The ranking on screen (nullopt while computing or after an error).
    const std::optional<formation::EdgeRanking>& ranking() const { return ranking_; }

public slots:
    /// Ranks the current design (cancels a running ranking).
    void compute();
    void cancel();
    /// Applies the selected entry (one undo step).
    void applySelected();

signals:
    /// The entry to preview on the canvas (nullopt: none); `removal` for an edge to take away.
    void previewChanged(std::optional<formation::Edge> edge, bool removal, const QString& why);
    void rankingShown();

protected:
    void showEvent(QShowEvent* e) override;
    void hideEvent(QHideEvent* e) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void show(std::uint64_t generation, std::optional<formation::EdgeRanking> r, const QString& error);
    void setBusy(bool busy);
    void preview(QListWidgetItem* item);

    Document* doc_;
    QLabel* status_;
    QProgressBar* busyBar_;
    QPushButton* run_;
    QListWidget* list_;
    QPushButton* apply_;
    QTimer delay_;
    std::uint64_t generation_ = 0;
    std::shared_ptr<std::atomic<bool>> cancel_;
    std::optional<formation::EdgeRanking> ranking_;
    bool busy_ = false;
    bool stale_ = true;  ///< the design changed since the list was computed
};

}  // namespace fd
