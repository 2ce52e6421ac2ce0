from __future__ import annotations

import numpy as np
import pytest

from swarm_mj import regions

SHAPES = {
    "circle": regions.circle(10.0),
    "ellipse": regions.ellipse(18.0, 5.0),
    "rotated_ellipse": regions.ellipse(6.0, 2.0, angle=0.7),
    "ring": regions.ring(3.0, 8.0),
}


def _numeric_gradient(fn, rel, h=1e-6):
    grad = np.zeros_like(rel)
    for axis in range(2):
        step = np.zeros(2)
        step[axis] = h
        grad[:, axis] = (fn(rel + step) - fn(rel - step)) / (2 * h)
    return grad


@pytest.mark.parametrize("name", SHAPES)
@pytest.mark.parametrize("scale", ["unit_gradient", "paper"])
def test_potential_gradient_matches_finite_differences(name, scale):
    shape = SHAPES[name]
    rel = np.random.default_rng(1).uniform(-25, 25, (200, 2))
    analytic = regions.potential_gradient(shape, rel, scale)
    numeric = _numeric_gradient(lambda r: regions.potential(shape, r, scale), rel)
    np.testing.assert_allclose(analytic, numeric, rtol=1e-5, atol=1e-5 * np.abs(numeric).max())


@pytest.mark.parametrize("name", SHAPES)
def test_objective_gradients_match_finite_differences(name):
    shape = SHAPES[name]
    rel = np.random.default_rng(2).uniform(-20, 20, (100, 2))
    _, grad = regions.objectives(shape, rel)
    for m in range(grad.shape[1]):
        numeric = _numeric_gradient(lambda r, m=m: regions.objectives(shape, r)[0][:, m], rel)
        np.testing.assert_allclose(grad[:, m], numeric, rtol=1e-6, atol=1e-6)


def test_circle_objective_is_paper_eq8_rescaled():
    # eq. (8), outer part: g = ||p - p_r||^2 - r^2; unit-gradient scaling divides it by 2r.
    rel = np.random.default_rng(3).uniform(-20, 20, (50, 2))
    r = 10.0
    g_unit, _ = regions.objectives(regions.circle(r), rel, "unit_gradient")
    g_paper, _ = regions.objectives(regions.circle(r), rel, "paper")
    eq8 = np.sum(rel**2, axis=1) - r**2
    np.testing.assert_allclose(g_unit[:, 0], eq8 / (2 * r))
    np.testing.assert_allclose(g_paper[:, 0], eq8)


def test_unit_gradient_objective_is_near_signed_distance_at_boundary():
    shape = regions.circle(10.0)
    rel = np.array([[10.1, 0.0], [0.0, -9.9]])
    g, grad = regions.objectives(shape, rel)
    np.testing.assert_allclose(g[:, 0], [0.1, -0.1], atol=1e-3)
    np.testing.assert_allclose(np.linalg.norm(grad[:, 0], axis=1), [1.01, 0.99])


@pytest.mark.parametrize("name", SHAPES)
def test_potential_is_zero_exactly_inside(name):
    shape = SHAPES[name]
    rel = np.random.default_rng(4).uniform(-20, 20, (2000, 2))
    rho_out, rho_in = regions.normalized_level(shape, rel)
    strictly_inside = (rho_out < 1) & (rho_in > 1)
    assert strictly_inside.any() and (~strictly_inside).any()
    pot = regions.potential(shape, rel)
    assert np.all(pot[strictly_inside] == 0)
    assert np.all(pot[~strictly_inside] >= 0)
    assert np.all(regions.violation(shape, rel)[strictly_inside] == 0)


def test_inside_tolerance_is_fraction_of_size():
    shape = regions.circle(10.0)
    rel = np.array([[10.4, 0.0], [10.6, 0.0], [0.0, 0.0]])
    assert regions.inside(shape, rel, 0.05).tolist() == [True, False, True]
    ring = regions.ring(4.0, 8.0)
    assert regions.inside(ring, np.array([[3.9, 0.0], [3.7, 0.0]]), 0.05).tolist() == [True, False]


def test_violation_is_distance_outside_for_circle_and_ring():
    rel = np.array([[13.0, 0.0], [0.0, -12.0]])
    np.testing.assert_allclose(regions.violation(regions.circle(10.0), rel), [3.0, 2.0])
    np.testing.assert_allclose(regions.violation(regions.ring(3.0, 8.0), np.array([[1.0, 0.0]])), [2.0])


def test_schedule_is_continuous_across_a_blend():
    sched = regions.RegionSchedule((
        regions.ScheduleEntry(0.0, regions.circle(10.0)),
        regions.ScheduleEntry(11.0, regions.ellipse(18.0, 5.0), blend=4.0),
    ))
    assert sched.shape_at(10.999) == regions.circle(10.0)
    assert sched.shape_at(15.0) == regions.ellipse(18.0, 5.0)
    ts = np.linspace(10.5, 15.5, 2001)
    a = np.array([sched.shape_at(t).a for t in ts])
    # smoothstep: bounded slope 1.5 * 8 m / 4 s = 3 m/s, monotone, no jump
    assert np.all(np.diff(a) >= 0)
    assert np.max(np.abs(np.diff(a) / np.diff(ts))) <= 3.0 + 1e-6
    mid = sched.shape_at(13.0)
    assert mid.a == pytest.approx(14.0) and mid.b == pytest.approx(7.5)
