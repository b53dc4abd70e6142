#pragma once
#include "commands/command.h"

#include <optional>

namespace fd {

/// Declares (or clears, nullopt) leader_velocity.bound, the d-bar_1 of Lemma 1
/// (docs/scenario-format.md). The document checks the samples first.
class SetVelocityBound : public Command {
public:
    SetVelocityBound(Document* doc, std::optional<double> bound);
    void redo() override;
    void undo() override;

private:
    void apply(std::optional<double> bound);
    std::optional<double> old_, new_;
};

}  // namespace fd
