#pragma once
#include "commands/command.h"

namespace fd {

/// Sets collision avoidance (10)-(11) on or off.
class SetAvoidance : public Command {
public:
    SetAvoidance(Document* doc, bool enabled);
    void redo() override;
    void undo() override;

private:
    void apply(bool on);
    bool old_;
    bool new_;
};

}  // namespace fd
