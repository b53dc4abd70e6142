"""formation.simulate / analyze / estimate equal formation-cli on every example:
the CSV columns bit for bit, the JSON figures exactly."""

import csv
import json
import os

import numpy as np
import pytest

import formation
from conftest import EXAMPLES, run_cli

assert len(EXAMPLES) >= 5, EXAMPLES


def read_csv(path, n, steps):
    """The columns of `formation-cli simulate --csv` as (steps+1, n) / (steps, n) arrays."""
    cols = {k: np.zeros((steps + 1, n)) for k in ("x", "y", "theta", "u1", "u2", "u3")}
    rows = 0
    with open(path, newline="") as f:
        assert f.readline().startswith("# ")  # the provenance comment line (docs/cli.md)
        reader = csv.reader(f)
        assert next(reader) == ["t", "robot", "x", "y", "theta", "u1", "u2", "u3"]
        for t, robot, x, y, theta, u1, u2, u3 in reader:
            t, i = int(t), int(robot) - 1
            cols["x"][t, i], cols["y"][t, i], cols["theta"][t, i] = float(x), float(y), float(theta)
            if t < steps:
                cols["u1"][t, i], cols["u2"][t, i], cols["u3"][t, i] = float(u1), float(u2), int(u3)
            else:
                assert (u1, u2, u3) == ("", "", "")
            rows += 1
    assert rows == (steps + 1) * n
    for k in ("u1", "u2", "u3"):
        cols[k] = cols[k][:steps]
    return cols


def same_bits(a, b):
    a = np.ascontiguousarray(a, dtype=np.float64)
    b = np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


@pytest.mark.parametrize("example", EXAMPLES, ids=os.path.basename)
@pytest.mark.parametrize("quantized", [True, False], ids=["quantized", "unquantized"])
def test_simulate_equals_cli_csv(example, quantized, tmp_path):
    out = tmp_path / "run.csv"
    run_cli("simulate", example, "--csv", str(out), *([] if quantized else ["--unquantized"]))
    sc = formation.load(example)
    want = read_csv(out, len(sc.robots), sc.steps)
    for r in (formation.simulate(example, quantized=quantized), formation.simulate(sc, quantized=quantized)):
        assert r["x"].shape == (sc.steps + 1, len(sc.robots))
        assert r["u1"].shape == (sc.steps, len(sc.robots))
        for k in ("x", "y", "theta", "u1", "u2"):
            assert same_bits(r[k], want[k]), k
        assert r["u3"].dtype == np.int8
        assert np.array_equal(r["u3"], want["u3"].astype(np.int8))


@pytest.mark.parametrize("example", EXAMPLES, ids=os.path.basename)
def test_simulate_steps_override_equals_cli(example, tmp_path):
    out = tmp_path / "run.csv"
    run_cli("simulate", example, "--steps", "7", "--csv", str(out))
    want = read_csv(out, len(formation.load(example).robots), 7)
    r = formation.simulate(example, steps=7)
    assert all(same_bits(r[k], want[k]) for k in ("x", "y", "theta", "u1", "u2"))


@pytest.mark.parametrize("example", EXAMPLES, ids=os.path.basename)
def test_analyze_equals_cli_json(example):
    _, stdout, _ = run_cli("analyze", example)
    want = formation.from_cli_json(stdout)  # the eigenvalues [[re, im], ...] as a complex array
    assert want.pop("provenance")["command"][1:] == ["analyze", example]  # how it was made, not a figure
    got = formation.analyze(example)
    assert got == want
    assert formation.analyze(formation.load(example)) == want
    assert list(got) == list(want)  # the same keys in the same order


def test_analyze_fig07_theorem1_bound():
    # The bound docs/analysis.md derives for the paper's example (1 + sum) * e-bar.
    a = formation.analyze(os.path.join(os.path.dirname(EXAMPLES[0]), "fig07-proposed.json"))
    assert abs(a["theorem1_bound"] - 1.26597) < 1e-5


def test_analyze_steps_override_equals_cli():
    _, stdout, _ = run_cli("analyze", EXAMPLES[0], "--steps", "30")
    want = formation.from_cli_json(stdout)
    want.pop("provenance")
    assert formation.analyze(EXAMPLES[0], steps=30) == want


@pytest.mark.parametrize("shard", [None, (0, 2), (1, 2)])
def test_estimate_equals_cli_json(shard):
    args = ["estimate", EXAMPLES[0], "--samples", "60", "--seed", "3", "--spread", "0.5", "--threads", "1"]
    kwargs = {}
    if shard:
        args += ["--shard", f"{shard[0] + 1}/{shard[1]}"]
        kwargs["shard"] = shard
    _, stdout, _ = run_cli(*args)
    want = json.loads(stdout)
    assert want.pop("provenance")["seed"] == 3
    assert formation.estimate(EXAMPLES[0], samples=60, seed=3, spread=0.5, threads=1, **kwargs) == want
