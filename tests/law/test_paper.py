"""The control law on a few robots, without MuJoCo."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from chase import chase

from swarm_mj.geometry import regions
from swarm_mj.law import paper as ctl

PARAMS = ctl.ControllerParams()
# eq. (9)-(15) as written: one fixed detection range, the APF as a force
LITERAL = ctl.ControllerParams(range_mode="fixed", apf_mode="force")
CIRCLE = regions.circle(5.0)


def _obs(p, v, shape=CIRCLE, v_r=(0.0, 0.0), active=None):
    p = np.asarray(p, dtype=float)
    return ctl.Observation(
        p,
        np.asarray(v, dtype=float),
        np.zeros(2),
        np.asarray(v_r, dtype=float),
        shape,
        np.ones(len(p), bool) if active is None else np.asarray(active),
    )


def _step(params, obs, state=None):
    state = state or ctl.initial_state(params, len(obs.positions))
    return ctl.step(params, state, obs, 0.01)


def test_robot_at_rest_inside_alone_gets_no_control():
    out, _ = _step(PARAMS, _obs([[1.0, 1.0]], [[0.0, 0.0]]))
    np.testing.assert_array_equal(out.u, 0.0)


def test_robot_outside_is_pulled_toward_the_region_with_bounded_shape_action():
    far = [[0.0, 40.0]]
    force = replace(PARAMS, shape_mode="force", network=False)
    out, _ = _step(force, _obs(far, [[0.0, 0.0]]))
    assert out.u[0, 0] == 0.0 and out.u[0, 1] == -force.shape_accel_max
    unbounded = replace(force, shape_accel_max=np.inf)
    out2, _ = _step(unbounded, _obs(far, [[0.0, 0.0]]))
    # eq. (6)-(8) in the paper's scaling: grad G = (d^2 - r^2) * 2 (p - p_r)
    assert out2.u[0, 1] == -PARAMS.k_g * (40.0**2 - 25.0) * 2 * 40.0
    # velocity mode: the offset v_is enters e_ivr, so at rest u = k_v beta v_is, |v_is| = bound
    velocity = replace(PARAMS, network=False)
    out3, _ = _step(velocity, _obs(far, [[0.0, 0.0]]))
    np.testing.assert_allclose(out3.e_s[0], [0.0, PARAMS.beta * PARAMS.shape_speed_max])
    np.testing.assert_allclose(out3.u[0], [0.0, -PARAMS.k_v * PARAMS.beta * PARAMS.shape_speed_max])


def test_velocity_mode_is_eq_20_inside_the_region():
    p, v = [[1.0, -2.0], [3.0, 0.5]], [[0.3, -0.2], [1.0, 1.0]]
    state = ctl.ControllerState(np.random.default_rng(9).normal(size=(2, len(ctl.rbf_centres(PARAMS)), 2)))
    a, sa = _step(PARAMS, _obs(p, v), state)
    b, sb = _step(replace(PARAMS, shape_mode="force"), _obs(p, v), state)
    np.testing.assert_array_equal(a.u, b.u)
    np.testing.assert_array_equal(sa.weights, sb.weights)


def test_apf_repels_symmetrically_within_detection_range_only():
    d = LITERAL.detection_range
    near = _step(LITERAL, _obs([[0.0, 0.0], [0.8 * d, 0.0]], [[0.0, 0.0], [0.0, 0.0]]))[0]
    assert near.u[0, 0] < 0 < near.u[1, 0]
    np.testing.assert_allclose(near.u.sum(axis=0), 0.0, atol=1e-12)  # equal and opposite
    # eq. (9)-(12): |u| = 2 k_q c / r^3
    r = 0.8 * d
    assert np.isclose(abs(near.u[1, 0]), 2 * LITERAL.k_q * LITERAL.apf_c / r**3)
    apart = _step(LITERAL, _obs([[0.0, 0.0], [1.01 * d, 0.0]], [[0.0, 0.0], [0.0, 0.0]]))[0]
    np.testing.assert_array_equal(apart.u, 0.0)


def test_velocity_consensus_error_matches_eq_13_to_15():
    p = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [3.0, 3.0]]  # all inside the circle
    v = [[1.0, 0.0], [0.0, 2.0], [-1.0, 0.5], [3.0, 3.0]]
    v_r = np.array([0.5, 0.5])
    out, _ = _step(LITERAL, _obs(p, v, v_r=v_r))
    va = np.asarray(v)
    expected = np.zeros((4, 2))
    neighbours = {0: [1, 2], 1: [0, 2], 2: [0, 1], 3: []}  # 1-2 are 1.41 m apart, within 1.5 m
    for i, js in neighbours.items():
        expected[i] = sum((va[i] - va[j] for j in js), np.zeros(2)) + LITERAL.beta * (va[i] - v_r)
    np.testing.assert_allclose(out.e_s, expected)
    assert out.degree.tolist() == [2, 2, 2, 0]


def test_permuting_robots_permutes_the_output():
    rng = np.random.default_rng(0)
    p = rng.uniform(-6, 6, (30, 2))
    v = rng.uniform(-2, 2, (30, 2))
    state = ctl.ControllerState(rng.normal(size=(30, len(ctl.rbf_centres(PARAMS)), 2)))
    out, new = _step(PARAMS, _obs(p, v), state)
    perm = rng.permutation(30)
    out_p, new_p = _step(PARAMS, _obs(p[perm], v[perm]), ctl.ControllerState(state.weights[perm]))
    np.testing.assert_allclose(out_p.u, out.u[perm], atol=1e-12)
    np.testing.assert_allclose(new_p.weights, new.weights[perm], atol=1e-12)


def test_adaptive_law_eq_21_one_euler_step():
    params = PARAMS
    obs = _obs([[2.0, 0.0]], [[2.0, -1.0]])  # inside: no shape term
    centres = ctl.rbf_centres(params)
    w0 = np.random.default_rng(5).normal(size=(1, len(centres), 2))
    out, new = ctl.step(params, ctl.ControllerState(w0), obs, 0.01)
    mu = np.concatenate([np.zeros(2), obs.velocities[0]])  # no neighbours: e_iv = 0
    phi = np.exp(-np.sum((mu - centres) ** 2, axis=1) / params.rbf_width**2)
    e_s = params.beta * obs.velocities[0]
    expected = w0[0] + 0.01 * params.gamma * (np.outer(phi, e_s) * params.beta - params.k_F * w0[0])
    np.testing.assert_allclose(new.weights[0], expected, rtol=1e-12)
    np.testing.assert_allclose(out.f_hat[0], phi @ w0[0], rtol=1e-12)


def test_in_place_step_equals_the_pure_step_across_blocks_and_failures():
    rng = np.random.default_rng(7)
    n = 2 * ctl.ADAPTIVE_LAW_BLOCK + 11  # three blocks, the last one partial
    p, v = rng.uniform(-10, 10, (n, 2)), rng.uniform(-3, 3, (n, 2))
    w0 = rng.normal(size=(n, len(ctl.rbf_centres(PARAMS)), 2))
    for active in (np.ones(n, bool), rng.random(n) < 0.4):
        obs = _obs(p, v, v_r=(1.0, 0.5), active=active)
        pure_out, pure = ctl.step(PARAMS, ctl.ControllerState(w0.copy()), obs, 0.01)
        state = ctl.ControllerState(w0.copy())
        out, new = ctl.step(PARAMS, state, obs, 0.01, in_place=True)
        assert new.weights is state.weights  # no new (N, n, 2) array
        np.testing.assert_array_equal(new.weights, pure.weights)
        np.testing.assert_array_equal(new.weights[~active], w0[~active])  # failed robots frozen
        np.testing.assert_array_equal(out.u, pure_out.u)
        # the per-robot norms the step reports are those of the new weights
        expected = np.where(active, np.sum(pure.weights**2, axis=(1, 2)), 0.0)
        np.testing.assert_allclose(out.weight_norm_sq, expected, rtol=1e-12)


def test_network_off_freezes_weights_and_drops_the_estimate():
    params = replace(PARAMS, network=False)
    obs = _obs([[7.0, 0.0]], [[2.0, -1.0]])
    w0 = np.ones((1, len(ctl.rbf_centres(params)), 2))
    out, new = _step(params, obs, ctl.ControllerState(w0))
    np.testing.assert_array_equal(new.weights, w0)
    np.testing.assert_array_equal(out.f_hat, 0.0)


def test_inactive_robots_are_neither_controlled_nor_sensed():
    p = [[0.0, 0.0], [0.5, 0.0]]
    out, _ = _step(PARAMS, _obs(p, [[0.0, 0.0], [0.0, 0.0]], active=[True, False]))
    np.testing.assert_array_equal(out.u, 0.0)
    assert out.degree.tolist() == [0, 0]


def test_separable_rbf_basis_equals_the_distance_form_of_eq_19():
    mu = np.random.default_rng(11).uniform(-12, 12, (50, 4))
    centres = ctl.rbf_centres(PARAMS)
    np.testing.assert_allclose(
        ctl.rbf_features_grid(PARAMS, mu),
        ctl.rbf_features(centres, PARAMS.rbf_width, mu),
        rtol=1e-9,
        atol=1e-300,
    )
    # and both equal eq. (19) written out on the grid of centres
    for m in mu[:5]:
        np.testing.assert_allclose(ctl.rbf_features_grid(PARAMS, m[None, :])[0], _phi(PARAMS, m), rtol=1e-9,
                                   atol=1e-300)


def _velocity_apf(**kw):
    return replace(PARAMS, apf_mode="velocity", network=False, **kw)


def test_velocity_apf_is_eq_12_to_15_when_no_neighbour_is_in_range():
    p, v = [[0.0, 0.0], [3.0, 0.0]], [[0.4, -0.2], [-1.0, 0.5]]  # 3 m apart, range 1.5 m
    force, _ = _step(replace(PARAMS, network=False), _obs(p, v, v_r=(1.0, 0.0)))
    velocity, _ = _step(_velocity_apf(), _obs(p, v, v_r=(1.0, 0.0)))
    np.testing.assert_array_equal(velocity.u, force.u)


def test_velocity_apf_is_a_bounded_gradient_flow_with_no_feedback_against_it():
    params = _velocity_apf()
    p = np.array([[0.0, 0.0], [1.0, 0.0]])  # 1 m apart: -k_q grad Psi = 2 k_q c / r^3 = 16 m/s^2
    push = min(2 * params.k_q * params.apf_c / 1.0**3, params.apf_accel_max)
    v_ic = min(params.apf_speed_gain * push, params.apf_speed_max)
    # robots moving apart exactly at v_r + v_ic: e_iv = e_ivr = 0, so u = 0 (the force mode would
    # push them further and its consensus would brake them)
    v = np.array([[1.0 - v_ic, 0.0], [1.0 + v_ic, 0.0]])
    out, _ = _step(params, _obs(p, v, v_r=(1.0, 0.0)))
    np.testing.assert_allclose(out.e_s, 0.0, atol=1e-12)
    np.testing.assert_allclose(out.u, 0.0, atol=1e-12)
    # at rest: e_iv = -(v_ic - v_jc) and e_ivr = -v_ic, so u drives them apart, symmetrically
    out, _ = _step(params, _obs(p, np.zeros((2, 2))))
    assert out.u[0, 0] < 0 < out.u[1, 0] and np.isclose(out.u[0, 0], -out.u[1, 0])


def test_velocity_apf_never_holds_a_robot_outside_its_region():
    params = _velocity_apf()
    # robot 0 just outside the circle (r = 5 m), robot 1 inside, 0.8 m closer to the centre: the
    # APF pushes 0 outward, the region term pulls it in; the outward part is dropped
    p = np.array([[5.3, 0.0], [4.5, 0.0]])
    out, _ = _step(params, _obs(p, np.zeros((2, 2))))
    assert out.u[0, 0] < 0  # towards the region
    shape = ctl.shape_term(params, CIRCLE, p)
    v_ic = ctl.apf_velocity_offset(params, np.array([[30.0, 0.0], [0.0, 0.0]]), shape)
    assert np.einsum("k,k->", v_ic[0], shape[0]) >= 0
    assert np.linalg.norm(shape[0] + v_ic[0]) <= params.shape_speed_max + 1e-12
    assert np.linalg.norm(v_ic, axis=1).max() <= params.apf_speed_max + 1e-12


def test_apf_taper_fades_the_push_to_zero_at_the_range_and_leaves_the_near_field():
    tapered = replace(LITERAL, apf_taper=0.2, network=False)
    d = LITERAL.detection_range
    r = np.array([0.5 * d, 0.8 * d, 0.9 * d, 0.999 * d, d])
    f = ctl.range_taper(tapered, r, d)
    np.testing.assert_array_equal(f[:2], 1.0)  # inside (1 - 0.2) d: eq. (9) unchanged
    assert 0.0 < f[3] < f[2] < 1.0 and f[4] == 0.0  # smooth fade to zero at d, no jump
    # smoothstep(x) = 3x^2 - 2x^3 of x = (d - r) / (0.2 d): x = 1/2 at 0.9 d, 1/200 at 0.999 d
    assert f[2] == pytest.approx(0.5, rel=1e-12)
    assert f[3] == pytest.approx(3 / 200**2 - 2 / 200**3, rel=1e-9)
    untapered = ctl.range_taper(LITERAL, r, d)
    assert untapered.shape == r.shape
    np.testing.assert_array_equal(untapered, 1.0)  # apf_taper = 0: eq. (9)
    np.testing.assert_array_equal(ctl.range_taper(tapered, np.array([1.2 * d, 3 * d]), d), 0.0)  # beyond d
    # a pair at 0.9 d: the push is eq. (12)'s, times the factor
    p = [[0.0, 0.0], [0.9 * d, 0.0]]
    plain, _ = _step(replace(LITERAL, network=False), _obs(p, np.zeros((2, 2))))
    faded, _ = _step(tapered, _obs(p, np.zeros((2, 2))))
    np.testing.assert_allclose(faded.u, plain.u * f[2], rtol=1e-12)


# --- the law against eq. (15), (19)-(21) computed here, independently of the package's own output ---

def _phi(params, mu):
    """eq. (19) over the grid of centres (e_iv levels x e_iv levels x e_ivr levels x e_ivr levels)."""
    nb, tr = params.rbf_neighbor_levels, params.rbf_tracking_levels
    centres = np.array([(a, b, c, d) for a in nb for b in nb for c in tr for d in tr])
    return np.exp(-np.sum((np.asarray(mu) - centres) ** 2, axis=1) / params.rbf_width**2)


def test_u_is_eq_20_with_and_without_the_network_on_one_robot():
    # one robot inside the region (grad G = 0), no neighbour (no APF, e_iv = 0): eq. (20) is
    # u = -k_v beta (v - v_r) - Phi^T phi(mu), mu = (0, 0, v - v_r)
    p, v, v_r = [[1.0, -0.5]], [[1.7, -2.2]], np.array([0.4, 0.3])
    n = len(ctl.rbf_centres(PARAMS))
    w = np.random.default_rng(3).normal(0.0, 2.0, size=(1, n, 2))
    e_vr = np.asarray(v[0]) - v_r
    f_hat = _phi(PARAMS, [0.0, 0.0, *e_vr]) @ w[0]
    assert np.linalg.norm(f_hat) > 1.0  # the network's output is large enough to matter
    on, _ = _step(PARAMS, _obs(p, v, v_r=v_r), ctl.ControllerState(w.copy()))
    np.testing.assert_allclose(on.f_hat[0], f_hat, rtol=1e-12)
    np.testing.assert_allclose(on.u[0], -PARAMS.k_v * PARAMS.beta * e_vr - f_hat, rtol=1e-12)
    off, _ = _step(replace(PARAMS, network=False), _obs(p, v, v_r=v_r), ctl.ControllerState(w.copy()))
    np.testing.assert_allclose(off.u[0], -PARAMS.k_v * PARAMS.beta * e_vr, rtol=1e-12)
    np.testing.assert_allclose(on.u[0] - off.u[0], -f_hat, rtol=1e-10)


def test_one_step_of_eq_21_by_hand_with_neighbours():
    # three robots in a row 1 m apart (range 1.5 m): 0-1 and 1-2 are neighbours, 0-2 are not
    params = replace(PARAMS, detection_range=1.5, gamma=2.0, k_F=0.7, beta=0.6, k_v=3.0)
    p = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]
    v = [[1.0, 0.5], [0.0, -1.0], [2.0, 1.0]]
    v_r = np.array([0.5, 0.0])
    n = len(ctl.rbf_centres(params))
    w0 = np.random.default_rng(8).normal(size=(3, n, 2))
    out, new = ctl.step(params, ctl.ControllerState(w0.copy()), _obs(p, v, v_r=v_r), 0.02)
    # robot 1: e_iv = (v1 - v0) + (v1 - v2) = (-1, -1.5) + (-2, -2) = (-3, -3.5); e_ivr = (-0.5, -1);
    # d_1 = 2; e_s = e_iv + beta e_ivr = (-3.3, -4.1)
    e_iv, e_ivr, d1 = np.array([-3.0, -3.5]), np.array([-0.5, -1.0]), 2
    e_s = e_iv + 0.6 * e_ivr
    np.testing.assert_allclose(out.e_s[1], [-3.3, -4.1], rtol=1e-12)
    assert out.degree.tolist() == [1, 2, 1]
    phi = _phi(params, [*e_iv, *e_ivr])
    # eq. (21), one explicit Euler step of 0.02 s: Phi += dt gamma (phi e_s^T (d + beta) - k_F Phi)
    expected = w0[1] + 0.02 * 2.0 * (np.outer(phi, e_s) * (d1 + 0.6) - 0.7 * w0[1])
    np.testing.assert_allclose(new.weights[1], expected, rtol=1e-12, atol=1e-14)
    # and eq. (20) for that robot: the APF pushes it from both sides equally (they cancel)
    np.testing.assert_allclose(out.u[1], -3.0 * e_s - phi @ w0[1], rtol=1e-12, atol=1e-12)


def test_the_leakage_of_eq_21_settles_at_its_closed_form():
    # Inputs held fixed: dPhi/dt = gamma (phi e_s (d + beta) - k_F Phi) has the solution
    # Phi(t) = Phi* + (Phi(0) - Phi*) exp(-gamma k_F t), Phi* = phi e_s^T (d + beta) / k_F, and its
    # explicit Euler steps of dt are Phi_k = Phi* + (Phi_0 - Phi*) (1 - dt gamma k_F)^k exactly.
    params = replace(PARAMS, gamma=1.5, k_F=0.8, beta=0.7)
    p, v, v_r = [[0.5, 0.5]], [[1.2, -0.8]], np.zeros(2)
    n = len(ctl.rbf_centres(params))
    w0 = np.random.default_rng(4).normal(size=(1, n, 2))
    e_s = 0.7 * np.array([1.2, -0.8])
    star = np.outer(_phi(params, [0.0, 0.0, 1.2, -0.8]), e_s) * (0 + 0.7) / 0.8
    state, dt = ctl.ControllerState(w0.copy()), 0.01
    for k in range(1, 501):
        _, state = ctl.step(params, state, _obs(p, v, v_r=v_r), dt)
        if k in (1, 10, 100, 500):
            discrete = star + (w0[0] - star) * (1.0 - dt * 1.5 * 0.8) ** k
            np.testing.assert_allclose(state.weights[0], discrete, rtol=1e-9, atol=1e-12)
            continuous = star + (w0[0] - star) * np.exp(-1.5 * 0.8 * k * dt)
            # first-order method: error O(dt gamma k_F) relative to the transient
            assert np.abs(state.weights[0] - continuous).max() <= 0.01 * np.abs(w0[0] - star).max()
    # after 5 s (6 time constants) the weights are at Phi* to within 0.3% of the start's distance
    assert np.abs(state.weights[0] - star).max() <= 3e-3 * np.abs(w0[0] - star).max()


def test_weights_stay_below_a_bound_set_by_the_inputs_alone():
    # Ten robots 4 m apart (no neighbours: d_i = 0, e_iv = 0), inside the region, v_r = 0: e_is =
    # beta v_i, and with 0 < phi_k <= 1 eq. (21) keeps |Phi_kj| <= beta^2 max|v_j| / k_F. The velocities
    # are all positive, so without the leakage the weights would grow without bound.
    params = replace(LITERAL, detection_range=1.5)  # a fixed range: 4 m apart senses no one
    rng = np.random.default_rng(6)
    p = np.stack([np.arange(10) * 4.0 - 18.0, np.zeros(10)], axis=1)
    region = regions.circle(30.0)
    v_max = 3.0
    state = ctl.initial_state(params, 10)
    for _ in range(3000):  # 30 s, 15 leakage time constants 1 / (gamma k_F)
        v = rng.uniform(0.5, v_max, (10, 2))
        out, state = ctl.step(params, state, _obs(p, v, shape=region), 0.01)
        assert out.degree.max() == 0
    bound = params.beta**2 * v_max / params.k_F
    assert np.isfinite(state.weights).all() and np.abs(state.weights).max() <= bound
    # and the weights do approach it (the adaptive law is not idle)
    assert np.abs(state.weights).max() >= 0.3 * bound


# --- the adaptive detection range (§3.2, §4.2): per-robot ranges, directed sensing, c_i, images ---

def _adaptive(**kw):
    # the APF as a force and the image at twice the gap (boundary_image_factor 2): the forms the
    # references below are written for; the defaults' velocity offset is tested on its own
    base = dict(range_mode="adaptive", apf_mode="force", boundary_image_factor=2.0, network=False,
                boundary_images=False, apf_taper=0.0,
                apf_accel_max=1e6, apf_scales_with_range=True, detection_range=1.2, apf_c=2.0, k_q=1.5,
                k_v=4.0, beta=0.8, range_time_constant=0.5)
    base.update(kw)
    return replace(PARAMS, **base)


def test_adaptive_step_senses_within_each_robots_own_range_with_c_growing_like_d_cubed():
    # Robots 1.25 m apart in a row, each with its own range: robot 0 (d = 1 m) senses no one,
    # robot 1 (d = 1.5 m) senses 0 and 2 (exactly 1.5 m away: within), robot 2 (d = 1.5 m) senses 1.
    # eq. (9)-(12) per sensing robot i with c_i = c (d_i / d_0)^3: push 2 k_q c_i / r^3 away from j;
    # eq. (13) over the robots i senses.
    params = _adaptive()
    p = np.array([[0.0, 0.0], [1.25, 0.0], [2.75, 0.0]])
    v = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.5]])
    v_r = np.array([0.2, -0.1])
    ranges = np.array([1.0, 1.5, 1.5])
    n = len(ctl.rbf_centres(params))
    state = ctl.ControllerState(np.zeros((3, n, 2)), ranges.copy())
    obs = ctl.Observation(p, v, np.zeros(2), v_r, regions.circle(50.0), np.ones(3, bool))
    out, new = ctl.step(params, state, obs, 0.01)
    c = 2.0 * (ranges / 1.2) ** 3  # detection_range 1.2 m
    push = lambda i, r: 2 * 1.5 * c[i] / r**3  # noqa: E731
    apf = np.array([[0.0, 0.0],
                    [push(1, 1.25) - push(1, 1.5), 0.0],  # away from 0 (+x) and from 2 (-x)
                    [push(2, 1.5), 0.0]])
    e_v = np.array([[0.0, 0.0], (v[1] - v[0]) + (v[1] - v[2]), v[2] - v[1]])
    e_s = e_v + 0.8 * (v - v_r)
    np.testing.assert_allclose(out.e_s, e_s, rtol=1e-12)
    np.testing.assert_allclose(out.u, -4.0 * e_s + apf, rtol=1e-12, atol=1e-12)
    assert out.degree.tolist() == [0, 2, 1]
    assert sorted(zip(*(x.tolist() for x in out.pairs), strict=True)) == [(0, 1), (1, 2)]
    np.testing.assert_array_equal(out.ranges, ranges)
    # the ranges follow their targets through a first-order filter: d += (dt / tau) (target - d)
    target = ctl.adaptive_ranges(params, p, [(np.ones(3, bool), obs.shape, np.zeros(2))])
    np.testing.assert_allclose(new.ranges, ranges + 0.01 / 0.5 * (target - ranges), rtol=1e-12)
    np.testing.assert_array_equal(state.ranges, ranges)  # the input state is not changed
    # a filter step longer than the time constant lands on the target
    _, jump = ctl.step(params, ctl.ControllerState(np.zeros((3, n, 2)), ranges.copy()), obs, 0.7)
    np.testing.assert_allclose(jump.ranges, target, rtol=1e-12)


def test_adaptive_step_with_taper_and_fixed_c():
    # 0.9 d into a 20% taper: smoothstep(1/2) = 1/2 of eq. (12)'s push; without c scaling c_i = c
    params = _adaptive(apf_taper=0.2, apf_scales_with_range=False)
    p = np.array([[0.0, 0.0], [1.8, 0.0]])
    n = len(ctl.rbf_centres(params))
    state = ctl.ControllerState(np.zeros((2, n, 2)), np.array([2.0, 2.0]))
    obs = ctl.Observation(p, np.zeros((2, 2)), np.zeros(2), np.zeros(2), regions.circle(50.0),
                          np.ones(2, bool))
    out, _ = ctl.step(params, state, obs, 0.01)
    half = 0.5 * 2 * 1.5 * 2.0 / 1.8**3
    np.testing.assert_allclose(out.u, [[-half, 0.0], [half, 0.0]], rtol=1e-12)


def test_adaptive_step_with_no_active_robot_and_a_state_without_ranges():
    params = _adaptive(detection_range=1.5)
    n = len(ctl.rbf_centres(params))
    obs = ctl.Observation(np.array([[0.0, 0.0], [0.5, 0.0]]), np.ones((2, 2)), np.zeros(2), np.zeros(2),
                          regions.circle(5.0), np.zeros(2, bool))
    out, new = ctl.step(params, ctl.initial_state(params, 2), obs, 0.01)
    np.testing.assert_array_equal(out.u, 0.0)
    np.testing.assert_array_equal(new.ranges, 1.5)
    # a state without ranges means detection_range for every robot, in both modes
    np.testing.assert_array_equal(ctl.initial_state(params, 3).ranges, 1.5)
    for mode in ("fixed", "adaptive"):
        obs = ctl.Observation(np.array([[0.0, 0.0], [1.2, 0.0]]), np.zeros((2, 2)), np.zeros(2), np.zeros(2),
                              regions.circle(50.0), np.ones(2, bool))
        no_ranges = ctl.ControllerState(np.zeros((2, n, 2)))
        out, new = ctl.step(replace(params, range_mode=mode), no_ranges, obs, 0.01)
        np.testing.assert_array_equal(out.ranges, 1.5)
        assert out.degree.tolist() == [1, 1]
        if mode == "fixed":  # the fixed range does not move
            np.testing.assert_array_equal(new.ranges, 1.5)


def test_boundary_images_of_an_ellipse_and_of_a_hole():
    # The image of robot i in a boundary is 2 gap away, gap its distance to that boundary along the
    # ray from the centre (exact on the axes); eq. (9)-(12): push 2 k_q c_i / r^3 along the boundary's
    # inward normal, sensed within d_i.
    params = replace(PARAMS, k_q=1.5, apf_taper=0.0, boundary_image_factor=2.0)  # the mirror image
    k = lambda c, r: 2 * 1.5 * c / r**3  # noqa: E731
    ellipse = regions.ellipse(18.0, 5.0)
    rel = np.array([[17.0, 0.0], [0.0, -4.6], [0.0, 0.0], [18.0, 0.0], [16.0, 0.0]])
    c = np.array([1.0, 2.0, 1.0, 1.0, 1.0])
    push = ctl.boundary_image_push(params, ellipse, rel, np.full(5, 2.5), c)
    # 1 m from the end of the long axis: image 2 m away; 0.4 m from the short axis' end: 0.8 m
    # away; at the centre, on the boundary and 2 m in (image 4 m away), no push
    np.testing.assert_allclose(push, [[-k(1.0, 2.0), 0.0], [0.0, k(2.0, 0.8)], [0, 0], [0, 0], [0, 0]],
                               rtol=1e-12, atol=1e-12)
    hole = regions.Shape(a=10.0, b=10.0, a_in=4.0, b_in=2.0)
    rel = np.array([[4.5, 0.0], [0.0, 2.4], [0.0, 2.75]])
    push = ctl.boundary_image_push(params, hole, rel, np.full(3, 1.5), np.ones(3))
    # out of the hole along x by 0.5 m (image 1 m away), along y by 0.4 m (0.8 m) and by 0.75 m (the
    # image exactly 1.5 m away: within range)
    np.testing.assert_allclose(push, [[k(1.0, 1.0), 0.0], [0.0, k(1.0, 0.8)], [0.0, k(1.0, 1.5)]], rtol=1e-12)
    # with a 20% taper an image at 0.9 d pushes half as hard
    tapered = replace(params, apf_taper=0.2)
    push = ctl.boundary_image_push(tapered, regions.circle(5.0), np.array([[4.1, 0.0]]), np.array([2.0]),
                                   np.ones(1))
    np.testing.assert_allclose(push, [[-0.5 * k(1.0, 1.8), 0.0]], rtol=1e-12)


def test_adaptive_step_adds_the_boundary_image_push():
    # robot 0 is 0.5 m inside a 5 m circle (its image 1 m away) and 1.2 m from robot 1; both push it
    params = _adaptive(boundary_images=True)
    ref = np.array([3.0, -2.0])
    p = np.array([[4.5, 0.0], [4.5, 1.2]]) + ref
    n = len(ctl.rbf_centres(params))
    obs = ctl.Observation(p, np.zeros((2, 2)), ref, np.zeros(2), regions.circle(5.0), np.ones(2, bool))
    c0 = 2.0 * (1.5 / 1.2) ** 3  # c_i = c (d_i / detection_range)^3
    out, _ = ctl.step(params, ctl.ControllerState(np.zeros((2, n, 2)), np.array([1.5, 1.0])), obs, 0.01)
    k = lambda c, r: 2 * 1.5 * c / r**3  # noqa: E731
    np.testing.assert_allclose(out.u[0], [-k(c0, 1.0), -k(c0, 1.2)], rtol=1e-12)
    # with apf_scales_with_range off, c_i = c for every robot, images included
    fixed_c = replace(params, apf_scales_with_range=False)
    out, _ = ctl.step(fixed_c, ctl.ControllerState(np.zeros((2, n, 2)), np.array([1.5, 1.0])), obs, 0.01)
    np.testing.assert_allclose(out.u[0], [-k(2.0, 1.0), -k(2.0, 1.2)], rtol=1e-12)
    # the total push is bounded by apf_accel_max in this mode
    bounded = replace(params, apf_accel_max=3.0)
    out, _ = ctl.step(bounded, ctl.ControllerState(np.zeros((2, n, 2)), np.array([1.5, 1.0])), obs, 0.01)
    np.testing.assert_allclose(np.linalg.norm(out.u[0]), 3.0, rtol=1e-12)
    # coincident robots: the distance is floored at min_distance, and the push stays finite
    close = ctl.Observation(np.array([[0.0, 0.0], [0.01, 0.0]]), np.zeros((2, 2)), np.zeros(2), np.zeros(2),
                            regions.circle(50.0), np.ones(2, bool))
    out, _ = ctl.step(params, ctl.ControllerState(np.zeros((2, n, 2)), np.array([1.2, 1.2])), close, 0.01)
    np.testing.assert_allclose(out.u[1], [k(2.0, 0.05) * 0.01 / 0.05, 0.0], rtol=1e-12)


def test_adaptive_range_targets_in_corner_cases():
    params = replace(PARAMS, range_mode="adaptive", range_factor=1.0, sensing_horizon=4.0, range_min=0.1)
    shape, ref = regions.circle(10.0), np.array([30.0, -20.0])

    def targets(p):
        return ctl.adaptive_ranges(params, np.asarray(p, dtype=float) + ref,
                                   [(np.ones(len(p), bool), shape, ref)])

    # alone in the middle: n = 1 in the whole disc, the target (1.9 h) is clipped to the horizon h
    np.testing.assert_allclose(targets([[0.0, 0.0]]), [4.0])
    # outside, its disc reaching into the region, no robot of the region in range: the horizon
    np.testing.assert_allclose(targets([[13.0, 0.0]]), [4.0])
    # outside, one robot of the region within h: n = 1 over the sliver of its disc in the region
    from references import lens_area

    t = targets([[13.0, 0.0], [10.4, 0.0]])
    area = lens_area(4.0, 10.5, 13.0)  # the disc of radius h against the region grown by 5%
    assert t[0] == pytest.approx(np.sqrt(2 * area / np.sqrt(3)), rel=0.05)
    # the sliver 0.2 m deep (well under 1 m^2) still gives a target, not the horizon
    t = targets([[14.3, 0.0], [10.4, 0.0]])
    assert 0.1 < t[0] < 1.0
    # a sliver so thin that the target falls below range_min is clipped up to it
    tight = replace(params, range_min=1.0)
    t = ctl.adaptive_ranges(tight, np.array([[14.3, 0.0], [10.4, 0.0]]) + ref,
                            [(np.ones(2, bool), shape, ref)])
    assert t[0] == 1.0


def test_unit_disc_points_fill_the_disc_evenly():
    # the density estimate needs |disc & region| / |disc| from these points: the fraction of points
    # beyond a chord at distance s from the centre is the segment's area over pi
    pts = regions.unit_disc_points()
    assert pts.shape == (256, 2) and np.all(np.hypot(pts[:, 0], pts[:, 1]) <= 1.0)
    np.testing.assert_array_equal(pts, regions.unit_disc_points())
    for angle in np.linspace(0.0, np.pi, 7):
        normal = np.array([np.cos(angle), np.sin(angle)])
        for s in (-0.6, -0.2, 0.0, 0.3, 0.7):
            segment = (np.arccos(s) - s * np.sqrt(1 - s * s)) / np.pi
            assert np.mean(pts @ normal > s) == pytest.approx(segment, abs=0.015)
    for rho in (0.3, 0.5, 0.8):  # and of points within radius rho: rho^2
        assert np.mean(np.hypot(pts[:, 0], pts[:, 1]) <= rho) == pytest.approx(rho**2, abs=0.01)


# --- groups, the reference point, obstacles and the smaller pieces of the law ---

def test_each_group_follows_its_own_region_and_reference():
    # Two groups far apart, each robot alone in range: a robot's law is its own group's eq. (14)-(15)
    # with its own p_r, v_r and region; a robot outside its region is pulled toward its own p_r.
    params = replace(LITERAL, network=False, detection_range=1.5)
    refs = np.array([[0.0, 0.0], [40.0, 10.0]])
    vels = np.array([[1.0, 0.0], [0.0, -2.0]])
    shapes = (regions.circle(5.0), regions.circle(2.0))
    p = np.array([[1.0, 1.0], [0.0, 9.0], [41.0, 10.0], [40.0, 14.0]])  # in, out, in, out
    v = np.array([[0.5, 0.5], [0.0, 0.0], [0.3, -1.0], [1.0, 1.0]])
    group = np.array([0, 0, 1, 1])
    obs = ctl.Observation(p, v, refs, vels, shapes, np.ones(4, bool), group=group)
    out, _ = ctl.step(params, ctl.initial_state(params, 4), obs, 0.01)
    for i in range(4):
        g = group[i]
        alone = ctl.Observation(p[i:i + 1], v[i:i + 1], refs[g], vels[g], shapes[g], np.ones(1, bool))
        own, _ = ctl.step(params, ctl.initial_state(params, 1), alone, 0.01)
        np.testing.assert_allclose(out.u[i], own.u[0], rtol=1e-12)
    # the inside robots: eq. (15) with their own v_r
    np.testing.assert_allclose(out.e_s[[0, 2]], params.beta * (v[[0, 2]] - vels), rtol=1e-12)
    # the outside robots are pulled toward their own reference point (robot 1 down, robot 3 down)
    assert out.u[1, 1] < 0 and out.u[3, 1] < 0
    toward = lambda i, g: np.dot(out.u[i] + params.k_v * params.beta * (v[i] - vels[g]), refs[g] - p[i])  # noqa: E731
    assert toward(1, 0) > 0 and toward(3, 1) > 0


def test_the_law_does_not_change_when_everything_moves_with_the_reference():
    # eq. (5)-(15) see only p_i - p_r and p_i - p_j: shifting every robot and p_r by one offset
    # changes nothing, inside or outside the region
    rng = np.random.default_rng(12)
    p, v = rng.uniform(-7, 7, (12, 2)), rng.uniform(-2, 2, (12, 2))
    w = rng.normal(size=(12, len(ctl.rbf_centres(PARAMS)), 2))
    offset = np.array([123.0, -45.0])
    for params in (PARAMS, replace(PARAMS, range_mode="adaptive")):
        results = []
        for shift in (np.zeros(2), offset):
            obs = ctl.Observation(p + shift, v, shift, np.array([0.5, 0.0]), regions.circle(4.0),
                                  np.ones(12, bool))
            results.append(ctl.step(params, ctl.ControllerState(w.copy(), np.full(12, 1.5)), obs, 0.01))
        (a, sa), (b, sb) = results
        assert np.abs(a.u).max() > 1.0
        np.testing.assert_allclose(b.u, a.u, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(sb.ranges, sa.ranges, rtol=1e-9)


def test_shape_term_in_unit_gradient_scaling_is_eq_7_bounded():
    params = replace(PARAMS, objective_scale="unit_gradient", k_g=1.4, shape_mode="force",
                     shape_accel_max=np.inf)
    # circle r = 5 m, robot at 8 m: g = (64 - 25) / (2 * 5), grad g = (p - p_r) / r, grad G = g grad g
    term = ctl.shape_term(params, regions.circle(5.0), np.array([[0.0, 8.0]]))
    np.testing.assert_allclose(term, [[0.0, -1.4 * 3.9 * 8.0 / 5.0]], rtol=1e-12)


def test_bounded_scales_long_rows_down_to_the_bound_and_leaves_short_ones():
    x = np.array([[0.3, 0.4], [0.03, 0.04], [0.0, 0.0], [6.0, 8.0]])
    np.testing.assert_allclose(ctl.bounded(x, 0.2), [[0.12, 0.16], [0.03, 0.04], [0.0, 0.0], [0.12, 0.16]])
    np.testing.assert_array_equal(ctl.bounded(x, np.inf), x)


def test_velocity_apf_offset_by_hand():
    # v_ic = sat(T_c sat(a, a_max), v_max); for a robot outside (v_is != 0) the part of v_ic against
    # v_is is dropped, then |v_is + v_ic| <= shape_speed_max
    params = replace(PARAMS, apf_speed_gain=0.3, apf_accel_max=10.0, apf_speed_max=1.0, shape_speed_max=1.5)
    apf = np.array([[5 / 3, 1.0], [5 / 3, 1.0], [0.5, 0.0], [100.0, 0.0]])
    shape = np.array([[-0.5, 0.0], [0.0, 0.0], [0.5, 0.0], [0.0, 0.0]])
    v_ic = ctl.apf_velocity_offset(params, apf, shape)
    np.testing.assert_allclose(v_ic, [
        [0.0, 0.3],    # (0.5, 0.3) less its part against v_is = (-0.5, 0): (0.5, 0)
        [0.5, 0.3],    # inside: untouched
        [0.15, 0.0],   # along v_is: kept
        [1.0, 0.0],    # 100 m/s^2 -> 10 -> 3 m/s -> 1 m/s
    ], rtol=1e-12, atol=1e-15)
    # |v_is + v_ic| is held to shape_speed_max
    v_ic = ctl.apf_velocity_offset(params, np.array([[0.0, 3.0]]), np.array([[1.2, 0.0]]))
    np.testing.assert_allclose(np.linalg.norm(v_ic + [[1.2, 0.0]]), 1.5, rtol=1e-12)
    np.testing.assert_allclose(ctl.apf_velocity_offset(params, apf, None)[0], [0.5, 0.3], rtol=1e-12)


def test_a_robot_outside_yields_less_the_closer_its_nearest_neighbour():
    # yield_weight: 1 beyond 2 c_y, 0 within c_y, linear between; c_y = 0 yields at every distance
    params = replace(PARAMS, apf_yield_clearance=0.4, apf_speed_gain=0.3, apf_accel_max=10.0,
                     apf_speed_max=1.0, shape_speed_max=1.5)
    nearest = np.array([np.inf, 0.8, 0.6, 0.4, 0.1])
    np.testing.assert_allclose(ctl.yield_weight(params, nearest)[:, 0], [1.0, 1.0, 0.5, 0.0, 0.0])
    assert ctl.yield_weight(replace(params, apf_yield_clearance=0.0), nearest) == 1.0
    # a robot outside (v_is = (-0.5, 0)) pushed back at (0.5, 0.3) m/s: it drops all of the
    # (0.5, 0) against its way in with no neighbour near, half of it at 0.6 m, none at 0.4 m
    apf = np.tile([5 / 3, 1.0], (5, 1))
    shape = np.tile([-0.5, 0.0], (5, 1))
    v_ic = ctl.apf_velocity_offset(params, apf, shape, nearest)
    np.testing.assert_allclose(v_ic, [[0.0, 0.3], [0.0, 0.3], [0.25, 0.3], [0.5, 0.3], [0.5, 0.3]],
                               rtol=1e-12, atol=1e-15)
    # inside (v_is = 0) nothing is yielded whatever the distance
    inside = ctl.apf_velocity_offset(params, apf, np.zeros((5, 2)), nearest)
    np.testing.assert_allclose(inside, np.tile([0.5, 0.3], (5, 1)), rtol=1e-12)


@pytest.mark.parametrize("range_mode", ["fixed", "adaptive"])
def test_a_robot_coming_in_does_not_run_into_the_one_ahead(range_mode):
    # The one outside comes in at up to shape_speed_max (2 m/s), the one ahead flees at most at
    # apf_speed_max (1.5 m/s): yielding at every distance, the gap closes to 0.25 m, less than the
    # two bodies' 0.4 m; with the clearance the one outside keeps its push and stays 0.67 m off
    params = replace(PARAMS, network=False, range_mode=range_mode)
    assert chase(params, ctl.step) > 0.6
    assert chase(replace(params, apf_yield_clearance=0.0), ctl.step) < 0.4


def test_apf_is_finite_for_coincident_robots_and_the_closest_distance_is_min_distance():
    # eq. (9) is singular at r = 0: below min_distance the magnitude 2 k_q c / r^4 uses min_distance
    params = replace(LITERAL, network=False, min_distance=0.05, k_q=2.0, apf_c=4.0)
    p = np.array([[0.0, 0.0], [0.01, 0.0]])
    out, _ = _step(params, _obs(p, np.zeros((2, 2))))
    np.testing.assert_allclose(out.u[1], [2 * 2.0 * 4.0 * 0.01 / 0.05**4, 0.0], rtol=1e-12)
    d = np.array([[0.0, 0.0], [0.0, 0.0]])
    out, _ = _step(params, _obs(d, np.zeros((2, 2))))
    assert np.all(np.isfinite(out.u))


def test_obstacles_are_repelled_within_obstacle_range_only():
    params = replace(PARAMS, network=False, obstacle_range=1.5, apf_accel_max=100.0, k_q=2.0, apf_c=4.0)
    p = np.array([[0.0, 0.0], [1.5, 0.0], [0.0, -1.6], [9.0, 9.0]]) + [7.0, 3.0]
    obs = ctl.Observation(p, np.zeros((4, 2)), np.array([7.0, 3.0]), np.zeros(2), regions.circle(20.0),
                          np.array([True, False, False, True]), obstacle=np.array([False, True, True, False]))
    # the body exactly 1.5 m away is repelled (eq. 12: 2 k_q c / r^3), the one 1.6 m away is not;
    # the taper of the robots' APF does not apply to obstacles
    for taper in (0.0, 0.2):
        out, _ = ctl.step(replace(params, apf_taper=taper), ctl.initial_state(params, 4), obs, 0.01)
        np.testing.assert_allclose(out.u[0], [-2 * 2.0 * 4.0 / 1.5**3, 0.0], rtol=1e-12)
        np.testing.assert_array_equal(out.u[1:3], 0.0)


def test_velocity_apf_with_the_shape_term_as_a_force():
    # shape_mode force: the shape term is an acceleration in u, not an offset, so v_ic keeps its
    # outward part. Robot 0 is 0.3 m outside a 5 m circle, 0.8 m from robot 1 inside; at rest:
    # v_ic = +-sat(0.3 sat(2 k_q c / 0.8^3, 10), 1) = +-1 m/s, e_0v = -2, e_0vr = -1 (x components)
    params = replace(PARAMS, apf_mode="velocity", shape_mode="force", network=False, k_v=3.0, beta=0.8,
                     k_q=2.0, apf_c=4.0, apf_speed_gain=0.3, apf_accel_max=10.0, apf_speed_max=1.0,
                     detection_range=1.5, shape_accel_max=4.0, objective_scale="paper", k_g=1.4)
    out, _ = _step(params, _obs([[5.3, 0.0], [4.5, 0.0]], np.zeros((2, 2))))
    e_s = -2.0 + 0.8 * -1.0
    np.testing.assert_allclose(out.u[0], [-3.0 * e_s - 4.0, 0.0], rtol=1e-12)  # k_g grad G capped at 4


def test_rbf_basis_is_one_at_its_centres():
    centres = ctl.rbf_centres(PARAMS)
    nb, tr = len(PARAMS.rbf_neighbor_levels), len(PARAMS.rbf_tracking_levels)
    assert centres.dtype == np.float64 and centres.shape == (nb * nb * tr * tr, 4)
    phi = ctl.rbf_features(centres, PARAMS.rbf_width, centres[:5] + 0.01)
    np.testing.assert_allclose(phi[np.arange(5), np.arange(5)], np.exp(-4 * 0.01**2 / PARAMS.rbf_width**2),
                               rtol=1e-12)
    np.testing.assert_allclose(ctl.rbf_features_grid(PARAMS, centres[:5])[np.arange(5), np.arange(5)], 1.0)


def test_network_off_with_failed_robots_keeps_weights_and_reports_their_norms():
    params = replace(PARAMS, network=False)
    n = len(ctl.rbf_centres(params))
    w0 = np.random.default_rng(2).normal(size=(3, n, 2))
    obs = _obs([[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]], np.ones((3, 2)), active=[True, False, True])
    out, new = _step(params, obs, ctl.ControllerState(w0.copy()))
    np.testing.assert_array_equal(new.weights, w0)
    np.testing.assert_allclose(out.weight_norm_sq, [np.sum(w0[0] ** 2), 0.0, np.sum(w0[2] ** 2)], rtol=1e-12)


def test_the_pure_step_leaves_its_input_state_alone_when_robots_have_failed():
    rng = np.random.default_rng(3)
    w0 = rng.normal(size=(4, len(ctl.rbf_centres(PARAMS)), 2))
    state = ctl.ControllerState(w0.copy(), np.full(4, 1.5))
    obs = _obs(rng.uniform(-3, 3, (4, 2)), rng.uniform(-2, 2, (4, 2)), active=[True, False, True, True])
    _, new = ctl.step(PARAMS, state, obs, 0.01)
    np.testing.assert_array_equal(state.weights, w0)
    assert not np.array_equal(new.weights, w0)


@pytest.mark.parametrize("params", [LITERAL, PARAMS], ids=["fixed range", "adaptive range"])
def test_the_output_pairs_are_every_pair_a_robot_senses(params):
    # ControlOutput.pairs (the metrics read min_distance from them) against a dense search: every
    # pair within the range of at least one of its robots, each once, in global indices.
    rng = np.random.default_rng(3)
    p = rng.uniform(-3.0, 3.0, (30, 2))
    active = np.ones(30, bool)
    active[[4, 17]] = False  # failed robots are sensed by no one and take no part
    out, _ = _step(replace(params, network=False), _obs(p, np.zeros((30, 2)), active=active))
    ranges = out.ranges
    d = np.linalg.norm(p[:, None] - p[None], axis=2)
    live = np.flatnonzero(active)
    want = {(i, j) for i in live for j in live if i < j and d[i, j] <= max(ranges[i], ranges[j])}
    got = {tuple(sorted((int(i), int(j)))) for i, j in zip(*out.pairs, strict=True)}
    assert got == want and len(got) == len(out.pairs[0]) > 0
