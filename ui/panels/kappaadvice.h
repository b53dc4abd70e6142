#pragma once
// The kappa advice under the kappa field of the parameter panel: a target
// ("settle within T steps" or "E <= X") and a line of advice from
// formation::adviseKappa (docs/analysis.md, "Suggestions"), computed off the
// UI thread and superseded by every edit, with Apply (one undo step).

#include "document.h"

#include "formation/suggest.h"

#include <QTimer>
#include <QWidget>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace fd {

class KappaAdvicePanel : public QWidget {
    Q_OBJECT
public:
    explicit KappaAdvicePanel(Document* doc, QWidget* parent = nullptr);
    ~KappaAdvicePanel() override;

    QComboBox* targetBox() const { return target_; }
    QSpinBox* stepsBox() const { return steps_; }
    QDoubleSpinBox* boundBox() const { return bound_; }
    QLabel* adviceLabel() const { return text_; }
    QPushButton* applyButton() const { return apply_; }
    /// The advice on screen (nullopt while computing, after an error, or before the first one).
    const std::optional<formation::KappaAdvice>& advice() const { return advice_; }
    bool isBusy() const { return busy_; }

signals:
    /// A new advice (or an error) is on screen.
    void adviceShown();

private:
    void schedule();
    void start();
    void show(std::uint64_t generation, const std::optional<formation::KappaAdvice>& a, const QString& error);
    formation::KappaTarget currentTarget() const;

    Document* doc_;
    QComboBox* target_;
    QSpinBox* steps_;
    QDoubleSpinBox* bound_;
    QLabel* text_;
    QPushButton* apply_;
    QTimer delay_;
    std::uint64_t generation_ = 0;
    std::shared_ptr<std::atomic<bool>> cancel_;
    std::optional<formation::KappaAdvice> advice_;
    bool busy_ = false;
};

}  // namespace fd
