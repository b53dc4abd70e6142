#pragma once
#include "commands/command.h"

#include <string>

namespace fd {

/// Changes one component of the leader velocity d_1(t) (axis 0: d_11, 1: d_12).
class ChangeExpression : public Command {
public:
    ChangeExpression(Document* doc, int axis, std::string text);
    void redo() override;
    void undo() override;

private:
    void apply(const std::string& text);
    int axis_;
    std::string old_, new_;
};

}  // namespace fd
