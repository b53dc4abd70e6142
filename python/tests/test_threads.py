"""Long calls release the GIL: Python code in another thread runs while they compute."""

import threading
import time

import numpy  # noqa: F401  (imported here, so that no call below spends its time importing it)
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
