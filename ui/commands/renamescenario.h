#pragma once
#include "commands/command.h"

#include <string>

namespace fd {

/// Changes the scenario's descriptive name.
class RenameScenario : public Command {
public:
    RenameScenario(Document* doc, std::string name);
    void redo() override;
    void undo() override;

private:
    std::string old_, new_;
};

}  // namespace fd
