"""formation.sweep equals the points of `formation-cli sweep` exactly; each point is analyze of the scenario
with its values written in; bad grids raise ValueError."""

import os

import pytest

import formation
from conftest import EXAMPLES, run_cli


@pytest.mark.parametrize("example", EXAMPLES, ids=os.path.basename)
def test_sweep_equals_cli(example):
    _, stdout, _ = run_cli("sweep", example, "--param", "kappa", "--values", "0.02,0.05,0.3", "--threads", "1")
    want = formation.from_cli_json(stdout)["points"]
    assert formation.sweep(example, {"kappa": [0.02, 0.05, 0.3]}, threads=1) == want
    assert formation.sweep(formation.load(example), {"kappa": [0.02, 0.05, 0.3]}) == want


def test_two_axes_options_and_shards_equal_cli():
    args = ["sweep", EXAMPLES[0], "--param", "vbar", "--values", "0.1,0.2", "--param", "rotation_divisions",
            "--values", "2,4,8", "--steps", "40", "--max-settling", "300"]
    _, stdout, _ = run_cli(*args)
    grid = {"vbar": [0.1, 0.2], "rotation_divisions": [2, 4, 8]}
    want = formation.from_cli_json(stdout)["points"]
    assert formation.sweep(EXAMPLES[0], grid, steps=40, max_settling=300) == want
    _, stdout, _ = run_cli(*args, "--no-run", "--shard", "2/3")
    assert formation.sweep(EXAMPLES[0], grid, run=False, steps=40, max_settling=300, shard=(1, 3)) == formation.from_cli_json(
        stdout)["points"]


def test_each_point_is_analyze_with_its_values():
    sc = formation.load(EXAMPLES[0])
    for p in formation.sweep(sc, {"kappa": [0.03, 0.4]}):
        s = formation.load(EXAMPLES[0])
        s.kappa = p["values"]["kappa"]
        a = formation.analyze(s)
        assert {k: v for k, v in p.items() if k != "values"} == a


def test_grid_errors():
    cases = [
        ({}, r"^grid: needs at least one parameter"),
        ({"kapa": [0.1]}, r"^grid: unknown parameter 'kapa' \(one of kappa, .*rotation_divisions\)$"),
        ({"kappa": []}, r"^grid: kappa has no values$"),
        ({"kappa": "0.1"}, r"^grid: kappa: expected a list of numbers$"),
        ({"kappa": [0.1, "x"]}, r"^grid: kappa: expected numbers, got str$"),
        ({"kappa": [-1]}, r"^controller\.kappa: must be a finite number > 0, got -1$"),
        ({"rotation_divisions": [3]}, r"^controller\.rotation_divisions: "),
    ]
    for grid, pattern in cases:
        with pytest.raises(ValueError, match=pattern):
            formation.sweep(EXAMPLES[0], grid)
    with pytest.raises(ValueError, match=r"^grid: the grid has more than 1000000 points$"):
        formation.sweep(EXAMPLES[0], {"kappa": [0.1] * 1001, "vbar": [0.1] * 1001}, run=False)
