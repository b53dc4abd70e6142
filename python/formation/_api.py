"""The public functions of the package: plain Python functions over the extension `_formation`, so that
they pickle by reference (multiprocessing, concurrent.futures, dask.distributed send them by name),
`inspect.signature()` sees their parameters, and they carry numpy-style docstrings. Each long call
can be stopped with Ctrl-C (KeyboardInterrupt within tens of milliseconds) and takes an optional
`progress(done, total)` callback, called on the calling thread (docs/python.md)."""

import os
from typing import Callable, Optional, Tuple, Union

from . import _formation
from ._formation import Scenario
from ._results import Analysis, SimulationResult, _analysis

__all__ = ["analyze", "estimate", "load", "save", "simulate", "sweep"]

PathLike = Union[str, bytes, "os.PathLike[str]"]
ScenarioLike = Union[Scenario, str, bytes, "os.PathLike[str]"]
Progress = Optional[Callable[[int, int], object]]


def _public(f):
    f.__module__ = "formation"  # pickled as formation.<name>, the same object
    return f


@_public
def load(path: PathLike) -> Scenario:
    """Read a scenario file.

    Parameters
    ----------
    path : str, bytes or os.PathLike
        The scenario file (docs/scenario-format.md).

    Returns
    -------
    Scenario

    Raises
    ------
    ScenarioFileNotFoundError
        The file does not exist (a FileNotFoundError, and a ValueError).
    ValueError
        The file is not a valid scenario: the line formation-cli prints after "error: ".
    """
    return _formation.load(path)


@_public
def save(scenario: Scenario, path: PathLike) -> None:
    """Write the scenario file, atomically (a temporary file renamed; a failed write leaves the old file).

    Parameters
    ----------
    scenario : Scenario
    path : str, bytes or os.PathLike

    Raises
    ------
    OSError
        The file cannot be written.
    """
    _formation.save(scenario, path)


@_public
def simulate(scenario: ScenarioLike, quantized: bool = True, steps: Optional[int] = None,
             progress: Progress = None, threads: int = 0) -> SimulationResult:
    """Run (1), (6)-(9) for t = 0..N.

    Parameters
    ----------
    scenario : Scenario or path
        A Scenario or the path of a scenario file.
    quantized : bool, default True
        False runs the unquantized twin x*(t) (as `formation-cli simulate --unquantized`).
    steps : int, optional
        Overrides the horizon N like `--steps`.
    progress : callable, optional
        Called as progress(t, N) while the run goes on (on this thread).
    threads : int, default 0
        At most this many threads (0: every core), as `--threads`: a run of 512 robots or more steps
        the system, its twin and the figures concurrently. The result does not depend on it.

    Returns
    -------
    SimulationResult
        A dict of numpy arrays: t (N+1,), x, y, theta (N+1, n) and u1, u2, u3 (N, n), the columns of
        `formation-cli simulate --csv` bit for bit; `.to_xarray()`, `.to_pandas()`.

    Raises
    ------
    ValueError
        An invalid scenario, or a state that stops being finite.
    KeyboardInterrupt
        Ctrl-C during the run.
    """
    arrays = _formation.simulate(scenario, quantized, steps, progress, threads)
    name = scenario.name if isinstance(scenario, Scenario) else ""
    return SimulationResult(arrays, quantized, name)


@_public
def analyze(scenario: ScenarioLike, steps: Optional[int] = None, threads: int = 0) -> Analysis:
    """The analysis of `formation-cli analyze`: (C1), (C2), Lemma 1, Lemma 2, Theorem 1, the run's figures.

    Parameters
    ----------
    scenario : Scenario or path
    steps : int, optional
        Overrides the horizon N like `--steps`.
    threads : int, default 0
        At most this many threads (0: every core), as `--threads`; the result does not depend on it.

    Returns
    -------
    Analysis
        The dict of `formation-cli analyze` (keys in docs/cli.md) with "eigenvalues" as a complex128
        numpy array.

    Raises
    ------
    ValueError
        An invalid scenario.
    KeyboardInterrupt
        Ctrl-C during the analysis.
    """
    return _analysis(_formation.analyze(scenario, steps, threads))


@_public
def estimate(scenario: ScenarioLike, samples: int, seed: int = 1, spread: float = 1.0,
             shard: Tuple[int, int] = (0, 1), threads: int = 0, bound: Optional[float] = None,
             progress: Progress = None) -> dict:
    """The estimate of E (19) from below (docs/estimate.md), as `formation-cli estimate`.

    Parameters
    ----------
    scenario : Scenario or path
    samples : int
        The budget of samples (random starts and local search), 1..10^9.
    seed : int, default 1
    spread : float, default 1.0
        R: follower offsets uniform in [-R, R]^2.
    shard : (int, int), default (0, 1)
        (i, k) runs the random phase of shard i (0-based) of k, as `--shard i+1/k`.
    threads : int, default 0
        0: every core.
    bound : float, optional
        Compared against instead of the Theorem 1 bound.
    progress : callable, optional
        Called as progress(samples evaluated, samples) while it runs (on this thread).

    Returns
    -------
    dict
        The dict of `formation-cli estimate`.

    Raises
    ------
    ValueError
        An invalid scenario or argument.
    KeyboardInterrupt
        Ctrl-C during the estimate.
    """
    return _formation.estimate(scenario, samples, seed, spread, shard, threads, bound, progress)


@_public
def sweep(scenario: ScenarioLike, grid: dict, run: bool = True, steps: Optional[int] = None, threads: int = 0,
          max_settling: Optional[int] = None, shard: Tuple[int, int] = (0, 1),
          progress: Progress = None) -> list:
    """The analysis at every point of a grid of scenario parameters, as `formation-cli sweep`.

    Parameters
    ----------
    scenario : Scenario or path
    grid : dict
        {parameter: [values], ...}, the keys of `formation-cli sweep --param`; the last varies fastest.
    run : bool, default True
        False skips the simulation (`--no-run`).
    steps : int, optional
        Overrides the horizon N.
    threads : int, default 0
        0: every core.
    max_settling : int, optional
        Only points with settling_steps <= max_settling compete for the best.
    shard : (int, int), default (0, 1)
        (i, k) runs the points with index % k == i (`--shard i+1/k`).
    progress : callable, optional
        Called as progress(points done, points) while it runs (on this thread).

    Returns
    -------
    list of Analysis
        The points: {"values": {...}, ...the keys of analyze...} or, where a point failed, its "error".

    Raises
    ------
    ValueError
        A bad grid or scenario.
    KeyboardInterrupt
        Ctrl-C during the sweep.
    """
    return [_analysis(p) for p in _formation.sweep(scenario, grid, run, steps, threads, max_settling, shard,
                                                   progress)]
