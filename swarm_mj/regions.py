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
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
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


def _scales(shape: Shape, scale: ObjectiveScale) -> tuple[float, float]:
    if scale == "unit_gradient":
        return min(shape.a, shape.b), min(shape.a_in, shape.b_in)
    return 2.0 * shape.a * shape.b, 2.0 * shape.a_in * shape.b_in


def objectives(
    shape: Shape, rel: FloatArray, scale: ObjectiveScale = "unit_gradient"
) -> tuple[FloatArray, FloatArray]:
    """Shape objective functions g_m (eq. 3, 8) and their gradients with respect to p_i.

    Args:
        shape: The region.
        rel: Robot positions relative to the reference point, p_i - p_r, (N, 2), m.
        scale: Scaling of g (see module docstring).

    Returns:
        g: (N, M) objective values, M = 1 (disc) or 2 (with hole); <= 0 inside.
        grad: (N, M, 2) gradients d g_m / d p_i.
    """
    q = _region_frame(shape, rel)  # (N, 2)
    s_out, s_in = _scales(shape, scale)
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


def potential(shape: Shape, rel: FloatArray, scale: ObjectiveScale = "unit_gradient") -> FloatArray:
    """Region potential G_i of eq. (5), (N,)."""
    g, _ = objectives(shape, rel, scale)
    return 0.5 * np.sum(np.maximum(0.0, g) ** 2, axis=1)


def potential_gradient(
    shape: Shape, rel: FloatArray, scale: ObjectiveScale = "unit_gradient"
) -> FloatArray:
    """Gradient of the region potential, eq. (6): sum_m max(0, g_m) grad g_m, (N, 2)."""
    g, grad = objectives(shape, rel, scale)
    return np.einsum("nm,nmk->nk", np.maximum(0.0, g), grad)


def normalized_level(shape: Shape, rel: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Scale-free position of each robot in the region.

    Returns:
        rho_out: sqrt((q_x/a)^2 + (q_y/b)^2), (N,); 1 on the outer boundary, < 1 inside.
        rho_in: the same for the hole, (N,); > 1 outside the hole (inf when there is none).
    """
    q = _region_frame(shape, rel)
    rho_out = np.hypot(q[:, 0] / shape.a, q[:, 1] / shape.b)
    if shape.has_hole:
        rho_in = np.hypot(q[:, 0] / shape.a_in, q[:, 1] / shape.b_in)
    else:
        rho_in = np.full(len(q), np.inf)
    return rho_out, rho_in


def inside(shape: Shape, rel: FloatArray, tolerance: float = 0.05) -> NDArray[np.bool_]:
    """Whether each robot lies in the region grown by ``tolerance`` (a fraction of its size), (N,)."""
    rho_out, rho_in = normalized_level(shape, rel)
    return (rho_out <= 1.0 + tolerance) & (rho_in >= 1.0 - tolerance)


def violation(shape: Shape, rel: FloatArray) -> FloatArray:
    """Approximate distance outside the region, m (0 inside), (N,).

    The normalised level times the local radius: exact for circles and rings, first-order for
    ellipses. Used for metrics only.
    """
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
    shape: Shape
    blend: float = 0.0


@dataclass(frozen=True)
class RegionSchedule:
    """Piecewise region over time with smooth (C1) transitions between consecutive shapes.

    At time t the last entry with start <= t is active; during its first ``blend`` seconds its shape
    is interpolated from the previous shape with a smoothstep, so the objective functions and their
    gradients change continuously.
    """

    entries: tuple[ScheduleEntry, ...]

    def shape_at(self, t: float) -> Shape:
        entries = self.entries
        k = 0
        for idx, e in enumerate(entries):
            if e.start <= t:
                k = idx
        e = entries[k]
        if k == 0 or e.blend <= 0.0 or t >= e.start + e.blend:
            return e.shape
        return entries[k - 1].shape.lerp(e.shape, smoothstep((t - e.start) / e.blend))


def expected_spacing(area: float, count: int) -> float:
    """Spacing of ``count`` robots in a hexagonal packing that covers ``area``, m.

    Each robot of a hexagonal lattice at spacing a covers (sqrt(3)/2) a^2, so a = sqrt(2 A / (sqrt(3) N)).
    """
    return float(np.sqrt(2.0 * area / (np.sqrt(3.0) * max(count, 1))))


def grid_points(shape: Shape, step: float) -> FloatArray:
    """Points of a square grid of pitch ``step`` that lie in the region, relative to p_r, (K, 2)."""
    ext = max(shape.a, shape.b)
    axis = np.arange(-ext, ext + 0.5 * step, step)
    xx, yy = np.meshgrid(axis, axis)
    pts = np.stack([xx.ravel(), yy.ravel()], axis=1)
    return pts[inside(shape, pts, 0.0)]
