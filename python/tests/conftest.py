"""Shared fixtures of the module's tests: the source tree, the CLI binary
(FORMATION_CLI, set by ctest) and a runner for it."""

import glob
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("FD_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = sorted(glob.glob(os.path.join(SOURCE_DIR, "examples", "*.json")))


def cli_path():
    path = os.environ.get("FORMATION_CLI")
    if not path:
        pytest.fail("FORMATION_CLI is not set (ctest sets it to the built formation-cli)")
    return path


def run_cli(*args, check=True):
    """formation-cli with args: (returncode, stdout, stderr)."""
    p = subprocess.run([cli_path(), *args], capture_output=True, timeout=300)
    if check and p.returncode != 0:
        pytest.fail(f"formation-cli {' '.join(args)} failed: {p.stderr.decode(errors='replace')}")
    return p.returncode, p.stdout.decode(), p.stderr.decode(errors="backslashreplace")
