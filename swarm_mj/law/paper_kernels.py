"""The numba kernels of the compiled control step: the law of :mod:`swarm_mj.law.paper`, the same numbers.

Pure numpy and numba; imports neither mujoco nor rerun. :mod:`swarm_mj.law.paper` is the readable
reference (vectorised numpy, one function per equation); these kernels are the fast path, written as
scalar loops over robots and over each robot's neighbours, with the flat parameter layout
(:func:`pack_params`) they read. :mod:`swarm_mj.law.paper_compiled` is their Python side (the
workspace and ``step`` with the reference's signature), and ``tests/law/test_paper_compiled.py``
holds the two equal on inputs captured from real runs and on every mode of
:class:`~swarm_mj.law.params.ControllerParams`.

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
one compiled call (:func:`step_kernel`); ``paper_compiled.warm_up`` loads it before a run's step
loop.

Every mode combination of ``ControllerParams`` is compiled. The results agree with the reference
to rounding (summation order: the reference sums with ``np.add.at`` and BLAS, this module robot by
robot); both make the same discrete decisions (who senses whom, who is inside) from the same
arithmetic.
"""

from __future__ import annotations

import functools

import numpy as np

from swarm_mj import _jit_cache  # noqa: F401  (before any @njit: the kernels' cache stamp)
from swarm_mj._jit import KERNEL, JitOptions, kernel
from swarm_mj.geometry import regions
from swarm_mj.geometry.kernels import (
    IA,
    IB,
    S_IN,
    S_OUT,
    SA_IN,
    SB_IN,
    SHOLE,
    SSIZE,
    U_IN,
    U_OUT,
    cell_span,
    disc_points,
    disc_shortcut,
    grid_build,
    inside_region,
    region_frame,
    region_gradient,
    region_levels,
)
from swarm_mj.law.envelope import GOVERNOR_ITERATIONS
from swarm_mj.law.params import ControllerParams
from swarm_mj.types import FloatArray, IntArray

# Indices of the packed float parameters (see _packed_params).
K_G, K_V, BETA, K_Q, GAMMA, K_F, APF_C, DET_RANGE, RANGE_FACTOR, HORIZON, RANGE_MIN = range(11)
RANGE_TAU, IMAGE_FACTOR, APF_ACCEL_MAX, OBSTACLE_RANGE, SHAPE_SPEED_MAX, APF_TAPER = range(11, 17)
APF_SPEED_GAIN, APF_SPEED_MAX, SHAPE_ACCEL_MAX, MIN_DISTANCE, RBF_WIDTH_SQ, PI_H2 = range(17, 23)
YIELD_CLEARANCE = 23
# Indices of the packed switches.
ADAPTIVE, SCALES_WITH_RANGE, IMAGES, YIELDS, SHAPE_VELOCITY, APF_VELOCITY, NETWORK = range(7)



# --- regions (swarm_mj.geometry.regions, one robot at a time) ----------------------------------------------


@kernel(**KERNEL)
def _bounded(x: float, y: float, bound: float) -> tuple[float, float]:
    """controller.bounded for one row: scale (x, y) down to norm <= bound."""
    if not np.isfinite(bound):
        return x, y
    norm = np.sqrt(x * x + y * y)
    f = bound / max(norm, 1e-300)
    if f >= 1.0:
        f = 1.0
    return x * f, y * f


@kernel(**KERNEL)
def _taper(fp: FloatArray, r: float, d: float) -> float:
    """controller.range_taper: smoothstep((d - r) / (apf_taper d)), 1 with apf_taper = 0."""
    if fp[APF_TAPER] <= 0.0:
        return 1.0
    x = (d - r) / (fp[APF_TAPER] * d)
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


# --- the actuator envelope (swarm_mj.law.envelope, one robot at a time) ------------------------------


@kernel(**KERNEL)
def _envelope_bound(terms: FloatArray, vx: float, vy: float) -> float:
    """max_a rho_a(v): envelope.bound for one robot, the larger axis, m/s^2."""
    ax, ay = abs(vx), abs(vy)
    rx = ry = 0.0
    for k in range(len(terms)):
        term = terms[k, 1] * ax ** int(terms[k, 2]) * ay ** int(terms[k, 3])
        if terms[k, 0] == 0.0:
            rx += term
        else:
            ry += term
    return max(rx, ry)


@kernel(**KERNEL)
def _governor(terms: FloatArray, vrx: float, vry: float, ox: float, oy: float, limit: float) -> float:
    """envelope.governor for one robot: lambda in [0, 1], the same bisection."""
    if not _envelope_bound(terms, vrx + ox, vry + oy) > limit:
        return 1.0
    lo, hi = 0.0, 1.0
    for _ in range(GOVERNOR_ITERATIONS):
        mid = 0.5 * (lo + hi)
        if _envelope_bound(terms, vrx + mid * ox, vry + mid * oy) <= limit:
            lo = mid
        else:
            hi = mid
    return lo


@kernel(**KERNEL)
def _growth_gain(terms: FloatArray, ax: float, ay: float) -> float:
    """envelope.growth_gain for one robot at the box corner (ax, ay), 1/s."""
    j00 = j01 = j10 = j11 = 0.0
    for k in range(len(terms)):
        c, px, py = terms[k, 1], int(terms[k, 2]), int(terms[k, 3])
        dx = c * px * ax ** (px - 1) * ay**py if px > 0 else 0.0
        dy = c * py * ax**px * ay ** (py - 1) if py > 0 else 0.0
        if terms[k, 0] == 0.0:
            j00, j01 = j00 + dx, j01 + dy
        else:
            j10, j11 = j10 + dx, j11 + dy
    return np.sqrt(j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11)  # type: ignore[no-any-return]  # numpy: Any


# --- the cell grid ----------------------------------------------------------------------------------


# --- pass 1: shape term, APF, velocity offsets -------------------------------------------------------


@kernel(**KERNEL)
def _image_beyond_reach(fp: FloatArray, sh: FloatArray, g: int, x: float, y: float, d_i: float) -> bool:
    """Whether a robot at rel = (x, y) in a region without a hole surely senses no mirror image:
    it is outside (gap <= 0), or its image lies beyond d_i (boundary_image_factor gap > d_i).

    From the squared level and sqrt instead of the two hypots that decide exactly: the slack,
    1e-9 of the distances involved, is far wider than the two forms' rounding apart (about 1e-15
    of them), so a robot this says yes to gets no push from :func:`_image_push` either; near the
    centre (level below 1e-10) the exact path decides.
    """
    qx, qy = region_frame(sh, g, x, y)
    u, w = qx * sh[g, IA], qy * sh[g, IB]
    rho2 = u * u + w * w
    if rho2 >= 1.0 + 1e-9:
        return True
    if not rho2 >= 1e-20:  # (NaN included)
        return False
    rho = np.sqrt(rho2)
    span = np.sqrt(x * x + y * y) / rho  # dist / rho_out, m
    reach = fp[IMAGE_FACTOR] * ((1.0 - rho) * span)  # to the image, m
    return reach > d_i + 1e-9 * (d_i + fp[IMAGE_FACTOR] * span)  # type: ignore[no-any-return]  # numpy: Any


@kernel(**KERNEL)
def _image_push(fp: FloatArray, sh: FloatArray, g: int, x: float, y: float, d_i: float,
                c_i: float) -> tuple[float, float]:
    """controller.boundary_image_push for one robot at rel = (x, y): its mirror images' APF push."""
    if sh[g, SHOLE] == 0.0 and _image_beyond_reach(fp, sh, g, x, y, d_i):
        return 0.0, 0.0  # (what the loop below leaves for it, without its two hypots)
    _, gx0, gy0, _, gx1, gy1 = region_gradient(sh, g, x, y, sh[g, U_OUT], sh[g, U_IN])
    rho_out, rho_in = region_levels(sh, g, x, y)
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


@kernel(**KERNEL)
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
        g0, gx0, gy0, g1, gx1, gy1 = region_gradient(sh, g, relx, rely, sh[g, S_OUT], sh[g, S_IN])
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
        cx_lo, cx_hi, cy_lo, cy_hi = cell_span(x, y, geom)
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
            cx_lo, cx_hi, cy_lo, cy_hi = cell_span(x, y, geom_o)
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


@kernel(**KERNEL)
def _axis_basis(mu: float, levels: FloatArray, w2: float, out: FloatArray, row: int) -> None:
    """out[row, k] = exp(-(mu - level_k)^2 / eta^2) for each level of one axis of the centre grid
    (eq. 19)."""
    for k in range(len(levels)):
        t = mu - levels[k]
        out[row, k] = np.exp(-(t * t) / w2)


# reductions only: their order is free, to rounding
_SUMS: JitOptions = {**KERNEL, "fastmath": {"reassoc", "nsz"}}
# The network's helpers take the weights (N, 2, n) and a robot's index, not the robot's (2, n)
# slice: in numba each slice made in a loop costs an incref and a decref (atomic), about 20 ns.


@kernel(**_SUMS)
def _dot2(w: FloatArray, i: int, phi: FloatArray, n: int) -> tuple[float, float]:
    """Phi^T phi for robot i's weights w[i] (2, n), in vector lanes."""
    fx = fy = 0.0
    for k in range(n):
        fx += w[i, 0, k] * phi[k]
        fy += w[i, 1, k] * phi[k]
    return fx, fy


@kernel(**_SUMS)
def _sum_sq(x: FloatArray, n: int) -> float:
    total = 0.0
    for k in range(n):
        total += x[k] * x[k]
    return total


@kernel(**_SUMS)
def _norm_sq(w: FloatArray, i: int, n: int) -> float:
    total = 0.0
    for k in range(n):
        total += w[i, 0, k] * w[i, 0, k] + w[i, 1, k] * w[i, 1, k]
    return total


@kernel(**KERNEL)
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


@kernel(**_SUMS)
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


@kernel(**KERNEL)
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


@kernel(**KERNEL)
def deferred_update(weights: FloatArray, idx: IntArray, na: int, saved: FloatArray, lev_nb: FloatArray,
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


@kernel(**KERNEL)
def _pass2(fp: FloatArray, ip: IntArray, va: FloatArray, idx: IntArray, na: int,
           grp: IntArray, vrefs: FloatArray, sensed_start: IntArray, sensed: IntArray,
           shape: FloatArray, apf: FloatArray, vic: FloatArray, wv: FloatArray,
           lev_nb: FloatArray, lev_tr: FloatArray, factors: FloatArray, phi: FloatArray,
           weights: FloatArray, dt: float, u_out: FloatArray,
           es_out: FloatArray, fh_out: FloatArray, deg_out: FloatArray, norm_out: FloatArray,
           defer: bool, saved: FloatArray, norm_prev: FloatArray, env_terms: FloatArray,
           env_limit: float) -> None:
    """e_iv, e_ivr, e_is (eq. 13-15), u (eq. 20) and the network with eq. (21), robot by robot.

    Over the robots that pass 1 found each robot senses (``sensed``), in its order.

    ``weights`` are updated in place. With ``defer`` they are only read (f_hat needs the weights
    before the step): each robot's errors and drive go to ``saved`` for :func:`deferred_update`,
    and the new weights' squared norm comes from the old one (``norm_prev``) without them:
    ||decay Phi + drive (x) phi||^2 =
    decay^2 ||Phi||^2 + 2 decay drive . (Phi^T phi) + |drive|^2 ||phi||^2.

    With the envelope (``env_terms`` not empty: the caller passes none when
    ``ControllerParams.envelope`` is off), the velocity offsets are first scaled by the reference
    governor (``env_limit`` = eta a_max, m/s^2) and u gets the growth feedback.
    """
    shape_velocity = ip[SHAPE_VELOCITY] != 0
    apf_velocity = ip[APF_VELOCITY] != 0
    enveloped = len(env_terms) > 0
    if enveloped and (shape_velocity or apf_velocity):
        for a in range(na):  # the reference governor on v_is + v_ic (law.paper._governed)
            g = grp[a]
            ox, oy = vic[a, 0], vic[a, 1]
            if shape_velocity:
                ox, oy = ox + shape[a, 0], oy + shape[a, 1]
            lam = _governor(env_terms, vrefs[g, 0], vrefs[g, 1], ox, oy, env_limit)
            vic[a, 0], vic[a, 1] = vic[a, 0] * lam, vic[a, 1] * lam
            if shape_velocity:
                shape[a, 0], shape[a, 1] = shape[a, 0] * lam, shape[a, 1] * lam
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
        if enveloped:  # feedback that dominates the declared growth between v_i and v_i - e_ivr
            vx, vy = va[a, 0], va[a, 1]
            gain = _growth_gain(env_terms, max(abs(vx), abs(vx - evrx)), max(abs(vy), abs(vy - evry)))
            ux, uy = ux - gain * evrx, uy - gain * evry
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


@kernel(**KERNEL)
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
    grid_build(pa, na, h, cs, cursor, order, geom)
    xs, ys = sorted_xy[0], sorted_xy[1]
    for s in range(na):
        b = order[s]
        xs[s], ys[s] = pa[b, 0], pa[b, 1]
    for g in range(n_groups):
        for s in range(na):
            in_region[g, s] = inside_region(shapes, g, xs[s] - refs[g, 0], ys[s] - refs[g, 1], tol)
    h2 = h * h
    ny = int(geom[4])
    alpha = min(1.0, dt / fp[RANGE_TAU])
    sqrt3 = np.sqrt(3.0)
    for a in range(na):
        g = grp[a]
        x, y = pa[a, 0], pa[a, 1]
        n_in = 0
        cx_lo, cx_hi, cy_lo, cy_hi = cell_span(x, y, geom)
        for cx in range(cx_lo, cx_hi + 1):
            for s in range(cs[cx * ny + cy_lo], cs[cx * ny + cy_hi + 1]):
                dx, dy = x - xs[s], y - ys[s]
                if dx * dx + dy * dy <= h2:
                    n_in += in_region[g, s]
        count = float(n_in)
        # the disc's points in the region: from its centre where that decides, else point by point
        # (called here, not through a function of both: that one cost 40 ns more per disc)
        inside = disc_shortcut(shapes, g, x, y, refs, h, tol, hdisc.shape[1])
        if inside < 0:
            inside = disc_points(shapes, g, x, y, refs, hdisc, tol)
        area = fp[PI_H2] * (inside / hdisc.shape[1])
        if count > 0 and area > 0:
            target = fp[RANGE_FACTOR] * np.sqrt(2.0 * area / (sqrt3 * max(count, 1.0)))
        else:
            target = h
        target = min(max(target, fp[RANGE_MIN]), h)
        new_ranges[idx[a]] = ra[a] + alpha * (target - ra[a])


# --- the whole step -----------------------------------------------------------------------------------------


@kernel(**KERNEL)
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
    grid_build(pa, na, radius, cs, cursor, wi[0], geoms[0])
    if len(obst):
        grid_build(obst, len(obst), fp[OBSTACLE_RANGE], cs_o, cursor_o, wi[1], geoms[1])
    return _pass1(fp, ip, pa, na, grp, shapes, refs, ra, obst, geoms[0], cs, wi[0], geoms[1], cs_o,
                  wi[1], wf[2], wf[3], wf[4], wf[6, :, 1], idx, sensed_start, sensed, pairs)


@kernel(**KERNEL)
def _second_half(fp: FloatArray, ip: IntArray, idx: IntArray, grp: IntArray, shapes: FloatArray,
                 refs: FloatArray, vrefs: FloatArray, hdisc: FloatArray, tol: float, lev_nb: FloatArray,
                 lev_tr: FloatArray, weights: FloatArray, dt: float,
                 wf: FloatArray, wi: IntArray, geoms: FloatArray, cs: IntArray, cursor: IntArray,
                 factors: FloatArray, phi: FloatArray, sorted_xy: FloatArray, in_region: IntArray,
                 defer: bool, sensed_start: IntArray, sensed: IntArray,
                 saved: FloatArray, norm_prev: FloatArray, u: FloatArray, e_s: FloatArray,
                 f_hat: FloatArray, degree: FloatArray, norm: FloatArray,
                 out_ranges: FloatArray, new_ranges: FloatArray, env_terms: FloatArray,
                 env_limit: float) -> None:
    """Second half: pass 2 (errors, law, network and eq. 21) and the adaptive range rule, into the
    caller's arrays (u, e_s, f_hat, degree, norm, out_ranges zeroed; new_ranges the old ranges)."""
    na = len(idx)
    pa, ra = wf[0], wf[6, :, 0]
    _pass2(fp, ip, wf[1], idx, na, grp, vrefs, sensed_start, sensed, wf[2], wf[3], wf[4], wf[5],
           lev_nb, lev_tr, factors, phi, weights, dt, u, e_s, f_hat, degree, norm, defer, saved,
           norm_prev, env_terms, env_limit)
    for a in range(na):
        out_ranges[idx[a]] = ra[a]
    if ip[ADAPTIVE] != 0 and na:
        _adaptive_ranges(fp, pa, na, grp, shapes, refs, ra, hdisc, tol, dt, geoms[2], cs, cursor,
                         wi[0], sorted_xy, in_region, idx, new_ranges)


@kernel(**KERNEL)
def step_kernel(fp: FloatArray, ip: IntArray, pos: FloatArray, vel: FloatArray, idx: IntArray,
                 grp: IntArray, shapes: FloatArray, refs: FloatArray, vrefs: FloatArray,
                 ranges_all: FloatArray, obst: FloatArray, hdisc: FloatArray, tol: float,
                 lev_nb: FloatArray, lev_tr: FloatArray, weights: FloatArray, dt: float, defer: bool,
                 u: FloatArray, e_s: FloatArray, f_hat: FloatArray, degree: FloatArray,
                 norm: FloatArray, out_ranges: FloatArray, new_ranges: FloatArray, wf: FloatArray,
                 wi: IntArray, geoms: FloatArray, cs: IntArray, cursor: IntArray, cs_o: IntArray,
                 cursor_o: IntArray, factors: FloatArray, phi: FloatArray, sorted_xy: FloatArray,
                 in_region: IntArray, sensed_start: IntArray, sensed: IntArray, pairs: IntArray,
                 saved: FloatArray, norm_prev: FloatArray, env_terms: FloatArray, env_limit: float) -> int:
    """A whole step in one call (each call from Python costs about 60 ns per array argument):
    :func:`_first_half`, then :func:`_second_half`; the workspace's arrays last, as
    :attr:`_Workspace.scratch` holds them, then the envelope's terms and limit. Returns the number
    of pairs, or -1 when the neighbour lists are too short: nothing but pass 1's scratch has then
    been written (the weights not yet updated), and the caller grows the lists and calls again.

    The kernels return no arrays: boxing one runs Python code (numba unpickles its dtype) where a
    Ctrl-C would land as a SystemError instead of a KeyboardInterrupt.
    """
    n_pairs = _first_half(fp, ip, pos, vel, idx, grp, shapes, refs, ranges_all, obst, wf, wi, geoms, cs,
                          cursor, cs_o, cursor_o, sensed_start, sensed, pairs)
    if n_pairs >= 0:
        _second_half(fp, ip, idx, grp, shapes, refs, vrefs, hdisc, tol, lev_nb, lev_tr, weights, dt, wf, wi,
                     geoms, cs, cursor, factors, phi, sorted_xy, in_region, defer, sensed_start, sensed,
                     saved, norm_prev, u, e_s, f_hat, degree, norm, out_ranges, new_ranges, env_terms,
                     env_limit)
    return n_pairs


# --- packing ------------------------------------------------------------------------------------


@functools.lru_cache(maxsize=16)
def pack_params(params: ControllerParams) -> tuple[FloatArray, IntArray, FloatArray, FloatArray,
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
    # the reference's points, scaled as it does; (2, K)
    hdisc = np.ascontiguousarray((h * regions.UNIT_DISC).T)
    for arr in (fp, ip, lev_nb, lev_tr, hdisc):
        arr.flags.writeable = False
    return fp, ip, lev_nb, lev_tr, hdisc
