"""Provenance in every output of formation-cli (docs/cli.md, "Provenance"):
the version and commit of --version, the scenario's name and the SHA-256 of
its canonical JSON (checked against sha256 of `generate`'s output, which is
that JSON), the command line, threads, seed and date, in analyze, estimate
(shards and merges), sweep (JSON, shards, merges, CSV), suggest and simulate
--csv; --merge refuses shards of another version or scenario, or without one.

    provenance.py CLI EXAMPLES_DIR OUTDIR
"""
import hashlib
import json
import os
import re
import sys

from cli_check import cli, examples, fail, failures, out, run  # noqa: E402


version_line, commit_line = run("--version").stdout.splitlines()[:2]
VERSION, COMMIT = version_line.split()[-1], commit_line.split()[-1]


def check(prov, args, sha, name, seed=None, threads=None, where=""):
    where = where or " ".join(args[:1])
    want = {"tool": "formation-cli", "version": VERSION, "commit": COMMIT, "scenario": {"name": name, "sha256": sha},
            "command": [cli, *args], "seed": seed}
    for k, v in want.items():
        if prov.get(k) != v:
            fail(f"{where}: provenance {k} = {prov.get(k)!r}, expected {v!r}")
    if not re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", prov.get("date", "")):
        fail(f"{where}: date {prov.get('date')!r}")
    if threads is not None and prov.get("threads") != threads:
        fail(f"{where}: threads {prov.get('threads')!r}, expected {threads}")
    if not (isinstance(prov.get("threads"), int) and prov["threads"] >= 1):
        fail(f"{where}: threads {prov.get('threads')!r}")


def last_member(text, where):
    """The provenance must be the last member: strip_provenance.py relies on it."""
    if list(json.loads(text))[-1] != "provenance":
        fail(f"{where}: provenance is not the last member")
    return json.loads(text)["provenance"]


# A scenario whose canonical JSON we have: generate prints toJson of what it made.
gen = os.path.join(out, "gen.json")
text = run("generate", "--robots", "6", "--seed", "4").stdout
open(gen, "w").write(text)
SHA = hashlib.sha256(text.encode()).hexdigest()
NAME = json.loads(text).get("name", "")

args = ["analyze", gen]
check(last_member(run(*args).stdout, "analyze"), args, SHA, NAME)
args = ["suggest", gen, "--top", "1", "--threads", "1"]
check(last_member(run(*args).stdout, "suggest"), args, SHA, NAME, threads=1)
args = ["estimate", gen, "--samples", "40", "--seed", "7", "--threads", "2"]
check(last_member(run(*args).stdout, "estimate"), args, SHA, NAME, seed=7, threads=2)
grid = ["--param", "kappa", "--values", "0.05,0.1,0.2"]
csv = os.path.join(out, "sweep.csv")
args = ["sweep", gen, *grid, "--csv", csv]
check(last_member(run(*args).stdout, "sweep"), args, SHA, NAME)
first = open(csv).readline()
if not first.startswith("# "):
    fail(f"sweep --csv: first line {first!r}")
else:
    check(json.loads(first[2:]), args, SHA, NAME, where="sweep --csv")
args = ["simulate", gen, "--steps", "3", "--csv", "-"]
first = run(*args).stdout.splitlines()[0]
check(json.loads(first[2:]) if first.startswith("# ") else {}, args, SHA, NAME, where="simulate --csv")

# Shards and merges: the merge's own provenance, the first shard's inside it.
shards = []
for i in (1, 2):
    args = ["estimate", gen, "--samples", "40", "--seed", "7", "--shard", f"{i}/2"]
    shards.append(os.path.join(out, f"e{i}.json"))
    text = run(*args).stdout
    open(shards[-1], "w").write(text)
    check(last_member(text, f"estimate shard {i}"), args, SHA, NAME, seed=7)
args = ["estimate", "--merge", *shards]
merged = last_member(run(*args).stdout, "estimate --merge")
check(merged, args, SHA, NAME, seed=7)
if merged.get("first_shard", {}).get("command", [])[-1:] != ["1/2"]:
    fail(f"estimate --merge: first_shard {merged.get('first_shard')}")

sweep_shards = []
for i in (1, 2):
    sweep_shards.append(os.path.join(out, f"s{i}.json"))
    open(sweep_shards[-1], "w").write(run("sweep", gen, *grid, "--shard", f"{i}/2").stdout)
args = ["sweep", "--merge", *sweep_shards]
check(last_member(run(*args).stdout, "sweep --merge"), args, SHA, NAME)


def tampered(path, name, change):
    doc = json.load(open(path))
    change(doc)
    new = os.path.join(out, name)
    json.dump(doc, open(new, "w"), indent=1)
    return new


def refused(args, text):
    p = run(*args, code=2)
    lines = p.stderr.splitlines()
    if len(lines) != 1 or text not in lines[0]:
        fail(f"{' '.join(args[:2])}: stderr {p.stderr!r}, expected one line with {text!r}")


old = tampered(shards[1], "e2-old.json", lambda d: d["provenance"].update(version="0.0.9"))
refused(["estimate", "--merge", shards[0], old],
        f"e2-old.json: was written by formation-cli 0.0.9 (commit {COMMIT}), not by {VERSION}")
other_commit = tampered(sweep_shards[1], "s2-commit.json", lambda d: d["provenance"].update(commit="0123456789ab"))
refused(["sweep", "--merge", sweep_shards[0], other_commit], "s2-commit.json: was written by formation-cli")
none = tampered(sweep_shards[1], "s2-none.json", lambda d: d.pop("provenance"))
refused(["sweep", "--merge", sweep_shards[0], none], "s2-none.json: has no provenance")
# The same grid over another scenario: the sweep shards alone cannot tell (they hold no scenario).
other = os.path.join(out, "other.json")
open(other, "w").write(run("generate", "--robots", "6", "--seed", "5").stdout)
other_shard = os.path.join(out, "s2-other.json")
open(other_shard, "w").write(run("sweep", other, *grid, "--shard", "2/2").stdout)
refused(["sweep", "--merge", sweep_shards[0], other_shard], "s2-other.json: is a shard of another scenario (sha256 ")

print(f"provenance failures: {len(failures)}")
sys.exit(1 if failures else 0)
