"""Every public function pickles by reference, so the four idioms Python users parallelise with work:
multiprocessing.Pool().map, concurrent.futures.ProcessPoolExecutor().map (with a timeout: it used to
hang), and dask.distributed's client.map / client.submit on a LocalCluster of worker processes. A
Simulation pickles and deep-copies with its whole state: stepped on elsewhere it stays bit-identical."""

import concurrent.futures
import copy
import functools
import multiprocessing
import os
import pickle

import numpy as np
import pytest

import formation
from conftest import EXAMPLES

PUBLIC = ["analyze", "estimate", "load", "save", "simulate", "sweep", "from_cli_json"]


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


@pytest.mark.parametrize("name", PUBLIC)
def test_public_functions_pickle_by_reference(name):
    f = getattr(formation, name)
    assert pickle.loads(pickle.dumps(f)) is f
    for sub in ("estimate", "sweep", "submit_estimate", "submit_sweep"):
        g = getattr(formation.distributed, sub)
        assert pickle.loads(pickle.dumps(g)) is g
    for cls in (formation.Scenario, formation.Simulation, formation.ScenarioFileNotFoundError):
        assert pickle.loads(pickle.dumps(cls)) is cls


def test_multiprocessing_pool_map():
    want = [formation.analyze(f) for f in EXAMPLES]  # TBB's threads are up in this process before the fork
    with multiprocessing.Pool(2) as pool:
        got = pool.map(formation.analyze, EXAMPLES)
    print(f"Pool(2).map(formation.analyze, {len(EXAMPLES)} files): theorem1_bound",
          [g["theorem1_bound"] for g in got])
    assert got == want


@pytest.mark.parametrize("method", ["fork", "spawn"])
def test_process_pool_executor_map_with_timeout(method):
    want = [formation.analyze(f) for f in EXAMPLES]
    ctx = multiprocessing.get_context(method)
    for attempt in range(3):  # it used to hang now and then
        with concurrent.futures.ProcessPoolExecutor(max_workers=2, mp_context=ctx) as ex:
            got = list(ex.map(formation.analyze, EXAMPLES, timeout=120))
        assert got == want, attempt
    with concurrent.futures.ProcessPoolExecutor(max_workers=2, mp_context=ctx) as ex:
        runs = list(ex.map(formation.simulate, EXAMPLES[:2], timeout=120))
    assert runs == [formation.simulate(f) for f in EXAMPLES[:2]]
    # estimate on every core here first (TBB's worker threads are up when the workers fork), then in them
    want = formation.estimate(EXAMPLES[0], 500, seed=3)
    with concurrent.futures.ProcessPoolExecutor(max_workers=2, mp_context=ctx) as ex:
        got = list(ex.map(functools.partial(formation.estimate, samples=500, seed=3), EXAMPLES[:1] * 4, timeout=120))
    assert got == [want] * 4
    print(f"ProcessPoolExecutor(2, {method}).map(analyze/simulate/estimate): equal to the local calls")


try:
    import distributed
except ImportError:  # python3-distributed (scripts/setup.sh); only the Dask idioms need it
    distributed = None


@pytest.fixture(scope="module")
def client():
    if distributed is None:
        pytest.skip("dask.distributed is not installed")
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None,
                                       scheduler_port=0, host="127.0.0.1")
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_dask_client_map_and_submit(client):
    pids = client.run(os.getpid)
    assert len(set(pids.values())) == 2 and os.getpid() not in pids.values()
    got = client.gather(client.map(formation.analyze, EXAMPLES))
    assert got == [formation.analyze(f) for f in EXAMPLES]
    sc = formation.load(EXAMPLES[0])
    run = client.submit(formation.simulate, sc, quantized=False, steps=50).result(timeout=120)
    assert isinstance(run, formation.SimulationResult)
    assert run == formation.simulate(sc, quantized=False, steps=50)
    print(f"client.map(formation.analyze, {len(EXAMPLES)} files) on {len(pids)} worker processes: equal; "
          f"client.submit(formation.simulate, ...): x{run['x'].shape} equal")


def _step_on(sim, steps):
    """Steps a Simulation on with its own law; the states and inputs at each step."""
    states = []
    for _ in range(steps):
        inputs = sim.step(sim.desired_velocity())
        states.append((sim.t, bits(sim.x), bits(sim.y), bits(sim.theta), bits(sim.xi0), bits(sim.xi1),
                       bits(inputs)))
    return states


def _unpickle_and_step(data, steps):
    return _step_on(pickle.loads(data), steps)


@pytest.fixture(scope="module")
def elsewhere():
    """Another process, started afresh (spawn): nothing of this one's state but what the pickle carries."""
    with concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("spawn")) as ex:
        yield ex


@pytest.mark.parametrize("example", EXAMPLES, ids=os.path.basename)
@pytest.mark.parametrize("quantized", [True, False], ids=["quantized", "twin"])
def test_simulation_pickled_at_step_40_steps_on_identically(example, quantized, elsewhere):
    sc = formation.load(example)
    sim = formation.Simulation(sc, quantized)
    for _ in range(40):
        sim.step(sim.desired_velocity())
    data = pickle.dumps(sim)
    rest = sc.steps - 40
    copies = [pickle.loads(data), copy.deepcopy(sim), copy.copy(sim)]
    for c in copies:
        assert c.t == 40 and c.quantized == quantized
    there = elsewhere.submit(_unpickle_and_step, data, rest).result(timeout=120)
    want = _step_on(sim, rest)
    assert len(want) == rest and want[-1][0] == sc.steps
    for got in [there] + [_step_on(c, rest) for c in copies]:
        assert len(got) == len(want)
        for g, w in zip(got, want):
            assert g[0] == w[0] and all(np.array_equal(a, b) for a, b in zip(g[1:], w[1:]))
    # and the whole run equals simulate() bit for bit
    r = formation.simulate(sc, quantized=quantized)
    assert np.array_equal(bits(sim.x), bits(r["x"][-1])) and np.array_equal(bits(sim.theta), bits(r["theta"][-1]))


def test_simulation_pickle_keeps_the_controller_memory():
    sim = formation.Simulation(EXAMPLES[0])
    for _ in range(40):
        sim.step(sim.desired_velocity())
    assert np.any(sim.xi0 != 0) and np.any(sim.xi1 != 0)
    c = pickle.loads(pickle.dumps(sim))
    assert np.array_equal(bits(c.xi0), bits(sim.xi0)) and np.array_equal(bits(c.xi1), bits(sim.xi1))
    with pytest.raises(ValueError, match="not a pickled Simulation state"):
        formation.Simulation.__new__(formation.Simulation).__setstate__(("{}", True, 0))
