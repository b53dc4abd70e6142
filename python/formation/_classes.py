"""Scenario and Simulation of the extension with Python-level constructors and methods: named, typed
signatures for inspect.signature() and numpy-style docstrings, Scenario(path) and Scenario(**fields)
(docs/python.md). The classes stay the extension's own (pickled by reference as formation.Scenario,
formation.Simulation); only their __init__ and methods are replaced by Python functions that call the
extension's."""

import numpy as np

from ._formation import Scenario, Simulation

__all__ = ["Scenario", "Simulation"]

# The keywords of Scenario(**fields): robots first (they fix n), then formation and edges, then the rest
# in the caller's order.
_FIRST = ("robots", "formation", "edges")
_FIELDS = _FIRST + ("name", "law", "steps", "rotation_divisions", "leader_velocity", "avoidance",
                    "kappa", "k", "vbar", "step", "kappa_phi", "radius")

_scenario_init = Scenario.__init__
_simulation_init = Simulation.__init__
_step = Simulation.step
_desired_velocity = Simulation.desired_velocity
_to_json = Scenario.to_json


def _scenario___init__(self, path=None, /, **fields) -> None:
    """A scenario: the paper's Fig. 7 example, the file at `path`, or either with `fields` set.

    Parameters
    ----------
    path : str, bytes, os.PathLike or Scenario, optional
        A scenario file to read (or a Scenario to copy); default the paper's Fig. 7 example.
    **fields
        Any of robots, formation, edges, name, law, steps, rotation_divisions, leader_velocity,
        avoidance, kappa, k, vbar, step, kappa_phi, radius, set as by assignment (robots, formation
        and edges first), with the setters' checks.

    Raises
    ------
    TypeError
        An unknown keyword.
    ScenarioFileNotFoundError
        `path` does not exist (a FileNotFoundError and a ValueError).
    ValueError
        A bad file or field value.
    """
    unknown = [k for k in fields if k not in _FIELDS]
    if unknown:
        raise TypeError(f"Scenario() got an unexpected keyword argument {unknown[0]!r} "
                        f"(one of {', '.join(_FIELDS)})")
    if path is None:
        _scenario_init(self)
    else:
        _scenario_init(self, path)
    for key in [k for k in _FIRST if k in fields] + [k for k in fields if k not in _FIRST]:
        setattr(self, key, fields[key])


def _scenario_to_json(self) -> str:
    """The scenario file's JSON text (docs/scenario-format.md).

    Returns
    -------
    str
    """
    return _to_json(self)


def _simulation___init__(self, scenario, quantized: bool = True) -> None:
    """The closed loop of a scenario one step at a time, at t = 0.

    Parameters
    ----------
    scenario : Scenario or path
    quantized : bool, default True
        False steps the unquantized twin x*(t) (g = v, u1 = ||v||_2, u2 = u3 = 0).

    Notes
    -----
    x, y, theta, xi0 and xi1 are read-only copies of the state at the current t (later steps do not
    change them). A Simulation pickles and deep-copies with its whole state (t, the robots and the
    controller memory): a copy steps on bit for bit like the original.
    """
    _simulation_init(self, scenario, quantized)


def _simulation_desired_velocity(self) -> np.ndarray:
    """u-tilde(t) of the scenario's law, (9) or (5), with the avoidance term (11) when on.

    Returns
    -------
    numpy.ndarray
        (n, 2); row 0 is d_1(t).

    Raises
    ------
    ValueError
        t is past the horizon (d_1(t) is sampled for t < N).
    """
    return _desired_velocity(self)


def _simulation_step(self, u) -> np.ndarray:
    """Apply K_i1-K_i3 (6)-(8) and model (1) to u-tilde = u; t goes to t + 1.

    Parameters
    ----------
    u : array_like
        (n, 2), finite.

    Returns
    -------
    numpy.ndarray
        (n, 3): u1, u2, u3 of each robot.

    Raises
    ------
    ValueError
        A u of the wrong shape or not finite, or a state that would not be finite (the state is
        unchanged).
    """
    return _step(self, u)


def _from_state(self):
    """copy.copy / copy.deepcopy of a Simulation: through its pickled state, so the copy is whole."""
    other = Simulation.__new__(Simulation)
    other.__setstate__(self.__getstate__())
    return other


def _install():
    for cls, name, f in ((Scenario, "__init__", _scenario___init__), (Scenario, "to_json", _scenario_to_json),
                         (Simulation, "__init__", _simulation___init__),
                         (Simulation, "desired_velocity", _simulation_desired_velocity),
                         (Simulation, "step", _simulation_step)):
        f.__name__ = name
        f.__qualname__ = f"{cls.__name__}.{name}"
        f.__module__ = "formation"
        setattr(cls, name, f)
    Simulation.__copy__ = lambda self: _from_state(self)
    Simulation.__deepcopy__ = lambda self, memo: _from_state(self)
    for cls in (Scenario, Simulation):
        cls.__module__ = "formation"


_install()
