#pragma once
#include "commands/command.h"
#include "document.h"

namespace fd {

/// Changes one controller / avoidance / horizon parameter.
class ChangeParameter : public Command {
public:
    ChangeParameter(Document* doc, Param param, double value);
    void redo() override;
    void undo() override;

private:
    Param param_;
    double old_, new_;
};

}  // namespace fd
