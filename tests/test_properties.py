"""Property-based tests (hypothesis): region gradients, the loader on arbitrary documents, the law."""

from __future__ import annotations

import numpy as np
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from swarm_mj import ScenarioError, parse_scenario
from swarm_mj.geometry import regions
from swarm_mj.law import paper as ctl

lengths = st.floats(0.5, 20.0)


@st.composite
def shapes(draw):
    a, b = draw(lengths), draw(lengths)
    angle = draw(st.floats(-np.pi, np.pi))
    if draw(st.booleans()):
        frac = draw(st.floats(0.1, 0.9))
        return regions.Shape(a=a, b=b, a_in=frac * a, b_in=frac * b, angle=angle)
    return regions.Shape(a=a, b=b, angle=angle)


@settings(max_examples=60, deadline=None)
@given(shape=shapes(), scale=st.sampled_from(["unit_gradient", "paper"]),
       point=st.tuples(st.floats(-40, 40), st.floats(-40, 40)))
def test_potential_gradient_is_the_gradient_of_the_potential(shape, scale, point):
    rel = np.array([point])
    h = 1e-6 * max(1.0, float(np.abs(rel).max()))
    numeric = np.array([
        (regions.potential(shape, rel + d, scale) - regions.potential(shape, rel - d, scale))[0] / (2 * h)
        for d in (np.array([[h, 0.0]]), np.array([[0.0, h]]))
    ])
    analytic = regions.potential_gradient(shape, rel, scale)[0]
    # G = max(0, g)^2 / 2 has a kink in its curvature on the boundary: there the central difference
    # is off by up to |grad g|^2 h, hence that term in the tolerance.
    _, grad_g = regions.objectives(shape, rel, scale)
    kink = float(np.sum(grad_g**2)) * h
    assert np.allclose(analytic, numeric, rtol=1e-4, atol=1e-4 * (1.0 + np.abs(analytic).max()) + kink)


@settings(max_examples=60, deadline=None)
@given(shape=shapes(), point=st.tuples(st.floats(-40, 40), st.floats(-40, 40)))
def test_gradient_descent_on_the_potential_moves_toward_the_region(shape, point):
    rel = np.array([point])
    grad = regions.potential_gradient(shape, rel)
    if np.linalg.norm(grad) == 0:
        # a zero gradient means inside, or the one critical point outside: the centre of a hole
        centre_of_hole = shape.has_hole and np.all(np.abs(rel) < 1e-6 * shape.a_in)  # or underflow near it
        assert regions.violation(shape, rel)[0] == 0 or centre_of_hole
        return
    step = rel - 1e-4 * grad / np.linalg.norm(grad)
    assert regions.potential(shape, step)[0] < regions.potential(shape, rel)[0]


scalars = st.one_of(st.none(), st.booleans(), st.integers(-5, 200), st.floats(allow_nan=True),
                    st.text(max_size=6))
documents = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=3),
        st.dictionaries(st.sampled_from(["robots", "count", "radius", "regions", "shape", "walls",
                                         "controller", "k_v", "simulation", "timestep", "expect",
                                         "initial", "size", "seed", "plant", "model"]) | st.text(max_size=5),
                        inner, max_size=4),
    ),
    max_leaves=12,
)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(doc=documents)
def test_loader_accepts_or_raises_one_line_scenario_error(doc):
    text = yaml.safe_dump(doc)
    try:
        parse_scenario(text, "random.yaml")
    except ScenarioError as err:
        assert "\n" not in str(err) and str(err).startswith("random.yaml")


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), n=st.integers(2, 25), apf_mode=st.sampled_from(["force", "velocity"]),
       range_mode=st.sampled_from(["fixed", "adaptive"]))
def test_permuting_robots_permutes_the_control(seed, n, apf_mode, range_mode):
    rng = np.random.default_rng(seed)
    params = ctl.ControllerParams(apf_mode=apf_mode, range_mode=range_mode)
    centres = ctl.rbf_centres(params)
    p, v = rng.uniform(-8, 8, (n, 2)), rng.uniform(-3, 3, (n, 2))
    w = rng.normal(size=(n, len(centres), 2))
    shape = regions.circle(5.0)

    def run(perm):
        obs = ctl.Observation(p[perm], v[perm], np.zeros(2), np.array([1.0, 0.0]), shape, np.ones(n, bool))
        return ctl.step(params, ctl.ControllerState(w[perm], np.full(n, 2.0)), obs, 0.01)

    out, new = run(np.arange(n))
    perm = rng.permutation(n)
    out_p, new_p = run(perm)
    assert np.allclose(out_p.u, out.u[perm], atol=1e-9)
    assert np.allclose(new_p.weights, new.weights[perm], atol=1e-9)


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), speed=st.floats(0.1, 5.0))
def test_weights_stay_below_their_leakage_bound(seed, speed):
    # dPhi/dt = gamma (phi e_s (d + beta) - k_F Phi) with 0 < phi_k <= 1 keeps each weight below
    # max |e_s| (d + beta) / k_F. The bound is built from the inputs, not from the law's own e_s:
    # every robot is inside the region (no shape offset) and v_r = 0, so per component
    # |e_ivr| <= speed and |e_iv| <= 2 d_i speed, with d_i <= 7 neighbours of 8 robots.
    rng = np.random.default_rng(seed)
    params = ctl.ControllerParams()
    state = ctl.initial_state(params, 8)
    for _ in range(200):
        p, v = rng.uniform(-4, 4, (8, 2)), rng.uniform(-speed, speed, (8, 2))
        obs = ctl.Observation(p, v, np.zeros(2), np.zeros(2), regions.circle(8.0), np.ones(8, bool))
        _, state = ctl.step(params, state, obs, 0.01)
    bound = (2 * 7 + params.beta) * speed * (7 + params.beta) / params.k_F
    assert np.all(np.isfinite(state.weights)) and np.abs(state.weights).max() <= bound + 1e-12
