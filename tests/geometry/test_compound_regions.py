"""Compound regions (polygons, smooth unions / intersections / differences, blends) against closed
forms written here: distances to discs and squares, lens areas, finite differences."""

from __future__ import annotations

import math

import numpy as np
import pytest
from references import lens_area

from swarm_mj.geometry import regions
from swarm_mj.law import paper as ctl
from swarm_mj.scenario.load import load_scenario

SQUARE = regions.Polygon(((-5.0, -5.0), (5.0, -5.0), (5.0, 5.0), (-5.0, 5.0)))
CRESCENT_SHARP = regions.Compound("difference", (regions.Disc(11.0), regions.Disc(9.0, (6.0, 0.0))), 0.0)
CRESCENT = regions.Compound("difference", (regions.Disc(11.0), regions.Disc(9.0, (6.0, 0.0))), 1.0)
UNION = regions.Compound("union", (regions.Disc(4.0, (-3.0, 0.0)), regions.Disc(4.0, (3.0, 0.0))), 1.0)
CAR = load_scenario(__import__("pathlib").Path(__file__).resolve().parents[2]
                    / "scenarios" / "shapes.yaml").regions[3].to_shape()
COMPOUNDS = {"square": SQUARE, "crescent": CRESCENT, "union": UNION, "car": CAR,
             "blend": regions.lerp(regions.circle(10.0), CRESCENT, 0.4)}


def square_distance(p: np.ndarray) -> np.ndarray:
    """Signed distance to the 10 m square centred at 0 (the textbook box formula)."""
    q = np.abs(p) - 5.0
    outside = np.hypot(np.maximum(q[:, 0], 0.0), np.maximum(q[:, 1], 0.0))
    return outside + np.minimum(np.maximum(q[:, 0], q[:, 1]), 0.0)


def test_polygon_distance_is_the_box_formula():
    p = np.random.default_rng(0).uniform(-12, 12, (500, 2))
    np.testing.assert_allclose(regions.distance(SQUARE, p)[0], square_distance(p), atol=1e-12)
    clockwise = regions.Polygon(SQUARE.points[::-1])
    np.testing.assert_allclose(regions.distance(clockwise, p)[0], square_distance(p), atol=1e-12)


def test_sharp_difference_is_the_exact_max_and_its_area_the_lens_formula():
    p = np.random.default_rng(1).uniform(-15, 15, (500, 2))
    d_out = np.hypot(p[:, 0], p[:, 1]) - 11.0
    d_hole = np.hypot(p[:, 0] - 6.0, p[:, 1]) - 9.0
    np.testing.assert_allclose(regions.distance(CRESCENT_SHARP, p)[0], np.maximum(d_out, -d_hole))
    exact = math.pi * 11.0**2 - lens_area(11.0, 9.0, 6.0)
    assert CRESCENT_SHARP.area == pytest.approx(exact, rel=0.01)


def test_smooth_union_lies_within_a_quarter_smoothing_length_below_the_min():
    p = np.random.default_rng(2).uniform(-10, 10, (2000, 2))
    exact = np.minimum(np.hypot(p[:, 0] + 3, p[:, 1]) - 4.0, np.hypot(p[:, 0] - 3, p[:, 1]) - 4.0)
    d = regions.distance(UNION, p)[0]
    assert np.all(d <= exact + 1e-12)
    assert np.all(d >= exact - 0.25 * UNION.smooth - 1e-12)
    far = np.abs(np.hypot(p[:, 0] + 3, p[:, 1]) - np.hypot(p[:, 0] - 3, p[:, 1])) >= UNION.smooth
    np.testing.assert_allclose(d[far], exact[far])  # the exact min away from where they meet


@pytest.mark.parametrize("name", COMPOUNDS)
def test_gradient_matches_finite_differences(name):
    region = COMPOUNDS[name]
    p = np.random.default_rng(3).uniform(-16, 16, (400, 2))
    d, grad = regions.distance(region, p)
    h = 1e-6
    numeric = np.stack([(regions.distance(region, p + h * e)[0] - regions.distance(region, p - h * e)[0])
                        / (2 * h) for e in np.eye(2)], axis=1)
    # away from kinks (medial axis, reflex-vertex bisectors) the two agree
    smooth = np.linalg.norm(numeric - grad, axis=1) < 1e-3
    assert smooth.mean() > 0.9
    # and the potential gradient of eq. (6) is max(0, g) grad g, in both scalings
    for scale in ("unit_gradient", "paper"):
        g, _ = regions.objectives(region, p, scale)
        s = 1.0 if scale == "unit_gradient" else 2.0 * region.scale_length
        np.testing.assert_allclose(g[:, 0], s * d)
        np.testing.assert_allclose(regions.potential_gradient(region, p, scale),
                                   (s * s) * np.maximum(d, 0.0)[:, None] * grad)


def test_shape_term_pulls_outside_robots_closer_to_the_region():
    params = ctl.ControllerParams()
    p = np.random.default_rng(4).uniform(-20, 20, (300, 2))
    for region in COMPOUNDS.values():
        d = regions.distance(region, p)[0]
        out = d > 0.1
        v = ctl.shape_term(params, region, p)  # velocity offset, m/s
        moved = regions.distance(region, p + 0.01 * v)[0]
        assert np.all(moved[out] < d[out])
        assert np.all(v[d < 0] == 0.0)  # eq. (6): no region term inside
        assert np.all(np.linalg.norm(v, axis=1) <= params.shape_speed_max + 1e-12)


def test_boundary_images_push_robots_inside_away_from_the_boundary():
    params = ctl.ControllerParams()
    # just inside the crescent's outer rim at the back (-x) and its inner rim
    rel = np.array([[-10.5, 0.0], [-3.5, 0.0], [0.0, 10.6]])
    push = ctl.boundary_image_push(params, CRESCENT, rel, np.full(3, 2.0), np.full(3, params.apf_c))
    d = regions.distance(CRESCENT, rel)[0]
    assert np.all(d < 0)
    assert np.all(regions.distance(CRESCENT, rel + 1e-3 * push)[0] < d)  # deeper in


def test_blend_ends_are_its_regions_and_basic_shapes_still_interpolate_parameters():
    circle, ellipse = regions.circle(10.0), regions.ellipse(18.0, 5.0)
    assert regions.lerp(circle, ellipse, 0.5) == circle.lerp(ellipse, 0.5)
    assert isinstance(regions.lerp(circle, ellipse, 0.5), regions.Shape)
    assert regions.lerp(circle, CRESCENT, 0.0) is circle
    assert regions.lerp(circle, CRESCENT, 1.0) is CRESCENT
    p = np.random.default_rng(5).uniform(-15, 15, (300, 2))
    mid = regions.lerp(circle, CRESCENT, 0.25)
    expected = 0.75 * (np.hypot(p[:, 0], p[:, 1]) - 10.0) + 0.25 * regions.distance(CRESCENT, p)[0]
    np.testing.assert_allclose(regions.distance(mid, p)[0], expected)


def test_disc_part_gives_the_paper_s_normalised_radius():
    """For a disc, rho from the depth (share of the area deeper than the robot) is r / R."""
    disc = regions.Compound("union", (regions.Disc(10.0), regions.Disc(10.0)), smooth=0.0)
    p = np.random.default_rng(6).uniform(-7, 7, (200, 2))
    rho, _ = regions.normalized_level(disc, p)
    np.testing.assert_allclose(rho, np.hypot(p[:, 0], p[:, 1]) / 10.0, atol=0.01)
    out = np.array([[12.0, 0.0]])
    assert regions.normalized_level(disc, out)[0][0] == pytest.approx(1.2, abs=0.01)
    assert disc.size == pytest.approx(10.0, abs=0.1)
    assert disc.area == pytest.approx(math.pi * 100.0, rel=0.005)


@pytest.mark.parametrize("name", COMPOUNDS)
def test_outline_lies_on_the_boundary(name):
    region = COMPOUNDS[name]
    loops = regions.outline(region)
    assert loops
    pts = np.concatenate(loops)
    lo, hi = regions.bounding_box(region)
    pitch = float(np.max(hi - lo)) / 200
    assert np.all(np.abs(regions.distance(region, pts)[0]) < 0.5 * pitch)
    for loop in loops:
        np.testing.assert_array_equal(loop[0], loop[-1])  # closed


def test_inside_grows_by_the_tolerance_times_the_inradius():
    assert SQUARE.size == pytest.approx(5.0, abs=0.1)
    edge = np.array([[5.2, 0.0], [5.3, 0.0]])
    tol = 0.05  # 0.05 x 5 m = 0.25 m
    np.testing.assert_array_equal(regions.inside(SQUARE, edge, tol), [True, False])


@pytest.mark.parametrize("points, problem", [
    (((0, 0), (12, 0), (0, 10), (10, 12)), "cross"),
    (((0, 0), (1, 0), (2, 0)), "no area"),
    (((0, 0), (1, 0), (1, 0), (0, 1)), "repeats"),
    (((0, 0), (4, 0), (0, 3)), ""),
])
def test_polygon_problem(points, problem):
    found = regions.polygon_problem(points)
    assert (problem in found) if problem else found == ""
