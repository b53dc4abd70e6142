"""Long calls release the GIL: Python code in another thread runs while they compute."""

import threading
import time

import numpy  # imported here, so that no call below spends its time importing it
import pytest

import formation
from conftest import run_cli


@pytest.fixture(scope="module")
def big():
    _, text, _ = run_cli("generate", "--robots", "1000", "--seed", "5")
    sc = formation.Scenario.from_json(text)
    sc.steps = 600
    return sc


@pytest.mark.parametrize("call", ["simulate", "analyze", "estimate", "step"])
def test_other_threads_run_during_a_call(big, call):
    calls = {
        "simulate": lambda: formation.simulate(big, steps=4000),
        "analyze": lambda: formation.analyze(big),
        "estimate": lambda: formation.estimate(big, samples=2, threads=1),
    }
    if call == "step":
        sim = formation.Simulation(big)

        def steps():
            for _ in range(300):
                sim.step(sim.desired_velocity())

        calls["step"] = steps
    span = {}

    def worker():
        span["start"] = time.perf_counter()
        calls[call]()
        span["end"] = time.perf_counter()

    seen = []
    th = threading.Thread(target=worker)
    th.start()
    while th.is_alive():
        seen.append(time.perf_counter())
    th.join()
    start, end = span["start"], span["end"]
    assert end - start > 0.05, "the call is too short to tell"
    inside = [t for t in seen if start + 0.25 * (end - start) < t < end - 0.25 * (end - start)]
    # With the GIL held for the whole call, this thread would not run at all in its middle half.
    assert len(inside) > 100


def test_the_thread_count_changes_no_result(big):
    """threads=1 runs the streams one after the other, 0 overlaps them (n = 1000 >= 512): the same arrays."""
    one = formation.simulate(big, quantized=False, steps=150, threads=1)
    every = formation.simulate(big, quantized=False, steps=150)
    for key in ("x", "y", "theta", "u1", "u2", "u3"):
        assert numpy.array_equal(one[key], every[key], equal_nan=True), key
    a, b = formation.analyze(big, steps=150, threads=1), formation.analyze(big, steps=150)
    for key in ("performance_index", "min_distance", "final_formation_error", "saturated", "theorem1_bound"):
        assert a[key] == b[key], key
    with pytest.raises(ValueError, match="threads"):
        formation.simulate(big, threads=-1)
