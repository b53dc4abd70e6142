#pragma once
// The commands a four-legged robot is given each step: the quantized inputs
// u_i(t) = (u_i1, u_i2, u_i3) of (8) of a run, with a plain reading of each
// under model (1) (docs/paper-notes.md, (1); docs/cli.md, `commands`).

#include "formation/robot_model.h"
#include "formation/scenario.h"
#include "formation/simulator.h"

#include <memory>
#include <ostream>
#include <string>

namespace formation {

/// The plain reading of input u under model (1) for the step s of q and m
/// rotation divisions: first the turn by u2 = j pi/m ("rotate +45°": theta
/// grows, counter-clockwise), then the walk of |u1| metres along the new
/// heading (u3 = 0: "walk straight 0.10 m", "walk straight -0.05 m
/// (backwards)") or across it (u3 = 1: "walk lateral 0.10 m (to the right)",
/// "walk lateral -0.10 m (to the left)"); "stand" when u1 = u2 = 0. The
/// metres have as many decimals as s needs (at least 2), the degrees are
/// j * 180 / m to 8 significant digits.
std::string commandReading(const Input& u, double step, int rotationDivisions);

/// Writes the commands of a run while it runs (quantized system only):
///  - CSV: `t,robot,u1,u2,u3,reading` for t = 0..N-1, robot 1-based, the
///    reading quoted;
///  - JSON: {"format": "formation-commands", "version": 1, "name", "robots",
///    "steps", "step", "rotation_divisions", "start": [{"robot", "x", "y",
///    "theta"}], "commands": [{"t", "robot", "u1", "u2", "u3", "reading"}]}.
/// Every number is the shortest text that reads back to the same double
/// (std::to_chars), the values `formation-cli simulate --csv` prints. Either
/// stream may be null. The streams are flushed after t = N; their state is
/// the caller's to check.
class CommandsWriter : public SimulationObserver {
public:
    CommandsWriter(const Scenario& scenario, std::ostream* csv, std::ostream* json);
    ~CommandsWriter() override;
    void onFrame(const Frame& frame) override;
    bool needsTwinNorms() const override { return false; }

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

/// Runs the scenario (steps: the horizon, -1 for the file's) without the
/// twin and writes its commands. Throws InputError / NumericalError as simulate().
void writeCommands(const Scenario& scenario, int steps, std::ostream* csv, std::ostream* json);

}  // namespace formation
