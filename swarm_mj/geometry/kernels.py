"""Compiled geometry the law's and the metrics' kernels share: regions one point at a time, the
uniform cell grid of the neighbour search, the sensing disc's points in a region, and the packed
shape rows all of them read.

Pure numpy and numba; imports neither mujoco nor rerun. Each function is the scalar twin of a
function of :mod:`swarm_mj.geometry.regions` (named in its docstring) and decides as that function
decides; ``tests/law/test_paper_compiled.py`` and ``tests/metrics/test_metric_kernels.py`` hold the
kernels that call them to the numpy references. The kernels of :mod:`swarm_mj.law.paper_compiled` and
:mod:`swarm_mj.metrics.kernels` inline these helpers into their own machine code, which is why this
file is one of :data:`swarm_mj._jit_cache.KERNEL_FILES`.
"""

from __future__ import annotations

import functools

import numpy as np

from swarm_mj import _jit_cache  # noqa: F401  (before any @njit: the kernels' cache stamp)
from swarm_mj._jit import KERNEL, kernel
from swarm_mj.geometry import regions
from swarm_mj.types import FloatArray, IntArray

# Columns of a group's shape row (see shape_row).
SA, SB, SA_IN, SB_IN, SCOS, SSIN, SROT, S_OUT, S_IN, SHOLE, SSIZE, U_OUT, U_IN = range(13)
IA, IB, IA_IN, IB_IN = range(13, 17)  # 1 / the radii (0 for a hole that is not there)
CELL_SLACK = 1.0 + 1e-9  # cells a hair wider than the radius: a pair exactly d apart stays adjacent
INSIDE_MARGIN = 1e-9  # normalised level margin of the whole-disc shortcut in the area estimate


# --- regions (swarm_mj.geometry.regions, one robot at a time) ------------------------------------


@kernel(**KERNEL)
def region_frame(sh: FloatArray, g: int, x: float, y: float) -> tuple[float, float]:
    """World offset p - p_r -> offset in the region's axes (regions._region_frame)."""
    if sh[g, SROT] != 0.0:
        return sh[g, SCOS] * x + sh[g, SSIN] * y, -sh[g, SSIN] * x + sh[g, SCOS] * y
    return x, y


@kernel(**KERNEL)
def to_world(sh: FloatArray, g: int, x: float, y: float) -> tuple[float, float]:
    if sh[g, SROT] != 0.0:
        return sh[g, SCOS] * x - sh[g, SSIN] * y, sh[g, SSIN] * x + sh[g, SCOS] * y
    return x, y


@kernel(**KERNEL)
def region_gradient(sh: FloatArray, g: int, x: float, y: float, s_out: float,
                     s_in: float) -> tuple[float, float, float, float, float, float]:
    """Objectives g_m (eq. 3, 8) and their world gradients at rel = (x, y), scaled by s_out, s_in.

    Returns (g_out, gx_out, gy_out, g_in, gx_in, gy_in); the hole's terms are 0 without a hole.
    """
    qx, qy = region_frame(sh, g, x, y)
    a, b = sh[g, SA], sh[g, SB]
    qa, qb = qx / a, qy / b
    g0 = 0.5 * s_out * (qa * qa + qb * qb - 1.0)
    gx0, gy0 = to_world(sh, g, s_out * (qa / a), s_out * (qb / b))
    g1 = gx1 = gy1 = 0.0
    if sh[g, SHOLE] != 0.0:
        ai, bi = sh[g, SA_IN], sh[g, SB_IN]
        ia, ib = qx / ai, qy / bi
        g1 = 0.5 * s_in * (1.0 - ia * ia - ib * ib)
        gx1, gy1 = to_world(sh, g, -s_in * (ia / ai), -s_in * (ib / bi))
    return g0, gx0, gy0, g1, gx1, gy1


@kernel(**KERNEL)
def region_levels(sh: FloatArray, g: int, x: float, y: float) -> tuple[float, float]:
    """Normalised levels rho_out, rho_in (regions.normalized_level); rho_in = inf without a hole."""
    qx, qy = region_frame(sh, g, x, y)
    rho_out = np.hypot(qx / sh[g, SA], qy / sh[g, SB])
    rho_in = np.inf
    if sh[g, SHOLE] != 0.0:
        rho_in = np.hypot(qx / sh[g, SA_IN], qy / sh[g, SB_IN])
    return rho_out, rho_in


@kernel(**KERNEL)
def level_within(u: float, w: float, limit: float, below: bool) -> bool:
    """hypot(u, w) <= limit (``below``) or >= limit, decided as regions.inside decides it.

    The squared level settles every case but a sliver around the limit (relative 1e-12, far
    wider than the rounding of either form), where the hypot of the reference decides.
    """
    r2 = u * u + w * w
    lim2 = limit * limit
    if r2 < lim2 * (1.0 - 1e-12):
        return below
    if r2 > lim2 * (1.0 + 1e-12):
        return not below
    rho = np.hypot(u, w)
    return rho <= limit if below else rho >= limit  # type: ignore[no-any-return]  # numpy: Any


@kernel(**KERNEL)
def inside_region(sh: FloatArray, g: int, x: float, y: float, tol: float) -> bool:
    """regions.inside: in the region grown by ``tol`` (a fraction of its size)."""
    qx, qy = region_frame(sh, g, x, y)
    if not level_within(qx / sh[g, SA], qy / sh[g, SB], 1.0 + tol, True):
        return False
    return sh[g, SHOLE] == 0.0 or level_within(qx / sh[g, SA_IN], qy / sh[g, SB_IN], 1.0 - tol, False)


# --- the cell grid -------------------------------------------------------------------------------


@kernel(**KERNEL)
def grid_build(pts: FloatArray, n: int, radius: float, cell_start: IntArray, cursor: IntArray,
                order: IntArray, geom: FloatArray) -> None:
    """Counting-sort the first n points into square cells at least ``radius`` wide.

    ``geom`` gets (x0, y0, cell, nx, ny). Cells are widened (doubled) until they fit in
    ``cursor`` (len(cursor) cells): far-flung points then cost more candidates, never a miss.
    ``order`` lists the points cell by cell (in index order within a cell); cell c holds
    order[cell_start[c]:cell_start[c + 1]].
    """
    cap = len(cursor)
    x0, y0, x1, y1 = np.inf, np.inf, -np.inf, -np.inf
    for k in range(n):
        x0, x1 = min(x0, pts[k, 0]), max(x1, pts[k, 0])
        y0, y1 = min(y0, pts[k, 1]), max(y1, pts[k, 1])
    if n == 0 or not (np.isfinite(x1 - x0) and np.isfinite(y1 - y0)):
        x0 = y0 = 0.0
        x1 = y1 = 0.0
    cell = max(radius * CELL_SLACK, 1e-12)
    nx = int((x1 - x0) / cell) + 1
    ny = int((y1 - y0) / cell) + 1
    while nx * ny > cap:
        cell *= 2.0
        nx = int((x1 - x0) / cell) + 1
        ny = int((y1 - y0) / cell) + 1
    cells = nx * ny
    cell_start[: cells + 1] = 0
    for k in range(n):
        key = cell_key(pts[k, 0], pts[k, 1], x0, y0, cell, nx, ny)
        cell_start[key + 1] += 1
    for c in range(cells):
        cell_start[c + 1] += cell_start[c]
        cursor[c] = cell_start[c]
    for k in range(n):
        key = cell_key(pts[k, 0], pts[k, 1], x0, y0, cell, nx, ny)
        order[cursor[key]] = k
        cursor[key] += 1
    geom[0], geom[1], geom[2], geom[3], geom[4] = x0, y0, cell, nx, ny


@kernel(**KERNEL)
def cell_key(x: float, y: float, x0: float, y0: float, cell: float, nx: int, ny: int) -> int:
    cx = min(max(int((x - x0) / cell), 0), nx - 1)  # clamped: NaN or roundoff stays on the grid
    cy = min(max(int((y - y0) / cell), 0), ny - 1)
    return cx * ny + cy


@kernel(**KERNEL)
def cell_span(x: float, y: float, geom: FloatArray) -> tuple[int, int, int, int]:
    """The cells (cx_lo..cx_hi, cy_lo..cy_hi) around a query point; empty when it is far off the grid."""
    x0, y0, cell, nx, ny = geom[0], geom[1], geom[2], int(geom[3]), int(geom[4])
    fx = np.floor((x - x0) / cell)
    fy = np.floor((y - y0) / cell)
    if not (fx >= -1.0 and fx <= nx and fy >= -1.0 and fy <= ny):
        return 0, -1, 0, -1
    cx, cy = int(fx), int(fy)
    return max(cx - 1, 0), min(cx + 1, nx - 1), max(cy - 1, 0), min(cy + 1, ny - 1)


# --- the sensing disc in a region (the adaptive range rule, the density metric) ------------------


@kernel(**KERNEL)
def disc_shortcut(sh: FloatArray, g: int, x: float, y: float, refs: FloatArray, h: float, tol: float,
                   k_pts: int) -> int:
    """0 or ``k_pts`` for a disc wholly outside or wholly inside the grown region, else -1.

    The normalised levels are norms with Lipschitz constant 1 / (smallest radius), so they change
    by at most h / min(a, b) across the disc. The tests (rho - spread > limit etc.) are made on the
    centre's squared levels against squared limits, without a hypot or a division; the margin is
    far wider than the two forms' rounding apart.
    """
    hole = sh[g, SHOLE] != 0.0
    lo, hi = 1.0 - tol, 1.0 + tol
    m = INSIDE_MARGIN
    qx, qy = region_frame(sh, g, x - refs[g, 0], y - refs[g, 1])
    u, w = qx * sh[g, IA], qy * sh[g, IB]
    r2 = u * u + w * w
    spread_out = h * max(sh[g, IA], sh[g, IB])
    far = hi + m + spread_out
    if r2 > far * far:
        return 0
    q2 = spread_in = 0.0
    if hole:
        u, w = qx * sh[g, IA_IN], qy * sh[g, IB_IN]
        q2 = u * u + w * w
        spread_in = h * max(sh[g, IA_IN], sh[g, IB_IN])
        deep = lo - m - spread_in
        if deep > 0.0 and q2 < deep * deep:
            return 0
    near = hi - m - spread_out
    clear = lo + m + spread_in
    if near > 0.0 and r2 < near * near and (not hole or q2 > clear * clear):
        return k_pts
    return -1


@kernel(**KERNEL)
def disc_point(cx: float, cy: float, hdisc: FloatArray, k: int, rot: bool, cs: float, sn: float,
                ia: float, ib: float) -> tuple[float, float, float]:
    """Disc point k about the region-relative centre (cx, cy), in the region's axes, and its squared
    outer level (ia, ib: 1 / the outer radii)."""
    px, py = cx + hdisc[0, k], cy + hdisc[1, k]
    if rot:
        px, py = cs * px + sn * py, -sn * px + cs * py
    u, w = px * ia, py * ib
    return px, py, u * u + w * w


@kernel(**KERNEL)
def disc_points(sh: FloatArray, g: int, x: float, y: float, refs: FloatArray, hdisc: FloatArray,
                 tol: float) -> int:
    """How many of the sensing disc's points p + h disc_k - p_r (``hdisc`` (2, K)) lie in the grown
    region, each tested."""
    k_pts = hdisc.shape[1]
    hole = sh[g, SHOLE] != 0.0
    lo, hi = 1.0 - tol, 1.0 + tol
    # Each point by its squared level in a cheaper form (offsets from the centre, reciprocals),
    # branch-free so that the loop vectorises; a point within a sliver of 1e-9 of either limit, far
    # wider than the two forms' rounding apart, is unsure, and a disc with one is tested again
    # point by point, its unsure points exactly as the reference tests them.
    cx, cy = x - refs[g, 0], y - refs[g, 1]
    rot = sh[g, SROT] != 0.0
    cs, sn = sh[g, SCOS], sh[g, SSIN]
    ia, ib, iai, ibi = sh[g, IA], sh[g, IB], sh[g, IA_IN], sh[g, IB_IN]
    out_lo, out_hi = hi * hi * (1.0 - 1e-9), hi * hi * (1.0 + 1e-9)
    in_lo, in_hi = lo * lo * (1.0 - 1e-9), lo * lo * (1.0 + 1e-9)
    count = 0
    unsure = 0
    for k in range(k_pts):
        px, py, r2 = disc_point(cx, cy, hdisc, k, rot, cs, sn, ia, ib)
        sure_in = r2 < out_lo
        edge = (r2 >= out_lo) & (r2 <= out_hi)
        if hole:
            u, w = px * iai, py * ibi
            q2 = u * u + w * w
            edge = edge | (sure_in & (q2 >= in_lo) & (q2 <= in_hi))
            sure_in = sure_in & (q2 > in_hi)
        count += sure_in
        unsure += edge
    if unsure == 0:
        return count
    count = 0
    for k in range(k_pts):
        px, py, r2 = disc_point(cx, cy, hdisc, k, rot, cs, sn, ia, ib)
        if r2 > out_hi:
            continue
        sure = r2 < out_lo
        if hole and sure:
            u, w = px * iai, py * ibi
            r2 = u * u + w * w
            if r2 < in_lo:
                continue
            sure = r2 > in_hi
        if sure or inside_region(sh, g, (x + hdisc[0, k]) - refs[g, 0], (y + hdisc[1, k]) - refs[g, 1], tol):
            count += 1
    return count


# --- packed shapes -------------------------------------------------------------------------------


@functools.lru_cache(maxsize=256)
def shape_row(shape: regions.Shape, scale: regions.ObjectiveScale) -> tuple[float, ...]:
    """One group's region: radii, rotation (cos, sin as regions computes them), objective scales."""
    s_out, s_in = regions.objective_scales(shape, scale)
    u_out, u_in = regions.objective_scales(shape, "unit_gradient")  # the boundary images' scaling
    rotated = shape.angle != 0.0
    hole = shape.has_hole
    return (shape.a, shape.b, shape.a_in, shape.b_in, float(np.cos(shape.angle)),
            float(np.sin(shape.angle)), float(rotated), s_out, s_in, float(hole), shape.size,
            u_out, u_in, 1.0 / shape.a, 1.0 / shape.b, 1.0 / shape.a_in if hole else 0.0,
            1.0 / shape.b_in if hole else 0.0)


@functools.lru_cache(maxsize=64)
def shape_table(shapes: tuple[regions.Shape, ...], scale: regions.ObjectiveScale) -> FloatArray:
    """The groups' shape rows (G, 17), read-only."""
    table = np.array([shape_row(sh, scale) for sh in shapes], dtype=np.float64).reshape(len(shapes), -1)
    table.flags.writeable = False
    return table
