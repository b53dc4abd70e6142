#pragma once
// The trajectory CSV of `formation-cli simulate --csv` (docs/cli.md).

#include "formation/simulator.h"

#include <memory>
#include <ostream>

namespace formation {

/// Writes `t,robot,x,y,theta,u1,u2,u3` rows for t = 0..N (robot 1-based; the
/// u columns empty on the last row). With twin = true, writes the
/// unquantized twin (u1 = ||v||_2, u2 = u3 = 0, theta held at its start).
/// Every number is the shortest text that reads back to the same double
/// (std::to_chars). The rows are formatted and written on a second thread
/// while the simulation goes on; everything is in `out` (flushed) when the
/// frame t = N has been handled. Errors of that thread (out of memory) are
/// rethrown from onFrame().
class CsvWriter : public SimulationObserver {
public:
    CsvWriter(std::ostream& out, bool twin);
    ~CsvWriter() override;
    void onFrame(const Frame& frame) override;
    bool needsTwinNorms() const override { return twin_; }

    struct Impl;

private:
    bool twin_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace formation
