"""Bad input raises ValueError with formation-cli's one-line message and leaves nothing changed."""

import glob
import os

import pytest

import formation
from conftest import EXAMPLES, SOURCE_DIR, run_cli

BAD = sorted(glob.glob(os.path.join(SOURCE_DIR, "tests", "data", "bad", "*.json")))
ERRORS = [f for f in BAD if "exit 0" not in open(f[:-5] + ".expected").read().splitlines()]
assert len(ERRORS) >= 30, len(ERRORS)


@pytest.mark.parametrize("path", ERRORS, ids=os.path.basename)
def test_bad_file_raises_the_cli_message(path):
    rc, _, stderr = run_cli("analyze", path, check=False)
    assert rc == 2
    lines = [l for l in stderr.splitlines() if l.startswith("error: ")]
    assert len(lines) == 1
    want = lines[0][len("error: "):]
    for call in (formation.analyze, formation.simulate, formation.Simulation):
        with pytest.raises(ValueError) as e:
            call(path)
        assert str(e.value) == want, call.__name__


def test_missing_file():
    rc, _, stderr = run_cli("analyze", "no/such.json", check=False)
    with pytest.raises(ValueError) as e:
        formation.load("no/such.json")
    assert "error: " + str(e.value) == stderr.strip()


def test_pathlike_and_type_errors(tmp_path):
    import pathlib

    assert formation.load(pathlib.Path(EXAMPLES[0])) == formation.load(EXAMPLES[0])
    assert formation.load(os.fsencode(EXAMPLES[0])) == formation.load(EXAMPLES[0])
    with pytest.raises(TypeError):
        formation.analyze(42)
    with pytest.raises(TypeError):
        formation.load(formation.Scenario())


def test_from_json_errors_name_the_field():
    with pytest.raises(ValueError, match=r"^not a scenario: the top level is an array, expected an object$"):
        formation.Scenario.from_json("[]")
    text = open(EXAMPLES[0]).read().replace('"steps": 120', '"steps": 0')
    with pytest.raises(ValueError) as e:
        formation.Scenario.from_json(text)
    assert str(e.value) == "simulation.steps: must be an integer in 1..1000000, got 0"


def test_warnings_become_python_warnings():
    text = open(EXAMPLES[0]).read().replace('"edges": [', '"edges": [[2, 1], ', 1)
    with pytest.warns(UserWarning, match=r"edges\[0\]: edge 2 -> 1 into the leader has no effect"):
        formation.Scenario.from_json(text)


def test_control_characters_and_bad_utf8_are_escaped(tmp_path):
    bad = os.path.join(os.fsencode(tmp_path), b"a\nb\xff.json")
    with open(bad, "w") as f:
        f.write("{")
    rc, _, stderr = run_cli("analyze", bad, check=False)
    with pytest.raises(ValueError) as e:
        formation.load(bad.decode("utf-8", "surrogateescape"))
    msg = str(e.value)
    assert "\n" not in msg and "a\\x0ab\\xff.json" in msg
    assert rc == 2 and "error: " + msg == stderr.strip()


def test_estimate_argument_errors():
    with pytest.raises(ValueError, match=r"^samples: must be in 1\.\.1000000000, got 0$"):
        formation.estimate(EXAMPLES[0], samples=0)
    with pytest.raises(ValueError, match=r"^shard: expected \(i, k\) with 0 <= i < k"):
        formation.estimate(EXAMPLES[0], samples=10, shard=(2, 2))
    with pytest.raises(ValueError, match=r"^spread: must be in 0\.\.1e\+06, got 2e\+06$"):
        formation.estimate(EXAMPLES[0], samples=10, spread=2e6)
    with pytest.raises(ValueError, match=r"^threads: must be >= 0"):
        formation.estimate(EXAMPLES[0], samples=10, threads=-1)
    # estimateE's own checks on the options name the keyword, not the file
    with pytest.raises(ValueError, match=r"^spread: starts of robot \d+ would exceed the limit 1e9$"):
        sc = formation.load(EXAMPLES[0])
        f = sc.formation.copy()  # sc.formation is a read-only copy
        f[2, 0] = 9.995e8
        sc.formation = f
        formation.estimate(sc, samples=10, spread=1e6)


def test_steps_override_errors():
    with pytest.raises(ValueError, match=r"^steps: must be in 1\.\.1000000, got 0$"):
        formation.simulate(EXAMPLES[0], steps=0)
