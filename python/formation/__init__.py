"""Formation Designer from Python: scenarios, simulation and analysis of
leader-follower formations with discrete-valued inputs (Izumi & Xin, 2023).

See docs/python.md for the API; every function that takes a scenario also
takes the path of a scenario file, and errors raise ValueError with the
one-line message of formation-cli.
"""

from . import distributed
from ._formation import Scenario, Simulation, analyze, estimate, load, save, simulate, sweep

__all__ = ["Scenario", "Simulation", "analyze", "distributed", "estimate", "load", "save", "simulate", "sweep"]
