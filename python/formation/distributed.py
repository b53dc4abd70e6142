"""Sweeps and estimates of E on a Dask cluster (dask.distributed): each shard
runs as one task on a worker, and the shards are merged by the core's own
merge (`formation-cli sweep --merge`, `estimate --merge`), so the result
equals the one-machine call exactly. See docs/python.md.

The workers need the module on their path (PYTHONPATH=build/python or an
installed package). The scenario travels to them as the text of its file
(docs/scenario-format.md).
"""

import json

from . import _formation
from ._formation import Scenario, load

__all__ = ["estimate", "sweep"]


def _scenario_text(scenario):
    """The file text of a Scenario or of the scenario file at a path (read here, so that its errors and
    warnings are the caller's)."""
    return (scenario if isinstance(scenario, Scenario) else load(scenario)).to_json()


def _shard_count(client, shards):
    if shards is None:
        shards = max(1, len(client.scheduler_info().get("workers", {})))
    if isinstance(shards, bool) or not isinstance(shards, int) or not 1 <= shards <= 1000000:
        raise ValueError(f"shards: expected an integer in 1..1000000, got {shards!r}")
    return shards


def _estimate_shard(text, samples, seed, spread, shard, threads, bound):
    return _formation._estimate_json(Scenario.from_json(text), samples, seed, spread, shard, threads, bound)


def _sweep_shard(text, grid, run, steps, threads, max_settling, shard):
    return _formation._sweep_json(Scenario.from_json(text), grid, run, steps, threads, max_settling, shard)


def estimate(client, scenario, samples, seed=1, shards=None, spread=1.0, bound=None, threads=1):
    """formation.estimate(scenario, samples, seed, spread, bound=bound) computed as `shards` tasks on
    `client` (default: one per worker): the random phase of shard i runs on a worker as
    `formation-cli estimate --shard i+1/shards`; the merge and the local search run here with `threads`.
    Returns the same dict, equal (==) to the one-machine call."""
    k = _shard_count(client, shards)
    text = _scenario_text(scenario)
    futures = [client.submit(_estimate_shard, text, samples, seed, spread, (i, k), threads, bound, pure=False)
               for i in range(k)]
    texts = client.gather(futures)
    if k == 1:  # the whole estimate, local search included, ran on the worker
        return json.loads(texts[0])
    return _formation._merge_estimates(texts, threads)


def sweep(client, scenario, grid, run=True, steps=None, max_settling=None, shards=None, threads=1):
    """formation.sweep(scenario, grid, run, steps, max_settling=max_settling) computed as `shards` tasks
    on `client` (default: one per worker), shard i holding the points with index % shards == i, each
    task with `threads` threads. Returns the same list of points, equal (==) to the one-machine call."""
    k = _shard_count(client, shards)
    text = _scenario_text(scenario)
    grid = {key: list(values) if not isinstance(values, str) else values for key, values in dict(grid).items()}
    futures = [client.submit(_sweep_shard, text, grid, run, steps, threads, max_settling, (i, k), pure=False)
               for i in range(k)]
    texts = client.gather(futures)
    if k == 1:
        return json.loads(texts[0])["points"]
    return _formation._merge_sweep_shards(texts)
