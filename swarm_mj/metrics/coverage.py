"""How well robots fill a region, from their positions alone.

Pure numpy, but for the nearest-neighbour searches: those of the grid points (to the robots, to the
boundary) and each robot's k-th nearest are the compiled, exact
:func:`swarm_mj.metrics.kernels.nearest_distance` and :func:`~swarm_mj.metrics.kernels.kth_nearest`
(their numpy references: :func:`swarm_mj.geometry.neighbors.nearest_distance`, :func:`reference_knn_radius`).
Imports neither mujoco nor rerun. Every function takes robot positions relative to the
region's reference point (``rel``, (N, 2), m) and a :class:`swarm_mj.geometry.regions.Region`, and describes
one formation: call it once per formation (a group, or groups merged into one region).

Reference values for N = 100 in a circle of radius 10 m (hexagonal spacing 1.90 m), from the fills
built independently in ``tests/metrics/test_coverage.py``:

=============================  =========  =========  ============  ==========  =================
fill                           mean rho2  rim share  empty circle  empty area  kNN density /
                                                     / spacing     share       nominal
=============================  =========  =========  ============  ==========  =================
hexagonal lattice (clipped)    0.50       0.16-0.25  1.14          0           1.65 (interior)
sunflower                      0.50       0.19       1.37          0           about 1
uniform random                 0.50       0.19       2.0-3.2       0.02-0.06   about 1
ring on the rim (rho = 0.97)   0.94       1.00       10            0.6
band abs(y) <= 5.1 m, even     0.39       0.12       2.8           0.20
the same band, rim-lined       0.54       0.24       3.5           0.31
=============================  =========  =========  ============  ==========  =================

Compound regions (:mod:`swarm_mj.geometry.regions`: unions, intersections, differences, polygons) have no
normalised radius of their own; rho is defined from each robot's depth delta (its distance inside
the boundary): rho^2 is the share of the region's area deeper than delta (outside, rho = 1 + the
distance out over the inradius). For a disc this is r / R exactly; for any region a uniform fill
has rho^2 uniform on [0, 1], so its mean rho^2 is 0.5 and its rim share 0.19, and the bounds below
keep their meaning. The empty circle uses the exact depth as the distance to the boundary. Measured
in ``tests/metrics/test_coverage.py`` for 100 robots in the shipped crescent, heart and car
(``scenarios/shapes.yaml``):

=============================  =========  =========  ============  ==========
fill (crescent / heart / car)  mean rho2  rim share  empty circle  empty area
=============================  =========  =========  ============  ==========
hexagonal lattice (clipped)    0.49-0.50  0.13-0.21  1.12-1.15     0
uniform random (5 draws each)  0.47-0.56  0.15-0.29  2.1-3.2       0.01-0.08
robots lining the boundary     0.96-0.98  1.00       3.8-6.8       0.46-0.61
=============================  =========  =========  ============  ==========

(20,000 uniform points read mean rho^2 0.50 and rim share 0.19 in each, within 0.01.)

The metrics' local density is :func:`cell_density` (each robot's Voronoi cell in the region), not
the kNN density of the first table: 0.98 and 0.99 of N / A on the lattice and the sunflower
(interior and outer row alike), 1.07-1.16 on uniform random fills (a Poisson cell's median area is
below its mean), 1.00 on the ring (its cells are wedges: the other metrics see it). The kNN
density stays for comparison (``benchmarks/merging_density.py``): it reads the order.

The bounds the paper's scenarios check (inside the region >= 0.95, mean rho^2 in [0.42, 0.58],
rim share <= 0.30, empty circle <= 1.8 spacings, empty area <= 0.05) pass the lattice and the
sunflower and fail the ring and the band. A radial statistic alone cannot tell a band from a disc
(the band's mean rho^2 is in the even range): the empty circle and the empty area can.
"""

from __future__ import annotations

import functools
from typing import cast

import numpy as np
from numpy.typing import NDArray

from swarm_mj.geometry import regions
from swarm_mj.metrics.kernels import disc_shares, kth_nearest, nearest_distance, nearest_site
from swarm_mj.types import FloatArray

RIM = 0.9  # normalised radius beyond which a robot counts as on the rim (share 0.19 when even)
GRID_PER_SPACING = 5  # grid points per hexagonal spacing for the empty circle and the empty area
DENSITY_K = 6  # neighbours of the k-nearest-neighbour density (a hexagonal lattice's first shell)
CELL_GRID_PER_SPACING = 10  # grid points per spacing for the Voronoi cells' areas (about 87 a cell)


def spacing(shape: regions.Region, count: int) -> float:
    """The hexagonal spacing sqrt(2A / (sqrt(3) N)) that fills the region with ``count`` robots, m."""
    return regions.expected_spacing(shape.area, count)


def mean_sq_radius(shape: regions.Region, rel: FloatArray) -> float:
    """Mean of rho^2 over the robots, rho their normalised radius in the region's own axes.

    An even fill of an ellipse (or disc) gives 0.5 (rho^2 is uniform on [0, 1]); robots crowding the
    rim push it towards 1, robots bunched at the centre towards 0. NaN with no robot.
    """
    if len(rel) == 0:
        return float("nan")
    rho = regions.normalized_level(shape, rel)[0]
    return float(np.mean(rho**2))


def rim_share(shape: regions.Region, rel: FloatArray, rim: float = RIM) -> float:
    """Share of the robots with rho > ``rim`` (0.9): 1 - 0.81 = 0.19 for an even fill, 0.16 for a
    clipped hexagonal lattice (its outermost row keeps half a spacing from the boundary), 1 for a
    swarm lining the rim. NaN with no robot."""
    if len(rel) == 0:
        return float("nan")
    rho = regions.normalized_level(shape, rel)[0]
    return float(np.mean(rho > rim))


def _boundary_points(shape: regions.Shape, step: float) -> FloatArray:
    """Points along the region's boundaries, at most ``step`` apart, relative to p_r, (K, 2)."""
    loops = [(shape.a, shape.b)]
    if shape.has_hole:
        loops.append((shape.a_in, shape.b_in))
    pts = []
    c, s = np.cos(shape.angle), np.sin(shape.angle)
    for a, b in loops:
        # Ramanujan's perimeter is within 0.5% for the paper's 18 x 5 ellipse; the pitch is then
        # about step / 2 everywhere on the loop, since |d/dt (a cos t, b sin t)| <= max(a, b)
        n = max(16, int(np.ceil(2.0 * np.pi * max(a, b) / (0.5 * step))))
        t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
        x, y = a * np.cos(t), b * np.sin(t)
        pts.append(np.stack([c * x - s * y, s * x + c * y], axis=1))
    return np.concatenate(pts)


@functools.lru_cache(maxsize=8)
def _grid(shape: regions.Region, count: int, per_spacing: int = GRID_PER_SPACING
          ) -> tuple[FloatArray, float, float]:
    """Grid points in the region at pitch spacing / per_spacing, the pitch and the spacing (kept:
    the empty circle and the empty area of one formation use the same grid, the cell density its
    finer one; read-only; a few only, since a blending region makes new grids at every evaluation:
    3.5 and 14 MB at 10,000 robots)."""
    a = spacing(shape, count)
    step = a / per_spacing
    pts = regions.grid_points(shape, step)
    pts.flags.writeable = False
    return pts, step, a


def largest_empty_circle(shape: regions.Region, rel: FloatArray) -> float:
    """Diameter of the largest circle contained in the region that holds no robot, over the spacing.

    The circle's centre runs over a grid of pitch spacing/5 in the region; its radius is the smaller
    of the distance to the nearest robot and the distance to the boundary (to points along it at
    most half a pitch apart), so the circle stays in the region. The result can fall short of the
    true maximum by about one pitch over the spacing (0.2 x sqrt(2)/2).

    A hexagonal lattice at spacing a leaves holes of circumradius a/sqrt(3): 1.15. A sunflower fill
    reads about 1.4, a uniform random fill about 2.5, a swarm lining the rim nearly the region's
    diameter. With no robot, the region's inscribed diameter over the spacing of one robot.
    """
    pts, step, a = _grid(shape, len(rel))
    if len(pts) == 0:
        return float("nan")
    # cells one spacing wide (about one robot each when even: the fewest candidates per point, 1.8x
    # faster than two spacings at 10,000 robots; the distances are exact whatever the width)
    near = nearest_distance(pts, rel, cell=a) if len(rel) else None  # to the robots, m
    if isinstance(shape, regions.Shape):
        # min(to the boundary, to the robots): the boundary search stops at the nearest robot
        # (most grid points lie deep inside, far from every boundary point)
        edge = nearest_distance(pts, _boundary_points(shape, step), cell=10.0 * step, cap=near)
    else:
        edge = -regions.distance(shape, pts)[0]  # the depth: exact distance to the boundary
        if near is not None:
            edge = np.minimum(edge, near)
    return float(2.0 * np.max(edge) / a)


def empty_area(shape: regions.Region, rel: FloatArray) -> float:
    """Share of the region's area farther than one spacing from every robot.

    Measured on the grid of :func:`largest_empty_circle`. 0 for a lattice or a sunflower fill
    (every point is within a/sqrt(3) of a robot), about exp(-2 pi / sqrt(3)) = 0.027 for a uniform
    random (Poisson) fill, about 0.3 for robots lining the rim of a 100-robot disc. 1 with no robot.
    """
    pts, step, a = _grid(shape, len(rel))
    if len(pts) == 0:
        return float("nan")
    if len(rel) == 0:
        return 1.0
    return float(np.mean(nearest_distance(pts, rel, cell=a) > a))  # cells as in largest_empty_circle


def _cell_grid(shape: regions.Region, count: int) -> tuple[FloatArray, float]:
    """:func:`_grid` at CELL_GRID_PER_SPACING and the area each point stands for (the region's area
    over their number, so that the cells' areas add up to the region's), m^2."""
    pts = _grid(shape, count, CELL_GRID_PER_SPACING)[0]
    return pts, shape.area / max(len(pts), 1)


def _densities(owner: NDArray[np.int64], n: int, cell_area: float) -> FloatArray:
    """1 / the area of each of n robots' cells from the grid points' owners (-1: none), m^-2; a
    robot that owns no point reads the density of half a point's area."""
    return 1.0 / (np.maximum(np.bincount(owner[owner >= 0], minlength=n), 0.5) * cell_area)


def cell_density(shape: regions.Region, rel: FloatArray) -> FloatArray:
    """Local density of each robot, 1 / the area of its Voronoi cell within the region (the part of
    the region nearer to it than to any other robot of ``rel``), robots per m^2, (N,).

    The areas are counted on a grid of about 87 points per cell at the even spacing
    (:func:`_cell_grid`), a 1-2% step. Unlike the k-nearest density it does not read the local
    order: a hexagonal lattice reads its nominal density in its interior and in its outer row alike
    (the outer row's cells reach the rim), so a group that ends as a cap of a formation compares
    with the rest by its density, not by its share of rim. A crowd packed into part of the region
    reads denser than N / A in its interior, its outer row sparser (its cells reach to the empty
    rim), so the median reads the packing. A robot that owns no grid point (squeezed between
    others, or outside the region) reads the density of half a grid point's area.
    """
    n = len(rel)
    if n == 0:
        return np.zeros(0)
    pts, cell_area = _cell_grid(shape, n)
    owner = nearest_site(pts, rel, cell=spacing(shape, n))  # cells as in largest_empty_circle
    return _densities(owner, n, cell_area)


def cell_density_reference(shape: regions.Region, rel: FloatArray) -> FloatArray:
    """:func:`cell_density` by a dense nearest search over the same grid, in blocks (the tests')."""
    pts, cell_area = _cell_grid(shape, len(rel))
    owner = np.empty(len(pts), dtype=np.int64)
    for s in range(0, len(pts), 4096):
        d = pts[s:s + 4096, None, :] - rel[None, :, :]
        owner[s:s + 4096] = np.argmin(d[..., 0] ** 2 + d[..., 1] ** 2, axis=1)
    return _densities(owner, len(rel), cell_area)


def cell_density_ratio(rho: FloatArray, members: NDArray[np.bool_]) -> float:
    """Median of the cell densities ``rho`` (:func:`cell_density`, of one formation) over the
    robots in ``members``, over that of the others; NaN when either side is empty. Two groups
    spread evenly through one region read 1; a group packed at twice the other's density reads 2."""
    if not members.any() or members.all():
        return float("nan")
    return float(np.median(rho[members]) / np.median(rho[~members]))




def knn_density(p: FloatArray, k: int = DENSITY_K, shape: regions.Region | None = None) -> FloatArray:
    """Local density of each robot, k / (pi r_k^2), r_k the distance to its k-th nearest other robot,
    robots per m^2, (N,); NaN for every robot when there are k or fewer.

    With ``shape`` (``p`` then relative to its reference point), the disc's area is taken only where
    it lies in the region, k / |disc(p_i, r_k) & region| (measured on 256 points of the disc): robots
    at the boundary then read the density of the fill, not about half of it, so a group that sits at
    the edge of a formation compares fairly with one inside it.

    On a hexagonal lattice at spacing a (the six nearest at a) this is 6 / (pi a^2), 1.65 times the
    lattice's nominal density 2 / (sqrt(3) a^2); a sunflower or random fill reads about its nominal
    density. Compare like with like (two groups in one formation, two filled circles), never
    against N / A.
    """
    n = len(p)
    if n <= k:
        return np.full(n, np.nan)
    # the k-th nearest other robot through a cell grid, O(N k): the dense (N, N) distances took
    # 2.7 s at 10,000 robots (reference_knn_radius is that search, for the tests)
    r_k = np.maximum(kth_nearest(p, k), 1e-12)
    area = np.pi * r_k**2
    if shape is not None:
        if regions.is_basic(shape):  # compiled, the same decisions without the (N, K, 2) points
            share = disc_shares(shape, p, r_k, regions.UNIT_DISC)  # type: ignore[arg-type]
        else:
            share = disc_share_reference(shape, p, r_k)
        area = area * np.maximum(share, 1.0 / len(regions.UNIT_DISC))
    return cast(FloatArray, k / area)  # numpy's stubs: Any


def disc_share_reference(shape: regions.Region, p: FloatArray, r_k: FloatArray) -> FloatArray:
    """Share of each robot's disc of radius r_k in the region, on the 256 points of
    ``regions.UNIT_DISC``, (N,) (the numpy reference of :func:`swarm_mj.metrics.kernels.disc_shares`,
    and its compound path)."""
    pts = p[:, None, :] + r_k[:, None, None] * regions.UNIT_DISC[None, :, :]  # (N, K, 2)
    return cast(FloatArray,  # mean(axis=): Any in numpy's stubs
                regions.inside(shape, pts.reshape(-1, 2), 0.0).reshape(len(p), -1).mean(axis=1))


def reference_knn_radius(p: FloatArray, k: int = DENSITY_K) -> FloatArray:
    """The dense reference of the k-th-nearest search: distance from each robot of p (N, 2) to its
    k-th nearest other robot, m, (N,), from blocks of the full distance matrix (N > k)."""
    n = len(p)
    r_k = np.empty(n)
    chunk = max(1, 2_000_000 // n)  # rows of distances per block: about 16 MB at a time
    for s in range(0, n, chunk):
        e = min(n, s + chunk)
        d = p[s:e, None, :] - p[None, :, :]  # (B, N, 2)
        d2 = d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1]
        d2[np.arange(e - s), np.arange(s, e)] = np.inf  # not its own neighbour
        r_k[s:e] = np.sqrt(np.partition(d2, k - 1, axis=1)[:, k - 1])
    return r_k


def median_density(p: FloatArray, k: int = DENSITY_K, shape: regions.Region | None = None) -> float:
    """Median over robots of :func:`knn_density`, robots per m^2; NaN with k or fewer robots."""
    if len(p) <= k:
        return float("nan")
    return float(np.median(knn_density(p, k, shape)))


def density_ratio(p: FloatArray, members: NDArray[np.bool_], k: int = DENSITY_K,
                  shape: regions.Region | None = None) -> float:
    """Median local density of the robots in ``members`` over that of the others, one formation.

    Each robot's k nearest are taken among all of ``p`` (the whole formation), so two groups spread
    evenly through one region read 1; a group packed at twice the other's density reads 2. With
    ``shape``, the edge-corrected density of :func:`knn_density`. NaN when either side is empty or
    the formation has k or fewer robots.
    """
    if len(p) <= k or not members.any() or members.all():
        return float("nan")
    rho = knn_density(p, k, shape)
    return float(np.median(rho[members]) / np.median(rho[~members]))
