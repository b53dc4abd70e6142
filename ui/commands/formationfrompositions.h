#pragma once
#include "commands/command.h"
#include "formation/types.h"

#include <vector>

namespace fd {

/// Sets the desired formation to the current layout: p_i = x_i - x_1.
class FormationFromPositions : public Command {
public:
    explicit FormationFromPositions(Document* doc);
    void redo() override;
    void undo() override;

private:
    std::vector<formation::Vec2> old_, new_;
};

}  // namespace fd
