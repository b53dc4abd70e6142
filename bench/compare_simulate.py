#!/usr/bin/env python3
"""`formation-cli simulate` beside the numpy baselines, in one run, interleaved.

    compare_simulate.py BUILD_DIR [--robots 10000] [--steps 1000] [--repeat 3]

Generates the scenario (`formation-cli generate --robots N --seed 42`), then
repeats: the whole CLI process (user + sys CPU, from wait4, and wall time; the
same with --threads 1 as the wall baseline), the CLI with
`--csv` to a file in /dev/shm (when it exists), numpy_simulate.py (quantized only) and
numpy_simulate.py --same-work. Prints the best rate of each and the ratios.
For n = 5 the CLI's process start dominates; use bench_simulation's
BM_CliVsStepper/n:5 for the simulation itself.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))


def cpu_of(cmd, stdout=subprocess.DEVNULL):
    """(CPU = user + sys, wall) seconds of the whole process."""
    start = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=stdout, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - start
    if status != 0:
        sys.exit(f"{cmd}: failed: {p.stderr.read().decode()}")
    return usage.ru_utime + usage.ru_stime, wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--robots", type=int, default=10000)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    cli = os.path.join(a.build, "app", "formation-cli")
    work = tempfile.mkdtemp(dir="/dev/shm" if os.path.isdir("/dev/shm") else None)
    scenario = os.path.join(work, "scenario.json")
    with open(scenario, "w") as f:
        subprocess.run([cli, "generate", "--robots", str(a.robots), "--seed", "42"], stdout=f, check=True)
    csv = os.path.join(work, "out.csv")
    work_done = a.robots * a.steps
    best = {}
    py = sys.executable
    for _ in range(a.repeat):
        runs = {
            "cli": [cli, "simulate", scenario, "--steps", str(a.steps)],
            "cli --csv": [cli, "simulate", scenario, "--steps", str(a.steps), "--csv", csv],
        }
        for name, cmd in runs.items():
            cpu, wall = cpu_of(cmd)
            best[name] = min(best.get(name, 1e99), cpu)
            best[name + " (wall)"] = min(best.get(name + " (wall)", 1e99), wall)
        # The same run on one thread (the streams not overlapped): the baseline of the wall figures.
        cpu, wall = cpu_of(runs["cli"] + ["--threads", "1"])
        best["cli --threads 1 (wall)"] = min(best.get("cli --threads 1 (wall)", 1e99), wall)
        for name, extra in (("numpy quantized only", []), ("numpy same work", ["--same-work"])):
            out = subprocess.run([py, os.path.join(here, "numpy_simulate.py"), scenario, "--steps", str(a.steps), *extra],
                                 capture_output=True, text=True, check=True).stdout
            best[name] = min(best.get(name, 1e99), json.loads(out)["cpu_s"])
    size = os.path.getsize(csv)
    os.remove(csv)
    print(f"n = {a.robots}, {a.steps} steps, best of {a.repeat} (CPU seconds, or wall where marked; "
          "robot-steps/s; the numpy loops run on one thread, their CPU is their wall):")
    for name, cpu in best.items():
        print(f"  {name:22s} {cpu:8.3f} s  {work_done / cpu:10.3g}/s")
    c = best["cli"]
    print(f"  cli vs numpy quantized only: {best['numpy quantized only'] / c:.2f}x")
    print(f"  cli vs numpy same work:      {best['numpy same work'] / c:.2f}x")
    w = best["cli (wall)"]
    print(f"  wall: cli vs numpy quantized only: {best['numpy quantized only'] / w:.2f}x, "
          f"vs numpy same work: {best['numpy same work'] / w:.2f}x, "
          f"vs cli --threads 1: {best['cli --threads 1 (wall)'] / w:.2f}x")
    print(f"  cli --csv / cli:             {best['cli --csv'] / c:.2f}x "
          f"(CSV {size / 1e6:.0f} MB, {size / 1e6 / max(best['cli --csv'] - c, 1e-9):.0f} MB per added CPU second)")
    shutil.rmtree(work)


if __name__ == "__main__":
    main()
