"""Desired regions: the shape objective functions of eq. (3)-(8) and their schedule over time.

Pure numpy; imports neither mujoco nor rerun.

Every shape the paper uses is one family here, an *elliptical annulus* centred on the reference
point p_r:

- outer boundary: an ellipse with radii (a, b) along the region's own axes, rotated by ``angle``;
- inner boundary: an optional ellipse with radii (a_in, b_in) (zero for a disc).

A circle of radius r is (a, b) = (r, r) with no hole; the paper's ellipse is (18, 5); the ring of
eq. (8) is (r2, r2) with hole (r1, r1). Because all shapes share these parameters, a transition
between any two of them is a smooth interpolation of the parameters, so the objective functions and
their gradients are continuous in time (see :class:`RegionSchedule`).

Objective functions (eq. 3; g_m <= 0 inside). With q = R(-angle) (p - p_r) in the region frame::

    g_out = s/2 * ((q_x/a)^2 + (q_y/b)^2 - 1)
    g_in  = s_in/2 * (1 - (q_x/a_in)^2 - (q_y/b_in)^2)

For a circle this is exactly eq. (8) multiplied by 1/(2r) when ``s = r`` (the default scaling
``"unit_gradient"``, s = min(a, b)): then g is close to the signed distance to the boundary and
|grad g| = 1 on the tightest side, so k_g has units of 1/s^2 (a spring). With ``"paper"`` scaling
(s = 2ab), g is in m^2 and a circle's g is eq. (8) literally.

Beyond the paper's family, *compound regions* (:class:`Polygon`, :class:`Compound` unions,
intersections and differences of parts such as :class:`Disc`, and :class:`Blend` transitions) are
described by a signed distance; see "compound regions" below. Every function here takes either
(:data:`Region`); the paper's shapes go through exactly the code they always did.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache
from typing import Literal, cast

import numpy as np
from numpy.typing import NDArray

from swarm_mj.types import FloatArray

ObjectiveScale = Literal["unit_gradient", "paper"]


@dataclass(frozen=True)
class Shape:
    """One region shape, relative to the reference point.

    Attributes:
        a: Outer radius along the region's x axis, m.
        b: Outer radius along the region's y axis, m.
        a_in: Inner (hole) radius along x, m; 0 for no hole.
        b_in: Inner (hole) radius along y, m; 0 for no hole.
        angle: Rotation of the region's axes from the world x axis, rad.
    """

    a: float
    b: float
    a_in: float = 0.0
    b_in: float = 0.0
    angle: float = 0.0

    @property
    def has_hole(self) -> bool:
        return self.a_in > 0.0 and self.b_in > 0.0

    @property
    def area(self) -> float:
        """Area of the region, m^2."""
        return float(np.pi * (self.a * self.b - self.a_in * self.b_in))

    @property
    def size(self) -> float:
        """A characteristic size of the region, m: its smallest outer radius."""
        return min(self.a, self.b)

    def lerp(self, other: Shape, s: float) -> Shape:
        """Parameter interpolation: s = 0 gives self, s = 1 gives other."""
        return Shape(
            a=self.a + s * (other.a - self.a),
            b=self.b + s * (other.b - self.b),
            a_in=self.a_in + s * (other.a_in - self.a_in),
            b_in=self.b_in + s * (other.b_in - self.b_in),
            angle=self.angle + s * (other.angle - self.angle),
        )


def circle(radius: float) -> Shape:
    return Shape(a=radius, b=radius)


def ellipse(a: float, b: float, angle: float = 0.0) -> Shape:
    return Shape(a=a, b=b, angle=angle)


def ring(inner: float, outer: float) -> Shape:
    return Shape(a=outer, b=outer, a_in=inner, b_in=inner)


def _region_frame(shape: Shape, rel: FloatArray) -> FloatArray:
    """World offsets p - p_r (N, 2) -> offsets in the region's axes (N, 2)."""
    if shape.angle == 0.0:
        return rel
    c, s = np.cos(shape.angle), np.sin(shape.angle)
    return np.stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]], axis=1)


def _to_world(shape: Shape, vec: FloatArray) -> FloatArray:
    if shape.angle == 0.0:
        return vec
    c, s = np.cos(shape.angle), np.sin(shape.angle)
    return np.stack([c * vec[:, 0] - s * vec[:, 1], s * vec[:, 0] + c * vec[:, 1]], axis=1)


def objective_scales(shape: Shape, scale: ObjectiveScale) -> tuple[float, float]:
    if scale == "unit_gradient":
        return min(shape.a, shape.b), min(shape.a_in, shape.b_in)
    return 2.0 * shape.a * shape.b, 2.0 * shape.a_in * shape.b_in


def objectives(
    shape: Region, rel: FloatArray, scale: ObjectiveScale = "unit_gradient"
) -> tuple[FloatArray, FloatArray]:
    """Shape objective functions g_m (eq. 3, 8) and their gradients with respect to p_i.

    Args:
        shape: The region; a compound one has M = 1, g its signed distance (scaled by 2 S with
            ``paper`` scaling; see "compound regions" below).
        rel: Robot positions relative to the reference point, p_i - p_r, (N, 2), m.
        scale: Scaling of g (see module docstring).

    Returns:
        g: (N, M) objective values, M = 1 (disc) or 2 (with hole); <= 0 inside.
        grad: (N, M, 2) gradients d g_m / d p_i.
    """
    if not isinstance(shape, Shape):
        d, grad_d = shape.signed_distance(rel)
        s = 1.0 if scale == "unit_gradient" else 2.0 * shape.scale_length
        return (s * d)[:, None], (s * grad_d)[:, None, :]
    q = _region_frame(shape, rel)  # (N, 2)
    s_out, s_in = objective_scales(shape, scale)
    qa, qb = q[:, 0] / shape.a, q[:, 1] / shape.b
    g = [0.5 * s_out * (qa**2 + qb**2 - 1.0)]
    grad = [s_out * np.stack([qa / shape.a, qb / shape.b], axis=1)]
    if shape.has_hole:
        ia, ib = q[:, 0] / shape.a_in, q[:, 1] / shape.b_in
        g.append(0.5 * s_in * (1.0 - ia**2 - ib**2))
        grad.append(-s_in * np.stack([ia / shape.a_in, ib / shape.b_in], axis=1))
    g_arr = np.stack(g, axis=1)
    grad_arr = np.stack([_to_world(shape, gr) for gr in grad], axis=1)
    return g_arr, grad_arr


def potential(shape: Region, rel: FloatArray, scale: ObjectiveScale = "unit_gradient") -> FloatArray:
    """Region potential G_i of eq. (5), (N,)."""
    g, _ = objectives(shape, rel, scale)
    return cast(FloatArray, 0.5 * np.sum(np.maximum(0.0, g) ** 2, axis=1))  # np.sum(axis=): Any


def potential_gradient(
    shape: Region, rel: FloatArray, scale: ObjectiveScale = "unit_gradient"
) -> FloatArray:
    """Gradient of the region potential, eq. (6): sum_m max(0, g_m) grad g_m, (N, 2)."""
    g, grad = objectives(shape, rel, scale)
    return cast(FloatArray, np.einsum("nm,nmk->nk", np.maximum(0.0, g), grad))  # einsum: Any


def normalized_level(shape: Region, rel: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Scale-free position of each robot in the region.

    For a compound region rho_out is defined from the depth delta = -d (the distance inside the
    boundary): rho^2 is the share of the region's area that lies deeper than the robot, and outside
    rho = 1 + |d| / size. For a disc this is exactly r / R (the points deeper than a robot at radius
    r form the disc of radius r); for any region an even (uniform) fill makes rho^2 uniform on
    [0, 1], so mean rho^2 = 0.5 and rho > 0.9 holds for 19% of the robots, as in a disc.

    Returns:
        rho_out: sqrt((q_x/a)^2 + (q_y/b)^2), (N,); 1 on the outer boundary, < 1 inside.
        rho_in: the same for the hole, (N,); > 1 outside the hole (inf when there is none).
    """
    if not isinstance(shape, Shape):
        d, _ = shape.signed_distance(rel)
        inner = np.sqrt(depth_share(shape, -d))
        outer = 1.0 + np.maximum(d, 0.0) / max(shape.size, 1e-12)
        return np.where(d > 0.0, outer, inner), np.full(len(rel), np.inf)
    q = _region_frame(shape, rel)
    rho_out = np.hypot(q[:, 0] / shape.a, q[:, 1] / shape.b)
    if shape.has_hole:
        rho_in = np.hypot(q[:, 0] / shape.a_in, q[:, 1] / shape.b_in)
    else:
        rho_in = np.full(len(q), np.inf)
    return rho_out, rho_in


def inside(shape: Region, rel: FloatArray, tolerance: float = 0.05) -> NDArray[np.bool_]:
    """Whether each robot lies in the region grown by ``tolerance`` (a fraction of its size), (N,).

    A compound region is grown by ``tolerance`` times its inradius (for an ellipse, min(a, b)).
    """
    if not isinstance(shape, Shape):
        return shape.depth(rel) <= tolerance * shape.size
    rho_out, rho_in = normalized_level(shape, rel)
    return (rho_out <= 1.0 + tolerance) & (rho_in >= 1.0 - tolerance)


def violation(shape: Region, rel: FloatArray) -> FloatArray:
    """Approximate distance outside the region, m (0 inside), (N,).

    The normalised level times the local radius: exact for circles and rings, first-order for
    ellipses; the signed distance for compound regions. Used for metrics only.
    """
    if not isinstance(shape, Shape):
        return np.maximum(shape.depth(rel), 0.0)
    rho_out, rho_in = normalized_level(shape, rel)
    q = _region_frame(shape, rel)
    dist = np.hypot(q[:, 0], q[:, 1])
    # Boundary radius on the ray through the robot; at the centre the ray is undefined: use the
    # smallest radius.
    theta_r = np.where(rho_out > 1e-12, dist / np.maximum(rho_out, 1e-300), shape.size)
    out = np.maximum(0.0, rho_out - 1.0) * theta_r
    if shape.has_hole:
        r_in = np.where(rho_in > 1e-12, dist / np.maximum(rho_in, 1e-300), min(shape.a_in, shape.b_in))
        out = out + np.maximum(0.0, 1.0 - rho_in) * r_in
    return out


def smoothstep(x: float) -> float:
    """C1 ramp from 0 (x <= 0) to 1 (x >= 1) with zero slope at both ends."""
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


@dataclass(frozen=True)
class ScheduleEntry:
    """From ``start`` on the region is ``shape``; it blends from the previous one over ``blend`` s."""

    start: float
    shape: Region
    blend: float = 0.0


@dataclass(frozen=True)
class RegionSchedule:
    """Piecewise region over time with smooth (C1) transitions between consecutive shapes.

    At time t the last entry with start <= t is active; during its first ``blend`` seconds its shape
    is interpolated from the previous shape with a smoothstep, so the objective functions and their
    gradients change continuously.
    """

    entries: tuple[ScheduleEntry, ...]

    def shape_at(self, t: float) -> Region:
        entries = self.entries
        k = 0
        for idx, e in enumerate(entries):
            if e.start <= t:
                k = idx
        e = entries[k]
        if k == 0 or e.blend <= 0.0 or t >= e.start + e.blend:
            return e.shape
        return lerp(entries[k - 1].shape, e.shape, smoothstep((t - e.start) / e.blend))


def expected_spacing(area: float, count: int) -> float:
    """Spacing of ``count`` robots in a hexagonal packing that covers ``area``, m.

    Each robot of a hexagonal lattice at spacing a covers (sqrt(3)/2) a^2, so a = sqrt(2 A / (sqrt(3) N)).
    """
    return float(np.sqrt(2.0 * area / (np.sqrt(3.0) * max(count, 1))))


def grid_points(shape: Region, step: float) -> FloatArray:
    """Points of a square grid of pitch ``step`` that lie in the region, relative to p_r, (K, 2)."""
    ext = reach(shape)
    axis = np.arange(-ext, ext + 0.5 * step, step)
    xx, yy = np.meshgrid(axis, axis)
    pts = np.stack([xx.ravel(), yy.ravel()], axis=1)
    return pts[inside(shape, pts, 0.0)]


# --- compound regions ----------------------------------------------------------------------------
#
# A compound region is described by a signed distance d(q) to its boundary (m; < 0 inside) and its
# gradient, relative to the reference point. Its objective function is g = d (``unit_gradient``)
# or g = 2 S d (``paper``; S = sqrt(A / pi), the radius of the disc of equal area, so that near the
# boundary g matches a circle's eq. (8), x^2 + y^2 - r^2 ~ 2 r d). Unions, intersections and
# differences combine the parts' distances with the polynomial smooth minimum of smoothing length k:
#
#     h = clip(1/2 + (d_b - d_a) / (2 k), 0, 1),   smin(d_a, d_b) = h d_a + (1 - h) d_b - k h (1 - h)
#
# whose gradient is exactly h grad d_a + (1 - h) grad d_b (continuous: the composition is C1 where
# the parts are). It equals min(d_a, d_b) where |d_a - d_b| >= k and is at most k/4 below it, so the
# union grows by at most k/4 near where the boundaries meet; corners of an intersection or a
# difference are rounded over about k. max is -smin(-a, -b); A \ B is max(d_A, -d_B).

SMOOTHING = 1.0  # m: default smoothing length k, about half the spacing of the paper's swarms
GRID_CELLS = 400  # cells along the longer side of the grid that measures area and depths (160 biased
# the car's depth distribution: its box edges lie along grid rows, whose cells share one depth)


def _smin(da: FloatArray, ga: FloatArray | None, db: FloatArray, gb: FloatArray | None, k: float
          ) -> tuple[FloatArray, FloatArray | None]:
    """Smooth minimum of two signed distances (N,) with gradients (N, 2) (None: not wanted);
    k = 0 is the exact min."""
    if k <= 0.0:
        pick = da <= db
        g = None if ga is None or gb is None else np.where(pick[:, None], ga, gb)
        return np.where(pick, da, db), g
    h = np.clip(0.5 + 0.5 * (db - da) / k, 0.0, 1.0)
    g = None if ga is None or gb is None else h[:, None] * ga + (1.0 - h[:, None]) * gb
    return h * da + (1.0 - h) * db - k * h * (1.0 - h), g


@dataclass(frozen=True, eq=True)
class _SdfRegion:
    """Common part of the compound region kinds: what callers of a :class:`Shape` read."""

    @property
    def has_hole(self) -> bool:
        return False  # a compound's holes are part of its one signed distance

    def signed_distance(self, rel: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Signed distance d (N,), m, < 0 inside, and its gradient (N, 2) at ``rel`` (N, 2)."""
        d, g = self._distance(rel, True)
        assert g is not None
        return d, g

    def depth(self, rel: FloatArray) -> FloatArray:
        """The signed distance alone (N,), m: what :func:`inside` needs, at about half the cost."""
        return self._distance(rel, False)[0]

    def _distance(self, rel: FloatArray, grad: bool) -> tuple[FloatArray, FloatArray | None]:
        raise NotImplementedError

    def box(self) -> tuple[FloatArray, FloatArray]:
        """Lower and upper corners (2,) each of a box that holds the region, m."""
        raise NotImplementedError

    @property
    def reach(self) -> float:
        """Radius about p_r of a circle that holds the region, m."""
        lo, hi = self.box()
        return float(np.max(np.hypot(*np.stack([np.r_[lo[0], hi[0]][[0, 0, 1, 1]],
                                                  np.r_[lo[1], hi[1]][[0, 1, 0, 1]]]))))

    _cells = GRID_CELLS  # grid cells along the box's longer side

    @cached_property
    def _grid(self) -> tuple[FloatArray, float, FloatArray]:
        """Cell centres of a grid over the box that lie inside, the cell area and their depths
        -d sorted ascending (what :attr:`area`, :attr:`size` and :func:`normalized_level` use)."""
        lo, hi = self.box()
        step = float(np.max(hi - lo)) / self._cells
        xs = np.arange(lo[0] + 0.5 * step, hi[0], step)
        ys = np.arange(lo[1] + 0.5 * step, hi[1], step)
        xx, yy = np.meshgrid(xs, ys)
        pts = np.stack([xx.ravel(), yy.ravel()], axis=1)
        d = self.depth(pts)
        keep = d <= 0.0
        return pts[keep], step * step, np.sort(-d[keep])

    @property
    def area(self) -> float:
        """Area of the region, m^2 (cell count of a grid of 400 cells, 80 for a blend, along the
        longer side of its box)."""
        pts, cell, _ = self._grid
        return float(len(pts) * cell)

    @property
    def size(self) -> float:
        """The inradius (largest depth inside), m: for a disc its radius, for an ellipse min(a, b)."""
        depth = self._grid[2]
        return float(depth[-1]) if len(depth) else 0.0

    @property
    def scale_length(self) -> float:
        """S = sqrt(A / pi), m: the ``paper`` objective scaling's length (module comment above)."""
        return float(np.sqrt(self.area / np.pi))

    def lerp(self, other: Region, s: float) -> Region:
        return lerp(cast(Region, self), other, s)  # each subclass is one of the Region kinds


@dataclass(frozen=True)
class Disc(_SdfRegion):
    """A disc as a part of a compound region; ``center`` relative to the reference point, m."""

    radius: float
    center: tuple[float, float] = (0.0, 0.0)

    def _distance(self, rel: FloatArray, grad: bool) -> tuple[FloatArray, FloatArray | None]:
        q = rel - np.asarray(self.center)[None, :]
        r = np.hypot(q[:, 0], q[:, 1])
        if not grad:
            return r - self.radius, None
        unit = np.where((r > 1e-12)[:, None], q / np.maximum(r, 1e-12)[:, None], np.array([1.0, 0.0]))
        return r - self.radius, unit

    def box(self) -> tuple[FloatArray, FloatArray]:
        c = np.asarray(self.center, dtype=np.float64)
        return c - self.radius, c + self.radius

    @property
    def scale_length(self) -> float:
        return self.radius


@dataclass(frozen=True)
class Polygon(_SdfRegion):
    """A simple polygon (either orientation), vertices relative to the reference point, m.

    Its signed distance is exact: the distance to the nearest edge, negative inside (even-odd
    rule). It is continuous everywhere and smooth except on the medial axis (inside, where the
    region's gradient is not used) and, outside, on the bisectors of reflex vertices, where the
    gradient turns between the two edges' normals (both point away from the region, so the shape
    term still pulls a robot in). Round corners by composing with a smoothing length if needed.
    """

    points: tuple[tuple[float, float], ...]

    def _distance(self, rel: FloatArray, grad: bool) -> tuple[FloatArray, FloatArray | None]:
        v = np.asarray(self.points, dtype=np.float64)  # (E, 2)
        w = np.roll(v, -1, axis=0)
        x, y = rel[:, 0].astype(np.float64), rel[:, 1].astype(np.float64)
        n = len(rel)
        best = np.full(n, np.inf)  # squared distance to the nearest edge so far
        vx, vy = np.zeros(n), np.zeros(n)  # from that edge's nearest point to the robot
        kx, ky = np.zeros(n), np.zeros(n)  # that edge's direction
        odd = np.zeros(n, dtype=bool)
        # one edge at a time over all robots: E passes over (N,) arrays instead of (N, E, 2) ones
        for (x0, y0), (x1, y1) in zip(v.tolist(), w.tolist(), strict=True):
            ex, ey = x1 - x0, y1 - y0
            dx, dy = x - x0, y - y0
            t = np.clip((dx * ex + dy * ey) * (1.0 / (ex * ex + ey * ey)), 0.0, 1.0)
            nx, ny = dx - t * ex, dy - t * ey
            d2 = nx * nx + ny * ny
            if grad:
                closer = d2 < best
                vx, vy = np.where(closer, nx, vx), np.where(closer, ny, vy)
                kx, ky = np.where(closer, ex, kx), np.where(closer, ey, ky)
            best = np.minimum(d2, best)
            if y0 != y1:  # even-odd crossing test of a ray towards +x
                crosses = (y0 > y) != (y1 > y)
                odd ^= crosses & (x < x0 + (y - y0) * (ex / ey))
        dist = np.sqrt(best)
        sign = np.where(odd, -1.0, 1.0)
        if not grad:
            return sign * dist, None
        vec = np.stack([vx, vy], axis=1)
        edge = np.stack([kx, ky], axis=1)
        # on the boundary the direction is the edge's outward normal
        normal = np.stack([edge[:, 1], -edge[:, 0]], axis=1)
        normal *= np.sign(self._orientation) / np.maximum(np.linalg.norm(normal, axis=1), 1e-300)[:, None]
        unit = np.where((dist > 1e-12)[:, None], vec / np.maximum(dist, 1e-12)[:, None] * sign[:, None],
                        normal)
        return sign * dist, unit

    @property
    def _orientation(self) -> float:
        """Twice the signed area: > 0 for counter-clockwise vertices."""
        v = np.asarray(self.points, dtype=np.float64)
        w = np.roll(v, -1, axis=0)
        return float(np.sum(v[:, 0] * w[:, 1] - w[:, 0] * v[:, 1]))

    def box(self) -> tuple[FloatArray, FloatArray]:
        v = np.asarray(self.points, dtype=np.float64)
        return v.min(axis=0), v.max(axis=0)


CompoundOp = Literal["union", "intersection", "difference"]


@dataclass(frozen=True)
class Compound(_SdfRegion):
    """Union, intersection or difference (the first part minus all the others) of regions, with the
    smooth minimum / maximum of smoothing length ``smooth`` (m; 0 is the sharp min / max)."""

    op: CompoundOp
    parts: tuple[Region, ...]
    smooth: float = SMOOTHING

    def _distance(self, rel: FloatArray, grad: bool) -> tuple[FloatArray, FloatArray | None]:
        def neg(g: FloatArray | None) -> FloatArray | None:
            return None if g is None else -g

        d, g = _part_distance(self.parts[0], rel, grad)
        for part in self.parts[1:]:
            dp, gp = _part_distance(part, rel, grad)
            if self.op == "union":
                d, g = _smin(d, g, dp, gp, self.smooth)
            elif self.op == "intersection":
                d, g = _smin(-d, neg(g), -dp, neg(gp), self.smooth)
                d, g = -d, neg(g)
            else:  # max(d, -d_p)
                d, g = _smin(-d, neg(g), dp, gp, self.smooth)
                d, g = -d, neg(g)
        return d, g

    def box(self) -> tuple[FloatArray, FloatArray]:
        boxes = [bounding_box(p) for p in self.parts]
        pad = 0.25 * self.smooth  # the smooth union grows by at most k/4
        if self.op == "union":
            lo = np.min([b[0] for b in boxes], axis=0)
            hi = np.max([b[1] for b in boxes], axis=0)
        elif self.op == "intersection":
            lo = np.max([b[0] for b in boxes], axis=0)
            hi = np.min([b[1] for b in boxes], axis=0)
            hi = np.maximum(hi, lo)
        else:
            lo, hi = boxes[0]
        return lo - pad, hi + pad


@dataclass(frozen=True)
class Blend(_SdfRegion):
    """The transition from ``first`` to ``second``: signed distance (1 - s) d_first + s d_second.

    Used where two consecutive regions are not both basic shapes (which interpolate their
    parameters instead). The objective function and its gradient are continuous in s and so in
    time; at s = 0 and s = 1 the region is exactly ``first`` and ``second``.
    """

    first: Region
    second: Region
    s: float
    _cells = 80  # a blend is a new region at every control step: a coarser grid

    def _distance(self, rel: FloatArray, grad: bool) -> tuple[FloatArray, FloatArray | None]:
        da, ga = _part_distance(self.first, rel, grad)
        db, gb = _part_distance(self.second, rel, grad)
        g = None if ga is None or gb is None else (1.0 - self.s) * ga + self.s * gb
        return (1.0 - self.s) * da + self.s * db, g

    @property
    def size(self) -> float:
        """(1 - s) size_first + s size_second, m: the tolerance of :func:`inside` during a blend,
        without measuring the blend's own inradius at every control step."""
        return (1.0 - self.s) * _size(self.first) + self.s * _size(self.second)

    def box(self) -> tuple[FloatArray, FloatArray]:
        (la, ha), (lb, hb) = bounding_box(self.first), bounding_box(self.second)
        return np.minimum(la, lb), np.maximum(ha, hb)

    @property
    def scale_length(self) -> float:
        return (1.0 - self.s) * _scale_length(self.first) + self.s * _scale_length(self.second)


Region = Shape | Disc | Polygon | Compound | Blend
"""Any desired region: a basic :class:`Shape` (the paper's family) or a compound one."""

ELLIPSE_VERTICES = 256  # an ellipse inside a blend or a compound is this polygon (within 0.01%)


def is_basic(region: Region) -> bool:
    """Whether the region is one of the paper's elliptical annuli (its parameters interpolate)."""
    return isinstance(region, Shape)


@lru_cache(maxsize=64)
def _as_sdf(shape: Shape) -> Disc | Polygon | Compound:
    """A basic shape as a signed-distance region: circles exact, ellipses as fine polygons."""
    def outline(a: float, b: float) -> Disc | Polygon:
        if a == b:
            return Disc(a)
        t = np.linspace(0.0, 2.0 * np.pi, ELLIPSE_VERTICES, endpoint=False)
        c, s = np.cos(shape.angle), np.sin(shape.angle)
        x, y = a * np.cos(t), b * np.sin(t)
        return Polygon(tuple(zip((c * x - s * y).tolist(), (s * x + c * y).tolist(), strict=True)))

    outer = outline(shape.a, shape.b)
    if not shape.has_hole:
        return outer
    return Compound("difference", (outer, outline(shape.a_in, shape.b_in)), smooth=0.0)


def distance(region: Region, rel: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Signed distance to the region's boundary (N,), m, < 0 inside, and its gradient (N, 2).

    Exact for circles, rings, polygons and discs; for ellipses that of a 256-gon.
    """
    if isinstance(region, Shape):
        return _as_sdf(region).signed_distance(rel)
    return region.signed_distance(rel)


def _part_distance(region: Region, rel: FloatArray, grad: bool) -> tuple[FloatArray, FloatArray | None]:
    sdf = _as_sdf(region) if isinstance(region, Shape) else region
    return sdf._distance(rel, grad)


def _size(region: Region) -> float:
    return region.size


def bounding_box(region: Region) -> tuple[FloatArray, FloatArray]:
    """Corners of a box holding the region, relative to p_r, (2,) each, m."""
    if isinstance(region, Shape):
        r = reach(region)
        return np.array([-r, -r]), np.array([r, r])
    return region.box()


def reach(region: Region) -> float:
    """Radius about p_r of a circle that holds the region, m: max(a, b) for a basic shape."""
    if isinstance(region, Shape):
        return max(region.a, region.b)
    return region.reach


def _scale_length(region: Region) -> float:
    if isinstance(region, Shape):
        return float(np.sqrt(region.area / np.pi))
    return region.scale_length


def parameters(region: Region) -> tuple[float, float, float, float, float]:
    """(a, b, a_in, b_in, angle) of a basic shape; of a compound region's bounding circle about p_r
    (its :func:`reach`), which is what the run's 5-column region arrays hold for it."""
    if isinstance(region, Shape):
        return (region.a, region.b, region.a_in, region.b_in, region.angle)
    r = reach(region)
    return (r, r, 0.0, 0.0, 0.0)


def lerp(first: Region, second: Region, s: float) -> Region:
    """The region a fraction s of the way from ``first`` to ``second``: parameter interpolation
    between basic shapes (:meth:`Shape.lerp`), else a :class:`Blend` of their signed distances."""
    if isinstance(first, Shape) and isinstance(second, Shape):
        return first.lerp(second, s)
    if s <= 0.0:
        return first
    if s >= 1.0:
        return second
    return Blend(first, second, float(s))


def depth_share(region: _SdfRegion, depth: FloatArray) -> FloatArray:
    """Share of the region's area deeper (farther inside) than ``depth`` (N,), m, (N,)."""
    depths = region._grid[2]
    if len(depths) == 0:
        return np.zeros(len(depth))
    return 1.0 - np.searchsorted(depths, depth, side="right") / len(depths)


def outline(region: Region, cells: int = 200) -> list[FloatArray]:
    """The boundary as closed polylines relative to p_r, each (K, 2), m (marching squares on a grid
    of ``cells`` cells along the box's longer side, for drawing)."""
    lo, hi = bounding_box(region)
    span = float(np.max(hi - lo))
    step = span / cells
    lo, hi = lo - 2 * step, hi + 2 * step
    xs = np.arange(lo[0], hi[0] + 0.5 * step, step)
    ys = np.arange(lo[1], hi[1] + 0.5 * step, step)
    xx, yy = np.meshgrid(xs, ys)  # (Y, X)
    d = distance(region, np.stack([xx.ravel(), yy.ravel()], axis=1))[0].reshape(xx.shape)
    return _contour(xs, ys, d)


def _contour(xs: FloatArray, ys: FloatArray, d: FloatArray) -> list[FloatArray]:
    """Closed polylines of d = 0 on the grid (xs, ys), d of shape (len(ys), len(xs))."""
    neg = d < 0.0
    # crossings on horizontal edges (j, i)-(j, i+1) and vertical edges (j, i)-(j+1, i)
    points: dict[tuple[int, int, int], tuple[float, float]] = {}
    hj, hi_ = np.nonzero(neg[:, :-1] != neg[:, 1:])
    for j, i in zip(hj.tolist(), hi_.tolist(), strict=True):
        f = d[j, i] / (d[j, i] - d[j, i + 1])
        points[(0, j, i)] = (xs[i] + f * (xs[i + 1] - xs[i]), ys[j])
    vj, vi = np.nonzero(neg[:-1, :] != neg[1:, :])
    for j, i in zip(vj.tolist(), vi.tolist(), strict=True):
        f = d[j, i] / (d[j, i] - d[j + 1, i])
        points[(1, j, i)] = (xs[i], ys[j] + f * (ys[j + 1] - ys[j]))
    links: dict[tuple[int, int, int], list[tuple[int, int, int]]] = {}
    cj, ci = np.nonzero((neg[:-1, :-1] != neg[1:, 1:]) | (neg[:-1, 1:] != neg[1:, :-1])
                        | (neg[:-1, :-1] != neg[:-1, 1:]))
    for j, i in zip(cj.tolist(), ci.tolist(), strict=True):
        edges = [e for e in ((0, j, i), (1, j, i + 1), (0, j + 1, i), (1, j, i)) if e in points]
        if len(edges) == 4:  # saddle: pair by the centre's sign
            centre_neg = d[j:j + 2, i:i + 2].mean() < 0.0
            pairs = ([(edges[0], edges[1]), (edges[2], edges[3])] if centre_neg == neg[j, i]
                     else [(edges[0], edges[3]), (edges[1], edges[2])])
        elif len(edges) == 2:
            pairs = [(edges[0], edges[1])]
        else:
            continue
        for a, b in pairs:
            links.setdefault(a, []).append(b)
            links.setdefault(b, []).append(a)
    loops = []
    seen: set[tuple[int, int, int]] = set()
    for start in links:
        if start in seen:
            continue
        loop, prev, cur = [start], None, start
        seen.add(start)
        while True:
            nxt = [e for e in links[cur] if e != prev and e not in seen]
            if not nxt:
                break
            prev, cur = cur, nxt[0]
            seen.add(cur)
            loop.append(cur)
        loop.append(start)
        loops.append(np.array([points[e] for e in loop]))
    return loops


def moved(shape: Shape, offset: tuple[float, float]) -> Region:
    """A basic shape as a compound part centred at ``offset`` from the reference point."""
    return _shift(_as_sdf(shape), offset)


def _shift(region: Region, offset: tuple[float, float]) -> Region:
    ox, oy = offset
    if isinstance(region, Disc):
        return Disc(region.radius, (region.center[0] + ox, region.center[1] + oy))
    if isinstance(region, Polygon):
        return Polygon(tuple((x + ox, y + oy) for x, y in region.points))
    if isinstance(region, Compound):
        return Compound(region.op, tuple(_shift(p, offset) for p in region.parts), region.smooth)
    raise TypeError(f"cannot move {type(region).__name__}")


def polygon_problem(points: tuple[tuple[float, float], ...]) -> str:
    """Why the vertices do not make a simple polygon ("" if they do): zero area, a repeated
    vertex, or two edges that cross."""
    v = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    n = len(v)
    w = np.roll(v, -1, axis=0)
    if np.any(np.all(v == w, axis=1)):
        k = int(np.flatnonzero(np.all(v == w, axis=1))[0])
        return f"vertex {k} repeats the next one"
    area = 0.5 * abs(float(np.sum(v[:, 0] * w[:, 1] - w[:, 0] * v[:, 1])))
    if area <= 1e-9 * max(1.0, float(np.max(np.abs(v))) ** 2):
        return "the polygon has no area"

    def cross(o: FloatArray, a: FloatArray, b: FloatArray) -> float:
        return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))

    for i in range(n):
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                continue  # adjacent edges share a vertex
            p1, p2, q1, q2 = v[i], w[i], v[j], w[j]
            d1, d2 = cross(q1, q2, p1), cross(q1, q2, p2)
            d3, d4 = cross(p1, p2, q1), cross(p1, p2, q2)
            if ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and d1 * d2 <= 0 and d3 * d4 <= 0:
                return f"edges {i} and {j} cross"
    return ""


def unit_disc_points(k: int = 256) -> FloatArray:
    """k nearly uniform points in the unit disc (a sunflower pattern), (k, 2); deterministic."""
    n = np.arange(k) + 0.5
    r = np.sqrt(n / k)
    theta = np.pi * (3.0 - np.sqrt(5.0)) * n
    return np.stack([r * np.cos(theta), r * np.sin(theta)], axis=1)


UNIT_DISC = unit_disc_points()  # (256, 2): the sensing disc of the range rule and the density metric
