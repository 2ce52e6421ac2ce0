"""The per-sample metrics of :mod:`swarm_mj.metrics.sampler`, compiled with numba: the same numbers in
one pass.

Pure numpy and numba; imports neither mujoco nor rerun. :meth:`swarm_mj.metrics.sampler.MetricSampler.sample`
runs once per control step. Written with numpy it is dozens of small array calls (the region tests,
masks, norms, ``np.unique``, the neighbour search for the minimum distance): about 375 us per sample
at 100 robots, mostly call overhead, and at 10,000 robots the neighbour search's sorting and
temporary arrays. This kernel computes every metric that is not a coverage metric, a contact count
or a merge time in one loop over the robots plus a cell-grid search for the closest pair, with no
allocation. It applies where every region is basic (:func:`swarm_mj.geometry.regions.is_basic`); the numpy
code in :mod:`swarm_mj.metrics.sampler` stays the readable reference and runs for compound regions, and
``tests/metrics/test_metric_kernels.py`` holds the two equal on samples captured from real runs.

The region tests (``inside_region``, ``region_levels``, ``region_frame``), the shape rows and the cell
grid are :mod:`swarm_mj.law.paper_compiled`'s and the plant's f(v) is :mod:`swarm_mj.plant.kernels`';
they are called, not copied. numba's cache keys a function on its own file only: after editing one of
those helpers, touch this file (or clear ``__pycache__``) so that its cached machine code is rebuilt.

Sums run robot by robot, numpy's pairwise: means agree with the reference to rounding (relative
1e-15 at 100 robots, at most n eps in general); counts, maxima and minima agree exactly.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from swarm_mj import _jit_cache  # noqa: F401  (before any @njit: the kernels' cache stamp)
from swarm_mj._jit import KERNEL, kernel
from swarm_mj.geometry import regions
from swarm_mj.geometry.kernels import (
    SA,
    SA_IN,
    SB,
    SB_IN,
    SHOLE,
    SSIZE,
    cell_span,
    disc_points,
    disc_shortcut,
    grid_build,
    inside_region,
    region_frame,
    region_levels,
    shape_row,
)
from swarm_mj.plant.kernels import unknown_dynamics
from swarm_mj.types import FloatArray, IntArray

# Slots of the scalar parameters (see MetricKernel) and of the result row.
MASS, FORCE_LIMIT, RADIUS, METRIC_RANGE, TOLERANCE = range(5)
HAVE_OUT, HAVE_RANGES, HAVE_NORMS, F_MODEL = range(4)
RESULT_NAMES = ("inside_fraction", "max_violation", "min_distance", "control_effort", "wall_penetrations",
                "pillar_clearance", "mean_speed_error", "consensus_error", "weight_norm", "estimation_error",
                "estimation_error_isolated", "saturated_fraction", "live_robots", "density", "mean_range")


@kernel(**KERNEL)
def _violation(sh: FloatArray, g: int, x: float, y: float) -> float:
    """regions.violation of one robot of group g (row g of the shape table ``sh``) at
    rel = (x, y), m: the level outside times the local radius."""
    qx, qy = region_frame(sh, g, x, y)
    # clearly inside (squared levels 1e-12 from the boundary, far beyond hypot's rounding): both
    # terms are max(0, ...) = 0 exactly, without the three hypot calls
    u, w = qx / sh[g, SA], qy / sh[g, SB]
    if u * u + w * w < 1.0 - 1e-12:
        if sh[g, SHOLE] == 0.0:
            return 0.0
        ui, wi = qx / sh[g, SA_IN], qy / sh[g, SB_IN]
        if ui * ui + wi * wi > 1.0 + 1e-12:
            return 0.0
    rho_out, rho_in = region_levels(sh, g, x, y)
    dist = np.hypot(qx, qy)
    theta_r = dist / max(rho_out, 1e-300) if rho_out > 1e-12 else sh[g, SSIZE]
    out = max(0.0, rho_out - 1.0) * theta_r
    if sh[g, SHOLE] != 0.0:
        r_in = dist / max(rho_in, 1e-300) if rho_in > 1e-12 else min(sh[g, SA_IN], sh[g, SB_IN])
        out = out + max(0.0, 1.0 - rho_in) * r_in
    return out  # type: ignore[no-any-return]  # numpy: Any


@kernel(**KERNEL)
def _closest_pair(pa: FloatArray, na: int, cutoff: float, cs: IntArray, cursor: IntArray, order: IntArray,
                  geom: FloatArray) -> float:
    """Smallest squared distance between two of the first ``na`` points, m^2, or inf when no pair
    lies within ``cutoff`` (pairs farther apart may or may not be seen: callers cap at cutoff)."""
    grid_build(pa, na, cutoff, cs, cursor, order, geom)
    ny = int(geom[4])
    best = np.inf
    for a in range(na):
        x, y = pa[a, 0], pa[a, 1]
        cx_lo, cx_hi, cy_lo, cy_hi = cell_span(x, y, geom)
        for cx in range(cx_lo, cx_hi + 1):
            for c in range(cx * ny + cy_lo, cx * ny + cy_hi + 1):
                for k in range(cs[c], cs[c + 1]):
                    b = order[k]
                    if b > a:  # each pair once
                        dx = x - pa[b, 0]
                        dy = y - pa[b, 1]
                        d2 = dx * dx + dy * dy
                        if d2 < best:
                            best = d2
    return best


@kernel(**KERNEL)
def any_across(group: IntArray, pi: IntArray, pj: IntArray) -> bool:
    """Whether a pair joins robots of two groups (``np.any(group[pi] != group[pj])``)."""
    for k in range(len(pi)):
        if group[pi[k]] != group[pj[k]]:
            return True
    return False


@kernel(**KERNEL)
def per_sample(p: FloatArray, v: FloatArray, active: NDArray[np.bool_], group: IntArray, shapes: FloatArray,
               refs: FloatArray, v_refs: FloatArray, label: IntArray, areas: FloatArray, force: FloatArray,
               e_s: FloatArray, f_hat: FloatArray, degree: FloatArray, ranges: FloatArray,
               norms: FloatArray, pair_i: IntArray, pair_j: IntArray, wall_lo: FloatArray,
               wall_hi: FloatArray, pillars: FloatArray, fp: FloatArray, ip: IntArray, f_c: FloatArray,
               pa: FloatArray, cs: IntArray, cursor: IntArray, order: IntArray, geom: FloatArray,
               used: NDArray[np.bool_], res: FloatArray) -> None:  # pragma: no cover - compiled
    """One sample of the metrics named in RESULT_NAMES, written into ``res`` in that order.

    Args:
        p, v: All positions and velocities, (N, 2), m and m/s.
        active: Live robots, (N,).
        group: Group of each robot, (N,).
        shapes: Each group's region as a row of :func:`swarm_mj.geometry.kernels.shape_row`, (G, 17).
        refs, v_refs: Each group's reference point and velocity, (G, 2).
        label: Each group's formation label (a group index), (G,).
        areas: Each group's region area, (G,), m^2.
        force: The forces the motors are asked for, (N, 2), N.
        e_s, f_hat, degree, ranges, norms: The law's internals, (N, 2), (N, 2), (N,), (N,), (N,),
            read only where ``ip`` says they exist.
        pair_i, pair_j: The pairs the law sensed, (P,) each.
        wall_lo, wall_hi: Wall corners, (W, 2), m.
        pillars: Pillar centres and radii, (K, 3), m.
        fp: MASS, FORCE_LIMIT, RADIUS, METRIC_RANGE, TOLERANCE.
        ip: HAVE_OUT, HAVE_RANGES, HAVE_NORMS, F_MODEL (0/1 flags, the plant_kernels model switch).
        f_c: The plant's f(v) coefficients (plant_kernels.DYNAMICS_KERNELS order).
        pa, cs, cursor, order, geom: Scratch for the live positions and their cell grid.
        used: Scratch, (G,).
        res: Output, (len(RESULT_NAMES),).
    """
    nan = np.nan
    mass, limit, tol, reach = fp[MASS], fp[FORCE_LIMIT], fp[TOLERANCE], fp[METRIC_RANGE]
    have_out, have_ranges, have_norms = ip[HAVE_OUT] != 0, ip[HAVE_RANGES] != 0, ip[HAVE_NORMS] != 0
    n = p.shape[0]
    used[:] = False
    n_live = n_inside = n_sat = n_wall = n_iso = 0
    worst = -np.inf  # max violation
    effort = speed = consensus = est = est_iso = norm_sum = range_sum = 0.0
    range_min = np.inf
    clearance = np.inf
    for i in range(n):
        if not active[i]:
            continue
        x, y = p[i, 0], p[i, 1]
        pa[n_live, 0], pa[n_live, 1] = x, y
        n_live += 1
        g = group[i]
        used[label[g]] = True
        relx, rely = x - refs[g, 0], y - refs[g, 1]
        if inside_region(shapes, g, relx, rely, tol):  # the table and the row's index: no row views
            n_inside += 1
        viol = _violation(shapes, g, relx, rely)
        if viol != viol:  # np.max keeps a NaN: so does this (NaN > x is False from then on)
            worst = nan
        elif viol > worst:
            worst = viol
        fx, fy = force[i, 0], force[i, 1]
        ax = min(max(fx, -limit), limit) / mass  # applied acceleration, m/s^2
        ay = min(max(fy, -limit), limit) / mass
        effort += ax * ax + ay * ay
        if abs(fx) >= limit or abs(fy) >= limit:
            n_sat += 1
        dx, dy = v[i, 0] - v_refs[g, 0], v[i, 1] - v_refs[g, 1]
        speed += np.sqrt(dx * dx + dy * dy)
        for w in range(wall_lo.shape[0]):
            if wall_lo[w, 0] < x < wall_hi[w, 0] and wall_lo[w, 1] < y < wall_hi[w, 1]:
                n_wall += 1
                break
        for k in range(pillars.shape[0]):
            qx, qy = x - pillars[k, 0], y - pillars[k, 1]
            clearance = min(clearance, np.sqrt(qx * qx + qy * qy) - pillars[k, 2])
        if have_out:
            consensus += e_s[i, 0] * e_s[i, 0] + e_s[i, 1] * e_s[i, 1]
            f0, f1 = unknown_dynamics(ip[F_MODEL], f_c, v[i, 0], v[i, 1])
            ex, ey = f_hat[i, 0] - f0, f_hat[i, 1] - f1
            est += ex * ex + ey * ey
            if degree[i] == 0.0:
                n_iso += 1
                est_iso += ex * ex + ey * ey
            if have_ranges:
                range_sum += ranges[i]
                range_min = min(range_min, ranges[i])
            if have_norms:
                norm_sum += norms[i]
    # the minimum distance, capped at the metric range: over the law's pairs where every live robot
    # senses at least that far (they then hold every closer pair), else over a grid of live robots
    if have_out and have_ranges and n_live > 0 and range_min >= reach:
        closest2 = np.inf
        for k in range(len(pair_i)):
            dx, dy = p[pair_i[k], 0] - p[pair_j[k], 0], p[pair_i[k], 1] - p[pair_j[k], 1]
            closest2 = min(closest2, dx * dx + dy * dy)
    else:
        closest2 = _closest_pair(pa, n_live, reach, cs, cursor, order, geom)
    closest = np.sqrt(closest2)  # sqrt is monotonic and correctly rounded: the smallest norm
    area = 0.0
    for f in range(len(used)):  # ascending labels, as np.unique lists them
        if used[f]:
            area += areas[f]
    live = float(n_live)
    res[0] = n_inside / live if n_live else nan
    res[1] = worst if n_live else nan
    res[2] = min(closest, reach)
    res[3] = effort / live if n_live else 0.0
    res[4] = n_wall
    res[5] = clearance - fp[RADIUS] if pillars.shape[0] and n_live else nan
    res[6] = speed / live if n_live else nan
    res[7] = np.sqrt(consensus / live) if have_out and n_live else nan
    res[8] = np.sqrt(norm_sum) if have_out and have_norms else nan
    res[9] = np.sqrt(est / live) if have_out and n_live else nan
    res[10] = np.sqrt(est_iso / n_iso) if have_out and n_iso else nan
    res[11] = n_sat / live if n_live else nan
    res[12] = live
    res[13] = n_inside / area if area > 0.0 else nan
    res[14] = range_sum / live if have_out and have_ranges and n_live else nan


# --- coverage (swarm_mj.metrics.coverage): nearest sites of many grid points ----------------------------


@kernel(**KERNEL)
def _cell_nearest(x: float, y: float, sites: FloatArray, cs: IntArray, order: IntArray, cc: int,
                  best: float, who: int) -> tuple[float, int]:
    """The smaller of ``best`` and the squared distance from (x, y) to the sites of cell cc, with
    the site it belongs to (``who`` when ``best`` stays)."""
    for m in range(cs[cc], cs[cc + 1]):
        b = order[m]
        dx = x - sites[b, 0]
        dy = y - sites[b, 1]
        d2 = dx * dx + dy * dy
        if d2 < best:
            best = d2
            who = b
    return best, who


@kernel(**KERNEL)
def _nearest_within(points: FloatArray, sites: FloatArray, cell: float, cap: FloatArray, cs: IntArray,
                    cursor: IntArray, order: IntArray, geom: FloatArray,
                    out: FloatArray, owner: IntArray) -> None:  # pragma: no cover - compiled
    """out[q] = min(cap[q], distance from points[q] to its nearest site), m, exactly, and owner[q]
    that site's index (-1 where none lies within the cap).

    The sites are counting-sorted into cells at least ``cell`` wide; each point visits the rings
    of cells around its own, outward, until every unvisited site is farther than both the nearest
    found and its cap (a site in ring k + 1 or beyond is at least k cells away).
    """
    ns = sites.shape[0]
    grid_build(sites, ns, cell, cs, cursor, order, geom)
    x0, y0, c, nx, ny = geom[0], geom[1], geom[2], int(geom[3]), int(geom[4])
    for q in range(points.shape[0]):
        x, y = points[q, 0], points[q, 1]
        limit = cap[q]
        best = np.inf  # squared, m^2
        who = -1
        fx, fy = np.floor((x - x0) / c), np.floor((y - y0) / c)
        if ns == 0 or not (np.isfinite(fx) and np.isfinite(fy)):
            out[q] = min(np.inf, limit)
            owner[q] = -1
            continue
        cx = int(min(max(fx, -1e15), 1e15))
        cy = int(min(max(fy, -1e15), 1e15))
        k = max(0, -cx, cx - (nx - 1), -cy, cy - (ny - 1))  # the first ring that reaches the grid
        while True:
            lo_x, hi_x, lo_y, hi_y = cx - k, cx + k, cy - k, cy + k
            for i in range(max(lo_x, 0), min(hi_x, nx - 1) + 1):
                if i == lo_x or i == hi_x:  # a whole column of the ring
                    for j in range(max(lo_y, 0), min(hi_y, ny - 1) + 1):
                        best, who = _cell_nearest(x, y, sites, cs, order, i * ny + j, best, who)
                else:  # its top and bottom cells
                    if 0 <= lo_y < ny:
                        best, who = _cell_nearest(x, y, sites, cs, order, i * ny + lo_y, best, who)
                    if 0 <= hi_y < ny:
                        best, who = _cell_nearest(x, y, sites, cs, order, i * ny + hi_y, best, who)
            reach = k * c * (1.0 - 1e-9)  # every site not yet visited is at least this far, m
            if best <= reach * reach or reach >= limit:
                break
            if lo_x <= 0 and hi_x >= nx - 1 and lo_y <= 0 and hi_y >= ny - 1:
                break  # the whole grid seen
            k += 1
        d = np.sqrt(best)
        out[q] = min(d, limit)
        owner[q] = who if d <= limit else -1


def _nearest(points: FloatArray, sites: FloatArray, cell: float,
             cap: FloatArray | None) -> tuple[FloatArray, IntArray]:
    """Distances (K,) and indices (K,) of each point's nearest site, through _nearest_within."""
    points = np.ascontiguousarray(points, dtype=np.float64)
    sites = np.ascontiguousarray(sites, dtype=np.float64)
    ns = len(sites)
    cells = 4 * ns + 64
    out = np.empty(len(points))
    owner = np.empty(len(points), dtype=np.int64)
    limit = np.full(len(points), np.inf) if cap is None else np.ascontiguousarray(cap, dtype=np.float64)
    _nearest_within(points, sites, float(cell), limit, np.zeros(cells + 1, dtype=np.int64),
                    np.zeros(cells, dtype=np.int64), np.zeros(max(ns, 1), dtype=np.int64), np.zeros(5), out,
                    owner)
    return out, owner


def nearest_distance(points: FloatArray, sites: FloatArray, cell: float,
                     cap: FloatArray | None = None) -> FloatArray:
    """Distance from each point (K, 2) to its nearest site (N, 2), m, (K,), exactly; inf with no
    site. With ``cap`` (K,), min(cap, distance): the search stops at the cap. The compiled
    counterpart of :func:`swarm_mj.geometry.neighbors.nearest_distance` (its reference), same cell width."""
    return _nearest(points, sites, cell, cap)[0]


def nearest_site(points: FloatArray, sites: FloatArray, cell: float) -> IntArray:
    """Index of each point's (K, 2) nearest site (N, 2), (K,); -1 with no site. Of sites at the
    same distance, whichever the cell search meets first."""
    return _nearest(points, sites, cell, None)[1]


@kernel(**KERNEL)
def _kth_nearest(p: FloatArray, k: int, cell: float, cs: IntArray, cursor: IntArray, order: IntArray,
                 geom: FloatArray, top: FloatArray, out: FloatArray) -> None:  # pragma: no cover
    """out[i] = distance from p[i] to its k-th nearest other point, m, exactly (rings of cells
    outward, as in _nearest_within, until the k-th nearest found is nearer than every unvisited
    point); ``top`` is scratch of length k."""
    n = p.shape[0]
    grid_build(p, n, cell, cs, cursor, order, geom)
    x0, y0, c, nx, ny = geom[0], geom[1], geom[2], int(geom[3]), int(geom[4])
    for a in range(n):
        x, y = p[a, 0], p[a, 1]
        top[:] = np.inf  # the k smallest squared distances so far, ascending
        cx = min(max(int((x - x0) / c), 0), nx - 1)  # as grid_build files it
        cy = min(max(int((y - y0) / c), 0), ny - 1)
        r = 0
        while True:
            for i in range(max(cx - r, 0), min(cx + r, nx - 1) + 1):
                whole = i == cx - r or i == cx + r
                for j in range(max(cy - r, 0), min(cy + r, ny - 1) + 1):
                    if not whole and j != cy - r and j != cy + r:
                        continue
                    cc = i * ny + j
                    for m in range(cs[cc], cs[cc + 1]):
                        b = order[m]
                        if b == a:
                            continue
                        dx = x - p[b, 0]
                        dy = y - p[b, 1]
                        d2 = dx * dx + dy * dy
                        if d2 < top[k - 1]:  # insert, keeping top sorted
                            s = k - 1
                            while s > 0 and top[s - 1] > d2:
                                top[s] = top[s - 1]
                                s -= 1
                            top[s] = d2
            reach = r * c * (1.0 - 1e-9)  # every point not yet visited is at least this far, m
            if top[k - 1] <= reach * reach:
                break
            if cx - r <= 0 and cx + r >= nx - 1 and cy - r <= 0 and cy + r >= ny - 1:
                break  # the whole grid seen
            r += 1
        out[a] = np.sqrt(top[k - 1])


def kth_nearest(p: FloatArray, k: int) -> FloatArray:
    """Distance from each point of p (N, 2) to its k-th nearest other point, m, (N,), exactly
    (inf when there are k or fewer points); the compiled search of
    :func:`swarm_mj.metrics.coverage.knn_density`."""
    p = np.ascontiguousarray(p, dtype=np.float64)
    n = len(p)
    out = np.empty(n)
    if n == 0:
        return out
    span = np.ptp(p, axis=0) if n > 1 else np.zeros(2)
    # cells of about three points each where the swarm is even (the grid widens itself if too many)
    cell = float(np.sqrt(3.0 * max(span[0], 1e-9) * max(span[1], 1e-9) / n))
    cells = 4 * n + 64
    _kth_nearest(p, k, cell, np.zeros(cells + 1, dtype=np.int64), np.zeros(cells, dtype=np.int64),
                 np.zeros(n, dtype=np.int64), np.zeros(5), np.zeros(k), out)
    return out


@kernel(**KERNEL)
def _disc_shares(rel: FloatArray, r_k: FloatArray, sh: FloatArray, disc: FloatArray, hdisc: FloatArray,
                 out: FloatArray) -> None:  # pragma: no cover - compiled
    """out[i] = share of the disc points rel[i] + r_k[i] disc_k that lie in the region (tolerance
    0), as coverage.knn_density's ``regions.inside`` counts them (the adaptive range rule's count:
    geometry.kernels.disc_shortcut decides whole discs from the centre, geometry.kernels.disc_points the rest
    point by point); ``sh`` is a one-row shape table, ``hdisc`` (2, K) scratch."""
    zero = np.zeros((1, 2))
    k_pts = disc.shape[0]
    for i in range(rel.shape[0]):
        h = r_k[i]
        count = disc_shortcut(sh, 0, rel[i, 0], rel[i, 1], zero, h, 0.0, k_pts)
        if count < 0:
            for k in range(k_pts):
                hdisc[0, k] = h * disc[k, 0]
                hdisc[1, k] = h * disc[k, 1]
            count = disc_points(sh, 0, rel[i, 0], rel[i, 1], zero, hdisc, 0.0)
        out[i] = count / k_pts


def disc_shares(shape: regions.Shape, rel: FloatArray, r_k: FloatArray, disc: FloatArray) -> FloatArray:
    """Share of each robot's disc (radius r_k[i] about rel[i], sampled by the unit-disc points
    ``disc`` (K, 2)) inside a basic region, (N,); the compiled count of coverage.knn_density."""
    out = np.empty(len(rel))
    _disc_shares(np.ascontiguousarray(rel, dtype=np.float64), np.ascontiguousarray(r_k, dtype=np.float64),
                 np.array([shape_row(shape, "unit_gradient")]), np.ascontiguousarray(disc, dtype=np.float64),
                 np.empty((2, len(disc))), out)
    return out


_WARM = False


def warm_up() -> None:
    """Load (or, the first time, compile) every kernel with the argument types the sampler and
    coverage pass, once per process, so that the step loop's first sample does not pay for it."""
    global _WARM
    if _WARM:
        return
    f1, f2, i1 = np.zeros(1), np.zeros((1, 2)), np.zeros(1, dtype=np.int64)
    per_sample(f2, f2, np.ones(1, dtype=np.bool_), i1, np.ones((1, 13)), f2, f2, i1, f1, f2, f2, f2, f1,
               f1, f1, i1, i1, f2, f2, np.zeros((0, 3)), np.ones(5), np.zeros(4, dtype=np.int64), f1,
               f2, np.zeros(70, dtype=np.int64), np.zeros(69, dtype=np.int64), i1, np.zeros(5),
               np.zeros(1, dtype=np.bool_), np.zeros(len(RESULT_NAMES)))
    any_across(i1, i1, i1)
    nearest_distance(f2, f2, 1.0)
    grid = np.zeros((1, 2))
    grid.flags.writeable = False  # coverage's cached grids are read-only: numba types them apart
    nearest_distance(grid, f2, 1.0)
    kth_nearest(np.arange(16.0).reshape(8, 2), 6)
    disc_shares(regions.Shape(1.0, 1.0), f2, f1 + 0.5, np.zeros((4, 2)))
    _WARM = True
