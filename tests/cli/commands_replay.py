"""formation-cli commands: replaying the commands through model (1) from the start poses reproduces the
trajectory of `formation-cli simulate --csv` bit for bit (a re-implementation of (1) only, nothing of the
controller); the u columns are simulate's; CSV and JSON agree; each reading says what (1) does with its
input; bad input gives one line and exit 2, an unwritable output exit 1 and the old file kept.
    commands_replay.py CLI EXAMPLES_DIR OUTDIR"""

import csv
import glob
import json
import math
import os
import re
import struct
import subprocess
import sys

from cli_check import cli, examples, fail, failures, out  # noqa: E402


def run(*args):
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=300)


def bits(v):
    return struct.pack("<d", v)


def wrap(a):  # wrap(a) into (-pi, pi] as docs/paper-notes.md, (1)
    if -math.pi < a <= math.pi:
        return a
    r = math.fmod(a + math.pi, 2.0 * math.pi)
    if r <= 0.0:
        r += 2.0 * math.pi
    return r - math.pi


def step(x, y, th, u1, u2, u3):  # model (1): phi = theta + u2; g = u1 R(phi) [1 - u3, -u3]^T
    phi = th + u2
    c, s = math.cos(phi), math.sin(phi)
    a, b = 1.0 - u3, float(u3)
    return x + u1 * (a * c + b * s), y + u1 * (a * s - b * c), wrap(th + u2)


def check_reading(where, reading, u1, u2, u3, s, m):
    """The reading against (1): the turn u2 = j pi/m in degrees, then |u1| m straight (u3 = 0) or to the
    right of the heading (u3 = 1), the sign of u1 naming backwards / left."""
    parts = reading.split(", ")
    if u1 == 0 and u2 == 0:
        if reading != "stand":
            fail(f"{where}: {reading!r} for a zero input")
        return
    if u2 != 0:
        j = round(u2 / (math.pi / m))
        if j * (math.pi / m) != u2 or not 0 < j < m // 2 + 1:
            fail(f"{where}: u2 = {u2!r} is not j pi/{m}")
        want = f"rotate +{j * 180 / m:.8g}\u00b0"
        if parts.pop(0) != want:
            fail(f"{where}: {reading!r}: expected it to start with {want!r}")
    if u1 == 0:
        if parts:
            fail(f"{where}: {reading!r}: walks with u1 = 0")
        return
    dec = next((d for d in range(2, 9) if abs(s * 10**d - round(s * 10**d)) <= 1e-9 * s * 10**d), 9)
    kind = "straight" if u3 == 0 else "lateral"
    side = ("" if u1 > 0 else " (backwards)") if u3 == 0 else (" (to the right)" if u1 > 0 else " (to the left)")
    want = f"walk {kind} {u1:.{dec}f} m{side}"
    if parts != [want]:
        fail(f"{where}: {reading!r}: expected the walk {want!r}")
    # Where (1) moves a robot at the origin heading 0, relative to its heading after the turn by u2.
    x1, y1, _ = step(0.0, 0.0, 0.0, u1, u2, u3)
    towards = {"": 0.0, " (backwards)": math.pi, " (to the right)": -math.pi / 2, " (to the left)": math.pi / 2}[side]
    if abs(wrap(math.atan2(y1, x1) - u2 - towards)) > 1e-9:
        fail(f"{where}: {reading!r}, but (1) moves the robot towards {math.atan2(y1, x1) - u2!r} rad off its heading")


def scenarios():
    for path in sorted(glob.glob(os.path.join(examples, "*.json"))):
        yield os.path.basename(path), path
    base = json.load(open(os.path.join(examples, "fig07-proposed.json")))
    for m, s in ((8, 0.05), (2, 0.05), (6, 0.025), (4, 0.001)):
        sc = dict(base, version=2)
        sc["controller"] = dict(base["controller"], rotation_divisions=m, step=s)
        path = os.path.join(out, f"fig07-m{m}-s{s}.json")
        json.dump(sc, open(path, "w"))
        yield f"fig07 m={m} s={s}", path


rows_checked = 0
for k, (name, path) in enumerate(scenarios()):
    sc = json.load(open(path))
    ctl = sc["controller"]
    s, m = ctl["step"], ctl.get("rotation_divisions", 4)
    traj_path, c_path, j_path = (os.path.join(out, f"{k}-{x}") for x in ("traj.csv", "c.csv", "c.json"))
    ok = True
    for args in (["simulate", path, "--csv", traj_path], ["commands", path, "--csv", c_path, "--json", j_path]):
        p = run(*args)
        if p.returncode != 0:
            fail(f"{name}: {' '.join(args[:1])}: exit {p.returncode}: {p.stderr.strip()}")
            ok = False
    if not ok:
        continue
    traj = list(csv.reader(line for line in open(traj_path, newline="") if not line.startswith("#")))  # provenance
    cmds = list(csv.reader(open(c_path, newline="", encoding="utf-8")))
    doc = json.load(open(j_path, encoding="utf-8"))
    if cmds[0] != ["t", "robot", "u1", "u2", "u3", "reading"]:
        fail(f"{name}: CSV header {cmds[0]}")
    n, steps = len(sc["robots"]), sc["simulation"]["steps"] if "simulation" in sc else doc["steps"]
    if len(cmds) - 1 != n * doc["steps"] or doc["robots"] != n or len(doc["commands"]) != n * doc["steps"]:
        fail(f"{name}: {len(cmds) - 1} CSV rows, {len(doc['commands'])} JSON commands for n = {n}, N = {doc['steps']}")
    # The u columns are simulate's, as text.
    want_u = [r[:2] + r[5:8] for r in traj[1:] if r[5] != ""]
    if [r[:5] for r in cmds[1:]] != want_u:
        fail(f"{name}: t, robot, u1, u2, u3 differ from simulate --csv")
    for r, c in zip(cmds[1:], doc["commands"]):
        if [int(r[0]), int(r[1]), float(r[2]), float(r[3]), int(r[4]), r[5]] != [c["t"], c["robot"], c["u1"], c["u2"],
                                                                                c["u3"], c["reading"]]:
            fail(f"{name}: CSV row {r} differs from JSON {c}")
            break
    # The replay: the start poses of the file (headings wrapped, as (1) keeps them), then (1) per command.
    pose = [[float(rb["x"]), float(rb["y"]), wrap(float(rb["theta"]))] for rb in sc["robots"]]
    if [[p_["x"], p_["y"], p_["theta"]] for p_ in doc["start"]] != pose:
        fail(f"{name}: the JSON's start is not the file's start")
    states = {(0, i): tuple(pose[i]) for i in range(n)}
    seen = set()
    for r in cmds[1:]:
        t, i, u1, u2, u3 = int(r[0]), int(r[1]) - 1, float(r[2]), float(r[3]), int(r[4])
        states[(t + 1, i)] = step(*states[(t, i)], u1, u2, u3)
        if (r[2], r[3], r[4]) not in seen:
            seen.add((r[2], r[3], r[4]))
            check_reading(f"{name} t={t} robot {i + 1}", r[5], u1, u2, u3, s, m)
    bad = 0
    for r in traj[1:]:
        t, i = int(r[0]), int(r[1]) - 1
        got = states.get((t, i))
        want = (float(r[2]), float(r[3]), float(r[4]))
        if got is None or [bits(v) for v in got] != [bits(v) for v in want]:
            bad += 1
            if bad == 1:
                fail(f"{name}: replay differs from simulate --csv at t={t} robot {i + 1}: {got} vs {want}")
        rows_checked += 1
    print(f"{name}: {len(cmds) - 1} commands replayed, {len(seen)} distinct inputs")

# --steps, and - for standard output.
p = run("commands", os.path.join(examples, "fig07-proposed.json"), "--csv", "-", "--steps", "7")
if p.returncode != 0 or p.stdout.count("\n") != 1 + 7 * 5 or p.stderr:
    fail(f"--csv - --steps 7: exit {p.returncode}, {p.stdout.count(chr(10))} lines, stderr {p.stderr!r}")

# Bad input: one line, exit 2; an unwritable output: exit 1 and the previous file unchanged, nothing left behind.
fig07 = os.path.join(examples, "fig07-proposed.json")
keep = os.path.join(out, "keep.csv")
open(keep, "w").write("previous\n")
cases = [
    ([fig07], 2, "error: commands: needs --csv OUT or --json OUT"),
    ([], 2, "error: commands: missing scenario FILE"),
    ([fig07, "--csv"], 2, "error: commands: --csv needs a value"),
    ([fig07, "--csv", "a", "--bogus"], 2, "error: commands: unknown option '--bogus'"),
    ([fig07, "--csv", "-", "--json", "-"], 2, "error: commands: --csv and --json name the same output '-'"),
    ([fig07, "--csv", "x", "--steps", "0"], 2, "error: commands: --steps: must be in 1.."),
    ([os.path.join(out, "no-such.json"), "--csv", keep], 2, "no-such.json: "),
    ([fig07, "--csv", os.path.join(out, "no-dir", "c.csv")], 1, "c.csv: cannot open for writing"),
    ([fig07, "--csv", keep, "--json", os.path.join(out, "no-dir", "c.json")], 1, "c.json: cannot open for writing"),
]
bad_file = os.path.join(out, "bad.json")
open(bad_file, "w").write('{"format": "formation-designer-scenario", "version": 1, "robots": 3}')
cases.append(([bad_file, "--csv", keep], 2, "bad.json: "))
for args, rc, text in cases:
    p = run("commands", *args)
    lines = p.stderr.splitlines()
    if p.returncode != rc or len(lines) != 1 or text not in lines[0]:
        fail(f"commands {' '.join(args)}: exit {p.returncode}, stderr {p.stderr!r} (expected {rc}, {text!r})")
if open(keep).read() != "previous\n":
    fail("a failed run changed the previous output")
if glob.glob(os.path.join(out, "*.tmp*")):
    fail(f"temporary files left: {glob.glob(os.path.join(out, '*.tmp*'))}")

print(f"{rows_checked} trajectory rows replayed; commands failures: {len(failures)}")
sys.exit(1 if failures else 0)
