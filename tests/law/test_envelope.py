"""The actuator envelope (swarm_mj.law.envelope): the declared bound holds the plant, the growth gain
bounds its Jacobian, the governor keeps the command inside, and the mechanism stops the finite-time
escape that a fixed gain meets (the isolated robot of merging's seed 503 and narrow_space at 7 m/s)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from swarm_mj.geometry import regions
from swarm_mj.law import envelope as env
from swarm_mj.law import paper as ctl
from swarm_mj.law import paper_compiled as compiled
from swarm_mj.law.params import ControllerParams
from swarm_mj.plant.forces import Plant

PAPER = Plant("paper", {}, "paper", {}, np.array([0.999]))
TERMS = PAPER.declared_bound()


def test_the_declared_bound_holds_the_plant_everywhere():
    rng = np.random.default_rng(0)
    v = rng.uniform(-9.0, 9.0, (20_000, 2))
    for t in rng.uniform(0.0, 30.0, 20):
        plant = Plant("paper", {}, "paper", {}, rng.uniform(0.0, 1.0, len(v)))
        assert np.all(np.abs(plant.accel(float(t), v)) <= env.bound(TERMS, v) + 1e-12)
    # and it is tight: with w = 0 and v >= 0 it is f itself
    bare = Plant("paper", {}, "none", {}, np.zeros(len(v)))
    np.testing.assert_allclose(env.bound(bare.declared_bound(), np.abs(v)), bare.f(np.abs(v)), rtol=1e-12)


def test_the_bound_of_other_models():
    drag = Plant("linear_drag", {"c": -0.4}, "none", {}, np.zeros(3))
    v = np.array([[1.0, -2.0], [0.0, 3.0], [-4.0, 0.5]])
    np.testing.assert_allclose(env.bound(drag.declared_bound(), v), 0.4 * np.abs(v))
    assert Plant("none", {}, "none", {}, np.zeros(1)).declared_bound().shape == (0, 4)


def test_the_growth_gain_bounds_the_plant_between_any_two_velocities_in_its_box():
    rng = np.random.default_rng(1)
    bare = Plant("paper", {}, "none", {}, np.zeros(1))
    a, b = rng.uniform(-8.0, 8.0, (2, 50_000, 2))
    corner = np.maximum(np.abs(a), np.abs(b))
    gain = env.growth_gain(bare.declared_bound(), corner)
    change = np.linalg.norm(bare.f(a) - bare.f(b), axis=1)
    assert np.all(change <= gain * np.linalg.norm(a - b, axis=1) * (1 + 1e-12) + 1e-12)
    # not a loose constant: somewhere the bound is within 10% of the change
    assert np.max(change / np.maximum(gain * np.linalg.norm(a - b, axis=1), 1e-12)) > 0.9
    # at the paper scenarios' cruise, (5, 0) m/s, it is small against k_v beta = 8 1/s
    assert env.growth_gain(bare.declared_bound(), np.array([[5.0, 0.0]]))[0] == pytest.approx(0.2, abs=0.02)


def test_the_governor_keeps_the_command_inside_and_gives_up_nothing_it_need_not():
    rng = np.random.default_rng(2)
    n = 5_000
    v_r = np.column_stack([rng.uniform(-8, 8, n), rng.uniform(-6, 6, n)])
    offset = rng.uniform(-3.0, 3.0, (n, 2))
    limit = 22.5
    lam = env.governor(TERMS, v_r, offset, limit)
    assert np.all((lam >= 0.0) & (lam <= 1.0))
    inside = env.bound(TERMS, v_r).max(axis=1) <= limit
    command = v_r + lam[:, None] * offset
    assert np.all(env.bound(TERMS, command[inside]).max(axis=1) <= limit)
    whole = env.bound(TERMS, v_r + offset).max(axis=1) <= limit
    assert np.all(lam[whole] == 1.0) and whole.sum() > 100
    # a reference outside the set: the command is no worse than the reference itself
    lost = ~inside & ~whole
    assert lost.sum() > 100
    assert np.all(env.bound(TERMS, command[lost]).max(axis=1)
                  <= np.maximum(limit, env.bound(TERMS, v_r[lost]).max(axis=1)))
    cut = inside & ~whole
    assert cut.sum() > 100
    # where it cuts, it cuts at the boundary: a little more of the offset would leave the set
    more = v_r[cut] + (lam[cut] + 1e-6)[:, None] * offset[cut]
    assert np.mean(env.bound(TERMS, more).max(axis=1) > limit) > 0.99


def _isolated_robot(params: ControllerParams, v0, v_r, rel, duration=3.0, force_limit=30.0):
    """One robot with no neighbours, far outside its circle (the shape offset at its bound),
    integrated under the paper's plant with the actuators clipping at force_limit per axis.
    Returns the largest speed reached, m/s, and the final velocity error about the command."""
    dt, sub = 0.01, 5
    plant = Plant("paper", {}, "paper", {}, np.array([0.7]))
    envelope = env.Envelope(plant.declared_bound(), force_limit)
    state = ctl.initial_state(params, 1)
    p, v = np.array([rel], float), np.array([v0], float)
    top = 0.0
    for k in range(int(duration / dt)):
        obs = ctl.Observation(p, v, np.zeros(2), np.asarray(v_r, float), regions.circle(5.0),
                              np.ones(1, bool), envelope=envelope)
        out, state = ctl.step(params, state, obs, dt, in_place=True)
        u = np.clip(out.u, -force_limit, force_limit)
        for j in range(sub):
            t = k * dt + j * dt / sub
            v = v + (dt / sub) * (u + plant.accel(t, v))
            p = p + (dt / sub) * v
            top = max(top, float(np.linalg.norm(v)))
            if top > 100.0:
                return top, np.inf
        p = p - np.asarray(v_r) * dt  # the robot stays far out: its shape offset keeps its bound
    return top, float(np.linalg.norm(out.e_s))


def test_the_envelope_stops_the_escape_that_a_fixed_gain_meets():
    # merging's seed 503: a robot of group B alone, asked for v_r + 2 m/s towards its circle while
    # v_x is already 6.5 m/s; with k_v beta = 8 1/s there is no v_y equilibrium and f_y ~ v_x^2 v_y^2
    # outgrows the actuators within 1.5 s
    far = [-60.0, -80.0]  # the shape offset points along (0.6, 0.8): v_c = (6.2, 1.73) m/s
    without = replace(ControllerParams(), envelope=False)
    top, _ = _isolated_robot(without, [0.26, 0.11], [5.0, 0.13], far)
    assert top > 100.0
    top, err = _isolated_robot(ControllerParams(), [0.26, 0.11], [5.0, 0.13], far)
    assert top < 8.0 and err < 1.0


def test_the_governor_caps_a_command_the_actuators_cannot_hold():
    # moving along y at 5 m/s and asked for 2 m/s more: 0.1 v_y^3 would take 34 N of 30 at 7 m/s
    top, _ = _isolated_robot(ControllerParams(), [0.0, 5.0], [0.0, 5.0], [0.0, -80.0])
    cap = np.cbrt((0.75 * 30.0 - 0.3) / 0.1)  # the envelope's share of the actuators
    assert 5.5 < top < cap + 0.3


def _copy(state: ctl.ControllerState) -> ctl.ControllerState:
    assert state.ranges is not None
    return ctl.ControllerState(state.weights.copy(), state.ranges.copy())


def test_the_compiled_step_governs_as_the_reference_does():
    # a swarm fast enough that the governor cuts most offsets and the growth gain is large
    rng = np.random.default_rng(5)
    n = 40
    p = rng.uniform(-12.0, 12.0, (n, 2))
    v = rng.uniform(-6.0, 6.0, (n, 2))
    envelope = env.Envelope(TERMS, 30.0)
    obs = ctl.Observation(p, v, np.zeros(2), np.array([0.0, 5.0]), regions.ellipse(4.0, 6.0, 0.3),
                          np.ones(n, bool), envelope=envelope)
    lam_cut = 0
    for params in (ControllerParams(), ControllerParams(range_mode="fixed"),
                   ControllerParams(shape_mode="force"), ControllerParams(apf_mode="force"),
                   ControllerParams(envelope_share=0.4)):
        state = ctl.initial_state(params, n)
        state = ctl.ControllerState(rng.normal(scale=0.3, size=state.weights.shape), state.ranges)
        a, _ = ctl.step(params, _copy(state), obs, 0.01)
        b, _ = compiled.step(params, _copy(state), obs, 0.01)
        np.testing.assert_allclose(b.u, a.u, rtol=0, atol=1e-12 * np.max(np.abs(a.u)))
        np.testing.assert_allclose(b.e_s, a.e_s, rtol=0, atol=1e-12 * np.max(np.abs(a.e_s)))
        off = replace(params, envelope=False)
        c, _ = ctl.step(off, _copy(state), obs, 0.01)
        lam_cut += int(np.sum(np.abs(c.u - a.u) > 1e-6))
    assert lam_cut > n  # the envelope changed the forces of many robots
