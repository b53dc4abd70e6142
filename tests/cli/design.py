#!/usr/bin/env python3
"""formation-cli sweep and suggest against formation-cli analyze.

Every sweep point equals `analyze` of the scenario file with that value
written in (every key, exactly); --threads does not change the output;
shards merge to the whole sweep; --csv has a row per point; bad arguments
exit 2 with one line. suggest: the (C1) repair makes (C1) hold, every
improve figure equals analyze of the file with that edge added, and the
kappa advice agrees with a sweep to the sweep's resolution.
    design.py CLI EXAMPLES_DIR OUTDIR
"""
import json
import os
import sys

from cli_check import cli, examples, fail, failures, out, run  # noqa: E402


def bare(text):
    """The output without its provenance member (the last one, docs/cli.md "Provenance"), as printed."""
    at = text.rfind(',\n "provenance": {')
    return text[:at] + "\n}\n" if at >= 0 else "(no provenance) " + text


def write(doc, name):
    path = os.path.join(out, name)
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def load(name):
    with open(os.path.join(examples, name)) as f:
        return json.load(f)


PATHS = {"kappa": ("controller", "kappa"), "k": ("controller", "k"), "vbar": ("controller", "vbar"),
         "step": ("controller", "step"), "rotation_divisions": ("controller", "rotation_divisions"),
         "kappa_phi": ("collision_avoidance", "kappa_phi"), "radius": ("collision_avoidance", "radius")}
CASES = [("fig07-proposed.json", "kappa", "0.01,0.2"), ("fig07-proposed.json", "vbar", "0.1,0.25"),
         ("fig07-proposed.json", "step", "0.02,0.1"), ("fig07-proposed.json", "rotation_divisions", "2,8"),
         ("fig11-existing.json", "k", "0.02,0.1"), ("fig13-avoidance.json", "kappa_phi", "0.005,0.02"),
         ("fig13-avoidance.json", "radius", "0.2,0.4")]

# 1. Every point == analyze of the file with the value written in, for every key.
for example, key, values in CASES:
    src = os.path.join(examples, example)
    p = run("sweep", src, "--param", key, "--values", values)
    if p.returncode:
        continue
    sweep = json.loads(p.stdout)
    if sweep["params"] != [key] or len(sweep["points"]) != len(values.split(",")):
        fail(f"{key}: params/points {sweep['params']} {len(sweep['points'])}")
    for point in sweep["points"]:
        doc = load(example)
        section, field = PATHS[key]
        doc.setdefault(section, {})[field] = point["values"][key]
        if key == "rotation_divisions":
            doc["version"] = 2  # m != 4 needs the version-2 format
        a = run("analyze", write(doc, f"point-{key}.json"))
        expect = json.loads(a.stdout)
        expect.pop("provenance", None)  # how the output was made, not a figure
        got = {k: v for k, v in point.items() if k != "values"}
        if got != expect:
            diff = [k for k in set(got) | set(expect) if got.get(k) != expect.get(k)]
            fail(f"{key}={point['values'][key]}: the point differs from analyze in {diff}")

fig07 = os.path.join(examples, "fig07-proposed.json")
# 2. Threads, 2-D grids, CSV, shards.
grid = ["--param", "kappa", "--from", "0.01", "--to", "0.3", "--count", "5", "--log", "--param", "step",
        "--values", "0.03,0.05"]
t1 = run("sweep", fig07, *grid, "--threads", "1").stdout
t2 = run("sweep", fig07, *grid, "--threads", "2", "--csv", os.path.join(out, "grid.csv")).stdout
if bare(t1) != bare(t2):
    fail("--threads 1 and 2 differ")
g = json.loads(t1)
if len(g["points"]) != 10 or g["points"][1]["values"] != {"kappa": 0.01, "step": 0.05}:
    fail(f"2-D grid order: {[p['values'] for p in g['points'][:2]]}")
if g["points"][0]["values"]["kappa"] != 0.01 or g["points"][-1]["values"]["kappa"] != 0.3:
    fail("the range's ends are not exact")
with open(os.path.join(out, "grid.csv")) as f:
    rows = f.read().splitlines()
if not rows or not rows[0].startswith('# {"tool":"formation-cli"'):
    fail(f"CSV: no provenance comment line first: {rows[:1]}")
rows = [r for r in rows if not r.startswith("#")]
if len(rows) != 11 or not rows[0].startswith("point,kappa,step,"):
    fail(f"CSV: {len(rows)} lines, header {rows[0] if rows else None}")
best = g["best"]
finite = [p for p in g["points"] if p["c1"] and p["c2"] and p["theorem1_bound"] is not None]
if best is None or best["theorem1_bound"] != min(p["theorem1_bound"] for p in finite):
    fail(f"best is not the smallest bound: {best}")
shards = []
for i in (1, 2, 3):
    shards.append(write(json.loads(run("sweep", fig07, *grid, "--shard", f"{i}/3").stdout), f"shard{i}.json"))
merged = run("sweep", "--merge", *reversed(shards)).stdout
if bare(merged) != bare(t1):
    fail("--merge of 3 shards differs from one run")
run("sweep", "--merge", *shards[:2], code=2)

# 3. Bad arguments: exit 2, one line, nothing written.
with open(os.path.join(out, "keep.csv"), "w") as f:
    f.write("previous\n")
for bad in (["--param", "gain", "--values", "1"], ["--param", "kappa", "--values", "0.1,-1"],
            ["--param", "kappa", "--from", "0", "--to", "1", "--count", "3", "--log"],
            ["--param", "rotation_divisions", "--values", "3"], ["--param", "kappa"],
            ["--param", "kappa", "--values", "0.1", "--from", "0.1"], ["--values", "0.1"],
            ["--param", "kappa", "--values", "x"], ["--param", "kappa", "--values", "1e999"],
            ["--param", "kappa", "--from", "0.1", "--to", "0.2", "--count", "0"]):
    p = run("sweep", fig07, *bad, "--csv", os.path.join(out, "keep.csv"), code=2)
    if p.stderr.count("\n") != 1 or not p.stderr.startswith("error: "):
        fail(f"{bad}: not one error line: {p.stderr!r}")
with open(os.path.join(out, "keep.csv")) as f:
    if f.read() != "previous\n":
        fail("a failed sweep touched the previous --csv file")

# 4. suggest: (C1) repair with two unreachable groups.
doc = load("fig07-proposed.json")
doc["edges"] = [[1, 2], [4, 3], [3, 4]]  # {3, 4} and {5} unreachable
broken = write(doc, "broken.json")
s = json.loads(run("suggest", broken).stdout)
if len(s["c1_repair"]) != 2:
    fail(f"c1_repair: {s['c1_repair']}")
doc["edges"] += s["c1_repair"]
if json.loads(run("analyze", write(doc, "repaired.json")).stdout)["c1"] is not True:
    fail("(C1) does not hold after the repair")

# 5. improve: each figure equals analyze with the edge added; the first lowers the bound by what it says.
s = json.loads(run("suggest", fig07, "--top", "3").stdout)
if not s["improve"]:
    fail("no improvement on fig07")
base = json.loads(run("analyze", fig07).stdout)
if s["theorem1_bound"] != base["theorem1_bound"]:
    fail("suggest's own theorem1_bound differs from analyze")
for e in s["improve"]:
    doc = load("fig07-proposed.json")
    doc["edges"].append(e["edge"])
    a = json.loads(run("analyze", write(doc, "improved.json")).stdout)
    for key in ("theorem1_bound", "kappa_max", "settling_steps"):
        if e[key] != a[key]:
            fail(f"improve {e['edge']}: {key} {e[key]} != analyze {a[key]}")
    if not e["theorem1_bound"] < base["theorem1_bound"]:
        fail(f"improve {e['edge']} does not lower the bound")

# 6. kappa advice agrees with a sweep to the sweep's resolution (worst-case settling, guaranteed points).
s = json.loads(run("suggest", fig07, "--max-settling", "80", "--top", "0").stdout)
k = s["kappa"]
if k is None or k["settling_steps"] > 80 or k["theorem1_guaranteed"] is not True:
    fail(f"advice: {k}")
else:
    sw = json.loads(run("sweep", fig07, "--param", "kappa", "--from", "0.01", "--to", "0.3", "--count", "59",
                        "--max-settling", "80").stdout)
    step = (0.3 - 0.01) / 58
    b = sw["best"]["values"]["kappa"]
    if not (k["best"] <= b <= k["best"] + step):
        fail(f"sweep best {b} is not within one grid step above the advice {k['best']}")
    doc = load("fig07-proposed.json")
    doc["controller"]["kappa"] = k["best"]
    a = json.loads(run("analyze", write(doc, "advised.json")).stdout)
    if a["theorem1_bound"] != k["theorem1_bound"] or a["settling_steps"] != k["settling_steps"]:
        fail("the advice's figures differ from analyze at its kappa")
# 7. Worst-case settling and guaranteed points: fig07 settles in 116 steps (rate 90) with a 3.92x transient;
# 20 steps are met only where sat acts from t = 0, and no guaranteed point settles within 60.
a = json.loads(run("analyze", fig07).stdout)
if (a["settling_steps"], a["rate_steps"], round(a["transient_peak"], 5)) != (116, 90, 3.92375):
    fail(f"fig07 settling: {a['settling_steps']}, {a['rate_steps']}, {a['transient_peak']}")
s = json.loads(run("suggest", fig07, "--max-settling", "20", "--top", "0").stdout)
if s["kappa"] is not None or "guaranteed" not in s.get("kappa_note", ""):
    fail(f"suggest --max-settling 20 advised {s['kappa']} ({s.get('kappa_note')})")
sw = json.loads(run("sweep", fig07, "--param", "kappa", "--from", "0.01", "--to", "0.3", "--count", "59",
                    "--max-settling", "60").stdout)
if sw["best"] is not None or "guaranteed" not in sw.get("best_note", ""):
    fail(f"sweep --max-settling 60 best: {sw['best']}")
if any("theorem1_guaranteed" not in p for p in sw["points"]):
    fail("a sweep point without theorem1_guaranteed")
s = json.loads(run("suggest", fig07, "--top", "2").stdout)
if any("theorem1_guaranteed" not in e for e in s["improve"] + s["remove"]):
    fail("a suggestion without theorem1_guaranteed")
s = json.loads(run("suggest", os.path.join(examples, "fig11-existing.json"), "--max-settling", "60").stdout)
if s["kappa"] is not None or "kappa_note" not in s:
    fail("the existing law got a kappa advice")
run("suggest", fig07, "--max-settling", "60", "--max-bound", "1.3", code=2)
run("suggest", fig07, "--max-bound", "-1", code=2)

print("ok" if not failures else f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
