"""`formation-cli simulate --h5`: read back with h5py and compared with the
CSV of the same run, value for value and bit for bit (docs/cli.md); the
dataset t, the units and descriptions of every dataset, and datasets above
1 MiB chunked and compressed (the others contiguous).

    h5_roundtrip.py CLI SCENARIO.json OUTDIR
"""
import hashlib
import json
import os
import subprocess
import sys

import h5py
import numpy as np

cli, scenario, outdir = sys.argv[1:4]
os.makedirs(outdir, exist_ok=True)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def run(*args, expect=0):
    p = subprocess.run([cli, *args], capture_output=True, text=True)
    check(p.returncode == expect, f"{args}: exit {p.returncode}, expected {expect}; stderr {p.stderr!r}")
    return p


def read_csv(path):
    """Columns x, y, theta, u1, u2, u3 as (t, robot) arrays; Python's float()
    rounds correctly, so the shortest texts read back to the same doubles."""
    with open(path) as f:
        comment = f.readline()
        check(comment.startswith("# ") and json.loads(comment[2:])["tool"] == "formation-cli",
              f"{path}: no provenance comment line first: {comment!r}")
        header = f.readline().strip()
        check(header == "t,robot,x,y,theta,u1,u2,u3", f"{path}: header {header!r}")
        rows = [line.rstrip("\n").split(",") for line in f]
    steps = int(rows[-1][0])
    n = int(rows[-1][1])
    check(len(rows) == (steps + 1) * n, f"{path}: {len(rows)} rows")
    cols = {}
    for k, name in enumerate(["x", "y", "theta"]):
        cols[name] = np.array([float(r[2 + k]) for r in rows]).reshape(steps + 1, n)
    inputs = rows[: steps * n]
    for k, name in enumerate(["u1", "u2"]):
        cols[name] = np.array([float(r[5 + k]) for r in inputs]).reshape(steps, n)
    cols["u3"] = np.array([int(r[7]) for r in inputs], dtype=np.int8).reshape(steps, n)
    return steps, n, cols


def same_bits(a, b):
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()  # -0.0 too


def compare(group, cols, steps, n, where):
    for name in ["x", "y", "theta", "u1", "u2", "u3"]:
        d = group[name]
        rows = steps + 1 if name in ("x", "y", "theta") else steps
        check(d.shape == (rows, n), f"{where}/{name}: shape {d.shape}, expected {(rows, n)}")
        want = np.int8 if name == "u3" else np.float64
        check(d.dtype == want, f"{where}/{name}: dtype {d.dtype}")
        check(same_bits(d[()], cols[name]), f"{where}/{name}: differs from the CSV")


UNITS = {"x": "m", "y": "m", "theta": "rad", "u1": "m", "u2": "rad", "u3": "1"}


def text(attr):
    return attr.decode() if isinstance(attr, bytes) else attr


def check_layout(f, steps, n, where):
    """t, units, descriptions, chunking and compression of one file."""
    t = f["t"]
    check(t.dtype == np.int64 and t.shape == (steps + 1,), f"{where}: t is {t.dtype} {t.shape}")
    check(np.array_equal(t[()], np.arange(steps + 1)), f"{where}: t is not 0..N")
    check(text(t.attrs["units"]) == "step", f"{where}: t units {t.attrs.get('units')!r}")
    for group in (f, f["twin"]):
        for name, units in UNITS.items():
            d = group[name]
            check(text(d.attrs.get("units", "")) == units, f"{where}{d.name}: units {d.attrs.get('units')!r}")
            desc = text(d.attrs.get("description", ""))
            check(len(desc) > 20, f"{where}{d.name}: description {desc!r}")
            check(("twin" in desc) == (group.name == "/twin"), f"{where}{d.name}: description {desc!r}")
            big = d.size * d.dtype.itemsize > (1 << 20)
            check((d.chunks is not None) == big, f"{where}{d.name}: {d.size * d.dtype.itemsize} bytes, chunks {d.chunks}")
            check((d.compression == "gzip") == big, f"{where}{d.name}: compression {d.compression}")
            if big:
                check(d.shuffle and d.chunks[1] == n, f"{where}{d.name}: shuffle {d.shuffle}, chunks {d.chunks}")
    return any(f[name].chunks is not None for name in UNITS)


def roundtrip(scenario, tag, steps="120"):
    h5 = os.path.join(outdir, tag + ".h5")
    qcsv = os.path.join(outdir, tag + ".quantized.csv")
    ucsv = os.path.join(outdir, tag + ".unquantized.csv")
    for f in (h5, qcsv, ucsv):
        if os.path.exists(f):
            os.remove(f)
    p = run("simulate", scenario, "--steps", steps, "--csv", qcsv, "--h5", h5)
    check(f"wrote {h5}" in p.stdout, "the summary names the HDF5 file")
    run("simulate", scenario, "--steps", steps, "--unquantized", "--csv", ucsv)
    steps, n, q = read_csv(qcsv)
    _, _, u = read_csv(ucsv)
    with h5py.File(h5, "r") as f:
        compare(f, q, steps, n, "")
        compare(f["twin"], u, steps, n, "twin")
        chunked[tag] = check_layout(f, steps, n, tag)
        sc = json.loads(f.attrs["scenario"])
        check(len(sc["robots"]) == n, "the scenario attribute has the run's robots")
        prov = json.loads(f.attrs["provenance"])
        check(prov["scenario"]["sha256"] == hashlib.sha256(text(f.attrs["scenario"]).encode()).hexdigest(),
              "the provenance's sha256 is that of the scenario attribute (toJson)")
        check(prov["command"][1:3] == ["simulate", scenario] and "--h5" in prov["command"], f"command {prov['command']}")
        check(prov["version"] and prov["commit"] and prov["date"].endswith("Z"), f"provenance {prov}")
        a = json.loads(f.attrs["analysis"])
        line = next(l for l in p.stdout.splitlines() if "min distance" in l)
        check(f"min distance {a['min_distance']:.6g} (robots {a['min_distance_robots'][0]} and "
              f"{a['min_distance_robots'][1]} at t = {a['min_distance_time']})" in line,
              f"the analysis attribute matches the summary: {line!r} vs {a}")
        pi = next(l for l in p.stdout.splitlines() if "performance index" in l)
        check(f"= {a['performance_index']:.6g} at t = {a['performance_index_time']}" in pi, "performance index")
    return h5


chunked = {}
generated = os.path.join(outdir, "generated.json")
with open(generated, "w") as f:
    f.write(run("generate", "--robots", "200", "--seed", "9").stdout)
roundtrip(generated, "generated")
roundtrip(generated, "large", steps="1000")  # x: 1001 x 200 doubles = 1.6 MB, chunked; u3 0.2 MB, not
h5 = roundtrip(scenario, "run")
check(chunked == {"generated": False, "large": True, "run": False}, f"chunked datasets: {chunked}")

# Failures leave the previous file intact and say so in one line naming the file.
with open(h5, "wb") as f:
    f.write(b"previous")
bad = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "bad", "num_expr_nan_late.json")
p = run("simulate", bad, "--h5", h5, expect=2)
check(open(h5, "rb").read() == b"previous", "a failed run left the previous file")
missing = os.path.join(outdir, "no", "such", "dir", "run.h5")
p = run("simulate", scenario, "--steps", "5", "--h5", missing, expect=1)
err = p.stderr.strip().splitlines()
check(len(err) == 1 and err[0].startswith("error: " + missing + ": "), f"one error line naming the file: {err}")
folder = os.path.join(outdir, "a-folder.h5")
os.makedirs(folder, exist_ok=True)
p = run("simulate", scenario, "--steps", "5", "--h5", folder, expect=1)
err = p.stderr.strip().splitlines()
check(len(err) == 1 and err[0].startswith("error: " + folder + ": "), f"one error line naming the folder: {err}")
check(os.path.isdir(folder), "the folder is still there")
left = [f for f in os.listdir(outdir) if ".partial-" in f]
check(not left, f"no temporary files left: {left}")

sys.exit(1 if failures else 0)
