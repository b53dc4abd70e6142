"""Sweeps and estimates of E on a Dask cluster (dask.distributed): each shard
runs as one task on a worker, and the shards are merged by the core's own
merge (`formation-cli sweep --merge`, `estimate --merge`), so the result
equals the one-machine call exactly. See docs/python.md.

`estimate` and `sweep` block until the result is in; `submit_estimate` and
`submit_sweep` return at once with a dask Future of the same result (the
merge then runs as one more task on the cluster).

The workers need the module on their path (PYTHONPATH=build/python or an
installed package). The scenario travels to them as the text of its file
(docs/scenario-format.md).
"""

import json
from typing import Optional

from . import _formation
from ._formation import Scenario
from ._results import _analysis

__all__ = ["estimate", "sweep", "submit_estimate", "submit_sweep"]


def _scenario_text(scenario):
    """The file text of a Scenario or of the scenario file at a path (read here, so that its errors and
    warnings are the caller's)."""
    return (scenario if isinstance(scenario, Scenario) else _formation.load(scenario)).to_json()


def _shard_count(client, shards):
    """shards, default one per worker thread the client sees (the sum of the workers' nthreads)."""
    if shards is None:
        shards = max(1, sum(client.nthreads().values()))
    if isinstance(shards, bool) or not isinstance(shards, int) or not 1 <= shards <= 1000000:
        raise ValueError(f"shards: expected an integer in 1..1000000, got {shards!r}")
    return shards


def _estimate_shard(text, samples, seed, spread, shard, threads, bound):
    return _formation._estimate_json(Scenario.from_json(text), samples, seed, spread, shard, threads, bound)


def _sweep_shard(text, grid, run, steps, threads, max_settling, shard):
    return _formation._sweep_json(Scenario.from_json(text), grid, run, steps, threads, max_settling, shard)


def _merge_estimate(texts, threads):
    if len(texts) == 1:  # the whole estimate, local search included, ran on the worker
        return json.loads(texts[0])
    return _formation._merge_estimates(texts, threads)


def _merge_sweep(texts):
    points = json.loads(texts[0])["points"] if len(texts) == 1 else _formation._merge_sweep_shards(texts)
    return [_analysis(p) for p in points]


def _estimate_futures(client, scenario, samples, seed, shards, spread, bound, threads):
    k = _shard_count(client, shards)
    text = _scenario_text(scenario)
    return [client.submit(_estimate_shard, text, samples, seed, spread, (i, k), threads, bound, pure=False)
            for i in range(k)]


def _sweep_futures(client, scenario, grid, run, steps, max_settling, shards, threads):
    k = _shard_count(client, shards)
    text = _scenario_text(scenario)
    grid = {key: list(values) if not isinstance(values, str) else values for key, values in dict(grid).items()}
    return [client.submit(_sweep_shard, text, grid, run, steps, threads, max_settling, (i, k), pure=False)
            for i in range(k)]


def estimate(client, scenario, samples: int, seed: int = 1, shards: Optional[int] = None, spread: float = 1.0,
             bound: Optional[float] = None, threads: int = 1) -> dict:
    """formation.estimate on a Dask cluster, blocking.

    Parameters
    ----------
    client : distributed.Client
    scenario : Scenario or path
        Read here; it travels to the workers as its file text.
    samples, seed, spread, bound
        As formation.estimate.
    shards : int, optional
        Number of tasks; default one per worker thread (the sum of client.nthreads()).
    threads : int, default 1
        Threads of each task, and of the merge's local search (here).

    Returns
    -------
    dict
        Equal (==) to formation.estimate(scenario, samples, seed, spread, bound=bound).
    """
    return _merge_estimate(client.gather(_estimate_futures(client, scenario, samples, seed, shards, spread, bound,
                                                           threads)), threads)


def submit_estimate(client, scenario, samples: int, seed: int = 1, shards: Optional[int] = None,
                    spread: float = 1.0, bound: Optional[float] = None, threads: int = 1):
    """estimate() without blocking: the shards and their merge as tasks on the cluster.

    Returns
    -------
    distributed.Future
        Its .result() equals estimate(client, scenario, ...) (the merge runs on a worker).
    """
    futures = _estimate_futures(client, scenario, samples, seed, shards, spread, bound, threads)
    return client.submit(_merge_estimate, futures, threads, pure=False)


def sweep(client, scenario, grid: dict, run: bool = True, steps: Optional[int] = None,
          max_settling: Optional[int] = None, shards: Optional[int] = None, threads: int = 1) -> list:
    """formation.sweep on a Dask cluster, blocking.

    Parameters
    ----------
    client : distributed.Client
    scenario : Scenario or path
    grid, run, steps, max_settling
        As formation.sweep.
    shards : int, optional
        Number of tasks, shard i holding the points with index % shards == i; default one per worker
        thread.
    threads : int, default 1
        Threads of each task.

    Returns
    -------
    list of Analysis
        Equal (==) to formation.sweep(scenario, grid, run, steps, max_settling=max_settling).
    """
    return _merge_sweep(client.gather(_sweep_futures(client, scenario, grid, run, steps, max_settling, shards,
                                                     threads)))


def submit_sweep(client, scenario, grid: dict, run: bool = True, steps: Optional[int] = None,
                 max_settling: Optional[int] = None, shards: Optional[int] = None, threads: int = 1):
    """sweep() without blocking.

    Returns
    -------
    distributed.Future
        Its .result() equals sweep(client, scenario, grid, ...).
    """
    futures = _sweep_futures(client, scenario, grid, run, steps, max_settling, shards, threads)
    return client.submit(_merge_sweep, futures, pure=False)
