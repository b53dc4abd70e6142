#!/usr/bin/env python3
"""The estimate of E for the rotation steps pi/m, m = 2, 4, 8 (docs/rotation-step.md).

    PYTHONPATH=build/python python3 examples/python/rotation_divisions.py [--scenario FILE] [--samples 2000] [--out rotation_divisions.png]

For each m: formation.estimate (a lower estimate of E from random starts and a
local search, docs/estimate.md) and formation.analyze's Theorem 1 bound, whose
e-bar(m) of (20) shrinks with the rotation step. Writes a PNG of both against m.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from tqdm import tqdm

import formation

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default=os.path.join(HERE, "..", "fig07-proposed.json"))
    ap.add_argument("--samples", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="rotation_divisions.png")
    ap.add_argument("--quick", action="store_true", help="200 samples (the ctest run)")
    a = ap.parse_args()
    if a.quick:
        a.samples = 200
    sc = formation.load(a.scenario)
    ms, estimates, bounds, ebars = [2, 4, 8], [], [], []
    for m in ms:
        sc.rotation_divisions = m
        with tqdm(total=a.samples, desc=f"estimate m = {m}", unit="sample") as bar:  # Ctrl-C stops it
            e = formation.estimate(sc, samples=a.samples, seed=a.seed,
                                   progress=lambda done, total: bar.update(done - bar.n))
        an = formation.analyze(sc)
        estimates.append(e["e_estimate"])
        bounds.append(an["theorem1_bound"])
        ebars.append(an["quantization_error_bound"])
        print(f"m = {m}: E >= {e['e_estimate']:.4f} ({e['valid']} valid of {e['samples']} samples), "
              f"Theorem 1 bound {an['theorem1_bound']:.4f}, e-bar {an['quantization_error_bound']:.4f}")

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(ms, bounds, "o--", label="Theorem 1 bound (21)")
    ax.plot(ms, estimates, "s-", label=f"estimate of E ({a.samples} samples)")
    ax.plot(ms, ebars, "^:", label=r"$\bar e$ of (20)")
    ax.set_xscale("log", base=2)
    ax.set_xticks(ms, [rf"$\pi/{m}$" for m in ms])
    ax.set_yscale("log")
    ax.set_xlabel("rotation step")
    ax.set_ylabel("performance index")
    ax.set_title(os.path.basename(a.scenario))
    ax.legend()
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
