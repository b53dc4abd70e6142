#!/usr/bin/env python3
"""What formation.simulate() costs beyond the simulation: the same run with and
without filling the numpy arrays, in one process, interleaved.

    PYTHONPATH=build/python python3 bench/python_arrays.py BUILD_DIR [--robots 10000] [--steps 1000] [--repeat 3]

Generates the scenario (`formation-cli generate --robots N --seed 42`), then
repeats formation._formation._simulate_only (simulate() with no observer: the baseline)
and formation.simulate (the arrays x, y, theta, u1, u2, u3) and prints the
best CPU time of each and their difference (process CPU time, so the time
other programs take on a shared machine is not counted).
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

import formation
from formation._formation import _simulate_only


def best(f, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        f()
        times.append(time.process_time() - t0)
    return min(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--robots", type=int, default=10000)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    cli = os.path.join(a.build, "app", "formation-cli")
    text = subprocess.run([cli, "generate", "--robots", str(a.robots), "--seed", "42"], check=True,
                          capture_output=True, text=True).stdout
    sc = formation.Scenario.from_json(text)
    sc.steps = a.steps
    base, full = [], []
    for _ in range(a.repeat):  # interleaved, so that drift of the machine hits both alike
        base.append(best(lambda: _simulate_only(sc), 1))
        full.append(best(lambda: formation.simulate(sc), 1))
    b, f = min(base), min(full)
    r = formation.simulate(sc)
    size = sum(v.nbytes for v in r.values()) / 2**20
    print(f"n = {a.robots}, {a.steps} steps, arrays {size:.0f} MiB")
    print(f"simulate() without arrays  {b:8.3f} s CPU (best of {a.repeat})")
    print(f"formation.simulate()       {f:8.3f} s CPU")
    print(f"arrays beyond the run      {f - b:8.3f} s ({(f - b) / b * 100:.1f} % of the run)")


if __name__ == "__main__":
    sys.exit(main())
