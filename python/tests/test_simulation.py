"""formation.Simulation: stepping with desired_velocity() is simulate() bit for
bit; bad u leaves the state unchanged; one step checked by hand."""

import math
import os

import numpy as np
import pytest

import formation
from conftest import EXAMPLES


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


@pytest.mark.parametrize("example", EXAMPLES, ids=os.path.basename)
@pytest.mark.parametrize("quantized", [True, False], ids=["quantized", "unquantized"])
@pytest.mark.parametrize("m", [4, 8])
def test_loop_equals_simulate(example, quantized, m):
    sc = formation.load(example)
    sc.rotation_divisions = m
    r = formation.simulate(sc, quantized=quantized)
    sim = formation.Simulation(sc, quantized=quantized)
    x, y, theta = [sim.x.copy()], [sim.y.copy()], [sim.theta.copy()]
    inputs = []
    for t in range(sc.steps):
        assert sim.t == t
        inputs.append(sim.step(sim.desired_velocity()))
        x.append(sim.x.copy())
        y.append(sim.y.copy())
        theta.append(sim.theta.copy())
    inputs = np.array(inputs)
    assert np.array_equal(bits(x), bits(r["x"]))
    assert np.array_equal(bits(y), bits(r["y"]))
    assert np.array_equal(bits(theta), bits(r["theta"]))
    assert np.array_equal(bits(inputs[:, :, 0]), bits(r["u1"]))
    assert np.array_equal(bits(inputs[:, :, 1]), bits(r["u2"]))
    assert np.array_equal(inputs[:, :, 2], r["u3"])


def test_one_step_by_hand():
    # Robot 2 at the origin heading 0, no neighbour term: u = (0.1, 0) gives
    # v = sat(u + xi_1 = 0) = (0.1, 0), w = (0.1, 0), row "straight" of (8):
    # u_i = (q(0.1), 0, 0) = (0.1, 0, 0) and x_2(1) = x_2(0) + 0.1 e_1.
    sc = formation.load(EXAMPLES[0])
    sim = formation.Simulation(sc)
    x0, y0, th0 = sim.x.copy(), sim.y.copy(), sim.theta.copy()
    u = np.zeros((len(x0), 2))
    u[1] = [0.1 * math.cos(th0[1]), 0.1 * math.sin(th0[1])]
    u[2] = [0.0, 0.4]  # saturated at v-bar = 0.15 in each element
    inputs = sim.step(u)
    assert inputs.shape == (len(x0), 3)
    assert inputs[1, 0] == pytest.approx(0.1, abs=1e-15) and inputs[1, 1] == 0 and inputs[1, 2] == 0
    assert sim.x[1] == pytest.approx(x0[1] + 0.1 * math.cos(th0[1]), abs=1e-12)
    assert sim.y[1] == pytest.approx(y0[1] + 0.1 * math.sin(th0[1]), abs=1e-12)
    assert inputs[2, 0] % sc.step == pytest.approx(0, abs=1e-12) or inputs[2, 0] % sc.step == pytest.approx(sc.step)
    assert abs(inputs[2, 0]) <= 0.15 + sc.step / 2
    for i in (0, 3, 4):  # u = 0 and xi_1 = 0: u_i1 = q(0) = 0, nothing moves
        assert inputs[i, 0] == 0 and sim.x[i] == x0[i] and sim.y[i] == y0[i]


@pytest.mark.parametrize("bad", [np.zeros((4, 2)), np.zeros((5, 3)), np.zeros(10), "u", None])
def test_wrong_shape_raises_and_leaves_the_state(bad):
    sim = formation.Simulation(EXAMPLES[0])
    sim.step(sim.desired_velocity())
    before = (sim.x.copy(), sim.y.copy(), sim.theta.copy(), sim.t, sim.desired_velocity())
    with pytest.raises(ValueError, match=r"^step: u must"):
        sim.step(bad)
    after = (sim.x.copy(), sim.y.copy(), sim.theta.copy(), sim.t, sim.desired_velocity())
    assert all(np.array_equal(a, b) for a, b in zip(before, after))


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_u_raises_and_leaves_the_state(value):
    sim = formation.Simulation(EXAMPLES[0])
    sim.step(sim.desired_velocity())
    u = sim.desired_velocity()
    before = (sim.x.copy(), sim.y.copy(), sim.theta.copy(), sim.t, u.copy())
    u[3, 1] = value
    with pytest.raises(ValueError, match=r"^step: u\[3, 1\] \(robot 4\) is not finite$"):
        sim.step(u)
    after = (sim.x.copy(), sim.y.copy(), sim.theta.copy(), sim.t, sim.desired_velocity())
    assert all(np.array_equal(a, b) for a, b in zip(before, after))
    # and the loop goes on exactly as if nothing had happened
    r = formation.simulate(EXAMPLES[0])
    while sim.t < r["u1"].shape[0]:
        sim.step(sim.desired_velocity())
    assert np.array_equal(bits(sim.x), bits(r["x"][-1]))


def test_state_arrays_are_read_only_copies():
    sim = formation.Simulation(EXAMPLES[0])
    x = sim.x
    with pytest.raises(ValueError):
        x[0] = 1.0
    sim.step(sim.desired_velocity())
    assert not np.array_equal(x, sim.x)  # a copy of the state at t = 0: appending it needs no .copy()
    assert np.array_equal(x, formation.simulate(EXAMPLES[0])["x"][0])


def test_desired_velocity_past_the_horizon():
    sc = formation.load(EXAMPLES[0])
    sc.steps = 2
    sim = formation.Simulation(sc)
    sim.step(sim.desired_velocity())
    sim.step(sim.desired_velocity())
    with pytest.raises(ValueError, match=r"^desired_velocity: t = 2 is past the horizon"):
        sim.desired_velocity()
    sim.step(np.zeros((5, 2)))  # a law of the caller's own may go on
    assert sim.t == 3


def test_leader_follows_d1():
    sc = formation.load(EXAMPLES[0])
    u = formation.Simulation(sc).desired_velocity()
    assert tuple(u[0]) == (0.02, 0.0)  # d_1(0) = [0.02, 0.03 sin(0.05 t)]
