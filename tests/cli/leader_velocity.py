#!/usr/bin/env python3
"""d-bar_1 through formation-cli analyze (docs/analysis.md, "d-bar_1"):
fig07's bounded velocity is bounded at N = 100 (no "still grows"), growing
expressions are caught, a late step is seen, and a declared
leader_velocity.bound is used, written back, and refused when a sample
exceeds it (one line naming the field).
    leader_velocity.py CLI EXAMPLES_DIR OUTDIR
"""
import json
import os
import sys

from cli_check import examples, fail, failures, out, run  # noqa: E402


def load(name):
    with open(os.path.join(examples, name)) as f:
        return json.load(f)


def write(doc, name):
    path = os.path.join(out, name)
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


fig07 = os.path.join(examples, "fig07-proposed.json")
p = run("analyze", fig07, "--steps", "100")
a = json.loads(p.stdout)
if "still grows" in p.stderr or "d1_warning" in a or "d1_caution" in a or a["lemma1_bound"] is None:
    fail(f"fig07 --steps 100: {p.stderr.strip()} {a.get('d1_warning')}")
if a["d1_bar_declared"] is not False or a["d1_bar_horizon"] != 20000:
    fail(f"fig07 d1: {a['d1_bar_declared']}, {a['d1_bar_horizon']}")

for x in ("0.01*t", "0.1*exp(-t) + 0.00005*t"):
    doc = load("fig07-proposed.json")
    doc["leader_velocity"] = {"x": x, "y": "0"}
    p = run("analyze", write(doc, "growing.json"), "--steps", "60")
    a = json.loads(p.stdout)
    if "still grows" not in a.get("d1_warning", "") or a["lemma1_bound"] is not None:
        fail(f"{x}: {a.get('d1_warning')}, lemma1_bound {a['lemma1_bound']}")

doc = load("fig07-proposed.json")
doc["leader_velocity"] = {"x": "0.02*(t<1200 ? 1 : 5)", "y": "0"}
a = json.loads(run("analyze", write(doc, "step.json"), "--steps", "60").stdout)
if a["d1_bar"] != 0.1:
    fail(f"a step at t = 1200: d1_bar {a['d1_bar']}, not 0.1")

doc = load("fig07-proposed.json")
doc["leader_velocity"]["bound"] = 0.035
a = json.loads(run("analyze", write(doc, "declared.json"), "--steps", "60").stdout)
if a["d1_bar"] != 0.035 or a["d1_bar_declared"] is not True:
    fail(f"declared bound: {a['d1_bar']}, {a['d1_bar_declared']}")
doc["leader_velocity"]["bound"] = 0.025
p = run("analyze", write(doc, "below.json"), code=2)
lines = p.stderr.strip().splitlines()
if len(lines) != 1 or "leader_velocity.bound" not in lines[0] or "exceeds the declared bound 0.025" not in lines[0]:
    fail(f"a sample above the declared bound: {p.stderr.strip()!r}")

print("ok" if not failures else f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
