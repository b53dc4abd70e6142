"""Ctrl-C (SIGINT) during a long estimate, sweep, simulate or analyze raises KeyboardInterrupt within
0.5 s: each runs on a helper thread while the calling thread checks for signals every 20 ms and raises
the core's cancel flag (python/src/common.h, interruptible)."""

import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import EXAMPLES

FIG07 = os.path.join(os.path.dirname(EXAMPLES[0]), "fig07-proposed.json")

CHILD = r"""
import sys, time
import formation
fig07 = sys.argv[1]
started = False
def progress(done, total):
    global started
    if not started and done > 0:  # into the steps, samples or points (past the set-up)
        started = True
        print("running", flush=True)
calls = {
    "estimate": lambda: formation.estimate(fig07, 10**9, threads=1, progress=progress),
    "sweep": lambda: formation.sweep(fig07, {"kappa": [0.01 + 1e-5 * i for i in range(5000)]}, steps=20000,
                                     threads=1, progress=progress),
    "simulate": lambda: formation.simulate(formation.Scenario(fig07, steps=1000000, leader_velocity=("0.001", "0")),
                                           quantized=False, progress=progress),
}
try:
    calls[sys.argv[2]]()
    print("finished")
except KeyboardInterrupt:
    print("interrupted", repr(time.monotonic()), flush=True)
"""


@pytest.mark.parametrize("call", ["estimate", "sweep", "simulate"])
def test_ctrl_c_raises_keyboard_interrupt_within_half_a_second(call):
    p = subprocess.Popen([sys.executable, "-c", CHILD, FIG07, call], stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "running"
        time.sleep(0.1)  # well into the run
        sent = time.monotonic()
        os.kill(p.pid, signal.SIGINT)
        line = p.stdout.readline().split()
        p.wait(timeout=30)
    finally:
        p.kill()
    assert line and line[0] == "interrupted", line
    latency = float(line[1]) - sent  # time.monotonic is one clock for every process (CLOCK_MONOTONIC)
    print(f"{call}: KeyboardInterrupt {latency * 1000:.0f} ms after SIGINT")
    assert latency < 0.5
    assert p.returncode == 0
