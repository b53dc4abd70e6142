#!/usr/bin/env python3
"""The Theorem 1 bound and the measured performance index against kappa.

    PYTHONPATH=build/python python3 examples/python/kappa_sweep.py [--scenario FILE] [--points 25] [--out kappa_sweep.png]

formation.sweep analyzes the scenario at every kappa of the grid (each point
is `formation-cli analyze` of the scenario with that kappa; docs/cli.md,
`sweep`): the Theorem 1 bound (21) where (C1) and (C2) hold and the index
(19) of the file's start, max_t ||x(t) - x*(t)||_inf. Writes a PNG of both.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from tqdm import tqdm

import formation

HERE = os.path.dirname(os.path.abspath(__file__))


def tqdm_progress(bar):
    """A progress(done, total) callback for formation's long calls that moves a tqdm bar."""

    def progress(done, total):
        bar.total = total
        bar.update(done - bar.n)

    return progress


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default=os.path.join(HERE, "..", "fig07-proposed.json"))
    ap.add_argument("--points", type=int, default=25)
    ap.add_argument("--kappa-min", type=float, default=0.01)
    ap.add_argument("--kappa-max", type=float, default=0.99)
    ap.add_argument("--out", default="kappa_sweep.png")
    ap.add_argument("--quick", action="store_true", help="9 points (the ctest run)")
    a = ap.parse_args()
    if a.quick:
        a.points = 9
    kappas = list(np.geomspace(a.kappa_min, a.kappa_max, a.points))
    with tqdm(total=len(kappas), desc="sweep", unit="point") as bar:  # Ctrl-C stops the sweep
        points = formation.sweep(a.scenario, {"kappa": kappas}, progress=tqdm_progress(bar))
    k, bound, index, guaranteed = [], [], [], []
    for p in points:
        if "error" in p:
            print(f"kappa = {p['values']['kappa']:.4g}: {p['error']}")
            continue
        k.append(p["values"]["kappa"])
        bound.append(p["theorem1_bound"] if p.get("theorem1_bound") is not None else np.nan)
        index.append(p["performance_index"])
        guaranteed.append(bool(p.get("theorem1_guaranteed")))
        why = "" if guaranteed[-1] else " (not guaranteed: {})".format(
            "sat acted in the run" if p.get("saturated") else "a premise fails")
        print(f"kappa = {k[-1]:.4g}: Theorem 1 bound {bound[-1]:.4g}{why}, index {index[-1]:.4g}")

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(k, bound, "o--", label="Theorem 1 bound (21)")
    ax.plot(k, index, "s-", label="performance index (19), the file's start")
    not_g = [i for i, g in enumerate(guaranteed) if not g]
    if not_g:
        ax.plot([k[i] for i in not_g], [bound[i] for i in not_g], "x", color="red", ms=9,
                label="bound not guaranteed (a premise fails)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\kappa$ of (9)")
    ax.set_ylabel(r"$\max_t \|x(t) - x^*(t)\|_\infty$")
    ax.set_title(os.path.basename(a.scenario))
    ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
