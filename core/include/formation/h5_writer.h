#pragma once
// The HDF5 output of `formation-cli simulate --h5` (layout in docs/cli.md):
// x, y, theta as (N+1) x n arrays, u1, u2, u3 as N x n, the same for the
// unquantized twin in the group "twin", t = 0..N, the scenario and the run's
// figures as JSON string attributes; each dataset has "units" and
// "description" attributes, and those above 1 MiB are chunked and compressed.

#include "formation/simulator.h"

#include <memory>
#include <stdexcept>
#include <string>

namespace formation {

/// An output file could not be written; what() is one line starting with the file name.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Streams a run into a temporary file for `path` (an AtomicFile: unnamed
/// where the filesystem allows; rows buffered, about 1 MiB per array per
/// write); commit() adds the analysis and makes the file `path`. Until then (and if anything fails) `path` is untouched; the
/// destructor removes an uncommitted temporary file.
class H5Writer : public SimulationObserver {
public:
    /// Creates the temporary file and stores the scenario JSON (throws OutputError).
    H5Writer(std::string path, const std::string& scenarioJson);
    ~H5Writer() override;
    H5Writer(const H5Writer&) = delete;
    H5Writer& operator=(const H5Writer&) = delete;

    void onFrame(const Frame& frame) override;
    bool needsTwinNorms() const override { return true; }

    /// A UTF-8 string attribute of the file (e.g. "provenance"); throws OutputError.
    void addAttribute(const std::string& name, const std::string& text);

    /// After the last frame: stores `analysisJson`, closes and renames (throws OutputError).
    void commit(const std::string& analysisJson);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace formation
