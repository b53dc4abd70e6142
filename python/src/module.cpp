// The extension module formation._formation; python/formation/__init__.py
// re-exports it as the package formation (docs/python.md).

#include "bindings.h"
#include "common.h"

PYBIND11_MODULE(_formation, m) {
    m.doc() = "Formation Designer: scenarios, simulation and analysis of Izumi & Xin's formation control";
    formation::python::registerExceptions(m);
    formation::python::bindScenario(m);
    formation::python::bindRuns(m);
    formation::python::bindSweep(m);
    formation::python::bindSimulation(m);
}
