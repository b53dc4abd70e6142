"""Lemma 1: the paper's (13) is exceeded, the certified bound holds.

On followers 2->3->4->2 at 0.999 kappa_max with d_1 = [5e-5 cos(w t), 0]
(w the argument of M's dominant eigenvalue), the unquantized twin's tracking
error max_t,i ||x*_i - x*_1 - r_i1||_inf (from `simulate --unquantized --csv`)
exceeds lemma1_paper (13) and stays below lemma1_bound (docs/paper-notes.md).
    lemma1_counterexample.py CLI CASE OUTDIR
"""
import json
import os
import subprocess
import sys

cli, case, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def rows(text):  # CSV and JSON outputs may start with '# {provenance}' lines
    return [line for line in text.splitlines() if line and not line.startswith("#")]


a = json.loads("\n".join(rows(subprocess.run([cli, "analyze", case], check=True, capture_output=True,
                                               text=True).stdout)))
if not (a["c1"] and a["c2"]):
    fail("(C1) or (C2) fails on the counterexample")
csv = os.path.join(out, "twin.csv")
subprocess.run([cli, "simulate", case, "--unquantized", "--csv", csv], check=True, capture_output=True)
sc = json.load(open(case))
form = sc["formation"]
lines = rows(open(csv).read())
head = lines[0].split(",")
ti, ri, xi, yi = head.index("t"), head.index("robot"), head.index("x"), head.index("y")
leader = {}
worst = 0.0
for line in lines[1:]:
    f = line.split(",")
    t, r, x, y = int(f[ti]), int(f[ri]), float(f[xi]), float(f[yi])
    if r == 1:
        leader[t] = (x, y)
        continue
    lx, ly = leader[t]  # robot 1 comes first at each t
    ex = x - lx - (form[r - 1][0] - form[0][0])
    ey = y - ly - (form[r - 1][1] - form[0][1])
    worst = max(worst, abs(ex), abs(ey))
paper, cert = a["lemma1_paper"], a["lemma1_bound"]
print(f"(13) = {paper:.6g}, certified = {cert:.6g}, twin measured = {worst:.6g}")
if a["saturated"]:
    fail("sat acted")
if not worst > paper:
    fail(f"the twin ({worst}) does not exceed (13) ({paper})")
if not worst <= cert:
    fail(f"the twin ({worst}) exceeds the certified bound ({cert})")
if abs(paper - 0.004766) > 1e-6 or abs(cert - 0.052957) > 1e-6 or abs(worst - 0.04096) > 1e-4:
    fail(f"figures moved: {paper} {cert} {worst}")
