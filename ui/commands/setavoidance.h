#pragma once
#include "commands/command.h"

namespace fd {

/// Switches collision avoidance (10)-(11) on or off.
class ToggleAvoidance : public Command {
public:
    ToggleAvoidance(Document* doc, bool enabled);
    void redo() override;
    void undo() override;

private:
    void apply(bool on);
    bool enabled_;
};

} // namespace fd
