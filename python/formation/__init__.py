"""Formation Designer from Python: scenarios, simulation and analysis of
leader-follower formations with discrete-valued inputs (Izumi & Xin, 2023).

See docs/python.md for the API. Every function that takes a scenario also
takes the path of a scenario file; bad input raises ValueError with the
one-line message of formation-cli (a missing file ScenarioFileNotFoundError,
a FileNotFoundError that is also a ValueError). The functions are plain
Python functions over the extension formation._formation, so they pickle by
reference (multiprocessing, concurrent.futures, dask).
"""

from . import _classes  # noqa: F401  (the Python-level constructors and methods of Scenario, Simulation)
from ._api import analyze, estimate, load, save, simulate, sweep
from ._formation import Scenario, ScenarioFileNotFoundError, Simulation
from ._results import Analysis, SimulationResult, from_cli_json
from ._version import __version__

from . import distributed  # noqa: E402  (after the names it uses)

__all__ = ["Analysis", "Scenario", "ScenarioFileNotFoundError", "Simulation", "SimulationResult", "__version__",
           "analyze", "distributed", "estimate", "from_cli_json", "load", "save", "simulate", "sweep"]
