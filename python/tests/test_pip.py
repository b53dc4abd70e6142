"""`pip install .` into a venv (python3 -m venv --system-site-packages), offline (--no-index) with
--no-build-isolation and Debian's setuptools, wheel and pybind11: setup.py drives CMake to build the
module (the core is compiled again, through ccache when it is there), and the venv imports an
installed formation with the project's version. Slow (a build of formation_core): ctest label `pip`."""

import os
import shutil
import subprocess
import sys

import pytest

SOURCE_DIR = os.environ.get("FD_SOURCE_DIR")
BUILD_DIR = os.environ.get("FD_BUILD_DIR")
VERSION = os.environ.get("FD_VERSION")


def copy_source(dest):
    """The source tree without build directories and git metadata (the pip build writes into it)."""
    shutil.copytree(SOURCE_DIR, dest, ignore=shutil.ignore_patterns(".git", "build*", "*.egg-info",
                                                                     "__pycache__"))


def test_pip_install_into_a_venv():
    if not (SOURCE_DIR and BUILD_DIR and VERSION):
        pytest.fail("FD_SOURCE_DIR, FD_BUILD_DIR and FD_VERSION are set by ctest")
    # Under the build directory, with the build tree at src/build: the same relative paths as the main
    # build, so a ccache with base_dir above both hits.
    work = os.path.join(BUILD_DIR, "python", "pip-test")
    shutil.rmtree(work, ignore_errors=True)
    src, venv = os.path.join(work, "src"), os.path.join(work, "venv")
    copy_source(src)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    subprocess.run(["/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable, "-m", "venv",
                    "--system-site-packages", venv], check=True, env=env, timeout=300)
    env.update(FD_PIP_BUILD_DIR=os.path.join(src, "build"), CMAKE_BUILD_PARALLEL_LEVEL="2",
               FD_CMAKE_ARGS=os.environ.get("FD_PIP_CMAKE_ARGS", ""), PIP_NO_INDEX="1",
               PIP_DISABLE_PIP_VERSION_CHECK="1")
    p = subprocess.run([os.path.join(venv, "bin", "pip"), "install", "--no-build-isolation", "--no-index", "."],
                       cwd=src, env=env, capture_output=True, text=True, timeout=3000)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    fig07 = os.path.join(SOURCE_DIR, "examples", "fig07-proposed.json")
    code = ("import formation, sys; print(formation.__file__); print(formation.__version__); "
            "print(formation.analyze(sys.argv[1])['theorem1_bound'])")
    p = subprocess.run([os.path.join(venv, "bin", "python"), "-c", code, fig07], cwd=work, env=env,
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    file, version, bound = p.stdout.split()
    assert file.startswith(os.path.join(venv, "lib")) and version == VERSION
    assert float(bound) == 1.2659684191637188  # docs/python.md's figure
    p = subprocess.run([os.path.join(venv, "bin", "pip"), "show", "formation-designer"], env=env,
                       capture_output=True, text=True, timeout=120)
    assert f"Version: {VERSION}" in p.stdout
    print(f"pip install . into {venv}: formation {version} at {file}; analyze(fig07) theorem1_bound {bound}")
    shutil.rmtree(work, ignore_errors=True)
