"""The control law on a few robots, without MuJoCo."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from swarm_mj import controller as ctl
from swarm_mj import regions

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


def test_weights_stay_bounded_under_bounded_inputs():
    # With leakage k_F the weights converge to phi e_s (d + beta) / k_F: bounded by the inputs.
    rng = np.random.default_rng(6)
    params = PARAMS
    state = ctl.initial_state(params, 10)
    bound = 0.0
    for _ in range(3000):
        p = rng.uniform(-3, 3, (10, 2))
        v = rng.uniform(-3, 3, (10, 2))
        out, state = ctl.step(params, state, _obs(p, v), 0.01)
        e_bound = np.max(np.linalg.norm(out.e_s, axis=1) * (out.degree + params.beta))
        bound = max(bound, e_bound / params.k_F)
    per_weight = np.abs(state.weights).max()
    assert np.isfinite(per_weight) and per_weight <= bound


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
    np.testing.assert_array_equal(ctl.range_taper(LITERAL, r, d), 1.0)  # apf_taper = 0: eq. (9)
    # a pair at 0.9 d: the push is eq. (12)'s, times the factor
    p = [[0.0, 0.0], [0.9 * d, 0.0]]
    plain, _ = _step(replace(LITERAL, network=False), _obs(p, np.zeros((2, 2))))
    faded, _ = _step(tapered, _obs(p, np.zeros((2, 2))))
    np.testing.assert_allclose(faded.u, plain.u * f[2], rtol=1e-12)
