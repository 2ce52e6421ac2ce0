"""Coverage metrics on reference fills built here, independently of the code under test."""

from __future__ import annotations

import numpy as np
import pytest

from swarm_mj import coverage as cv
from swarm_mj import regions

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


def test_knn_density_needs_more_than_k_robots():
    assert np.isnan(cv.median_density(np.zeros((6, 2)) + np.arange(6)[:, None]))
