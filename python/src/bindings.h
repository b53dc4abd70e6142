#pragma once
// The parts of the module, each binding one area (python/src/*_bindings.cpp).

#include <pybind11/pybind11.h>

namespace formation::python {

void bindScenario(pybind11::module_& m);  ///< Scenario, load, save
void bindRuns(pybind11::module_& m);  ///< simulate, analyze, estimate
void bindSweep(pybind11::module_& m);  ///< sweep
void bindSimulation(pybind11::module_& m);  ///< the step-wise Simulation

}  // namespace formation::python
