#!/usr/bin/env python3
"""The closed loop (1), (6)-(9) in numpy, as a baseline for `formation-cli simulate`.

    numpy_simulate.py SCENARIO.json [--steps N] [--same-work]

Without --same-work: the quantized system alone (what a researcher would write
first). With --same-work: also the unquantized twin and, at every step, the
figures the CLI prints (closest pair with a scipy k-d tree, ||x - x*||_inf,
saturation). Proposed law (9) without collision avoidance only (what the
benchmark scenarios use); leader velocity d_1(t) is evaluated with Python's
math for the expressions `formation-cli generate` writes. Prints one JSON line
with the CPU seconds of the loop and robot-steps per second.
"""
import argparse
import json
import math
import time

import numpy as np

PI = math.pi


def wrap(a):
    r = np.fmod(a + PI, 2 * PI)
    r = np.where(r <= 0, r + 2 * PI, r)
    return np.where((a > -PI) & (a <= PI), a, r - PI)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario")
    ap.add_argument("--steps", type=int, default=None)
    ap.add_argument("--same-work", action="store_true")
    args = ap.parse_args()
    sc = json.load(open(args.scenario))
    if sc["controller"]["law"] != "proposed" or sc.get("collision_avoidance", {}).get("enabled", False):
        raise SystemExit("numpy_simulate.py: proposed law without avoidance only")
    steps = args.steps or sc["simulation"]["steps"]
    n = len(sc["robots"])
    kappa, vbar, s = (sc["controller"][k] for k in ("kappa", "vbar", "step"))
    p = np.array(sc["formation"], dtype=float).reshape(-1, 2)
    e = np.array(sc["edges"], dtype=np.int64).reshape(-1, 2) - 1
    e = e[e[:, 1] != 0]  # the leader ignores its in-edges
    j, i = e[:, 0], e[:, 1]
    deg = np.maximum(np.bincount(i, minlength=n), 1).astype(float)
    rx, ry = p[i, 0] - p[j, 0], p[i, 1] - p[j, 1]
    env = {"t": 0.0, "sin": math.sin, "cos": math.cos, "sqrt": math.sqrt, "exp": math.exp, "pi": PI}
    lv = sc["leader_velocity"]
    d1 = [(eval(lv["x"], {}, dict(env, t=t)), eval(lv["y"], {}, dict(env, t=t))) for t in range(steps)]

    def state():
        x = np.array([r["x"] for r in sc["robots"]])
        y = np.array([r["y"] for r in sc["robots"]])
        th = np.array([r["theta"] for r in sc["robots"]])
        return [x, y, th, np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)]  # x, y, theta, yx, yy, ex, ey

    def desired(st, t):
        x, y, _, yx, yy, _, _ = st
        ux = np.bincount(i, yx[j] - kappa * (x[i] - x[j] - rx), minlength=n) / deg
        uy = np.bincount(i, yy[j] - kappa * (y[i] - y[j] - ry), minlength=n) / deg
        ux[0], uy[0] = d1[t]
        return ux, uy

    # Rows of (8) by the sector of w2: sign of u1, u2, u3.
    sign = np.array([1, 1, 1, 1, -1, -1, -1, -1], dtype=float)
    u2row = np.array([0, 0, PI / 4, PI / 4, 0, PI / 4, PI / 4, 0])
    u3row = np.array([0, 1, 0, 1, 1, 0, 1, 0], dtype=float)
    # sector index of w2 by octant [-pi, -7pi/8) ... -> row
    edges8 = np.array([-7, -5, -3, -1, 1, 3, 5, 7]) * PI / 8
    octant_row = np.array([7, 5, 1, 3, 0, 2, 4, 6, 7])

    def quantized_step(st, t):
        x, y, th, yx, yy, ex, ey = st
        ux, uy = desired(st, t)
        vx, vy = np.clip(-ex + ux, -vbar, vbar), np.clip(-ey + uy, -vbar, vbar)
        w1 = np.hypot(vx, vy)
        w2 = wrap(np.arctan2(vy, vx) - th)
        row = octant_row[np.searchsorted(edges8, w2, side="right")]
        u1 = s * np.floor(sign[row] * w1 / s + 0.5)
        u2, u3 = u2row[row], u3row[row]
        phi = th + u2
        c, sn = np.cos(phi), np.sin(phi)
        gx, gy = u1 * ((1 - u3) * c + u3 * sn), u1 * ((1 - u3) * sn - u3 * c)
        sat = np.any((vx != -ex + ux) | (vy != -ey + uy))
        return [x + gx, y + gy, wrap(th + u2), gx, gy, gx - vx, gy - vy], sat

    def twin_step(st, t):
        x, y, th, yx, yy, ex, ey = st
        ux, uy = desired(st, t)
        vx, vy = np.clip(-ex + ux, -vbar, vbar), np.clip(-ey + uy, -vbar, vbar)
        np.hypot(vx, vy)  # u1 of the twin
        sat = np.any((vx != -ex + ux) | (vy != -ey + uy))
        return [x + vx, y + vy, th, vx, vy, 0 * vx, 0 * vy], sat

    if args.same_work:
        from scipy.spatial import cKDTree
    q, tw = state(), state()
    perf = 0.0
    best = math.inf
    t0 = time.process_time()
    for t in range(steps + 1):
        if args.same_work:
            perf = max(perf, float(np.max(np.maximum(np.abs(q[0] - tw[0]), np.abs(q[1] - tw[1])))))
            dist, _ = cKDTree(np.column_stack((q[0], q[1]))).query(np.column_stack((q[0], q[1])), k=2)
            best = min(best, float(dist[:, 1].min()))
        if t == steps:
            break
        q, _ = quantized_step(q, t)
        if args.same_work:
            tw, _ = twin_step(tw, t)
    cpu = time.process_time() - t0
    print(json.dumps({"robots": n, "steps": steps, "same_work": args.same_work, "cpu_s": cpu,
                      "robot_steps_per_s": n * steps / cpu, "performance_index": perf, "min_distance": best}))


if __name__ == "__main__":
    main()
