"""Coverage metrics on reference fills built here, independently of the code under test."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from references import lens_area

from swarm_mj.geometry import regions
from swarm_mj.metrics import coverage as cv

R, N = 10.0, 100
CIRCLE = regions.circle(R)
ELLIPSE = regions.ellipse(18.0, 5.0)
SPACING = np.sqrt(2.0 * np.pi * R * R / (np.sqrt(3.0) * N))  # 1.90 m


def hex_lattice(a: float, extent: float) -> np.ndarray:
    """A hexagonal lattice of spacing a covering [-extent, extent]^2, (K, 2)."""
    rows = int(extent / (a * np.sqrt(3.0) / 2.0)) + 2
    pts = [(x + (0.5 * a if r % 2 else 0.0), r * a * np.sqrt(3.0) / 2.0)
           for r in range(-rows, rows + 1) for x in np.arange(-extent - a, extent + a, a)]
    return np.array(pts)


def lattice_fill(mask, n: int, extent: float = 20.0) -> np.ndarray:
    """The hexagonal lattice whose clipping by ``mask`` holds about n points (bisection on a)."""
    lo, hi = 0.3, 5.0
    for _ in range(40):
        a = 0.5 * (lo + hi)
        pts = hex_lattice(a, extent)
        pts = pts[mask(pts)]
        lo, hi = (a, hi) if len(pts) > n else (lo, a)
    return pts


def in_circle(p: np.ndarray) -> np.ndarray:
    return np.hypot(p[:, 0], p[:, 1]) <= R


def in_ellipse(p: np.ndarray) -> np.ndarray:
    return (p[:, 0] / 18.0) ** 2 + (p[:, 1] / 5.0) ** 2 <= 1.0


def sunflower(n: int, radius: float) -> np.ndarray:
    k = np.arange(n) + 0.5
    r = radius * np.sqrt(k / n)
    theta = np.pi * (3.0 - np.sqrt(5.0)) * k
    return np.stack([r * np.cos(theta), r * np.sin(theta)], axis=1)


def uniform_disc(n: int, radius: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    r = radius * np.sqrt(rng.random(n))
    theta = 2.0 * np.pi * rng.random(n)
    return np.stack([r * np.cos(theta), r * np.sin(theta)], axis=1)


def rim_ring(n: int, radius: float) -> np.ndarray:
    theta = 2.0 * np.pi * np.arange(n) / n
    return 0.97 * radius * np.stack([np.cos(theta), np.sin(theta)], axis=1)


def band(n: int) -> np.ndarray:
    """n robots evenly in |y| <= 5.1 m of the circle: a swarm still holding the ellipse's band."""
    return lattice_fill(lambda p: in_circle(p) & (np.abs(p[:, 1]) <= 5.1), n)


def rim_lined_band(n: int) -> np.ndarray:
    """The band of the issue: robots crowd the band's edges (|y| near 5.1) and the circle's rim."""
    rng = np.random.default_rng(3)
    pts = uniform_disc(20 * n, R, 4)
    pts = pts[np.abs(pts[:, 1]) <= 5.1]
    rho = np.hypot(pts[:, 0], pts[:, 1]) / R
    weight = np.maximum(rho, np.abs(pts[:, 1]) / 5.1) ** 2
    return pts[rng.choice(len(pts), n, replace=False, p=weight / weight.sum())]


def bounds_pass(shape: regions.Shape, p: np.ndarray) -> bool:
    """The paper scenarios' coverage bounds (inside is a separate check)."""
    return (0.42 <= cv.mean_sq_radius(shape, p) <= 0.58 and cv.rim_share(shape, p) <= 0.30
            and cv.largest_empty_circle(shape, p) <= 1.8 and cv.empty_area(shape, p) <= 0.05)


def test_spacing_is_the_hexagonal_one():
    assert cv.spacing(CIRCLE, N) == pytest.approx(SPACING)


def test_hexagonal_lattice_reference_values():
    p = lattice_fill(in_circle, N)
    assert abs(len(p) - N) <= 3
    assert cv.mean_sq_radius(CIRCLE, p) == pytest.approx(0.5, abs=0.02)
    # 0.16-0.25 by how the lattice's outer row meets the rim; an even fill's 1 - 0.9^2 = 0.19
    assert 0.14 <= cv.rim_share(CIRCLE, p) <= 0.27
    # the lattice's holes have circumradius a/sqrt(3): diameter 1.155 spacings (grid pitch 0.2)
    assert cv.largest_empty_circle(CIRCLE, p) == pytest.approx(2.0 / np.sqrt(3.0), abs=0.08)
    assert cv.empty_area(CIRCLE, p) == 0.0
    a = np.median(np.sort(np.hypot(*(p[:, None] - p[None]).transpose(2, 0, 1)), axis=1)[:, 1])
    # interior robots: six neighbours at a, so 6 / (pi a^2)
    assert cv.median_density(p) == pytest.approx(6.0 / (np.pi * a * a), rel=0.02)
    assert bounds_pass(CIRCLE, p)


def test_ellipse_lattice_passes_in_the_ellipse_s_own_axes():
    p = lattice_fill(in_ellipse, N)
    assert cv.mean_sq_radius(ELLIPSE, p) == pytest.approx(0.5, abs=0.03)
    assert bounds_pass(ELLIPSE, p)


def test_sunflower_passes():
    p = sunflower(N, R)
    assert cv.mean_sq_radius(CIRCLE, p) == pytest.approx(0.5, abs=0.01)
    assert cv.rim_share(CIRCLE, p) == pytest.approx(0.19, abs=0.02)
    assert 1.2 <= cv.largest_empty_circle(CIRCLE, p) <= 1.6
    assert cv.empty_area(CIRCLE, p) == 0.0
    assert bounds_pass(CIRCLE, p)


def test_uniform_random_fill_is_even_radially_but_has_holes():
    values = [(cv.mean_sq_radius(CIRCLE, p), cv.largest_empty_circle(CIRCLE, p), cv.empty_area(CIRCLE, p))
              for p in (uniform_disc(N, R, s) for s in range(10))]
    rho2, lec, empty = np.array(values).T
    assert np.mean(rho2) == pytest.approx(0.5, abs=0.03)
    assert 2.0 <= np.mean(lec) <= 3.2
    # Poisson: exp(-lambda pi a^2) = exp(-2 pi / sqrt(3)) = 0.027 (edges add a little)
    assert 0.015 <= np.mean(empty) <= 0.06


@pytest.mark.parametrize("make", [lambda: rim_ring(N, R), lambda: band(N), lambda: rim_lined_band(N)],
                         ids=["ring", "band", "rim-lined band"])
def test_rim_and_band_fail_the_bounds(make):
    assert not bounds_pass(CIRCLE, make())


def test_ring_values():
    p = rim_ring(N, R)
    assert cv.mean_sq_radius(CIRCLE, p) == pytest.approx(0.97**2)
    assert cv.rim_share(CIRCLE, p) == 1.0
    # the empty disc of radius 0.97 R - (robot at the rim) nearly the whole diameter
    assert cv.largest_empty_circle(CIRCLE, p) == pytest.approx(2 * 0.97 * R / SPACING, rel=0.03)
    assert cv.empty_area(CIRCLE, p) > 0.5


def test_band_is_caught_by_the_empty_circle_and_area_not_by_the_radius():
    p = rim_lined_band(N)
    assert 0.42 <= cv.mean_sq_radius(CIRCLE, p) <= 0.58  # a radial statistic alone is fooled
    # the caps above |y| = 5.1 m hold a contained circle of diameter about 4.9 m
    assert cv.largest_empty_circle(CIRCLE, p) >= 4.5 / SPACING
    assert cv.empty_area(CIRCLE, p) > 0.1


def test_empty_circle_stays_in_the_region():
    """One robot at the centre: the largest contained empty circle sits between it and the rim
    (diameter R), not outside the region (the old largest_gap let circles leave it)."""
    lec = cv.largest_empty_circle(CIRCLE, np.zeros((1, 2)))
    a1 = cv.spacing(CIRCLE, 1)
    assert lec * a1 == pytest.approx(R, abs=0.1 * a1)


def test_density_ratio_sees_a_compressed_group():
    even = lattice_fill(in_circle, N)
    rng = np.random.default_rng(0)
    members = np.zeros(len(even), bool)
    members[rng.choice(len(even), 20, replace=False)] = True
    assert cv.density_ratio(even, members) == pytest.approx(1.0, abs=0.1)
    # group B packed at twice the density (spacing / sqrt 2) in a corner of the formation
    a = cv.spacing(CIRCLE, N)
    b = lattice_fill(lambda p: np.hypot(p[:, 0] - 4.0, p[:, 1]) <= 3.2, 20)
    b = hex_lattice(a / np.sqrt(2.0), 6.0)
    b = b[np.hypot(b[:, 0], b[:, 1]) <= 2.3 * a] + np.array([4.0, 0.0])
    a_part = even[np.hypot(even[:, 0] - 4.0, even[:, 1]) > 2.3 * a + 0.5 * a]
    p = np.concatenate([a_part, b])
    is_b = np.r_[np.zeros(len(a_part), bool), np.ones(len(b), bool)]
    assert cv.density_ratio(p, is_b) > 1.5


def test_density_ratio_of_a_cap_of_an_even_fill_reads_its_rows_not_its_density():
    """merging's B ends as the bottom fifth (a cap) of the merged circle. On an even lattice every
    robot has its nearest neighbour at one spacing, and k = 1 reads the cap as dense as the rest;
    but half the cap's robots are in the outer row, where the sixth neighbour is a second-shell one
    (sqrt(3) a), against about a quarter of the rest, whose interior reads the lattice's 1.65x: the
    k = 6 median reads the cap at 0.58 of the rest. A disordered even fill (the sunflower) has no
    first shell to read and reads the cap about 1 (README "Merging")."""
    radius = 5.0 * np.sqrt(5.0)  # the merged circle, m
    shape = regions.circle(radius)

    def cap(p):
        b = np.zeros(len(p), bool)
        b[np.argsort(p[:, 1])[:20]] = True
        return b

    lattice = lattice_fill(lambda p: np.hypot(p[:, 0], p[:, 1]) <= radius, 100)
    is_b = cap(lattice)
    outer = radius - np.hypot(lattice[:, 0], lattice[:, 1]) < 0.9 * cv.spacing(shape, len(lattice))
    assert np.mean(outer[is_b]) >= 0.45 and np.mean(outer[~is_b]) <= 0.3
    assert cv.density_ratio(lattice, is_b, 1, shape) == pytest.approx(1.0, abs=0.05)
    assert cv.density_ratio(lattice, is_b, 6, shape) < 0.7
    flower = sunflower(100, radius)
    assert cv.density_ratio(flower, cap(flower), 6, shape) == pytest.approx(1.0, abs=0.05)


def test_knn_density_needs_more_than_k_robots():
    assert np.isnan(cv.median_density(np.zeros((6, 2)) + np.arange(6)[:, None]))


# --- each function held to a reference computed here, and at its boundaries -------------------


def kth_distances(p: np.ndarray, k: int) -> np.ndarray:
    """Distance of each point to its k-th nearest other point, by sorting every distance."""
    d = np.hypot(*(p[:, None] - p[None]).transpose(2, 0, 1))
    return np.sort(d, axis=1)[:, k]  # column 0 is the point itself


def test_empty_inputs_read_nan_or_their_no_robot_value():
    none = np.zeros((0, 2))
    assert np.isnan(cv.mean_sq_radius(CIRCLE, none))
    assert np.isnan(cv.rim_share(CIRCLE, none))
    assert cv.empty_area(CIRCLE, none) == 1.0
    assert cv.knn_density(none).shape == (0,)
    assert np.isnan(cv.median_density(none))


@pytest.mark.parametrize("angle", [0.0, 0.7])
def test_mean_sq_radius_of_points_on_known_ellipses(angle):
    """Robots on the ellipses rho = 0.3 and rho = 0.8 of a rotated 18 x 5 ellipse: mean rho^2 is
    (n1 0.09 + n2 0.64) / (n1 + n2) whatever their angles."""
    shape = regions.ellipse(18.0, 5.0, angle)
    c, s = np.cos(angle), np.sin(angle)

    def on(rho, t):
        x, y = rho * 18.0 * np.cos(t), rho * 5.0 * np.sin(t)
        return np.stack([c * x - s * y, s * x + c * y], axis=1)

    p = np.concatenate([on(0.3, np.linspace(0, 6, 7)), on(0.8, np.linspace(1, 2, 3))])
    assert cv.mean_sq_radius(shape, p) == pytest.approx((7 * 0.09 + 3 * 0.64) / 10, rel=1e-12)
    assert cv.mean_sq_radius(shape, on(0.0, np.zeros(1))) == 0.0


def test_rim_share_at_known_radii_and_exactly_at_the_threshold():
    # 9 m in a 10 m circle is rho = 0.9 to the last bit: on the threshold, not beyond it
    assert regions.normalized_level(CIRCLE, np.array([[9.0, 0.0]]))[0][0] == 0.9
    p = np.array([[9.0, 0.0], [0.0, -9.0], [9.5, 0.0], [0.0, 9.99], [3.0, 4.0]])
    assert cv.rim_share(CIRCLE, p) == pytest.approx(2 / 5)
    # a rim of their own: 5 m (rho 0.5) is on it, not beyond; 9 m is beyond
    assert cv.rim_share(CIRCLE, p, rim=0.5) == pytest.approx(4 / 5)
    assert cv.rim_share(CIRCLE, p[:2], rim=0.89) == 1.0


@pytest.mark.parametrize("shape", [regions.ellipse(18.0, 5.0, 0.6), regions.ring(4.0, 10.0)],
                         ids=["rotated ellipse", "ring"])
@pytest.mark.parametrize("step", [0.3, 50.0])
def test_boundary_points_lie_on_every_boundary_at_most_half_a_step_apart(shape, step):
    pts = cv._boundary_points(shape, step)
    rho_out, rho_in = regions.normalized_level(shape, pts)
    on_out = np.isclose(rho_out, 1.0, atol=1e-9)
    on_in = np.isclose(rho_in, 1.0, atol=1e-9)
    assert np.all(on_out | on_in)
    loops = [pts[on_out]] + ([pts[on_in]] if shape.has_hole else [])
    assert on_in.any() == shape.has_hole
    for loop in loops:
        # in order along the loop, closed, no point repeated; at least 16 even for a coarse step
        assert len(loop) >= 16
        gaps = np.hypot(*(np.roll(loop, -1, axis=0) - loop).T)
        assert np.all(gaps > 0.0)
        assert np.all(gaps <= max(0.5 * step, 1e-9) + 1e-9) or step > 10.0
        # the loop's length is its perimeter (no part left out), within the chords' shortfall
        q = loop if not shape.angle else loop @ np.array(
            [[np.cos(shape.angle), -np.sin(shape.angle)], [np.sin(shape.angle), np.cos(shape.angle)]])
        a, b = np.max(np.abs(q), axis=0)
        t = np.linspace(0.0, 2.0 * np.pi, 20001)
        perimeter = np.sum(np.hypot(np.diff(a * np.cos(t)), np.diff(b * np.sin(t))))
        assert gaps.sum() == pytest.approx(perimeter, rel=0.03 if step > 10.0 else 1e-3)
        # every part of the loop is sampled: the angles of the points are spread over the turn
        theta = np.sort(np.arctan2(q[:, 1] / b, q[:, 0] / a))
        assert np.max(np.diff(np.r_[theta, theta[0] + 2 * np.pi])) <= 2 * np.pi / 16 + 1e-9
    if step < 1.0:
        # the documented pitch: step / 2 at most on every loop
        assert all(np.max(np.hypot(*(np.roll(lp, -1, axis=0) - lp).T)) <= 0.5 * step + 1e-9
                   for lp in loops)


def brute_empty_circle(p: np.ndarray, edge_distance, extent: float, pitch: float = 0.05) -> float:
    """Radius of the largest empty circle in the region, centres on a fine grid, m."""
    ax = np.arange(-extent, extent + pitch, pitch)
    xx, yy = np.meshgrid(ax, ax)
    c = np.stack([xx.ravel(), yy.ravel()], axis=1)
    edge = edge_distance(c)
    c, edge = c[edge > 0], edge[edge > 0]
    near = np.min(np.hypot(*(c[:, None] - p[None]).transpose(2, 0, 1)), axis=1) if len(p) else np.inf
    return float(np.max(np.minimum(edge, near)))


def _ellipse_edge(a: float, b: float, angle: float):
    t = np.linspace(0.0, 2.0 * np.pi, 1000, endpoint=False)
    x, y = a * np.cos(t), b * np.sin(t)
    c, s = np.cos(angle), np.sin(angle)
    bd = np.stack([c * x - s * y, s * x + c * y], axis=1)
    shape = regions.ellipse(a, b, angle)

    def dist(q):
        d = np.full(len(q), -1.0)  # outside
        inner = regions.inside(shape, q, 0.0)
        d[inner] = np.min(np.hypot(*(q[inner][:, None] - bd[None]).transpose(2, 0, 1)), axis=1)
        return d
    return dist


@pytest.mark.parametrize("case", ["circle", "ring", "rotated ellipse"])
def test_largest_empty_circle_matches_a_brute_force_search(case):
    rng = np.random.default_rng(7)
    if case == "circle":
        shape, extent = CIRCLE, R
        p = uniform_disc(12, R, 11)

        def edge(q):
            return R - np.hypot(q[:, 0], q[:, 1])
    elif case == "ring":
        shape, extent = regions.ring(4.0, 10.0), R
        p = uniform_disc(40, R, 12)
        p = p[np.hypot(p[:, 0], p[:, 1]) > 4.0][:12]

        def edge(q):
            r = np.hypot(q[:, 0], q[:, 1])
            return np.minimum(R - r, r - 4.0)
    else:
        shape, extent = regions.ellipse(9.0, 4.0, 0.5), 9.0
        p = rng.uniform(-2.0, 2.0, (12, 2))
        p = p[regions.inside(shape, p, 0.0)]
        edge = _ellipse_edge(9.0, 4.0, 0.5)
    a = cv.spacing(shape, len(p))
    pitch = a / cv.GRID_PER_SPACING
    ref = brute_empty_circle(p, edge, extent, pitch=0.12)
    got = cv.largest_empty_circle(shape, p) * a / 2.0  # radius, m
    # the coarse grid can miss the best centre by pitch / sqrt(2); never finds a larger circle
    # than there is (its boundary points are a little farther than the boundary: 1% here)
    assert ref - pitch / np.sqrt(2.0) - 0.02 <= got <= ref * 1.01 + 0.02


def test_largest_empty_circle_with_no_robot_is_the_inscribed_one():
    shape = regions.ellipse(9.0, 4.0, 0.3)
    got = cv.largest_empty_circle(shape, np.zeros((0, 2))) * cv.spacing(shape, 1)
    assert got == pytest.approx(8.0, abs=0.2 * cv.spacing(shape, 1))
    assert got <= 8.0 * 1.01


@pytest.mark.parametrize("where", [0.0, 10.0, 6.0])
def test_empty_area_against_the_clipped_disc_area(where):
    """N robots piled at one point: the area within one spacing of them is the disc of radius a
    clipped by the region's circle, so the empty share is 1 - lens / (pi R^2)."""
    p = np.tile([where, 0.0], (N, 1))
    a = cv.spacing(CIRCLE, N)
    expected = 1.0 - lens_area(R, a, where) / (np.pi * R * R)
    assert cv.empty_area(CIRCLE, p) == pytest.approx(expected, abs=0.005)


def test_empty_area_is_zero_within_one_spacing_and_one_far_from_the_robots():
    # one robot at the centre, the region its own spacing's circle (a > R): nothing is far
    assert cv.empty_area(CIRCLE, np.zeros((1, 2))) == 0.0
    # robots far outside the region: all of it is farther than a spacing
    assert cv.empty_area(CIRCLE, np.tile([100.0, 0.0], (N, 1))) == 1.0


@pytest.mark.parametrize("k", [1, 3, 6, 11])
def test_knn_density_against_a_dense_search(k):
    p = uniform_disc(12, R, 5)
    r_k = kth_distances(p, k)
    np.testing.assert_allclose(cv.knn_density(p, k), k / (np.pi * r_k**2), rtol=1e-9)


def test_knn_density_in_blocks_matches_the_dense_search():
    """Enough robots that the distances are taken in several blocks (2e6 per block)."""
    p = uniform_disc(2300, 30.0, 6)
    sub = np.r_[0:40, 1000:1040, 2260:2300]
    d = np.hypot(*(p[sub][:, None] - p[None]).transpose(2, 0, 1))
    r_k = np.sort(d, axis=1)[:, cv.DENSITY_K]
    np.testing.assert_allclose(cv.knn_density(p)[sub], cv.DENSITY_K / (np.pi * r_k**2), rtol=1e-9)


def test_knn_density_boundaries():
    p = uniform_disc(7, R, 8)
    # k robots or fewer: no k-th other robot, NaN for every one; k + 1: each has exactly k others
    assert np.all(np.isnan(cv.knn_density(p[:6], 6)))
    assert cv.knn_density(p[:6], 6).shape == (6,)
    assert np.all(np.isfinite(cv.knn_density(p, 6)))
    np.testing.assert_allclose(cv.knn_density(p, 6), 6 / (np.pi * np.max(
        np.hypot(*(p[:, None] - p[None]).transpose(2, 0, 1)), axis=1) ** 2), rtol=1e-9)
    # coincident robots: a finite (floored) distance, not a division by zero
    same = np.zeros((4, 2))
    rho = cv.knn_density(same, 2)
    assert np.all(np.isfinite(rho)) and np.all(rho > 1e20)
    # the chunked distances are exact where the expansion |x|^2 - 2 x.y + |y|^2 loses digits
    far = np.array([[1e4, 1e4], [1e4 + 1.0, 1e4], [1e4, 1e4 + 2.0], [1e4 + 3.0, 1e4 + 3.0]])
    assert cv.knn_density(far, 1)[0] == pytest.approx(1 / np.pi, rel=1e-6)


def test_edge_corrected_density_against_the_clipped_disc_area():
    p = uniform_disc(60, R, 9)
    k = 6
    r_k = kth_distances(p, k)
    lens = np.array([lens_area(R, r, np.hypot(*q)) for q, r in zip(p, r_k, strict=True)])
    got = cv.knn_density(p, k, CIRCLE)
    # 256 sunflower points measure the clipped share within about 2%
    np.testing.assert_allclose(got, k / lens, rtol=0.03)
    assert np.any(lens < 0.8 * np.pi * r_k**2)  # some discs are clipped a good deal
    assert cv.median_density(p, k, CIRCLE) == pytest.approx(np.median(k / lens), rel=0.03)
    assert cv.median_density(p, 3) == pytest.approx(np.median(3 / (np.pi * kth_distances(p, 3) ** 2)))


def test_edge_corrected_density_of_a_lattice():
    """A clipped hexagonal lattice: robots whose k-th neighbour disc lies in the region read the
    plain 6 / (pi a^2); those whose disc the rim clips read more than the plain estimate, by the
    clipped share of the disc."""
    p = lattice_fill(in_circle, 300)
    r_k = kth_distances(p, 6)
    a = np.median(kth_distances(p, 1))
    plain = cv.knn_density(p, 6)
    corrected = cv.knn_density(p, 6, CIRCLE)
    whole = np.hypot(p[:, 0], p[:, 1]) + r_k < R
    np.testing.assert_allclose(corrected[whole], plain[whole], rtol=1e-12)
    assert np.median(corrected[whole]) == pytest.approx(6.0 / (np.pi * a * a), rel=0.02)
    lens = np.array([lens_area(R, r, np.hypot(*q)) for q, r in zip(p[~whole], r_k[~whole], strict=True)])
    np.testing.assert_allclose(corrected[~whole], 6 / lens, rtol=0.03)
    assert np.all(corrected[~whole] >= plain[~whole])
    assert np.median(corrected[~whole] / plain[~whole]) > 1.2


def test_edge_corrected_density_of_a_disc_wholly_outside_is_floored_not_infinite():
    """A robot far outside the region with its neighbours: none of its disc lies in the region.
    The share is floored at one sample of the 256, so the density stays finite."""
    p = np.r_[np.zeros((6, 2)) + np.arange(6)[:, None] * [0.0, 1.0], [[50.0, 0.0], [50.0, 1.0]]]
    rho = cv.knn_density(p + [0.0, 0.0], 1, CIRCLE)
    assert np.all(np.isfinite(rho))
    assert rho[-1] == pytest.approx(256 / np.pi, rel=1e-9)


def test_unit_disc_samples_the_disc_evenly():
    d = regions.unit_disc_points()
    assert d.shape == (256, 2)
    r = np.hypot(d[:, 0], d[:, 1])
    assert np.all(r < 1.0)
    assert np.mean(r**2) == pytest.approx(0.5, rel=1e-12)  # uniform in area: rho^2 is uniform
    # the share on each side of a chord at distance h is the circular segment's area share
    for phi in np.linspace(0.0, np.pi, 7):
        u = d @ [np.cos(phi), np.sin(phi)]
        for h in (0.0, 0.3, 0.6):
            seg = (np.arccos(h) - h * np.sqrt(1 - h * h)) / np.pi
            assert np.mean(u > h) == pytest.approx(seg, abs=0.015)
    assert regions.unit_disc_points(64).shape == (64, 2)
    assert np.mean(np.hypot(*regions.unit_disc_points(64).T) ** 2) == pytest.approx(0.5, rel=1e-12)


def test_density_ratio_against_the_dense_medians_and_its_boundaries():
    p = uniform_disc(30, R, 10)
    members = np.arange(30) % 3 == 0
    for k, shape in ((6, None), (2, None), (6, CIRCLE)):
        rho = cv.knn_density(p, k, shape)
        dense = k / (np.pi * kth_distances(p, k) ** 2)
        if shape is None:
            np.testing.assert_allclose(rho, dense, rtol=1e-9)
        expected = np.median(rho[members]) / np.median(rho[~members])
        assert cv.density_ratio(p, members, k, shape) == pytest.approx(expected, rel=1e-12)
    ref = np.median(dense[members]) / np.median(dense[~members])
    assert cv.density_ratio(p, members, 6) == pytest.approx(ref, rel=1e-9)
    assert np.isnan(cv.density_ratio(p, np.zeros(30, bool)))
    assert np.isnan(cv.density_ratio(p, np.ones(30, bool)))
    one = np.zeros(30, bool)
    one[4] = True
    assert np.isfinite(cv.density_ratio(p, one))
    assert np.isfinite(cv.density_ratio(p, ~one))
    assert np.isnan(cv.density_ratio(p[:6], members[:6]))
    assert np.isfinite(cv.density_ratio(p[:7], members[:7]))
    assert np.isnan(cv.density_ratio(p[:3], members[:3], k=3))
    assert np.isfinite(cv.density_ratio(p[:4], members[:4], k=3))


def test_one_robot_has_a_share_and_a_mean():
    assert cv.rim_share(CIRCLE, np.array([[0.0, 9.5]])) == 1.0
    assert cv.rim_share(CIRCLE, np.array([[0.0, 5.0]])) == 0.0
    assert cv.mean_sq_radius(CIRCLE, np.array([[6.0, 8.0]])) == pytest.approx(1.0)


def test_density_ratio_of_an_empty_side_is_nan_without_a_numpy_warning():
    p = uniform_disc(30, R, 13)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no "mean of empty slice": the empty side is caught first
        assert np.isnan(cv.density_ratio(p, np.zeros(30, bool)))
        assert np.isnan(cv.density_ratio(p, np.ones(30, bool)))


def test_many_robots_empty_circle_and_area_against_a_dense_reference():
    """400 robots: enough grid points times robots that the nearest-robot search bins them in
    cells; the metrics still match a dense search over a grid built here."""
    n = 400
    p = uniform_disc(n, R, 14)
    a = cv.spacing(CIRCLE, n)
    step = a / cv.GRID_PER_SPACING
    ax = np.arange(-R, R + 0.5 * step, step)
    xx, yy = np.meshgrid(ax, ax)
    g = np.stack([xx.ravel(), yy.ravel()], axis=1)
    g = g[np.hypot(g[:, 0], g[:, 1]) <= R]
    assert len(g) * n > 2_000_000  # the binned path of the nearest-site search
    near = np.sqrt(np.min(np.sum((g[:, None, :] - p[None, :, :]) ** 2, axis=2), axis=1))
    assert cv.empty_area(CIRCLE, p) == pytest.approx(np.mean(near > a), abs=0.002)
    radius = np.max(np.minimum(near, R - np.hypot(g[:, 0], g[:, 1])))
    assert cv.largest_empty_circle(CIRCLE, p) == pytest.approx(2 * radius / a, rel=0.01)


@pytest.mark.parametrize("count", [0, 3])
def test_a_region_thinner_than_the_grid_reads_nan(count):
    """A 2 m x 0.2 mm ellipse: the grid's pitch (mm) is far wider than the ellipse, and no grid row
    comes within 0.1 mm of its axis, so no grid point lies in it: NaN, not an error."""
    shape = regions.ellipse(1.0, 1e-4)
    step = cv.spacing(shape, count) / cv.GRID_PER_SPACING
    rows = np.arange(-1.0, 1.0 + 0.5 * step, step)
    assert np.min(np.abs(rows)) > 1e-4  # every row misses the ellipse
    p = np.zeros((count, 2)) + [0.5, 0.0]
    assert np.isnan(cv.largest_empty_circle(shape, p))
    assert np.isnan(cv.empty_area(shape, p))


# Compound regions: rho from the depth (the share of the area deeper than the robot). The shipped
# crescent, heart and car of scenarios/shapes.yaml.
def _shipped_compounds() -> dict[str, regions.Region]:
    from pathlib import Path

    from swarm_mj.scenario.load import load_scenario

    sc = load_scenario(Path(__file__).resolve().parents[2] / "scenarios" / "shapes.yaml")
    return {"crescent": sc.regions[1].to_shape(), "heart": sc.regions[2].to_shape(),
            "car": sc.regions[3].to_shape()}


COMPOUNDS = _shipped_compounds()


def uniform_in(region: regions.Region, n: int, seed: int) -> np.ndarray:
    """n points uniform in the region (rejection from its box, tested with its own distance)."""
    rng = np.random.default_rng(seed)
    lo, hi = regions.bounding_box(region)
    pts = rng.uniform(lo, hi, (40 * n, 2))
    return pts[regions.distance(region, pts)[0] <= 0.0][:n]


@pytest.mark.parametrize("name", COMPOUNDS)
def test_compound_uniform_fill_has_the_disc_s_radial_statistics(name):
    """A uniform fill's rho^2 is uniform on [0, 1] in any region: mean 0.5, rim share 0.19."""
    region = COMPOUNDS[name]
    p = uniform_in(region, 20_000, 7)
    assert cv.mean_sq_radius(region, p) == pytest.approx(0.5, abs=0.01)
    assert cv.rim_share(region, p) == pytest.approx(0.19, abs=0.01)


@pytest.mark.parametrize("name", COMPOUNDS)
def test_compound_lattice_passes_the_paper_bounds_and_a_lined_boundary_fails(name):
    region = COMPOUNDS[name]
    p = lattice_fill(lambda q: regions.distance(region, q)[0] <= 0.0, N, extent=25.0)
    assert abs(len(p) - N) <= 4
    assert cv.mean_sq_radius(region, p) == pytest.approx(0.5, abs=0.04)
    assert 0.10 <= cv.rim_share(region, p) <= 0.27
    assert cv.largest_empty_circle(region, p) <= 1.5
    assert cv.empty_area(region, p) <= 0.01
    assert bounds_pass(region, p)
    # the same count of robots on the boundary (0.1 m inside it)
    rim = np.concatenate(regions.outline(region))
    rim = rim[np.linspace(0, len(rim) - 1, N).astype(int)]
    _, grad = regions.distance(region, rim)
    lined = rim - 0.1 * grad
    assert cv.mean_sq_radius(region, lined) > 0.9
    assert cv.rim_share(region, lined) > 0.9
    assert not bounds_pass(region, lined)


@pytest.mark.parametrize("name", COMPOUNDS)
def test_compound_uniform_random_fills_read_like_the_disc_s(name):
    """100 uniform robots: mean rho^2 and rim share in the even range, the empty circle above the
    lattice's (as in the disc, 2.0-3.2 spacings)."""
    region = COMPOUNDS[name]
    rho2, lec = [], []
    for seed in range(5):
        p = uniform_in(region, N, seed)
        rho2.append(cv.mean_sq_radius(region, p))
        lec.append(cv.largest_empty_circle(region, p))
    assert 0.42 <= np.mean(rho2) <= 0.58
    assert np.mean(lec) > 1.8


# --- the Voronoi-cell density (the metrics' local_density, density_ratio, merge_density_change) ---


CRESCENT = regions.Compound("difference", (regions.Disc(9.0), regions.Disc(6.0, (5.0, 0.0))), 1.0)


@pytest.mark.parametrize("shape", [CIRCLE, regions.Shape(9.0, 4.0, 2.0, 1.5, angle=0.3), CRESCENT],
                         ids=["circle", "rotated_annulus", "crescent"])
def test_cell_density_is_the_dense_nearest_search(shape):
    """The compiled cell search gives each grid point to the robot a dense argmin gives it to
    (random positions: no ties), some robots outside the region included."""
    rng = np.random.default_rng(3)
    rel = rng.uniform(-9.5, 9.5, size=(80, 2))
    got = cv.cell_density(shape, rel)
    np.testing.assert_array_equal(got, cv.cell_density_reference(shape, rel))
    inside = regions.inside(shape, rel, 0.0)
    # the cells of the robots inside, plus the far ones' floors, add up to the region's area
    areas = 1.0 / got
    pts, cell_area = cv._cell_grid(shape, len(rel))
    owned = areas > 0.5 * cell_area * (1 + 1e-9)
    assert np.sum(areas[owned]) == pytest.approx(shape.area, rel=1e-9)
    assert np.all(owned[inside] | (areas[inside] == pytest.approx(0.5 * cell_area)))


def test_cell_density_of_even_fills_reads_nominal_and_a_cap_like_the_rest():
    """A hexagonal lattice and a sunflower fill of the merged circle read about N / A, and B as
    the bottom 20 (a cap, where merging's B ends) reads like the rest: 1.0 where the k = 6 density
    reads the lattice's cap 0.58 (the test above)."""
    radius = 5.0 * np.sqrt(5.0)
    shape = regions.circle(radius)
    for p in (lattice_fill(lambda q: np.hypot(q[:, 0], q[:, 1]) <= radius, 100), sunflower(100, radius)):
        rho = cv.cell_density(shape, p)
        assert np.median(rho) / (len(p) / shape.area) == pytest.approx(1.0, abs=0.06)
        is_b = np.zeros(len(p), bool)
        is_b[np.argsort(p[:, 1])[:20]] = True
        assert cv.cell_density_ratio(rho, is_b) == pytest.approx(1.0, abs=0.08)


def test_cell_density_ratio_sees_a_compressed_group():
    """B (20 robots) packed at twice the density in a corner of A's even fill reads about 2 over
    A, beyond merging's 1.2 bound; the same 20 as a random pick of the even fill read 1."""
    even = lattice_fill(in_circle, N)
    rng = np.random.default_rng(0)
    members = np.zeros(len(even), bool)
    members[rng.choice(len(even), 20, replace=False)] = True
    assert cv.cell_density_ratio(cv.cell_density(CIRCLE, even), members) == pytest.approx(1.0, abs=0.1)
    a = cv.spacing(CIRCLE, N)
    b = hex_lattice(a / np.sqrt(2.0), 6.0)
    b = b[np.hypot(b[:, 0], b[:, 1]) <= 2.3 * a] + np.array([4.0, 0.0])
    a_part = even[np.hypot(even[:, 0] - 4.0, even[:, 1]) > 2.3 * a + 0.5 * a]
    p = np.concatenate([a_part, b])
    is_b = np.r_[np.zeros(len(a_part), bool), np.ones(len(b), bool)]
    assert cv.cell_density_ratio(cv.cell_density(CIRCLE, p), is_b) > 1.5


def test_cell_density_sees_a_swarm_packed_into_part_of_its_region():
    """100 robots evenly filling only the inner 0.8 R (0.64 of the area) read a median density
    1.5x N / A: merged over an even before, +0.5, beyond merging's 0.15; a uniform random fill
    of the whole circle reads within 0.15 of N / A (its cells vary, its median does not move)."""
    nominal = N / CIRCLE.area
    packed = lattice_fill(lambda q: np.hypot(q[:, 0], q[:, 1]) <= 0.8 * R, N)
    assert np.median(cv.cell_density(CIRCLE, packed)) / nominal > 1.4
    rng = np.random.default_rng(1)
    r, t = R * np.sqrt(rng.uniform(size=N)), rng.uniform(0, 2 * np.pi, N)
    random_fill = np.stack([r * np.cos(t), r * np.sin(t)], axis=1)
    assert np.median(cv.cell_density(CIRCLE, random_fill)) / nominal == pytest.approx(1.0, abs=0.2)


def test_cell_density_edges():
    assert cv.cell_density(CIRCLE, np.zeros((0, 2))).shape == (0,)
    one = cv.cell_density(CIRCLE, np.zeros((1, 2)))
    assert one[0] == pytest.approx(1.0 / CIRCLE.area, rel=1e-9)  # one robot owns the region
    # two robots at one point: the cell search gives every point to one, the other reads the floor
    same = cv.cell_density(CIRCLE, np.zeros((2, 2)))
    pts, cell_area = cv._cell_grid(CIRCLE, 2)
    assert sorted(same) == pytest.approx([1.0 / CIRCLE.area, 1.0 / (0.5 * cell_area)])
    assert np.isnan(cv.cell_density_ratio(one, np.ones(1, bool)))
    assert np.isnan(cv.cell_density_ratio(same, np.zeros(2, bool)))
