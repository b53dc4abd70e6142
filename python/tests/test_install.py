"""`cmake --install build --prefix P` puts the Python package under P (FD_PYTHON_INSTALL_DIR is relative
to the prefix), and `python3` with PYTHONPATH=P/<that dir> imports it from there, with its version."""

import os
import subprocess
import sys

import pytest

BUILD_DIR = os.environ.get("FD_BUILD_DIR")
INSTALL_DIR = os.environ.get("FD_PYTHON_INSTALL_DIR")
VERSION = os.environ.get("FD_VERSION")


def test_install_into_a_prefix(tmp_path):
    if not (BUILD_DIR and INSTALL_DIR and VERSION):
        pytest.fail("FD_BUILD_DIR, FD_PYTHON_INSTALL_DIR and FD_VERSION are set by ctest")
    assert not os.path.isabs(INSTALL_DIR), f"FD_PYTHON_INSTALL_DIR is absolute: {INSTALL_DIR}"
    prefix = tmp_path / "prefix"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "DESTDIR")}
    python_build = os.path.join(BUILD_DIR, "python")  # the install rules of python/ alone
    p = subprocess.run(["cmake", "--install", python_build, "--prefix", str(prefix)], capture_output=True,
                       text=True, env=env, timeout=600)
    assert p.returncode == 0, p.stderr
    site = prefix / INSTALL_DIR
    installed = sorted(f for f in os.listdir(site / "formation"))
    for f in ("__init__.py", "_api.py", "_classes.py", "_results.py", "distributed.py", "_version.py",
              "_formation.pyi", "py.typed"):
        assert f in installed
    assert any(f.startswith("_formation") and f.endswith(".so") for f in installed)
    # nothing outside the prefix: every path cmake reports installing is under P
    paths = [line.split(": ", 1)[1] for line in p.stdout.splitlines() if line.startswith("-- Installing: ")]
    assert paths and all(path.startswith(str(prefix) + os.sep) for path in paths), [
        path for path in paths if not path.startswith(str(prefix))][:3]
    code = ("import formation, sys; print(formation.__file__); print(formation.__version__); "
            "print(formation.analyze(sys.argv[1])['theorem1_bound'])")
    fig07 = os.path.join(os.environ["FD_SOURCE_DIR"], "examples", "fig07-proposed.json")
    p = subprocess.run([sys.executable, "-c", code, fig07], capture_output=True, text=True, timeout=300,
                       env={**env, "PYTHONPATH": str(site)}, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    file, version, bound = p.stdout.split()
    assert file.startswith(str(site)) and version == VERSION
    print(f"installed into {site}: formation {version}, analyze(fig07) theorem1_bound {bound}")
