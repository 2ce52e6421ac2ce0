"""The control step of :mod:`swarm_mj.controller`, compiled with numba: the same law, the same numbers.

Pure numpy and numba; imports neither mujoco nor rerun. :mod:`swarm_mj.controller` is the readable
reference (vectorised numpy, one function per equation); this module is the fast path, written as
scalar loops over robots and over each robot's neighbours, and ``tests/test_compiled.py`` holds it
equal to the reference on inputs captured from real runs and on every mode of
:class:`~swarm_mj.controller.ControllerParams`. :func:`step` has the reference's signature and
return types.

Per control step, for the robots that are active (eq. numbers of Lan et al. 2018):

1. Pass 1, per robot i: the bounded shape term -k_g grad G_i (eq. 5-7), the APF push
   -k_q grad Psi_i over the robots it senses (eq. 9-12; with each robot's own range d_i and APF
   constant c_i in ``"adaptive"`` range mode), its boundary images, the inert bodies it sees, and,
   with ``apf_mode="velocity"``, the offset v_ic (with outside-yields, weighted by the nearest
   sensed robot's distance) and the velocity it shares with its neighbours, v_i - v_is - v_ic.
   The robots each robot senses, and the pairs, are kept.
2. Pass 2, per robot i: e_iv (eq. 13) over the robots it senses (pass 1's lists), e_ivr (eq. 14),
   e_is (eq. 15), u_i (eq. 20), and the network fused with the adaptive law: the Gaussian basis phi(mu_i)
   (eq. 19, a product of one exponential per axis of the centre grid), f_hat = Phi_i^T phi and
   one explicit-Euler step of eq. (21), each weight read and written once.
3. In ``"adaptive"`` range mode, the range rule: the density count within the sensing horizon
   and the sensing disc's area in the region (the same 256 sunflower points and
   ``DENSITY_TOLERANCE``), then the first-order filter on d_i.

Neighbours are found through a uniform cell grid (a counting sort of the robots into cells at
least one search radius wide), so a step is O(N k) for k neighbours per robot. The whole step is
one compiled call (:func:`_step_kernel`); :func:`warm_up` loads it before a run's step loop.

Every mode combination of ``ControllerParams`` is compiled; :func:`step` falls back to
:func:`swarm_mj.controller.step` only for weights that are not float64 (nothing in the package
makes such weights). The results agree with the reference to rounding (summation order: the
reference sums with ``np.add.at`` and BLAS, this module robot by robot); both make the same discrete
decisions (who senses whom, who is inside) from the same arithmetic.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor

import numpy as np
from numba import njit
from numpy.typing import NDArray

from swarm_mj import (
    _jit_cache,  # noqa: F401  (before any @njit: the kernels' cache stamp)
    regions,
)
from swarm_mj import controller as ctl

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

_JIT = {"cache": True, "nogil": True}

# Indices of the packed float parameters (see _packed_params).
K_G, K_V, BETA, K_Q, GAMMA, K_F, APF_C, DET_RANGE, RANGE_FACTOR, HORIZON, RANGE_MIN = range(11)
RANGE_TAU, IMAGE_FACTOR, APF_ACCEL_MAX, OBSTACLE_RANGE, SHAPE_SPEED_MAX, APF_TAPER = range(11, 17)
APF_SPEED_GAIN, APF_SPEED_MAX, SHAPE_ACCEL_MAX, MIN_DISTANCE, RBF_WIDTH_SQ, PI_H2 = range(17, 23)
YIELD_CLEARANCE = 23
# Indices of the packed switches.
ADAPTIVE, SCALES_WITH_RANGE, IMAGES, YIELDS, SHAPE_VELOCITY, APF_VELOCITY, NETWORK = range(7)
# Columns of a group's shape row (see _shape_row).
SA, SB, SA_IN, SB_IN, SCOS, SSIN, SROT, S_OUT, S_IN, SHOLE, SSIZE, U_OUT, U_IN = range(13)
IA, IB, IA_IN, IB_IN = range(13, 17)  # 1 / the radii (0 for a hole that is not there)

_CELL_SLACK = 1.0 + 1e-9  # cells a hair wider than the radius: a pair exactly d apart stays adjacent
_INSIDE_MARGIN = 1e-9  # normalised level margin of the whole-disc shortcut in the area estimate


# --- regions (swarm_mj.regions, one robot at a time) ----------------------------------------------


@njit(**_JIT)
def _frame(sh: FloatArray, g: int, x: float, y: float) -> tuple[float, float]:
    """World offset p - p_r -> offset in the region's axes (regions._region_frame)."""
    if sh[g, SROT] != 0.0:
        return sh[g, SCOS] * x + sh[g, SSIN] * y, -sh[g, SSIN] * x + sh[g, SCOS] * y
    return x, y


@njit(**_JIT)
def _to_world(sh: FloatArray, g: int, x: float, y: float) -> tuple[float, float]:
    if sh[g, SROT] != 0.0:
        return sh[g, SCOS] * x - sh[g, SSIN] * y, sh[g, SSIN] * x + sh[g, SCOS] * y
    return x, y


@njit(**_JIT)
def _region_gradient(sh: FloatArray, g: int, x: float, y: float, s_out: float,
                     s_in: float) -> tuple[float, float, float, float, float, float]:
    """Objectives g_m (eq. 3, 8) and their world gradients at rel = (x, y), scaled by s_out, s_in.

    Returns (g_out, gx_out, gy_out, g_in, gx_in, gy_in); the hole's terms are 0 without a hole.
    """
    qx, qy = _frame(sh, g, x, y)
    a, b = sh[g, SA], sh[g, SB]
    qa, qb = qx / a, qy / b
    g0 = 0.5 * s_out * (qa * qa + qb * qb - 1.0)
    gx0, gy0 = _to_world(sh, g, s_out * (qa / a), s_out * (qb / b))
    g1 = gx1 = gy1 = 0.0
    if sh[g, SHOLE] != 0.0:
        ai, bi = sh[g, SA_IN], sh[g, SB_IN]
        ia, ib = qx / ai, qy / bi
        g1 = 0.5 * s_in * (1.0 - ia * ia - ib * ib)
        gx1, gy1 = _to_world(sh, g, -s_in * (ia / ai), -s_in * (ib / bi))
    return g0, gx0, gy0, g1, gx1, gy1


@njit(**_JIT)
def _levels(sh: FloatArray, g: int, x: float, y: float) -> tuple[float, float]:
    """Normalised levels rho_out, rho_in (regions.normalized_level); rho_in = inf without a hole."""
    qx, qy = _frame(sh, g, x, y)
    rho_out = np.hypot(qx / sh[g, SA], qy / sh[g, SB])
    rho_in = np.inf
    if sh[g, SHOLE] != 0.0:
        rho_in = np.hypot(qx / sh[g, SA_IN], qy / sh[g, SB_IN])
    return rho_out, rho_in


@njit(**_JIT)
def _level_within(u: float, w: float, limit: float, below: bool) -> bool:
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
    return rho <= limit if below else rho >= limit


@njit(**_JIT)
def _inside(sh: FloatArray, g: int, x: float, y: float, tol: float) -> bool:
    """regions.inside: in the region grown by ``tol`` (a fraction of its size)."""
    qx, qy = _frame(sh, g, x, y)
    if not _level_within(qx / sh[g, SA], qy / sh[g, SB], 1.0 + tol, True):
        return False
    return sh[g, SHOLE] == 0.0 or _level_within(qx / sh[g, SA_IN], qy / sh[g, SB_IN], 1.0 - tol, False)


@njit(**_JIT)
def _bounded(x: float, y: float, bound: float) -> tuple[float, float]:
    """controller.bounded for one row: scale (x, y) down to norm <= bound."""
    if not np.isfinite(bound):
        return x, y
    norm = np.sqrt(x * x + y * y)
    f = bound / max(norm, 1e-300)
    if f >= 1.0:
        f = 1.0
    return x * f, y * f


@njit(**_JIT)
def _taper(fp: FloatArray, r: float, d: float) -> float:
    """controller.range_taper: smoothstep((d - r) / (apf_taper d)), 1 with apf_taper = 0."""
    if fp[APF_TAPER] <= 0.0:
        return 1.0
    x = (d - r) / (fp[APF_TAPER] * d)
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


# --- the cell grid ----------------------------------------------------------------------------------


@njit(**_JIT)
def _grid_build(pts: FloatArray, n: int, radius: float, cell_start: IntArray, cursor: IntArray,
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
    cell = max(radius * _CELL_SLACK, 1e-12)
    nx = int((x1 - x0) / cell) + 1
    ny = int((y1 - y0) / cell) + 1
    while nx * ny > cap:
        cell *= 2.0
        nx = int((x1 - x0) / cell) + 1
        ny = int((y1 - y0) / cell) + 1
    cells = nx * ny
    cell_start[: cells + 1] = 0
    for k in range(n):
        key = _cell_key(pts[k, 0], pts[k, 1], x0, y0, cell, nx, ny)
        cell_start[key + 1] += 1
    for c in range(cells):
        cell_start[c + 1] += cell_start[c]
        cursor[c] = cell_start[c]
    for k in range(n):
        key = _cell_key(pts[k, 0], pts[k, 1], x0, y0, cell, nx, ny)
        order[cursor[key]] = k
        cursor[key] += 1
    geom[0], geom[1], geom[2], geom[3], geom[4] = x0, y0, cell, nx, ny


@njit(**_JIT)
def _cell_key(x: float, y: float, x0: float, y0: float, cell: float, nx: int, ny: int) -> int:
    cx = min(max(int((x - x0) / cell), 0), nx - 1)  # clamped: NaN or roundoff stays on the grid
    cy = min(max(int((y - y0) / cell), 0), ny - 1)
    return cx * ny + cy


@njit(**_JIT)
def _cell_span(x: float, y: float, geom: FloatArray) -> tuple[int, int, int, int]:
    """The cells (cx_lo..cx_hi, cy_lo..cy_hi) around a query point; empty when it is far off the grid."""
    x0, y0, cell, nx, ny = geom[0], geom[1], geom[2], int(geom[3]), int(geom[4])
    fx = np.floor((x - x0) / cell)
    fy = np.floor((y - y0) / cell)
    if not (fx >= -1.0 and fx <= nx and fy >= -1.0 and fy <= ny):
        return 0, -1, 0, -1
    cx, cy = int(fx), int(fy)
    return max(cx - 1, 0), min(cx + 1, nx - 1), max(cy - 1, 0), min(cy + 1, ny - 1)


# --- pass 1: shape term, APF, velocity offsets -------------------------------------------------------


@njit(**_JIT)
def _image_beyond_reach(fp: FloatArray, sh: FloatArray, g: int, x: float, y: float, d_i: float) -> bool:
    """Whether a robot at rel = (x, y) in a region without a hole surely senses no mirror image:
    it is outside (gap <= 0), or its image lies beyond d_i (boundary_image_factor gap > d_i).

    From the squared level and sqrt instead of the two hypots that decide exactly: the slack,
    1e-9 of the distances involved, is far wider than the two forms' rounding apart (about 1e-15
    of them), so a robot this says yes to gets no push from :func:`_image_push` either; near the
    centre (level below 1e-10) the exact path decides.
    """
    qx, qy = _frame(sh, g, x, y)
    u, w = qx * sh[g, IA], qy * sh[g, IB]
    rho2 = u * u + w * w
    if rho2 >= 1.0 + 1e-9:
        return True
    if not rho2 >= 1e-20:  # (NaN included)
        return False
    rho = np.sqrt(rho2)
    span = np.sqrt(x * x + y * y) / rho  # dist / rho_out, m
    reach = fp[IMAGE_FACTOR] * ((1.0 - rho) * span)  # to the image, m
    return reach > d_i + 1e-9 * (d_i + fp[IMAGE_FACTOR] * span)


@njit(**_JIT)
def _image_push(fp: FloatArray, sh: FloatArray, g: int, x: float, y: float, d_i: float,
                c_i: float) -> tuple[float, float]:
    """controller.boundary_image_push for one robot at rel = (x, y): its mirror images' APF push."""
    if sh[g, SHOLE] == 0.0 and _image_beyond_reach(fp, sh, g, x, y, d_i):
        return 0.0, 0.0  # (what the loop below leaves for it, without its two hypots)
    _, gx0, gy0, _, gx1, gy1 = _region_gradient(sh, g, x, y, sh[g, U_OUT], sh[g, U_IN])
    rho_out, rho_in = _levels(sh, g, x, y)
    dist = np.hypot(x, y)
    px = py = 0.0
    for m in range(2 if sh[g, SHOLE] != 0.0 else 1):
        if m == 0:
            gap = (1.0 - rho_out) * (dist / max(rho_out, 1e-300) if rho_out > 1e-12 else sh[g, SSIZE])
            gx, gy = gx0, gy0
        else:
            fallback = min(sh[g, SA_IN], sh[g, SB_IN])
            gap = (rho_in - 1.0) * (dist / max(rho_in, 1e-300) if rho_in > 1e-12 else fallback)
            gx, gy = gx1, gy1
        gn = max(np.sqrt(gx * gx + gy * gy), 1e-12)
        r = max(fp[IMAGE_FACTOR] * gap, fp[MIN_DISTANCE])  # to the image, m
        if gap > 0.0 and r <= d_i:
            mag = 2.0 * fp[K_Q] * c_i / r**3.0
            if fp[APF_TAPER] > 0.0:
                mag = mag * _taper(fp, r, d_i)
            px -= mag * (gx / gn)
            py -= mag * (gy / gn)
    return px, py


@njit(**_JIT)
def _pass1(fp: FloatArray, ip: IntArray, pa: FloatArray, na: int, grp: IntArray, shapes: FloatArray,
           refs: FloatArray, ra: FloatArray, obst: FloatArray, geom: FloatArray, cs: IntArray,
           order: IntArray, geom_o: FloatArray, cs_o: IntArray, order_o: IntArray, shape: FloatArray,
           apf: FloatArray, vic: FloatArray, ca: FloatArray, idx: IntArray, sensed_start: IntArray,
           sensed: IntArray, pairs: IntArray) -> int:
    """Shape term, APF and velocity offset of each active robot; returns the number of pairs, or -1
    when ``sensed`` or ``pairs`` is too short for them.

    The neighbour search is made here once: the robots that robot a senses go to
    ``sensed[sensed_start[a]:sensed_start[a + 1]]`` (active indices, in the order of the cell
    scan, which pass 2 sums in) and the pairs to ``pairs`` (2, P) (robot indices, i < j).
    """
    adaptive = ip[ADAPTIVE] != 0
    shape_velocity = ip[SHAPE_VELOCITY] != 0
    d_fixed = fp[DET_RANGE]
    dmax = d_fixed
    if adaptive:
        dmax = 0.0
        for a in range(na):
            dmax = max(dmax, ra[a])
            if ip[SCALES_WITH_RANGE] != 0:
                ca[a] = fp[APF_C] * (ra[a] / d_fixed) ** 3.0
            else:
                ca[a] = fp[APF_C]
    dmax2 = dmax * dmax
    md2 = fp[MIN_DISTANCE] ** 2.0
    kq2 = 2.0 * fp[K_Q]
    n_pairs = 0
    n_sensed = 0
    cap_sensed, cap_pairs = len(sensed), pairs.shape[1]
    for a in range(na):
        sensed_start[a] = n_sensed
        g = grp[a]
        sh = shapes  # rows indexed sh[g, column]: slicing out a row per robot costs an incref
        x, y = pa[a, 0], pa[a, 1]
        relx, rely = x - refs[g, 0], y - refs[g, 1]
        # eq. (5)-(7): -k_g grad G_i, bounded
        g0, gx0, gy0, g1, gx1, gy1 = _region_gradient(sh, g, relx, rely, sh[g, S_OUT], sh[g, S_IN])
        pgx = max(0.0, g0) * gx0
        pgy = max(0.0, g0) * gy0
        if sh[g, SHOLE] != 0.0:
            pgx += max(0.0, g1) * gx1
            pgy += max(0.0, g1) * gy1
        bound = fp[SHAPE_SPEED_MAX] if shape_velocity else fp[SHAPE_ACCEL_MAX]
        sx, sy = _bounded(-fp[K_G] * pgx, -fp[K_G] * pgy, bound)
        shape[a, 0], shape[a, 1] = sx, sy
        # eq. (9)-(12) over the robots that robot a senses
        d_a = ra[a] if adaptive else d_fixed
        c_a = ca[a] if adaptive else fp[APF_C]
        ux = uy = 0.0
        nearest2 = np.inf  # squared distance to the nearest robot that a senses, m^2
        cx_lo, cx_hi, cy_lo, cy_hi = _cell_span(x, y, geom)
        ny = int(geom[4])
        # the cells cy_lo..cy_hi of a column are one run of order, scanned in the same order
        for cx in range(cx_lo, cx_hi + 1):
            for s in range(cs[cx * ny + cy_lo], cs[cx * ny + cy_hi + 1]):
                b = order[s]
                if b == a:
                    continue
                dx, dy = x - pa[b, 0], y - pa[b, 1]
                dist2 = dx * dx + dy * dy
                if adaptive:
                    if dist2 > dmax2:
                        continue
                    dist = np.sqrt(dist2)
                    a_senses = dist <= d_a
                    pair = b > a and (a_senses or dist <= ra[b])
                else:
                    a_senses = dist2 <= dmax2
                    pair = a_senses and b > a
                if pair:
                    if n_pairs < cap_pairs:
                        pairs[0, n_pairs], pairs[1, n_pairs] = idx[a], idx[b]
                    n_pairs += 1
                if a_senses:
                    if n_sensed < cap_sensed:
                        sensed[n_sensed] = b
                    n_sensed += 1
                    nearest2 = min(nearest2, dist2)
                    r2 = max(dist2, md2)
                    mag = kq2 * c_a / (r2 * r2)
                    if fp[APF_TAPER] > 0.0:
                        mag = mag * _taper(fp, np.sqrt(r2), d_a)
                    ux += mag * dx
                    uy += mag * dy
        if adaptive and ip[IMAGES] != 0:
            px, py = _image_push(fp, sh, g, relx, rely, d_a, c_a)
            ux += px
            uy += py
        # the inert bodies it sees (not neighbours), bounded in both range modes
        ox = oy = 0.0
        if len(obst):
            r_o2 = fp[OBSTACLE_RANGE] ** 2.0
            cx_lo, cx_hi, cy_lo, cy_hi = _cell_span(x, y, geom_o)
            nyo = int(geom_o[4])
            for cx in range(cx_lo, cx_hi + 1):
                for s in range(cs_o[cx * nyo + cy_lo], cs_o[cx * nyo + cy_hi + 1]):
                    b = order_o[s]
                    dx, dy = x - obst[b, 0], y - obst[b, 1]
                    dist2 = dx * dx + dy * dy
                    if dist2 <= r_o2:
                        r2 = max(dist2, md2)
                        mag = kq2 * fp[APF_C] / (r2 * r2)
                        ox += mag * dx
                        oy += mag * dy
            ox, oy = _bounded(ox, oy, fp[APF_ACCEL_MAX])
        if ip[APF_VELOCITY] != 0:
            # controller.apf_velocity_offset: v_ic, then the APF leaves u (only the bodies push)
            bx, by = _bounded(ux, uy, fp[APF_ACCEL_MAX])
            vx, vy = _bounded(fp[APF_SPEED_GAIN] * bx, fp[APF_SPEED_GAIN] * by, fp[APF_SPEED_MAX])
            if shape_velocity:
                s_norm = np.sqrt(sx * sx + sy * sy)
                hx, hy = sx / max(s_norm, 1e-12), sy / max(s_norm, 1e-12)
                if ip[YIELDS] != 0:
                    against = min(vx * hx + vy * hy, 0.0) * (1.0 if s_norm > 1e-9 else 0.0)
                    c_y = fp[YIELD_CLEARANCE]  # controller.yield_weight, for a robot that yields
                    if c_y > 0.0 and against < 0.0:
                        against = against * min(max((np.sqrt(nearest2) - c_y) / c_y, 0.0), 1.0)
                    vx, vy = vx - against * hx, vy - against * hy
                tx, ty = _bounded(sx + vx, sy + vy, fp[SHAPE_SPEED_MAX])
                vx, vy = tx - sx, ty - sy
            vic[a, 0], vic[a, 1] = vx, vy
            ux, uy = 0.0 + ox, 0.0 + oy
            if adaptive:  # the bodies' push, bounded again as the sum, as the reference does
                ux, uy = _bounded(ux, uy, fp[APF_ACCEL_MAX])
        else:
            vic[a, 0] = vic[a, 1] = 0.0
            ux, uy = ux + ox, uy + oy
            if adaptive:
                ux, uy = _bounded(ux, uy, fp[APF_ACCEL_MAX])
        apf[a, 0], apf[a, 1] = ux, uy
    sensed_start[na] = n_sensed
    if n_sensed > cap_sensed or n_pairs > cap_pairs:
        return -1
    return n_pairs


# --- pass 2: errors, law, network and adaptive law ------------------------------------------------------


@njit(**_JIT)
def _axis_basis(mu: float, levels: FloatArray, w2: float, out: FloatArray, row: int) -> None:
    """out[row, k] = exp(-(mu - level_k)^2 / eta^2) for each level of one axis of the centre grid
    (eq. 19)."""
    for k in range(len(levels)):
        t = mu - levels[k]
        out[row, k] = np.exp(-(t * t) / w2)


_SUMS = {**_JIT, "fastmath": {"reassoc", "nsz"}}  # reductions only: their order is free, to rounding
# The network's helpers take the weights (N, 2, n) and a robot's index, not the robot's (2, n)
# slice: in numba each slice made in a loop costs an incref and a decref (atomic), about 20 ns.


@njit(**_SUMS)
def _dot2(w: FloatArray, i: int, phi: FloatArray, n: int) -> tuple[float, float]:
    """Phi^T phi for robot i's weights w[i] (2, n), in vector lanes."""
    fx = fy = 0.0
    for k in range(n):
        fx += w[i, 0, k] * phi[k]
        fy += w[i, 1, k] * phi[k]
    return fx, fy


@njit(**_SUMS)
def _sum_sq(x: FloatArray, n: int) -> float:
    total = 0.0
    for k in range(n):
        total += x[k] * x[k]
    return total


@njit(**_SUMS)
def _norm_sq(w: FloatArray, i: int, n: int) -> float:
    total = 0.0
    for k in range(n):
        total += w[i, 0, k] * w[i, 0, k] + w[i, 1, k] * w[i, 1, k]
    return total


@njit(**_JIT)
def _basis(f: FloatArray, phi: FloatArray, nb: int, nt: int) -> int:
    """phi(mu) of eq. (19) from the per-axis factors, in the order of controller.rbf_centres."""
    k = 0
    for i0 in range(nb):
        for i1 in range(nb):
            p01 = f[0, i0] * f[1, i1]
            for i2 in range(nt):
                p012 = p01 * f[2, i2]
                for i3 in range(nt):
                    phi[k] = p012 * f[3, i3]
                    k += 1
    return k


@njit(**_SUMS)
def _update(w: FloatArray, i: int, phi: FloatArray, k: int, drive0: float, drive1: float,
            decay: float) -> float:
    """Phi_i <- decay Phi_i + phi (x) drive in place, eq. (21); returns ||Phi_i,new||^2.

    The step and the deferred update both take this routine, so their new weights are the same
    bits; the update itself is the reference's arithmetic (a product, a product, a sum: no fused
    multiply-add), only the norm's sum is reordered. One row at a time and in place, so that the
    loop vectorises: with a separate output array that may be the input, the compiler's overlap
    check fails for in-place calls and the loop ran scalar (350 against 180 ns per robot).
    """
    total = 0.0
    for c in range(k):
        x = w[i, 0, c] * decay + drive0 * phi[c]
        w[i, 0, c] = x
        total += x * x
    for c in range(k):
        x = w[i, 1, c] * decay + drive1 * phi[c]
        w[i, 1, c] = x
        total += x * x
    return total


@njit(**_JIT)
def _network(w: FloatArray, i: int, f: FloatArray, phi: FloatArray, nb: int, nt: int, drive0: float,
             drive1: float, decay: float) -> tuple[float, float, float]:
    """f_hat = Phi_i^T phi (eq. 20), then Phi_i <- decay Phi_i + phi (x) drive (eq. 21), for robot i.

    ``w`` is the weights (N, 2, n), robot i's updated in place; ``f`` the per-axis factors (4, max
    levels); ``phi`` a buffer (n,) for the basis. Only the sums' order differs from the reference.
    The robot's 2 n weights are read from memory once (the update finds them in cache). Returns
    (f_hat_x, f_hat_y, ||Phi_i,new||^2).
    """
    k = _basis(f, phi, nb, nt)
    fx, fy = _dot2(w, i, phi, k)
    return fx, fy, _update(w, i, phi, k, drive0, drive1, decay)


@njit(**_JIT)
def _deferred_update(weights: FloatArray, idx: IntArray, na: int, saved: FloatArray, lev_nb: FloatArray,
                     lev_tr: FloatArray, w2: float, decay: float, factors: FloatArray,
                     phi: FloatArray) -> None:
    """The Euler step of eq. (21) in place, for a step that deferred it: the same basis and the same
    update as the fused step, from the errors and drives it saved (saved[a] = e_iv, e_ivr, drive)."""
    nb, nt = len(lev_nb), len(lev_tr)
    for a in range(na):
        _axis_basis(saved[a, 0], lev_nb, w2, factors, 0)
        _axis_basis(saved[a, 1], lev_nb, w2, factors, 1)
        _axis_basis(saved[a, 2], lev_tr, w2, factors, 2)
        _axis_basis(saved[a, 3], lev_tr, w2, factors, 3)
        k = _basis(factors, phi, nb, nt)
        _update(weights, idx[a], phi, k, saved[a, 4], saved[a, 5], decay)


@njit(**_JIT)
def _pass2(fp: FloatArray, ip: IntArray, va: FloatArray, idx: IntArray, na: int,
           grp: IntArray, vrefs: FloatArray, sensed_start: IntArray, sensed: IntArray,
           shape: FloatArray, apf: FloatArray, vic: FloatArray, wv: FloatArray,
           lev_nb: FloatArray, lev_tr: FloatArray, factors: FloatArray, phi: FloatArray,
           weights: FloatArray, dt: float, u_out: FloatArray,
           es_out: FloatArray, fh_out: FloatArray, deg_out: FloatArray, norm_out: FloatArray,
           defer: bool, saved: FloatArray, norm_prev: FloatArray) -> None:
    """e_iv, e_ivr, e_is (eq. 13-15), u (eq. 20) and the network with eq. (21), robot by robot.

    Over the robots that pass 1 found each robot senses (``sensed``), in its order.

    ``weights`` are updated in place. With ``defer`` they are only read (f_hat needs the weights
    before the step): each robot's errors and drive go to ``saved`` for :func:`_deferred_update`,
    and the new weights' squared norm comes from the old one (``norm_prev``) without them:
    ||decay Phi + drive (x) phi||^2 =
    decay^2 ||Phi||^2 + 2 decay drive . (Phi^T phi) + |drive|^2 ||phi||^2.
    """
    shape_velocity = ip[SHAPE_VELOCITY] != 0
    apf_velocity = ip[APF_VELOCITY] != 0
    # the velocity each robot shares: v_j - v_jc (- v_js) with the APF as a velocity offset
    for a in range(na):
        wx, wy = va[a, 0], va[a, 1]
        if apf_velocity:
            wx, wy = wx - vic[a, 0], wy - vic[a, 1]
            if shape_velocity:
                wx, wy = wx - shape[a, 0], wy - shape[a, 1]
        wv[a, 0], wv[a, 1] = wx, wy
    dtg = dt * fp[GAMMA]
    decay = 1.0 - dtg * fp[K_F]
    nb, nt = len(lev_nb), len(lev_tr)
    w2 = fp[RBF_WIDTH_SQ]
    for a in range(na):
        evx = evy = 0.0
        degree = 0.0
        for s in range(sensed_start[a], sensed_start[a + 1]):
            b = sensed[s]
            evx += wv[a, 0] - wv[b, 0]
            evy += wv[a, 1] - wv[b, 1]
            degree += 1.0
        g = grp[a]
        evrx, evry = wv[a, 0] - vrefs[g, 0], wv[a, 1] - vrefs[g, 1]
        if shape_velocity and not apf_velocity:
            evrx, evry = evrx - shape[a, 0], evry - shape[a, 1]  # eq. (14) about v_r + v_is
        esx, esy = evx + fp[BETA] * evrx, evy + fp[BETA] * evry  # eq. (15)
        ux, uy = -fp[K_V] * esx, -fp[K_V] * esy
        if not shape_velocity:
            ux, uy = ux + shape[a, 0], uy + shape[a, 1]
        ux, uy = ux + apf[a, 0], uy + apf[a, 1]
        i = idx[a]
        if ip[NETWORK] != 0:
            _axis_basis(evx, lev_nb, w2, factors, 0)  # mu = (e_iv, e_ivr), eq. (18)
            _axis_basis(evy, lev_nb, w2, factors, 1)
            _axis_basis(evrx, lev_tr, w2, factors, 2)
            _axis_basis(evry, lev_tr, w2, factors, 3)
            scale = degree + fp[BETA]
            d0, d1 = dtg * esx * scale, dtg * esy * scale
            if defer:
                k = _basis(factors, phi, nb, nt)
                fx, fy = _dot2(weights, i, phi, k)
                norm = (decay * decay * norm_prev[i] + 2.0 * decay * (d0 * fx + d1 * fy)
                        + (d0 * d0 + d1 * d1) * _sum_sq(phi, k))
                saved[a, 0], saved[a, 1], saved[a, 2], saved[a, 3] = evx, evy, evrx, evry
                saved[a, 4], saved[a, 5] = d0, d1
            else:
                fx, fy, norm = _network(weights, i, factors, phi, nb, nt, d0, d1, decay)
            ux, uy = ux - fx, uy - fy
            fh_out[i, 0], fh_out[i, 1] = fx, fy
        else:
            norm = _norm_sq(weights, i, weights.shape[2])
        u_out[i, 0], u_out[i, 1] = ux, uy
        es_out[i, 0], es_out[i, 1] = esx, esy
        deg_out[i] = degree
        norm_out[i] = norm


# --- the adaptive range rule ---------------------------------------------------------------------------


@njit(**_JIT)
def _disc_shortcut(sh: FloatArray, g: int, x: float, y: float, refs: FloatArray, h: float, tol: float,
                   k_pts: int) -> int:
    """0 or ``k_pts`` for a disc wholly outside or wholly inside the grown region, else -1.

    The normalised levels are norms with Lipschitz constant 1 / (smallest radius), so they change
    by at most h / min(a, b) across the disc. The tests (rho - spread > limit etc.) are made on the
    centre's squared levels against squared limits, without a hypot or a division; the margin is
    far wider than the two forms' rounding apart.
    """
    hole = sh[g, SHOLE] != 0.0
    lo, hi = 1.0 - tol, 1.0 + tol
    m = _INSIDE_MARGIN
    qx, qy = _frame(sh, g, x - refs[g, 0], y - refs[g, 1])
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


@njit(**_JIT)
def _disc_point(cx: float, cy: float, hdisc: FloatArray, k: int, rot: bool, cs: float, sn: float,
                ia: float, ib: float) -> tuple[float, float, float]:
    """Disc point k about the region-relative centre (cx, cy), in the region's axes, and its squared
    outer level (ia, ib: 1 / the outer radii)."""
    px, py = cx + hdisc[0, k], cy + hdisc[1, k]
    if rot:
        px, py = cs * px + sn * py, -sn * px + cs * py
    u, w = px * ia, py * ib
    return px, py, u * u + w * w


@njit(**_JIT)
def _disc_points(sh: FloatArray, g: int, x: float, y: float, refs: FloatArray, hdisc: FloatArray,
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
        px, py, r2 = _disc_point(cx, cy, hdisc, k, rot, cs, sn, ia, ib)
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
        px, py, r2 = _disc_point(cx, cy, hdisc, k, rot, cs, sn, ia, ib)
        if r2 > out_hi:
            continue
        sure = r2 < out_lo
        if hole and sure:
            u, w = px * iai, py * ibi
            r2 = u * u + w * w
            if r2 < in_lo:
                continue
            sure = r2 > in_hi
        if sure or _inside(sh, g, (x + hdisc[0, k]) - refs[g, 0], (y + hdisc[1, k]) - refs[g, 1], tol):
            count += 1
    return count


@njit(**_JIT)
def _adaptive_ranges(fp: FloatArray, pa: FloatArray, na: int, grp: IntArray, shapes: FloatArray,
                     refs: FloatArray, ra: FloatArray, hdisc: FloatArray, tol: float, dt: float,
                     geom: FloatArray, cs: IntArray, cursor: IntArray, order: IntArray,
                     sorted_xy: FloatArray, in_region: IntArray, idx: IntArray,
                     new_ranges: FloatArray) -> None:
    """controller.adaptive_ranges and the filter step: d_i += alpha (target_i - d_i).

    n_i counts the robots within h of robot i (itself included) that lie in i's region; A_i is the
    area of i's sensing disc in the region; target = kappa sqrt(2 A_i / (sqrt(3) n_i)) in
    [range_min, h].

    The robots are sorted into cells h wide, their positions and, per group, whether they lie in
    the region (``in_region``, 0 or 1) copied in that order (``sorted_xy`` (2, N)): the three cells
    of a column are then one contiguous run, counted in a loop without branches, which vectorises.
    Robot i is in its own run at distance 0, so it counts itself when it lies in its region.
    """
    h = fp[HORIZON]
    n_groups = len(shapes)
    _grid_build(pa, na, h, cs, cursor, order, geom)
    xs, ys = sorted_xy[0], sorted_xy[1]
    for s in range(na):
        b = order[s]
        xs[s], ys[s] = pa[b, 0], pa[b, 1]
    for g in range(n_groups):
        for s in range(na):
            in_region[g, s] = _inside(shapes, g, xs[s] - refs[g, 0], ys[s] - refs[g, 1], tol)
    h2 = h * h
    ny = int(geom[4])
    alpha = min(1.0, dt / fp[RANGE_TAU])
    sqrt3 = np.sqrt(3.0)
    for a in range(na):
        g = grp[a]
        x, y = pa[a, 0], pa[a, 1]
        n_in = 0
        cx_lo, cx_hi, cy_lo, cy_hi = _cell_span(x, y, geom)
        for cx in range(cx_lo, cx_hi + 1):
            for s in range(cs[cx * ny + cy_lo], cs[cx * ny + cy_hi + 1]):
                dx, dy = x - xs[s], y - ys[s]
                if dx * dx + dy * dy <= h2:
                    n_in += in_region[g, s]
        count = float(n_in)
        # the disc's points in the region: from its centre where that decides, else point by point
        # (called here, not through a function of both: that one cost 40 ns more per disc)
        inside = _disc_shortcut(shapes, g, x, y, refs, h, tol, hdisc.shape[1])
        if inside < 0:
            inside = _disc_points(shapes, g, x, y, refs, hdisc, tol)
        area = fp[PI_H2] * (inside / hdisc.shape[1])
        if count > 0 and area > 0:
            target = fp[RANGE_FACTOR] * np.sqrt(2.0 * area / (sqrt3 * max(count, 1.0)))
        else:
            target = h
        target = min(max(target, fp[RANGE_MIN]), h)
        new_ranges[idx[a]] = ra[a] + alpha * (target - ra[a])


# --- the whole step -----------------------------------------------------------------------------------------


@njit(**_JIT)
def _first_half(fp: FloatArray, ip: IntArray, pos: FloatArray, vel: FloatArray, idx: IntArray,
                grp: IntArray, shapes: FloatArray, refs: FloatArray, ranges_all: FloatArray,
                obst: FloatArray, wf: FloatArray, wi: IntArray, geoms: FloatArray, cs: IntArray,
                cursor: IntArray, cs_o: IntArray, cursor_o: IntArray, sensed_start: IntArray,
                sensed: IntArray, pairs: IntArray) -> int:
    """First half of a step: the active robots into the workspace, the grids, pass 1. Returns the
    number of neighbour pairs (in ``pairs``), or -1 when ``sensed`` or ``pairs`` is too short."""
    na = len(idx)
    pa, va = wf[0], wf[1]
    ra = wf[6, :, 0]
    adaptive = ip[ADAPTIVE] != 0
    for a in range(na):
        i = idx[a]
        pa[a, 0], pa[a, 1] = pos[i, 0], pos[i, 1]
        va[a, 0], va[a, 1] = vel[i, 0], vel[i, 1]
        ra[a] = ranges_all[i] if adaptive else fp[DET_RANGE]
    radius = fp[DET_RANGE]
    if adaptive:
        radius = 0.0
        for a in range(na):
            radius = max(radius, ra[a])
    _grid_build(pa, na, radius, cs, cursor, wi[0], geoms[0])
    if len(obst):
        _grid_build(obst, len(obst), fp[OBSTACLE_RANGE], cs_o, cursor_o, wi[1], geoms[1])
    return _pass1(fp, ip, pa, na, grp, shapes, refs, ra, obst, geoms[0], cs, wi[0], geoms[1], cs_o,
                  wi[1], wf[2], wf[3], wf[4], wf[6, :, 1], idx, sensed_start, sensed, pairs)


@njit(**_JIT)
def _second_half(fp: FloatArray, ip: IntArray, idx: IntArray, grp: IntArray, shapes: FloatArray,
                 refs: FloatArray, vrefs: FloatArray, hdisc: FloatArray, tol: float, lev_nb: FloatArray,
                 lev_tr: FloatArray, weights: FloatArray, dt: float,
                 wf: FloatArray, wi: IntArray, geoms: FloatArray, cs: IntArray, cursor: IntArray,
                 factors: FloatArray, phi: FloatArray, sorted_xy: FloatArray, in_region: IntArray,
                 defer: bool, sensed_start: IntArray, sensed: IntArray,
                 saved: FloatArray, norm_prev: FloatArray, u: FloatArray, e_s: FloatArray,
                 f_hat: FloatArray, degree: FloatArray, norm: FloatArray,
                 out_ranges: FloatArray, new_ranges: FloatArray) -> None:
    """Second half: pass 2 (errors, law, network and eq. 21) and the adaptive range rule, into the
    caller's arrays (u, e_s, f_hat, degree, norm, out_ranges zeroed; new_ranges the old ranges)."""
    na = len(idx)
    pa, ra = wf[0], wf[6, :, 0]
    _pass2(fp, ip, wf[1], idx, na, grp, vrefs, sensed_start, sensed, wf[2], wf[3], wf[4], wf[5],
           lev_nb, lev_tr, factors, phi, weights, dt, u, e_s, f_hat, degree, norm, defer, saved,
           norm_prev)
    for a in range(na):
        out_ranges[idx[a]] = ra[a]
    if ip[ADAPTIVE] != 0 and na:
        _adaptive_ranges(fp, pa, na, grp, shapes, refs, ra, hdisc, tol, dt, geoms[2], cs, cursor,
                         wi[0], sorted_xy, in_region, idx, new_ranges)


@njit(**_JIT)
def _step_kernel(fp: FloatArray, ip: IntArray, pos: FloatArray, vel: FloatArray, idx: IntArray,
                 grp: IntArray, shapes: FloatArray, refs: FloatArray, vrefs: FloatArray,
                 ranges_all: FloatArray, obst: FloatArray, hdisc: FloatArray, tol: float,
                 lev_nb: FloatArray, lev_tr: FloatArray, weights: FloatArray, dt: float, defer: bool,
                 u: FloatArray, e_s: FloatArray, f_hat: FloatArray, degree: FloatArray,
                 norm: FloatArray, out_ranges: FloatArray, new_ranges: FloatArray, wf: FloatArray,
                 wi: IntArray, geoms: FloatArray, cs: IntArray, cursor: IntArray, cs_o: IntArray,
                 cursor_o: IntArray, factors: FloatArray, phi: FloatArray, sorted_xy: FloatArray,
                 in_region: IntArray, sensed_start: IntArray, sensed: IntArray, pairs: IntArray,
                 saved: FloatArray, norm_prev: FloatArray) -> int:
    """A whole step in one call (each call from Python costs about 60 ns per array argument):
    :func:`_first_half`, then :func:`_second_half`; the workspace's arrays last, as
    :attr:`_Workspace.scratch` holds them. Returns the number of pairs, or -1 when the
    neighbour lists are too short: nothing but pass 1's scratch has then been written (the weights
    not yet updated), and the caller grows the lists and calls again.

    The kernels return no arrays: boxing one runs Python code (numba unpickles its dtype) where a
    Ctrl-C would land as a SystemError instead of a KeyboardInterrupt.
    """
    n_pairs = _first_half(fp, ip, pos, vel, idx, grp, shapes, refs, ranges_all, obst, wf, wi, geoms, cs,
                          cursor, cs_o, cursor_o, sensed_start, sensed, pairs)
    if n_pairs >= 0:
        _second_half(fp, ip, idx, grp, shapes, refs, vrefs, hdisc, tol, lev_nb, lev_tr, weights, dt, wf, wi,
                     geoms, cs, cursor, factors, phi, sorted_xy, in_region, defer, sensed_start, sensed,
                     saved, norm_prev, u, e_s, f_hat, degree, norm, out_ranges, new_ranges)
    return n_pairs


# --- Python side: packing, workspace, the public step ----------------------------------------------------


@functools.lru_cache(maxsize=16)
def _packed_params(params: ctl.ControllerParams) -> tuple[FloatArray, IntArray, FloatArray, FloatArray,
                                                          FloatArray]:
    """Float and switch vectors of ``params``, the basis levels and h times the disc points."""
    p = params
    h = p.sensing_horizon
    fp = np.zeros(24)
    fp[[K_G, K_V, BETA, K_Q, GAMMA, K_F, APF_C, DET_RANGE, RANGE_FACTOR, HORIZON, RANGE_MIN]] = (
        p.k_g, p.k_v, p.beta, p.k_q, p.gamma, p.k_F, p.apf_c, p.detection_range, p.range_factor, h,
        p.range_min)
    fp[[RANGE_TAU, IMAGE_FACTOR, APF_ACCEL_MAX, OBSTACLE_RANGE, SHAPE_SPEED_MAX, APF_TAPER]] = (
        p.range_time_constant, p.boundary_image_factor, p.apf_accel_max, p.obstacle_range,
        p.shape_speed_max, p.apf_taper)
    fp[[APF_SPEED_GAIN, APF_SPEED_MAX, SHAPE_ACCEL_MAX, MIN_DISTANCE, RBF_WIDTH_SQ, PI_H2]] = (
        p.apf_speed_gain, p.apf_speed_max, p.shape_accel_max, p.min_distance, p.rbf_width**2,
        np.pi * h * h)
    fp[YIELD_CLEARANCE] = p.apf_yield_clearance
    ip = np.zeros(7, dtype=np.int64)
    ip[[ADAPTIVE, SCALES_WITH_RANGE, IMAGES, YIELDS, SHAPE_VELOCITY, APF_VELOCITY, NETWORK]] = (
        p.range_mode == "adaptive", p.apf_scales_with_range, p.boundary_images, p.apf_outside_yields,
        p.shape_mode == "velocity", p.apf_mode == "velocity", p.network)
    lev_nb = np.asarray(p.rbf_neighbor_levels, dtype=np.float64)
    lev_tr = np.asarray(p.rbf_tracking_levels, dtype=np.float64)
    hdisc = np.ascontiguousarray((h * ctl._DISC).T)  # the reference's points, scaled as it does; (2, K)
    for arr in (fp, ip, lev_nb, lev_tr, hdisc):
        arr.flags.writeable = False
    return fp, ip, lev_nb, lev_tr, hdisc


@functools.lru_cache(maxsize=64)
def _shape_table(shapes: tuple[regions.Shape, ...], scale: regions.ObjectiveScale) -> FloatArray:
    """The groups' shape rows (G, 17), read-only."""
    table = np.array([_shape_row(sh, scale) for sh in shapes], dtype=np.float64).reshape(len(shapes), -1)
    table.flags.writeable = False
    return table


class _Last:
    """The last params and shapes a step was given and what was packed from them.

    A step loop passes the same params object (and mostly the same shape objects) every control
    step: an identity test costs about 0.05 us, hashing a frozen dataclass of 30 fields for the
    lru_cache about 1 us.
    """

    params: object = None
    packed: tuple[FloatArray, IntArray, FloatArray, FloatArray, FloatArray] | None = None
    shape: object = None
    scale: object = None
    table: FloatArray | None = None


@functools.lru_cache(maxsize=256)
def _shape_row(shape: regions.Shape, scale: regions.ObjectiveScale) -> tuple[float, ...]:
    """One group's region: radii, rotation (cos, sin as regions computes them), objective scales."""
    s_out, s_in = regions._scales(shape, scale)
    u_out, u_in = regions._scales(shape, "unit_gradient")  # the boundary images' scaling
    rotated = shape.angle != 0.0
    hole = shape.has_hole
    return (shape.a, shape.b, shape.a_in, shape.b_in, float(np.cos(shape.angle)),
            float(np.sin(shape.angle)), float(rotated), s_out, s_in, float(hole), shape.size,
            u_out, u_in, 1.0 / shape.a, 1.0 / shape.b, 1.0 / shape.a_in if hole else 0.0,
            1.0 / shape.b_in if hole else 0.0)


class _Workspace:
    """Per-robot scratch arrays of one swarm size, reused from step to step."""

    def __init__(self, n: int, n_groups: int, n_factors: int, n_centres: int) -> None:
        self.wf = np.zeros((7, n, 2))  # p, v, shape term, APF, v_ic, shared velocity, (d_i, c_i)
        self.wi = np.zeros((2, max(n, 1)), dtype=np.int64)  # cell orders: robots, bodies
        self.geoms = np.zeros((3, 5))
        cap = 4 * n + 64  # cells; more would only be empty
        self.cs = np.zeros(cap + 1, dtype=np.int64)
        self.cursor = np.zeros(cap, dtype=np.int64)
        self.cs_o = np.zeros(cap + 1, dtype=np.int64)
        self.cursor_o = np.zeros(cap, dtype=np.int64)
        self.sensed_start = np.zeros(n + 1, dtype=np.int64)  # pass 1's neighbour lists, for pass 2
        self.factors = np.zeros((4, n_factors))
        self.phi = np.zeros(n_centres)
        self.sorted_xy = np.zeros((2, n))  # positions in the order of the horizon's cells
        self.in_region = np.zeros((n_groups, n), dtype=np.int64)  # 1: in the group's region, same order
        # (the kernels only read these two; writeable, so that numba compiles one type for them)
        self.one_group = np.zeros(n, dtype=np.int64)  # every robot's group with one region
        self.no_bodies = np.zeros((0, 2))
        # the deferred update's own buffers (it runs beside the next physics steps)
        self.saved = np.zeros((n, 6))  # e_iv, e_ivr, drive of each active robot
        self.norm_prev = np.zeros(n)  # ||Phi_i||^2 of the weights the deferred update will leave
        self.norm_of: FloatArray | None = None  # the weights norm_prev is of
        self.factors_bg = np.zeros((4, n_factors))
        self.phi_bg = np.zeros(n_centres)
        self.grow_lists(16 * n + 64)

    def grow_lists(self, capacity: int) -> None:
        """Room for ``capacity`` sensed neighbours and as many pairs."""
        self.sensed = np.zeros(capacity, dtype=np.int64)
        self.pairs = np.zeros((2, capacity), dtype=np.int64)
        # _step_kernel's last arguments, in its order (one tuple: 16 attribute reads less a step)
        self.scratch = (self.wf, self.wi, self.geoms, self.cs, self.cursor, self.cs_o, self.cursor_o,
                        self.factors, self.phi, self.sorted_xy, self.in_region, self.sensed_start,
                        self.sensed, self.pairs, self.saved, self.norm_prev)


@functools.lru_cache(maxsize=4)
def _workspace(n: int, n_groups: int, n_factors: int, n_centres: int) -> _Workspace:
    return _Workspace(n, n_groups, n_factors, n_centres)


def _check_shapes(state: ctl.ControllerState, obs: ctl.Observation, pos: FloatArray, vel: FloatArray,
                  centres: int, grp: IntArray | None, refs: FloatArray, vrefs: FloatArray,
                  ranges: FloatArray, n_groups: int) -> None:
    """What numpy's indexing would refuse, refused before the kernels (which do not bounds-check).

    ``grp`` is the active robots' groups, None for one region."""
    n = len(pos)
    if (pos.shape != (n, 2) or vel.shape != (n, 2) or np.shape(obs.active) != (n,)
            or state.weights.shape != (n, centres, 2) or ranges.shape != (n,)
            or (obs.obstacle is not None and np.shape(obs.obstacle) != (n,))):
        raise ValueError(f"compiled.step: inconsistent shapes for {n} robots and {centres} RBF centres")
    if refs.shape != (n_groups, 2) or vrefs.shape != (n_groups, 2):
        raise ValueError(f"compiled.step: {n_groups} region(s) but references of shape {refs.shape}")
    if grp is not None and len(grp) and (grp.min() < 0 or grp.max() >= n_groups):
        raise IndexError(f"compiled.step: group index out of range for {n_groups} region(s)")


def step(
    params: ctl.ControllerParams,
    state: ctl.ControllerState,
    obs: ctl.Observation,
    dt: float,
    *,
    in_place: bool = False,
) -> tuple[ctl.ControlOutput, ctl.ControllerState]:
    """:func:`swarm_mj.controller.step`, compiled: the law (20), one Euler step of eq. (21) and the
    adaptive range filter, with the same arguments, results and purity.

    Args:
        params: Gains and design choices (every mode is compiled).
        state: Current RBF weights (N, n, 2) and detection ranges (N,).
        obs: What the robots sense.
        dt: Control period, s.
        in_place: Write the new weights into ``state.weights``; by default nothing is mutated.

    Returns:
        The control output and the next state. What :func:`compilable` refuses (other weight
        types, pillars, compound regions) goes to the reference.

    Not thread-safe: steps of swarms of one size share a workspace (runs in parallel use processes).
    """
    if not compilable(state, obs):
        return ctl.step(params, state, obs, dt, in_place=in_place)
    return _step(params, state, obs, dt, in_place, False)


def compilable(state: ctl.ControllerState, obs: ctl.Observation) -> bool:
    """Whether the kernels cover this step. Not compiled, and handed to the reference with the
    same results: weights that are not float64, pillars (the obstacle field's push at a pillar's
    surface, :func:`swarm_mj.controller.pillar_push`) and compound regions (polygons and smooth
    set operations, :mod:`swarm_mj.regions`), whose signed distances are numpy code."""
    shapes = (obs.shape,) if obs.group is None else tuple(obs.shape)  # type: ignore[arg-type]
    return (state.weights.dtype == np.float64 and (obs.pillars is None or not len(obs.pillars))
            and all(regions.is_basic(s) for s in shapes))


def _step(params: ctl.ControllerParams, state: ctl.ControllerState, obs: ctl.Observation, dt: float,
          in_place: bool, defer: bool) -> tuple[ctl.ControlOutput, ctl.ControllerState]:
    if params is not _Last.params:
        _Last.packed, _Last.params = _packed_params(params), params
    assert _Last.packed is not None
    fp, ip, lev_nb, lev_tr, hdisc = _Last.packed
    pos = np.ascontiguousarray(obs.positions, dtype=np.float64)
    vel = np.ascontiguousarray(obs.velocities, dtype=np.float64)
    n = len(pos)
    idx = np.asarray(obs.active).nonzero()[0].astype(np.int64, copy=False)  # flatnonzero: 1.6 us, this 0.3
    if obs.group is None:
        assert isinstance(obs.shape, regions.Shape)
        shape_list: tuple[regions.Shape, ...] = (obs.shape,)
        grp = None
    else:
        assert not isinstance(obs.shape, regions.Shape)
        shape_list = tuple(obs.shape)
        grp = np.asarray(obs.group, dtype=np.int64)[idx]
    if obs.shape is not _Last.shape or params.objective_scale is not _Last.scale or _Last.table is None:
        _Last.table = _shape_table(shape_list, params.objective_scale)
        _Last.shape, _Last.scale = obs.shape, params.objective_scale
    shapes = _Last.table
    refs = np.asarray(obs.ref_position, dtype=np.float64).reshape(-1, 2)
    vrefs = np.asarray(obs.ref_velocity, dtype=np.float64).reshape(-1, 2)
    ranges_all = (np.asarray(state.ranges, dtype=np.float64) if state.ranges is not None
                  else np.full(n, params.detection_range))
    n_factors, centres = max(len(lev_nb), len(lev_tr)), len(lev_nb) ** 2 * len(lev_tr) ** 2
    _check_shapes(state, obs, pos, vel, centres, grp, refs, vrefs, ranges_all, len(shape_list))
    ws = _workspace(n, len(shape_list), n_factors, centres)
    if grp is None:
        grp = ws.one_group[: len(idx)]
    if obs.obstacle is not None and obs.obstacle.any():
        obst = np.ascontiguousarray(pos[obs.obstacle])
    else:
        obst = ws.no_bodies
    weights = state.weights.transpose(0, 2, 1)  # (N, 2, n): contiguous rows for initial_state's layout
    if defer and ws.norm_of is not state.weights:  # first deferred step on these weights
        ws.norm_prev[:] = np.einsum("ijk,ijk->i", weights, weights)
        ws.norm_of = state.weights
    # The kernels update the weights in place (see _update): the pure step updates a copy, in
    # the same memory layout, so that the same compiled loops (and sums) serve both.
    new_weights = weights if (not params.network or in_place) else weights.copy(order="K")
    u, e_s, f_hat = np.zeros((3, n, 2))  # the (N, 2) outputs in one allocation, the (N,) in another
    degree, norm, out_ranges = np.zeros((3, n))
    new_ranges = ranges_all.copy()
    while True:
        n_pairs = _step_kernel(fp, ip, pos, vel, idx, grp, shapes, refs, vrefs, ranges_all, obst, hdisc,
                               ctl.DENSITY_TOLERANCE, lev_nb, lev_tr, new_weights, float(dt), defer, u, e_s,
                               f_hat, degree, norm, out_ranges, new_ranges, *ws.scratch)
        if n_pairs >= 0:
            break
        ws.grow_lists(2 * len(ws.sensed))  # nothing was written but pass 1's scratch: called again
    pairs = ws.pairs[:, :n_pairs].copy()  # the step's own, one allocation
    if defer:
        ws.norm_prev[idx] = norm[idx]
        decay = 1.0 - float(dt) * params.gamma * params.k_F
        _DEFERRED.start(_deferred_update, weights, idx, len(idx), ws.saved, lev_nb, lev_tr,
                        params.rbf_width**2, decay, ws.factors_bg, ws.phi_bg)
    if not params.network:
        all_weights = state.weights if (in_place or len(idx) == n) else state.weights.copy()
    elif in_place:
        all_weights = state.weights  # written through the transposed view
    else:
        all_weights = new_weights.transpose(0, 2, 1)
    # positional, in the fields' order (keywords cost 0.3 us a step more)
    output = ctl.ControlOutput(u, e_s, f_hat, degree, (pairs[0], pairs[1]), out_ranges, norm)
    return output, ctl.ControllerState(all_weights, new_ranges)


class _Pending:
    """At most one deferred weight update in flight, on a worker thread (the kernel holds no GIL)."""

    def __init__(self) -> None:
        self.pool: ThreadPoolExecutor | None = None
        self.future: Future[None] | None = None

    def start(self, kernel: Callable[..., None], *args: object) -> None:
        if self.pool is None:
            self.pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="swarm_mj-weights")
        self.future = self.pool.submit(kernel, *args)

    def wait(self) -> None:
        if self.future is not None:
            future, self.future = self.future, None
            future.result()


_DEFERRED = _Pending()


def step_deferred(
    params: ctl.ControllerParams,
    state: ctl.ControllerState,
    obs: ctl.Observation,
    dt: float,
    *,
    in_place: bool = True,
) -> tuple[ctl.ControlOutput, ctl.ControllerState]:
    """:func:`step` with eq. (21)'s weight update taken off the critical path.

    The output needs only the weights before the step (f_hat = Phi^T phi, eq. 20); their Euler step
    is needed at the next control step. So the update runs on a worker thread (a nogil kernel) while
    the caller goes on with its physics steps, and the next call waits for it first. The update is
    the same arithmetic on the same inputs as :func:`step`'s, so runs are bit-identical; only
    ``weight_norm_sq`` is computed another way (from the old norm, see :func:`_pass2`), equal to
    rounding.

    Only for the step loop: the returned state's weights are ``state.weights`` being written, valid
    after :func:`wait` (or the next call). ``in_place=False``, no network or non-float64 weights
    take :func:`step` (after waiting).
    """
    _DEFERRED.wait()
    if not in_place or not params.network or not compilable(state, obs):
        return step(params, state, obs, dt, in_place=in_place)
    return _step(params, state, obs, dt, True, True)


def wait() -> None:
    """Wait for the deferred weight update (if any): the weights are then those of the last step."""
    _DEFERRED.wait()


def warm_up(params: ctl.ControllerParams, deferred: bool = False) -> None:
    """Load (in a process's first call; the first time ever, compile) the step's kernels for the
    argument types the step loop passes, so that neither a run's first control step nor its CPU
    time includes it (about 30 ms from numba's cache).

    One step of three robots on throwaway weights, its positions, velocities and reference
    read-only as the loop's :class:`~swarm_mj.control_api.Sensed` views are (numba compiles a
    read-only array as a type of its own). ``deferred``: :func:`step_deferred`'s kernels too.
    """
    p = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    v, ref = np.zeros((3, 2)), np.zeros((1, 2))
    active = np.ones(3, dtype=bool)
    for a in (p, v, ref, active):
        a.flags.writeable = False
    obs = ctl.Observation(p, v, ref[0], ref[0], regions.circle(5.0), active)
    state = ctl.initial_state(params, 3)
    if not compilable(state, obs):
        return
    _step(params, state, obs, 0.01, True, False)
    if deferred and params.network:
        _step(params, state, obs, 0.01, True, True)
        _DEFERRED.wait()


step_deferred.wait = wait  # type: ignore[attr-defined]  # what the step loop calls after its last step
step.warm_up = warm_up  # type: ignore[attr-defined]  # what PaperController.reset calls
step_deferred.warm_up = functools.partial(warm_up, deferred=True)  # type: ignore[attr-defined]
