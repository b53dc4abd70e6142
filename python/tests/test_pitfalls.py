"""The pitfalls of first use: arrays that are copies raise when written to, a time vector, eigenvalues
as complex numpy arrays, setters for d_1(t) and avoidance, Scenario(path) and keyword construction,
named and typed signatures with numpy-style docstrings, FileNotFoundError, progress callbacks."""

import inspect
import os
import pickle

import numpy as np
import pytest

import formation
from conftest import EXAMPLES, run_cli

FIG07 = os.path.join(os.path.dirname(EXAMPLES[0]), "fig07-proposed.json")


def test_simulation_state_is_a_read_only_copy():
    sim = formation.Simulation(FIG07)
    xs = []
    for _ in range(3):
        xs.append(sim.x)  # no .copy() needed
        sim.step(sim.desired_velocity())
    r = formation.simulate(FIG07)
    assert all(np.array_equal(xs[t], r["x"][t]) for t in range(3))
    for a in (sim.x, sim.y, sim.theta, sim.xi0, sim.xi1):
        with pytest.raises(ValueError, match="read-only"):
            a[0] = 1.0


def test_scenario_arrays_raise_when_written_to():
    sc = formation.load(FIG07)
    with pytest.raises(ValueError, match="read-only"):
        sc.robots[0, 0] = 99
    with pytest.raises(ValueError, match="read-only"):
        sc.formation[1, 1] = 99
    robots = sc.robots.copy()
    robots[0, 0] = 99
    sc.robots = robots  # the way to change them
    assert sc.robots[0, 0] == 99


def test_simulate_has_a_time_vector():
    r = formation.simulate(FIG07, steps=30)
    assert r["t"].dtype == np.int64 and np.array_equal(r["t"], np.arange(31)) and r.t is r["t"]
    assert r["x"].shape == (31, 5) and r["u1"].shape == (30, 5)


def test_eigenvalues_are_a_complex_array():
    a = formation.analyze(FIG07)
    eig = a["eigenvalues"]
    assert isinstance(eig, np.ndarray) and eig.dtype == np.complex128
    _, stdout, _ = run_cli("analyze", FIG07)
    import json

    want = json.loads(stdout)["eigenvalues"]
    assert [[z.real, z.imag] for z in eig] == want
    cli = formation.from_cli_json(stdout)
    cli.pop("provenance")  # how the CLI's output was made, not a figure
    assert a == cli and a == formation.analyze(FIG07)
    assert a != formation.analyze(FIG07, steps=30) or a["eigenvalues"].size == 0
    assert pickle.loads(pickle.dumps(a)) == a


def test_leader_velocity_and_avoidance_setters():
    sc = formation.load(FIG07)
    assert sc.leader_velocity == ("0.02", "0.03*sin(0.05*t)")
    sc.leader_velocity = ("0.01", "0")
    assert formation.Simulation(sc).desired_velocity()[0].tolist() == [0.01, 0.0]
    before = sc.to_json()
    with pytest.raises(ValueError, match=r"^leader_velocity\.y: .*0\.1/\(t-7\)"):
        sc.leader_velocity = ("0", "0.1/(t-7)")
    with pytest.raises(ValueError, match=r"^leader_velocity\.x: expected a string, got int$"):
        sc.leader_velocity = (1, "0")
    with pytest.raises(ValueError, match=r"^leader_velocity: expected a pair"):
        sc.leader_velocity = "0.01"
    assert sc.to_json() == before  # refused: unchanged
    assert sc.avoidance is False
    sc.avoidance = True
    assert sc.avoidance is True and '"enabled": true' in sc.to_json().replace("\n", " ").replace("  ", " ")
    with pytest.raises(ValueError, match=r"^collision_avoidance\.enabled: expected true or false, got int$"):
        sc.avoidance = 1
    sc.kappa_phi, sc.radius = 0.02, 0.4
    assert formation.Scenario.from_json(sc.to_json()) == sc


def test_scenario_from_path_and_keywords(tmp_path):
    assert formation.Scenario(FIG07) == formation.load(FIG07)
    import pathlib

    assert formation.Scenario(pathlib.Path(FIG07)) == formation.load(FIG07)
    sc = formation.Scenario(FIG07, kappa=0.1, steps=50, name="mine")
    assert (sc.kappa, sc.steps, sc.name) == (0.1, 50, "mine")
    three = formation.Scenario(robots=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], formation=[[0, 0], [1, 0], [0, 1]],
                               edges=[(1, 2), (1, 3)], law="existing", k=0.2, leader_velocity=("0", "0"))
    assert len(three.robots) == 3 and three.law == "existing" and three.edges == [(1, 2), (1, 3)]
    assert formation.simulate(three, steps=5)["x"].shape == (6, 3)
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'kapa'"):
        formation.Scenario(kapa=0.1)
    with pytest.raises(ValueError, match=r"^controller\.kappa: must be a finite number > 0, got -1$"):
        formation.Scenario(kappa=-1)
    assert formation.Scenario() == formation.Scenario()


def test_missing_file_is_file_not_found():
    rc, _, stderr = run_cli("analyze", "no/such.json", check=False)
    for call in (formation.load, formation.analyze, formation.simulate, formation.Scenario, formation.Simulation):
        with pytest.raises(FileNotFoundError) as e:
            call("no/such.json")
        assert isinstance(e.value, ValueError) and e.value.errno == 2  # still a ValueError, as before
        assert "error: " + str(e.value) == stderr.strip()


def test_signatures_are_named_and_typed():
    sig = inspect.signature(formation.estimate)
    assert list(sig.parameters) == ["scenario", "samples", "seed", "spread", "shard", "threads", "bound", "progress"]
    assert sig.parameters["samples"].annotation is int and sig.parameters["seed"].default == 1
    assert list(inspect.signature(formation.simulate).parameters) == ["scenario", "quantized", "steps", "progress", "threads"]
    assert list(inspect.signature(formation.Simulation).parameters) == ["scenario", "quantized"]
    assert list(inspect.signature(formation.Simulation.step).parameters) == ["self", "u"]
    assert list(inspect.signature(formation.Scenario).parameters) == ["path", "fields"]
    for f in (formation.load, formation.save, formation.simulate, formation.analyze, formation.estimate,
              formation.sweep, formation.from_cli_json, formation.Scenario.__init__, formation.Simulation.__init__,
              formation.Simulation.step, formation.Simulation.desired_velocity, formation.distributed.estimate,
              formation.distributed.sweep, formation.distributed.submit_estimate, formation.distributed.submit_sweep):
        doc = inspect.getdoc(f)
        assert doc and ("Parameters\n----------" in doc or "Returns\n-------" in doc), f.__qualname__
        assert inspect.signature(f) is not None
    assert "handle" not in str(inspect.signature(formation.analyze))


def test_progress_callbacks():
    calls = []
    r = formation.simulate(FIG07, progress=lambda done, total: calls.append((done, total)))
    assert calls and calls[-1] == (120, 120) and all(t == 120 for _, t in calls)
    assert [d for d, _ in calls] == sorted(d for d, _ in calls)
    assert r == formation.simulate(FIG07)  # the callback changes nothing
    calls.clear()
    e = formation.estimate(FIG07, 300, seed=5, threads=1, progress=lambda d, t: calls.append((d, t)))
    assert e == formation.estimate(FIG07, 300, seed=5, threads=1)
    assert calls and calls[-1][1] == 300 and 0 < calls[-1][0] <= 300
    calls.clear()
    p = formation.sweep(FIG07, {"kappa": [0.02, 0.05, 0.1]}, progress=lambda d, t: calls.append((d, t)))
    assert calls[-1] == (3, 3) and p == formation.sweep(FIG07, {"kappa": [0.02, 0.05, 0.1]})

    def stop(done, total):
        raise RuntimeError(f"stopped at {done}")

    with pytest.raises(RuntimeError, match="^stopped at"):  # the callback's exception stops the run
        formation.estimate(FIG07, 10**7, threads=1, progress=stop)
