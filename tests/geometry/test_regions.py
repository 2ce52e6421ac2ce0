from __future__ import annotations

import numpy as np
import pytest

from swarm_mj.geometry import regions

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


def test_smoothstep_is_c1_with_zero_slope_at_both_ends():
    # 3x^2 - 2x^3: value 5/32 at 1/4, 1/2 at 1/2, 27/32 at 3/4; slope 6x(1 - x), zero at 0 and 1
    s = regions.smoothstep
    assert s(0.25) == pytest.approx(5 / 32, abs=1e-15)
    assert s(0.5) == pytest.approx(0.5, abs=1e-15)
    assert s(0.75) == pytest.approx(27 / 32, abs=1e-15)
    assert s(-1.0) == 0.0 and s(0.0) == 0.0 and s(1.0) == 1.0 and s(2.5) == 1.0
    h = 1e-4
    for x in (0.0, 1.0):  # one-sided slopes at the ends: O(h), not 1 as a linear ramp's
        assert abs(s(x + h) - s(x)) / h < 1e-3 and abs(s(x) - s(x - h)) / h < 1e-3
    for x in (0.1, 0.3, 0.6, 0.9):
        slope = (s(x + h) - s(x - h)) / (2 * h)
        assert slope == pytest.approx(6 * x * (1 - x), rel=1e-6)


def test_a_blend_leaves_and_reaches_its_shapes_with_zero_rate():
    sched = regions.RegionSchedule((
        regions.ScheduleEntry(0.0, regions.ring(1.0, 10.0)),
        regions.ScheduleEntry(11.0, regions.Shape(a=18.0, b=5.0, angle=0.4), blend=4.0),
    ))
    # a quarter of the way through: every parameter is 5/32 of the way (smoothstep, not linear)
    q = sched.shape_at(12.0)
    assert q.a == pytest.approx(10 + 8 * 5 / 32) and q.b == pytest.approx(10 - 5 * 5 / 32)
    assert q.a_in == pytest.approx(1 - 5 / 32) and q.angle == pytest.approx(0.4 * 5 / 32)
    h = 1e-3
    for t in (11.0, 15.0):  # the rate of change of the radius is zero at both ends of the blend
        rate = (sched.shape_at(t + h).a - sched.shape_at(t - h).a) / (2 * h)
        assert abs(rate) < 0.01
    assert sched.shape_at(15.0 + h) == regions.Shape(a=18.0, b=5.0, angle=0.4)
    assert sched.shape_at(11.0 - h) == regions.ring(1.0, 10.0)


def test_rotated_ellipse_objective_is_the_ellipse_equation_in_its_own_axes():
    # an ellipse turned by exactly 1 rad: g = s/2 ((q_x/a)^2 + (q_y/b)^2 - 1) with q the point
    # rotated by -1 rad, written out here; its gradient is R(1) (s q_x / a^2, s q_y / b^2)
    a, b, angle = 6.0, 2.0, 1.0
    shape = regions.ellipse(a, b, angle=angle)
    assert shape.angle == angle and regions.ellipse(a, b).angle == 0.0
    c, s = np.cos(angle), np.sin(angle)
    rel = np.array([[3.0, 4.0], [-1.0, 0.5], [a * c, a * s]])  # the last on the boundary
    qx, qy = c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]
    for scale, sc in (("unit_gradient", min(a, b)), ("paper", 2 * a * b)):
        g, grad = regions.objectives(shape, rel, scale)
        expected_g = sc / 2 * ((qx / a) ** 2 + (qy / b) ** 2 - 1)
        np.testing.assert_allclose(g[:, 0], expected_g, rtol=1e-12, atol=1e-12)
        gx, gy = sc * qx / a**2, sc * qy / b**2
        expected_grad = np.stack([c * gx - s * gy, s * gx + c * gy], axis=1)
        np.testing.assert_allclose(grad[:, 0], expected_grad, rtol=1e-12)
    assert regions.normalized_level(shape, rel[2:])[0][0] == pytest.approx(1.0)


def test_ring_objectives_in_the_papers_scaling_are_eq_8():
    # eq. (8): g_1 = r_1^2 - ||p - p_r||^2, g_2 = ||p - p_r||^2 - r_2^2
    rel = np.random.default_rng(5).uniform(-12, 12, (40, 2))
    g, _ = regions.objectives(regions.ring(3.0, 8.0), rel, "paper")
    d2 = np.sum(rel**2, axis=1)
    np.testing.assert_allclose(g[:, 0], d2 - 64.0, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(g[:, 1], 9.0 - d2, rtol=1e-12, atol=1e-9)


def test_the_default_scaling_is_unit_gradient():
    # eq. (5) with eq. (8) divided by 2r: G = 1/2 ((d^2 - r^2) / (2r))^2 at d = 13 m, r = 10 m
    rel = np.array([[13.0, 0.0]])
    shape = regions.circle(10.0)
    assert regions.potential(shape, rel)[0] == pytest.approx(0.5 * (69.0 / 20.0) ** 2, rel=1e-12)
    np.testing.assert_allclose(regions.potential_gradient(shape, rel), [[69.0 / 20.0 * 13.0 / 10.0, 0.0]],
                               rtol=1e-12)
    g, _ = regions.objectives(shape, rel)
    assert g[0, 0] == pytest.approx(69.0 / 20.0)


def test_inside_is_closed_at_the_grown_boundary_and_defaults_to_5_percent():
    circle, ring = regions.circle(10.0), regions.ring(4.0, 8.0)
    # default tolerance 0.05: 10.4 m in, 10.6 m out
    assert regions.inside(circle, np.array([[10.4, 0.0], [10.6, 0.0]])).tolist() == [True, False]
    # exactly on the grown boundaries (1.05 r_2 and 0.95 r_1, exact in binary here) counts as inside
    assert regions.inside(circle, np.array([[0.0, 10.0 * 1.05]]), 0.05).tolist() == [True]
    assert regions.inside(circle, np.array([[0.0, 10.0 * 1.25]]), 0.25).tolist() == [True]
    assert regions.inside(ring, np.array([[4.0 * 0.75, 0.0]]), 0.25).tolist() == [True]
    assert regions.inside(ring, np.array([[4.0 * 0.75 - 1e-9, 0.0]]), 0.25).tolist() == [False]


def test_violation_is_the_distance_along_the_axes_of_an_ellipse_and_its_hole():
    # on an axis the boundary point nearest along the ray is the nearest point: x - a, b - y, ...
    shape = regions.Shape(a=18.0, b=5.0, a_in=4.0, b_in=2.0)
    rel = np.array([[20.0, 0.0], [0.0, -6.5], [1.0, 0.0], [0.0, 0.5], [10.0, 0.0]])
    np.testing.assert_allclose(regions.violation(shape, rel), [2.0, 1.5, 3.0, 1.5, 0.0], rtol=1e-12)


def test_grid_points_are_the_square_lattice_points_in_the_region():
    shape, step = regions.circle(5.0), 0.5
    pts = regions.grid_points(shape, step)
    k = np.arange(-10, 11)
    lattice = np.array([(i * step, j * step) for i in k for j in k])
    expected = lattice[np.hypot(lattice[:, 0], lattice[:, 1]) <= 5.0 + 1e-12]
    assert len(pts) == len(expected)
    assert {tuple(np.round(q, 9)) for q in pts} == {tuple(np.round(q, 9)) for q in expected}
    assert regions.grid_points(regions.ellipse(3.0, 1.0), 1.0).shape == (9, 2)  # -3..3 on y = 0, +-1 x 0


def test_the_grid_of_a_tiny_region_and_the_spacing_of_one_robot():
    # (the largest empty circle moved to swarm_mj.metrics.coverage, where
    # tests/metrics/test_coverage.py holds it to reference fills; the grid and the spacing it builds on
    # stay here)
    tiny = regions.circle(0.4)
    np.testing.assert_allclose(regions.grid_points(tiny, 0.5), [[0.1, 0.1]], atol=1e-12)
    assert regions.expected_spacing(np.sqrt(3) / 2 * 9.0, 1) == pytest.approx(3.0)  # one robot


def test_lerp_moves_every_parameter_linearly():
    a = regions.Shape(a=10.0, b=8.0, a_in=3.0, b_in=2.0, angle=0.2)
    b = regions.Shape(a=18.0, b=5.0, a_in=1.0, b_in=4.0, angle=0.9)
    q = a.lerp(b, 0.25)
    assert (q.a, q.b, q.a_in, q.b_in) == pytest.approx((12.0, 7.25, 2.5, 2.5))
    assert q.angle == pytest.approx(0.375)
    assert a.lerp(b, 0.0) == a and b.lerp(a, 0.0) == b


def test_schedule_switches_at_the_start_and_ends_a_blend_on_the_exact_target():
    first, second, third = regions.circle(0.3), regions.Shape(a=0.9, b=0.2), regions.circle(5.0)
    sched = regions.RegionSchedule((
        regions.ScheduleEntry(0.0, first, blend=2.0),  # a blend on the first entry has nothing to blend from
        regions.ScheduleEntry(6.0, second, blend=0.0),  # instant
        regions.ScheduleEntry(10.0, third, blend=0.5),  # short
    ))
    assert sched.shape_at(0.0) == first and sched.shape_at(0.5) == first
    assert sched.shape_at(5.999) == first and sched.shape_at(6.0) == second and sched.shape_at(8.0) == second
    mid = sched.shape_at(10.25)  # half-way through the 0.5 s blend: smoothstep(1/2) = 1/2
    assert mid.a == pytest.approx(0.5 * (0.9 + 5.0)) and mid.b == pytest.approx(0.5 * (0.2 + 5.0))
    # at and after the end of a blend the shape is the target itself, not a rounding of it
    # (0.3 + (0.9 - 0.3) is not 0.9 in floating point)
    sched2 = regions.RegionSchedule((regions.ScheduleEntry(0.0, first),
                                     regions.ScheduleEntry(1.0, second, blend=2.0)))
    assert sched2.shape_at(3.0) == second and sched2.shape_at(3.5) == second
