"""Scenario's setters apply the rules of the file format with its messages:
each bad value gives the ValueError the file reader gives for the same value
in a file, and leaves the scenario unchanged."""

import json
import math

import numpy as np
import pytest

import formation
from conftest import EXAMPLES

# (attribute, value, where it goes in the file, value in the file)
PARAMETERS = [(k, "controller", k) for k in ("kappa", "k", "vbar", "step")] + [
    ("kappa_phi", "collision_avoidance", "kappa_phi"),
    ("radius", "collision_avoidance", "radius"),
]


def file_error(mutate):
    """The file reader's message for the example with `mutate` applied to its JSON."""
    d = json.load(open(EXAMPLES[0]))
    mutate(d)
    with pytest.raises(ValueError) as e:
        formation.Scenario.from_json(json.dumps(d))
    return str(e.value)


def setter_error(attr, value):
    sc = formation.load(EXAMPLES[0])
    before = sc.to_json()
    with pytest.raises(ValueError) as e:
        setattr(sc, attr, value)
    assert sc.to_json() == before, "a refused value changed the scenario"
    return str(e.value)


@pytest.mark.parametrize("attr,obj,key", PARAMETERS)
@pytest.mark.parametrize("value", [-1.0, 0.0, 1e300, 2e9])
def test_parameter_setters_match_the_file_format(attr, obj, key, value):
    def mutate(d):
        d[obj][key] = value

    assert setter_error(attr, value) == file_error(mutate)


@pytest.mark.parametrize("attr", [p[0] for p in PARAMETERS])
def test_parameter_setters_refuse_non_finite_and_non_numbers(attr):
    assert setter_error(attr, math.nan).endswith("must be a finite number > 0, got nan")
    assert setter_error(attr, math.inf).endswith("must be a finite number > 0, got inf")
    assert "expected a number" in setter_error(attr, "0.1")
    assert "expected a number" in setter_error(attr, True)


def test_parameter_setters_store_the_value():
    sc = formation.load(EXAMPLES[0])
    sc.kappa, sc.k, sc.vbar, sc.step = 0.08, 0.07, 0.2, np.float64(0.04)
    d = json.loads(sc.to_json())["controller"]
    assert (d["kappa"], d["k"], d["vbar"], d["step"]) == (0.08, 0.07, 0.2, 0.04)
    assert (sc.kappa, sc.k, sc.vbar, sc.step) == (0.08, 0.07, 0.2, 0.04)


@pytest.mark.parametrize("value", [0, -3, 1000001])
def test_steps(value):
    def mutate(d):
        d["simulation"]["steps"] = value

    assert setter_error("steps", value) == file_error(mutate)
    assert "expected an integer" in setter_error("steps", 12.5)
    sc = formation.load(EXAMPLES[0])
    sc.steps = np.int64(17)
    assert sc.steps == 17 and formation.simulate(sc)["x"].shape[0] == 18


@pytest.mark.parametrize("value", [0, 3, 1026, -2])
def test_rotation_divisions(value):
    def mutate(d):
        d["version"] = 2
        d["controller"]["rotation_divisions"] = value

    assert setter_error("rotation_divisions", value) == file_error(mutate)
    sc = formation.load(EXAMPLES[0])
    sc.rotation_divisions = 8
    assert sc.rotation_divisions == 8 and formation.Scenario.from_json(sc.to_json()).rotation_divisions == 8


def test_law():
    def mutate(d):
        d["controller"]["law"] = "fancy"

    assert setter_error("law", "fancy") == file_error(mutate)
    sc = formation.load(EXAMPLES[0])
    sc.law = "existing"
    assert sc.law == "existing" and json.loads(sc.to_json())["controller"]["law"] == "existing"


@pytest.mark.parametrize("edge", [(1, 1), (1, 9), (0, 2), (3, -1)])
def test_edges(edge):
    def mutate(d):
        d["edges"].append(list(edge))

    sc = formation.load(EXAMPLES[0])
    edges = sc.edges + [edge]
    assert setter_error("edges", edges).replace("edges[5]", "E") == file_error(mutate).replace("edges[5]", "E")


def test_edges_round_trip_one_based():
    sc = formation.load(EXAMPLES[0])
    assert sc.edges == [tuple(e) for e in json.load(open(EXAMPLES[0]))["edges"]]
    sc.edges = [(1, 2), (2, 3), (3, 4), (4, 5)]
    assert json.loads(sc.to_json())["edges"] == [[1, 2], [2, 3], [3, 4], [4, 5]]
    assert "expected (j, i)" in setter_error("edges", [(1, 2, 3)])
    assert "expected an integer" in setter_error("edges", [(1.5, 2)])


def test_robots_and_formation():
    sc = formation.load(EXAMPLES[0])
    d = json.load(open(EXAMPLES[0]))
    assert np.array_equal(sc.robots, [[r["x"], r["y"], r["theta"]] for r in d["robots"]])
    assert np.array_equal(sc.formation, d["formation"])
    r = sc.robots.copy()  # a read-only copy: change a copy and assign it
    r[2, 1] = 1e10

    def mutate(dd):
        dd["robots"][2]["y"] = 1e10

    assert setter_error("robots", r) == file_error(mutate)
    r[2, 1] = math.nan
    assert setter_error("robots", r) == "robots[2].y: must be a finite number, got nan"
    assert setter_error("robots", np.zeros((5, 2))) == "robots: expected shape (n, 3), got (5, 2)"
    assert setter_error("robots", np.zeros((0, 3))) == "robots: needs at least one robot (robot 1 is the leader)"
    f = sc.formation
    assert setter_error("formation", f[:4]) == "formation: has 4 entries but there are 5 robots"
    sc.robots = sc.robots + [0.5, 0.0, 0.0]
    sc.formation = 2 * f
    assert np.array_equal(formation.Scenario.from_json(sc.to_json()).formation, 2 * f)


def test_json_and_file_round_trip(tmp_path):
    sc = formation.load(EXAMPLES[0])
    assert formation.Scenario.from_json(sc.to_json()) == sc
    formation.save(sc, str(tmp_path / "out.json"))
    assert formation.load(str(tmp_path / "out.json")) == sc
    import pickle

    assert pickle.loads(pickle.dumps(sc)) == sc
    with pytest.raises(OSError):
        formation.save(sc, str(tmp_path / "no" / "dir" / "out.json"))


def test_leader_velocity_bound_and_worst_case_settling():
    """leader_velocity.bound: None by default, set and written like the file, refused below a sample of d_1;
    analyze gives the certified worst-case settling beside the rate (fig07: 116 against 90)."""
    sc = formation.load(next(e for e in EXAMPLES if e.endswith("fig07-proposed.json")))
    assert sc.leader_velocity_bound is None
    a = formation.analyze(sc, steps=60)
    assert (a["settling_steps"], a["rate_steps"], round(a["transient_peak"], 5)) == (116, 90, 3.92375)
    assert a["d1_bar_declared"] is False
    sc.leader_velocity_bound = 0.035
    assert json.loads(sc.to_json())["leader_velocity"]["bound"] == 0.035
    assert formation.analyze(sc, steps=60)["d1_bar"] == 0.035
    with pytest.raises(ValueError, match=r"^leader_velocity\.bound: .*exceeds the declared bound 0\.025"):
        sc.leader_velocity_bound = 0.025
    assert sc.leader_velocity_bound == 0.035
    sc.leader_velocity_bound = None
    assert "bound" not in json.loads(sc.to_json())["leader_velocity"]
