"""formation.distributed on a real dask.distributed LocalCluster of two worker processes: the sweep and the
estimate, each merged from shards that ran on the workers, equal the one-machine calls exactly."""

import os

import pytest

import formation
import formation.distributed
from conftest import EXAMPLES

distributed = pytest.importorskip("distributed")

FIG07 = os.path.join(os.path.dirname(EXAMPLES[0]), "fig07-proposed.json")


@pytest.fixture(scope="module")
def client():
    # Worker processes inherit the environment: PYTHONPATH (set by ctest) finds the module there.
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None,
                                       scheduler_port=0, host="127.0.0.1")
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_workers_are_two_processes(client):
    pids = client.run(os.getpid)
    assert len(pids) == 2 and os.getpid() not in pids.values() and len(set(pids.values())) == 2


def test_estimate_equals_one_machine(client):
    want = formation.estimate(FIG07, samples=300, seed=7, threads=1)
    for shards in (None, 3, 1):
        assert formation.distributed.estimate(client, FIG07, samples=300, seed=7, shards=shards) == want
    sc = formation.load(FIG07)
    sc.kappa = 0.1
    assert formation.distributed.estimate(client, sc, 200, seed=3, shards=2, spread=0.5) == formation.estimate(
        sc, 200, seed=3, spread=0.5)


def test_sweep_equals_one_machine(client):
    grid = {"kappa": [0.02, 0.05, 0.1], "rotation_divisions": [4, 8]}
    want = formation.sweep(FIG07, grid, steps=60, max_settling=500)
    for shards in (None, 4, 1):
        assert formation.distributed.sweep(client, FIG07, grid, steps=60, max_settling=500, shards=shards) == want
    assert formation.distributed.sweep(client, FIG07, {"vbar": [0.1, 0.2]}, run=False) == formation.sweep(
        FIG07, {"vbar": [0.1, 0.2]}, run=False)


def test_errors(client):
    with pytest.raises(ValueError, match=r"^shards: expected an integer in 1\.\.1000000, got 0$"):
        formation.distributed.estimate(client, FIG07, 10, shards=0)
    with pytest.raises(ValueError, match=r"no-such\.json: "):
        formation.distributed.sweep(client, "no-such.json", {"kappa": [0.1]})
    with pytest.raises(ValueError, match=r"^grid: unknown parameter 'kapa'"):  # raised on a worker, re-raised here
        formation.distributed.sweep(client, FIG07, {"kapa": [0.1]})
    with pytest.raises(ValueError, match=r"^samples: must be in 1\.\.1000000000, got 0$"):
        formation.distributed.estimate(client, FIG07, 0)


def test_default_is_one_shard_per_worker_thread():
    # One worker process with two threads: two shards by default (one per thread), not one per worker.
    cluster = distributed.LocalCluster(n_workers=1, processes=True, threads_per_worker=2, dashboard_address=None,
                                       scheduler_port=0, host="127.0.0.1")
    try:
        with distributed.Client(cluster) as c:
            assert sum(c.nthreads().values()) == 2
            assert formation.distributed._shard_count(c, None) == 2
            seen = []
            real_submit = c.submit

            def counting_submit(f, *args, **kwargs):
                seen.append(getattr(f, "__name__", f))
                return real_submit(f, *args, **kwargs)

            c.submit = counting_submit
            got = formation.distributed.estimate(c, FIG07, samples=200, seed=4)
            assert seen == ["_estimate_shard"] * 2
            assert got == formation.estimate(FIG07, samples=200, seed=4, threads=1)
    finally:
        cluster.close()


def test_futures_next_to_the_blocking_calls(client):
    grid = {"kappa": [0.02, 0.05, 0.1]}
    f_sweep = formation.distributed.submit_sweep(client, FIG07, grid, steps=60)
    f_est = formation.distributed.submit_estimate(client, FIG07, samples=300, seed=7)
    assert isinstance(f_sweep, distributed.Future) and isinstance(f_est, distributed.Future)
    assert f_est.result(timeout=120) == formation.estimate(FIG07, samples=300, seed=7, threads=1)
    assert f_sweep.result(timeout=120) == formation.sweep(FIG07, grid, steps=60)
    assert formation.distributed.submit_estimate(client, FIG07, 100, shards=1).result(timeout=120) == \
        formation.estimate(FIG07, 100, threads=1)
    with pytest.raises(ValueError, match=r"^grid: unknown parameter 'kapa'"):
        formation.distributed.submit_sweep(client, FIG07, {"kapa": [0.1]}).result(timeout=120)
