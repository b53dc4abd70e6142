"""What the formation-cli test scripts share (design.py, provenance.py,
commands_replay.py): their arguments CLI EXAMPLES_DIR OUTDIR, the list of
failures, and a run of formation-cli checked against its exit status."""
import os
import subprocess
import sys

cli, examples, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
failures = []


def fail(msg):
    print("FAIL:", msg)
    failures.append(msg)


def run(*args, code=0):
    p = subprocess.run([cli, *args], capture_output=True, text=True)
    if p.returncode != code:
        fail(f"{' '.join(args)}: exit {p.returncode}, expected {code}: {p.stderr.strip()}")
    return p
