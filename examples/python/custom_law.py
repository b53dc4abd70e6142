#!/usr/bin/env python3
"""A desired-velocity law of your own on the project's quantizer and robot model.

    PYTHONPATH=build/python python3 examples/python/custom_law.py [--scenario FILE] [--starts 40] [--out custom_law.png]

formation.Simulation steps the closed loop with any u-tilde(t): here the
paper's law (9) and a variant of it whose feed-forward is the neighbours' mean
displacement over the last two steps instead of the last one,

    u_i(t) = 1/|N_i| sum_j ( (dx_j(t) + dx_j(t-1)) / 2 - kappa (x_i - x_j - r_ij) ),

with dx_j(t) = x_j(t) - x_j(t-1). For each of a few random starts (followers
at x_1(0) + r_i1 + U[-R, R]^2, headings U(-pi, pi], the scheme of
formation.estimate) both laws run twice: quantized (K_i1-K_i3 and model (1))
and unquantized (Simulation(quantized=False)), and the performance index (19),
max_t ||x(t) - x*(t)||_inf, is recorded. Its max over the starts is a lower
estimate of E for each law (starts where sat acts are not set apart here;
formation.estimate, printed for the paper's law, does that and adds a local
search). Writes a PNG: the deviation over time at the worst start of each law
and the index of every start.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import formation

HERE = os.path.dirname(os.path.abspath(__file__))


class Graph:
    """The in-neighbours of each follower as index arrays, for vectorised sums over the edges."""

    def __init__(self, sc):
        edges = np.array(sc.edges, dtype=int) - 1  # (j, i), 0-based
        self.j, self.i = edges[:, 0], edges[:, 1]
        self.n = len(sc.robots)
        self.degree = np.bincount(self.i, minlength=self.n).astype(float)
        p = sc.formation
        self.r = p[self.i] - p[self.j]  # r_ij = p_i - p_j per edge
        self.kappa = sc.kappa

    def mean_over_neighbours(self, per_edge):
        out = np.zeros((self.n, 2))
        np.add.at(out, self.i, per_edge)
        followers = self.degree > 0
        out[followers] /= self.degree[followers, None]
        return out


def paper_law(g, pos, dx, dx_prev, d1):
    """(9) from positions: y_j(t) = g_j(t-1) = x_j(t) - x_j(t-1)."""
    u = g.mean_over_neighbours(dx[g.j] - g.kappa * (pos[g.i] - pos[g.j] - g.r))
    u[0] = d1
    return u


def smoothed_law(g, pos, dx, dx_prev, d1):
    """The variant: the feed-forward averaged over two steps."""
    u = g.mean_over_neighbours(0.5 * (dx[g.j] + dx_prev[g.j]) - g.kappa * (pos[g.i] - pos[g.j] - g.r))
    u[0] = d1
    return u


def run(sc, law, quantized):
    """Positions (steps+1, n, 2) of the closed loop with `law`."""
    g = Graph(sc)
    sim = formation.Simulation(sc, quantized=quantized)
    pos = np.stack([sim.x, sim.y], axis=1).copy()
    dx = np.zeros_like(pos)
    dx_prev = np.zeros_like(pos)
    out = [pos]
    for _ in range(sc.steps):
        d1 = sim.desired_velocity()[0]  # d_1(t), the leader's u-tilde
        sim.step(law(g, pos, dx, dx_prev, d1))
        new = np.stack([sim.x, sim.y], axis=1).copy()
        dx_prev, dx, pos = dx, new - pos, new
        out.append(pos)
    return np.array(out)


def deviation(sc, law):
    """||x(t) - x*(t)||_inf over all 2n coordinates, t = 0..N."""
    return np.abs(run(sc, law, True) - run(sc, law, False)).max(axis=(1, 2))


def random_start(sc, rng, spread):
    robots = sc.robots.copy()  # sc.robots is a read-only copy
    p = sc.formation
    n = len(robots)
    robots[1:, :2] = robots[0, :2] + (p[1:] - p[0]) + rng.uniform(-spread, spread, (n - 1, 2))
    robots[:, 2] = rng.uniform(-np.pi, np.pi, n)
    robots[0, :2] = sc.robots[0, :2]
    s = formation.Scenario.from_json(sc.to_json())
    s.robots = robots
    return s


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default=os.path.join(HERE, "..", "fig07-proposed.json"))
    ap.add_argument("--starts", type=int, default=40)
    ap.add_argument("--spread", type=float, default=0.5)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="custom_law.png")
    ap.add_argument("--quick", action="store_true", help="8 starts (the ctest run)")
    a = ap.parse_args()
    if a.quick:
        a.starts = 8
    sc = formation.load(a.scenario)

    # The Python form of (9) gives what the library computes (up to the rounding of x(t) - x(t-1)).
    g = Graph(sc)
    sim = formation.Simulation(sc)
    pos_prev = np.stack([sim.x, sim.y], axis=1).copy()
    for t in range(5):
        sim.step(sim.desired_velocity())
        pos = np.stack([sim.x, sim.y], axis=1).copy()
        mine = paper_law(g, pos, pos - pos_prev, None, sim.desired_velocity()[0])
        assert np.abs(mine - sim.desired_velocity()).max() < 1e-12, "the Python (9) differs from the library's"
        pos_prev = pos

    rng = np.random.default_rng(a.seed)
    starts = [sc] + [random_start(sc, rng, a.spread) for _ in range(a.starts)]
    laws = {"paper's law (9)": paper_law, "smoothed feed-forward": smoothed_law}
    index = {name: [] for name in laws}
    worst = {}
    for s in starts:
        for name, law in laws.items():
            dev = deviation(s, law)
            index[name].append(dev.max())
            if dev.max() >= max(index[name]):
                worst[name] = dev
    analysis = formation.analyze(sc)
    library = formation.estimate(sc, samples=200 if a.quick else 5000, seed=a.seed, spread=a.spread)
    for name in laws:
        print(f"{name:24s} E >= {max(index[name]):.4f} (max over {len(starts)} starts)")
    print(f"formation.estimate (9)   E >= {library['e_estimate']:.4f} ({library['samples']} samples, local search)")
    print(f"Theorem 1 bound (9)      {analysis['theorem1_bound']:.4f}")

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, dev in worst.items():
        left.plot(np.arange(1, len(dev)), dev[1:], label=f"{name} (worst start)")  # x(0) = x*(0)
    left.axhline(analysis["theorem1_bound"], color="k", ls="--", lw=1, label="Theorem 1 bound for (9)")
    left.set_yscale("log")
    left.set_xlabel("t")
    left.set_ylabel(r"$\|x(t) - x^*(t)\|_\infty$")
    left.legend(fontsize=8)
    left.set_title("Deviation from the unquantized twin")
    names = list(laws)
    right.scatter(index[names[0]], index[names[1]], s=14)
    hi = max(max(v) for v in index.values()) * 1.1
    right.plot([0, hi], [0, hi], color="gray", lw=1)
    right.set_xlim(0, hi)
    right.set_ylim(0, hi)
    right.set_xlabel(f"index (19), {names[0]}")
    right.set_ylabel(f"index (19), {names[1]}")
    right.set_title(f"{len(starts)} starts of {os.path.basename(a.scenario)}")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
