#pragma once
#include "commands/command.h"
#include "formation/scenario.h"

namespace fd {

/// Chooses the followers' law: proposed K'_i0 (9) or existing K_i0 (5).
class SetLaw : public Command {
public:
    SetLaw(Document* doc, formation::Law law);
    void redo() override;
    void undo() override;

private:
    formation::Law old_, new_;
};

}  // namespace fd
