"""The adaptive neural-network shape controller of Lan et al. (2018), eq. (5)-(21).

Pure numpy, vectorised over robots, functional: :func:`step` maps (params, state, observation) to
the control input and the next state and mutates nothing (unless the caller asks for the weights
to be updated in place). The state is the RBF weights and the detection ranges.

Control law (eq. 20), per robot i::

    u_i = -k_v e_is - Phi_i^T phi(mu_i) - k_g grad G_i - k_q grad Psi_i

with e_is = e_iv + beta e_ivr (eq. 13-15), the region potential gradient grad G_i (eq. 5-7), the
APF gradient grad Psi_i over the neighbour set (eq. 9-12), and the RBF network (eq. 18-19) whose
weights follow the adaptive law (eq. 21)::

    dPhi_i/dt = gamma [phi(mu_i) e_is^T (d_i + beta) - k_F Phi_i]

How the shape term enters is a choice (``shape_mode``):

- ``"force"`` is eq. (20) as written, with |k_g grad G_i| bounded by ``shape_accel_max``.
- ``"velocity"`` (the default) turns the bounded shape term into a velocity offset inside the
  region-tracking error (eq. 14)::

      v_is  = -sat(k_g grad G_i)          (|v_is| <= shape_speed_max)
      e_ivr = v_i - v_r - v_is

  so that u_i still holds the term k_v beta v_is (a bounded shape action), but the adaptive law no
  longer learns to cancel it: with the paper's leakage the network settles into a velocity-feedback
  gain ||phi||^2 (d_i + beta) / k_F, and in ``"force"`` mode that gain also brakes every robot that
  the shape term pulls toward the region. Inside the region grad G_i = 0 and both modes are exactly
  eq. (20)-(21). The README has the study behind this choice.

Detection range (§3.2: d "can be adjusted according to different target formation adaptively").
With ``range_mode="fixed"`` every robot uses ``detection_range``. With ``"adaptive"`` each robot
sets its own d_i from what it senses (decentralised; see :func:`adaptive_ranges`): N robots that
repel out to d settle about d apart, and a hexagonal packing at spacing d covers (sqrt(3)/2) d^2 per
robot, so the spacing that fills a region of area A with N robots is d* = sqrt(2 A / (sqrt(3) N)).
Robot i does not know N; it estimates the formation's density near itself, rho_i = n_i / A_i (n_i:
robots it senses within the horizon h that lie in its region, itself included; A_i: the area of its
sensing disc that lies in the region, which it can compute because it knows the region), and
targets d_i = kappa sqrt(2 / (sqrt(3) rho_i)). With kappa >= 1 the swarm is under slight pressure: it
spreads until its density is N / A, which only the region's boundary stops, so it fills the region
evenly. When robots fail, the survivors' rho_i drops and their d_i grows by sqrt(N / N_survivors).

How the APF enters is a choice too (``apf_mode``). ``"force"`` adds u_i^c = -k_q grad Psi_i to
u_i (eq. 12, 20). Pushing a robot relative to its neighbours then raises e_iv, and both k_v e_is
and the network resist it: with the paper's leakage the weights settle where Phi_i^T phi is about
(||phi||^2 (d_i + beta) / k_F) e_is, about 5 (d_i + beta) 1/s for the default centres (20 with
the earlier 441; ||phi(0)||^2 = 2.61 against 10.14), so a
crowd moves through itself like a very viscous fluid (holes left by failed robots closed at
centimetres per second). ``"velocity"`` turns the push into a bounded velocity offset v_ic, a
gradient flow on the APF potential, and measures eq. (13)-(14) about each robot's own formation
velocity v_r + v_is + v_ic::

    e_iv  = sum_j [(v_i - v_is - v_ic) - (v_j - v_js - v_jc)]
    e_ivr = v_i - v_r - v_is - v_ic

so a robot that moves as its region and APF terms ask has e_is = 0 and nothing resists it. Robots
share v_j - v_js - v_jc instead of v_j. With v_is = v_ic = 0 (inside the region, no neighbour
within d) this is eq. (13)-(14) exactly. Sharing v_j - v_jc alone (v_js left in) let the robots
already inside hold back each one coming in: its consensus error sum_j v_is asked it to slow to
about beta / (d_i + beta) of its shape speed, and the swarm was 83-84% inside at t = 10 s in
narrow_space (README: "One law").

Pillars (static obstacles with a radius, ``Observation.pillars``) are sensed as the APF's sources
too: eq. (9)-(12) applied to the nearest point of each pillar's surface within ``obstacle_range``
(:func:`pillar_push`), added to robot i's own APF term before it becomes v_ic, so that the
consensus of eq. (13)-(14) does not pull a robot back onto a pillar it steers around. Pillars are
not neighbours: they send no velocity and count for no degree or density. Without pillars the step
is exactly what it was before they existed.

The actuator envelope (``envelope``, not in the paper, whose plant has no force limit): with
``Observation.envelope`` (the force limit over the mass and the plant's declared growth, never f_i
itself) the velocity offsets v_is + v_ic are scaled down where the velocity they ask for would let
the plant's declared bound take more than ``envelope_share`` of the actuators (a reference
governor), and u_i gets -L_i e_ivr, a feedback whose gain L_i bounds the plant's Jacobian between
v_i and the command, so that no robot meets the finite-time escape of the paper's f_i. Inside a
formed swarm at the paper's 5 m/s along x, L_i is 0.2 1/s against k_v beta = 8 1/s. See
:mod:`swarm_mj.law.envelope` and ``docs/envelope.md``.

Decisions the paper leaves open are fields of :class:`ControllerParams`; see the README for the
evidence behind the defaults.
"""

from __future__ import annotations

from typing import NamedTuple, cast

import numpy as np
from numpy.typing import NDArray

from swarm_mj.geometry import regions
from swarm_mj.geometry.neighbors import neighbor_pairs
from swarm_mj.law import envelope as env
from swarm_mj.law.params import ControllerParams, rbf_centres
from swarm_mj.types import BoolArray, FloatArray, IntArray


class ControllerState(NamedTuple):
    """Explicit controller state.

    Attributes:
        weights: RBF weights Phi_hat, (N, n, 2).
        ranges: Detection ranges d_i, (N,), m; None means ``detection_range`` for all.
    """

    weights: FloatArray
    ranges: FloatArray | None = None


class Observation(NamedTuple):
    """What the robots sense and know at one control step.

    Attributes:
        positions: p_i, (N, 2), m.
        velocities: v_i, (N, 2), m/s.
        ref_position: p_r, (2,), m; with ``group``, one row per group, (G, 2).
        ref_velocity: v_r, (2,), m/s; with ``group``, (G, 2).
        shape: The desired region at this time (a basic or a compound one, see
            :mod:`swarm_mj.geometry.regions`); with ``group``, a tuple of G regions.
        active: Robots that run the controller and can be sensed, (N,); others are ignored.
        group: Group of each robot, (N,), indexing the rows of the reference and shapes; None for
            one region for all.
        obstacle: Bodies that are not formation members but that the survivors' range sensors see
            (robots that failed inert), (N,); the APF repels them within ``obstacle_range``.
        pillars: Static pillars the range sensors see, (K, 3): centre x, y and radius, m; the APF
            repels the nearest point of each pillar's surface within ``obstacle_range`` (see
            :func:`pillar_push`). None or (0, 3) for none.
        envelope: The actuators' limit and the plant's declared growth
            (:class:`swarm_mj.law.envelope.Envelope`), for ``ControllerParams.envelope``; None (or no
            terms) leaves the law without it.
    """

    positions: FloatArray
    velocities: FloatArray
    ref_position: FloatArray
    ref_velocity: FloatArray
    shape: regions.Region | tuple[regions.Region, ...]
    active: BoolArray
    group: IntArray | None = None
    obstacle: BoolArray | None = None
    pillars: FloatArray | None = None
    envelope: env.Envelope | None = None


class ControlOutput(NamedTuple):
    """The control input and the intermediate terms, for metrics.

    Attributes:
        u: Control input u_i of eq. (20), (N, 2), m/s^2; zero for inactive robots.
        e_s: Velocity error e_is of eq. (15), (N, 2), m/s.
        f_hat: Network estimate Phi_i^T phi(mu_i) of f_i, (N, 2), m/s^2.
        degree: Neighbour count d_i, (N,).
        pairs: Neighbour pairs (i, j) among all robots, each (P,) (i or j senses the other).
        ranges: Detection range d_i used at this step, (N,), m (0 for inactive robots).
        weight_norm_sq: ||Phi_i||^2 after this step, (N,) (0 for inactive robots).
    """

    u: FloatArray
    e_s: FloatArray
    f_hat: FloatArray
    degree: FloatArray
    pairs: tuple[NDArray[np.int64], NDArray[np.int64]]
    ranges: FloatArray | None = None
    weight_norm_sq: FloatArray | None = None


def initial_state(params: ControllerParams, n_robots: int) -> ControllerState:
    """Zero RBF weights, as the paper starts; every detection range at ``detection_range``."""
    n = len(rbf_centres(params))
    # (N, n, 2) with the centre axis contiguous in memory (a transposed (N, 2, n) array): the
    # adaptive law's outer product and the network's output then run on rows of n floats
    weights = np.zeros((n_robots, 2, n)).transpose(0, 2, 1)
    return ControllerState(weights=weights, ranges=np.full(n_robots, params.detection_range))


def bounded(x: FloatArray, bound: float) -> FloatArray:
    """Scale each row of x (N, 2) down to norm <= bound, keeping its direction."""
    if not np.isfinite(bound):
        return x
    norm = np.linalg.norm(x, axis=1, keepdims=True)
    return cast(FloatArray, x * np.minimum(1.0, bound / np.maximum(norm, 1e-300)))  # numpy: Any


def shape_term(params: ControllerParams, shape: regions.Region, rel: FloatArray) -> FloatArray:
    """Bounded region-shape term -k_g grad G_i (eq. 5-7), (N, 2).

    In ``"force"`` mode this is u_i^s of eq. (7) in m/s^2, bounded by ``shape_accel_max``; in
    ``"velocity"`` mode it is the velocity offset v_is in m/s, bounded by ``shape_speed_max``.
    """
    raw = -params.k_g * regions.potential_gradient(shape, rel, params.objective_scale)
    bound = params.shape_speed_max if params.shape_mode == "velocity" else params.shape_accel_max
    return bounded(raw, bound)


def yield_weight(params: ControllerParams, nearest: FloatArray | None) -> FloatArray | float:
    """How much of the opposing APF a robot outside drops, from its nearest sensed neighbour's
    distance (m, inf for none): 1 beyond 2 c_y, 0 within c_y, linear between
    (c_y = ``apf_yield_clearance``; 1 everywhere when it is 0 or ``nearest`` is None)."""
    c = params.apf_yield_clearance
    if c <= 0 or nearest is None:
        return 1.0
    return np.clip((nearest - c) / c, 0.0, 1.0)[:, None]


def apf_velocity_offset(
    params: ControllerParams, apf: FloatArray, shape_offset: FloatArray | None,
    nearest: FloatArray | None = None,
) -> FloatArray:
    """The APF push -k_q grad Psi_i (eq. 12) as a velocity offset v_ic, (N, 2), m/s.

    v_ic = sat(T_c sat(-k_q grad Psi_i, apf_accel_max), apf_speed_max): a gradient flow on the
    APF potential with time constant T_c = ``apf_speed_gain`` (s). With the velocity-mode shape
    offset v_is, robots outside the region (v_is != 0) drop the part of v_ic that opposes v_is (the
    crowd inside must not hold them out), scaled by :func:`yield_weight` of ``nearest`` (each
    robot's nearest sensed neighbour, m: a robot about to touch one keeps its push), and
    |v_is + v_ic| <= shape_speed_max, the bound that keeps the paper's f_i (cubic in v) within the
    actuators on the way in.
    """
    v_ic = bounded(params.apf_speed_gain * bounded(apf, params.apf_accel_max), params.apf_speed_max)
    if shape_offset is None:
        return v_ic
    s_norm = np.linalg.norm(shape_offset, axis=1, keepdims=True)  # (N, 1)
    s_hat = shape_offset / np.maximum(s_norm, 1e-12)
    if params.apf_outside_yields:
        against = np.minimum(np.einsum("nk,nk->n", v_ic, s_hat), 0.0)[:, None] * (s_norm > 1e-9)
        v_ic = v_ic - (against * yield_weight(params, nearest)) * s_hat
    return bounded(shape_offset + v_ic, params.shape_speed_max) - shape_offset


def range_taper(params: ControllerParams, r: FloatArray, d: FloatArray | float) -> FloatArray:
    """Factor that fades the APF to zero over the outer ``apf_taper`` fraction of the range d.

    smoothstep((d - r) / (apf_taper d)): 1 inside (1 - apf_taper) d, 0 at d, C1 in between; 1
    everywhere with ``apf_taper = 0`` (eq. 9 as written, which jumps to zero at d).
    """
    if params.apf_taper <= 0:
        return np.ones_like(r)
    x = np.clip((d - r) / (params.apf_taper * d), 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def apf_term(
    params: ControllerParams, p: FloatArray, i: NDArray[np.int64], j: NDArray[np.int64]
) -> FloatArray:
    """Collision avoidance u_i^c = -k_q grad Psi_i (eq. 9-12) over neighbour pairs, (N, 2).

    psi_ij = c / ||p_i - p_j||^2, so -grad_i psi_ij = 2 c (p_i - p_j) / ||p_i - p_j||^4.
    """
    diff = p[i] - p[j]  # (P, 2)
    r2 = np.maximum(np.einsum("pk,pk->p", diff, diff), params.min_distance**2)
    mag = 2.0 * params.k_q * params.apf_c / r2**2
    if params.apf_taper > 0:
        mag = mag * range_taper(params, np.sqrt(r2), params.detection_range)
    push = mag[:, None] * diff  # on i; -push on j
    u = np.zeros_like(p)
    np.add.at(u, i, push)
    np.add.at(u, j, -push)
    return u


def apf_directed(
    params: ControllerParams, p: FloatArray, i: IntArray, j: IntArray, q: FloatArray | None = None,
    c: FloatArray | None = None, ranges: FloatArray | None = None,
) -> FloatArray:
    """The APF push on robot i from body j for directed pairs "i senses j", (N, 2).

    The bodies are ``q`` (default: the robots themselves); only the robots i are pushed. ``c`` is
    each robot's APF constant, (N,) (default: ``apf_c`` for all).
    """
    q = p if q is None else q
    diff = p[i] - q[j]  # (P, 2)
    r2 = np.maximum(np.einsum("pk,pk->p", diff, diff), params.min_distance**2)
    c_i = params.apf_c if c is None else c[i]
    mag = 2.0 * params.k_q * c_i / r2**2
    if ranges is not None and params.apf_taper > 0:
        mag = mag * range_taper(params, np.sqrt(r2), ranges[i])
    u = np.zeros_like(p)
    np.add.at(u, i, mag[:, None] * diff)
    return u


PILLAR_BLOCK = 256  # robots per block of the robot-pillar distance search


def pillar_push(params: ControllerParams, p: FloatArray, pillars: FloatArray) -> FloatArray:
    """APF push on each robot from the pillars within ``obstacle_range`` of it, (N, 2).

    A pillar is not a point: robot i senses the nearest point of its surface,
    x_ik = q_k + R_k (p_i - q_k) / ||p_i - q_k||, at distance s_ik = ||p_i - q_k|| - R_k, and eq. (9)
    applies to that point as to a neighbour: psi_ik = c / s_ik^2, so that (eq. 10-12)
    -k_q grad_i psi_ik = 2 k_q c (p_i - x_ik) / s_ik^4, along the outward normal with magnitude
    2 k_q c / s_ik^3. Pairs with s_ik <= ``obstacle_range`` are sensed; s_ik is floored at
    ``min_distance`` like a neighbour distance, and a robot centre inside a pillar (s_ik <= 0) is
    pushed outwards at that floor. Pillars are obstacles only: they send no velocity
    (eq. 13), count for no degree d_i and no density.

    Args:
        params: ``k_q``, ``apf_c``, ``obstacle_range``, ``min_distance``.
        p: Robot positions, (N, 2), m.
        pillars: Centre x, y and radius of each pillar, (K, 3), m.
    """
    found_i, found_k = [], []
    # robots in blocks, so that the (B, K) distances stay small at 10,000 robots and 1,000 pillars
    for s in range(0, len(p), PILLAR_BLOCK):
        diff = p[s : s + PILLAR_BLOCK, None, :] - pillars[None, :, :2]  # (B, K, 2)
        surface = np.sqrt(np.einsum("ijk,ijk->ij", diff, diff)) - pillars[None, :, 2]  # (B, K), m
        bi, bk = np.nonzero(surface <= params.obstacle_range)
        found_i.append(bi + s)
        found_k.append(bk)
    oi = np.concatenate(found_i) if found_i else np.zeros(0, dtype=np.int64)
    ok = np.concatenate(found_k) if found_k else np.zeros(0, dtype=np.int64)
    diff = p[oi] - pillars[ok, :2]  # (P, 2)
    centre = np.sqrt(np.einsum("pk,pk->p", diff, diff))  # (P,), m
    normal = diff / np.maximum(centre, 1e-12)[:, None]  # outward, (P, 2)
    nearest = pillars[ok, :2] + pillars[ok, 2:3] * normal  # x_ik, (P, 2)
    # A robot centre inside a pillar (possible only in the ideal dynamics) would have its surface
    # point behind it and be pushed inwards: put the source min_distance behind it on the normal,
    # so it is pushed outwards as hard as the APF pushes at all.
    inside = centre <= pillars[ok, 2]
    nearest[inside] = p[oi[inside]] - params.min_distance * normal[inside]
    return apf_directed(params, p, oi, np.arange(len(oi)), nearest)


def velocity_errors(
    params: ControllerParams,
    v: FloatArray,
    v_r: FloatArray,
    i: NDArray[np.int64],
    j: NDArray[np.int64],
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Local synchronisation error e_iv (eq. 13), tracking error e_ivr (eq. 14), degree d_i.

    ``v_r`` is (2,) or one row per robot (N, 2).
    """
    n = len(v)
    dv = v[i] - v[j]  # (P, 2)
    e_v = np.zeros_like(v)
    np.add.at(e_v, i, dv)
    np.add.at(e_v, j, -dv)
    degree = np.bincount(i, minlength=n) + np.bincount(j, minlength=n)
    return e_v, v - np.atleast_2d(v_r), degree.astype(np.float64)


def velocity_errors_directed(
    v: FloatArray, v_r: FloatArray, i: IntArray, j: IntArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """eq. (13)-(14) for directed pairs "i senses j" (each robot with its own range)."""
    n = len(v)
    e_v = np.zeros_like(v)
    np.add.at(e_v, i, v[i] - v[j])
    degree = np.bincount(i, minlength=n).astype(np.float64)
    return e_v, v - np.atleast_2d(v_r), degree


def boundary_image_push(
    params: ControllerParams, shape: regions.Region, rel: FloatArray, ranges: FloatArray, c: FloatArray
) -> FloatArray:
    """APF push from each robot's mirror image in the region boundary, (N, 2).

    The distance to each boundary is the normalised level's first-order estimate (exact for circles
    and rings), its direction the objective function's gradient. Only robots inside are pushed. A
    compound region has one boundary: the distance is its signed distance's depth, the direction
    the signed distance's gradient.
    """
    push = np.zeros_like(rel)
    if not isinstance(shape, regions.Shape):
        d, normal_d = regions.distance(shape, rel)  # (N,), (N, 2)
        g, grad = d[:, None], normal_d[:, None, :]
        bounds = [-d]
    else:
        g, grad = regions.objectives(shape, rel)  # unit_gradient scaling: g ~ signed distance
        rho_out, rho_in = regions.normalized_level(shape, rel)
        dist = np.hypot(rel[:, 0], rel[:, 1])
        bounds = [(1.0 - rho_out) * np.where(rho_out > 1e-12, dist / np.maximum(rho_out, 1e-300),
                                             shape.size)]
        if shape.has_hole:
            bounds.append((rho_in - 1.0) * np.where(rho_in > 1e-12, dist / np.maximum(rho_in, 1e-300),
                                                    min(shape.a_in, shape.b_in)))
    for m, gap in enumerate(bounds):
        normal = grad[:, m] / np.maximum(np.linalg.norm(grad[:, m], axis=1, keepdims=True), 1e-12)
        r = np.maximum(params.boundary_image_factor * gap, params.min_distance)  # to the image
        near = (gap > 0) & (r <= ranges)
        mag = 2.0 * params.k_q * c[near] / r[near] ** 3
        if params.apf_taper > 0:
            mag = mag * range_taper(params, r[near], ranges[near])
        push[near] -= mag[:, None] * normal[near]
    return push


DENSITY_TOLERANCE = 0.05  # robots on the boundary count as in the region (fraction of its size)


def adaptive_ranges(
    params: ControllerParams,
    p: FloatArray,
    rel_of: list[tuple[NDArray[np.bool_], regions.Region, FloatArray]],
) -> FloatArray:
    """The adaptive rule's target d_i for each robot, (N_a,), m (see the module docstring).

    Args:
        params: ``range_factor`` kappa, ``sensing_horizon`` h, ``range_min``.
        p: Positions of the robots that sense one another, (N_a, 2).
        rel_of: For each group: its members (N_a,) mask, its shape and its reference point (2,).

    d_i = kappa sqrt(2 A_i / (sqrt(3) n_i)), with n_i the robots within h of robot i (itself
    included) that lie in robot i's region and A_i = |disc(p_i, h) & region|. A robot that senses no
    one in its region (or whose disc misses the region) uses h.
    """
    h = params.sensing_horizon
    n_a = len(p)
    count = np.zeros(n_a)
    area = np.zeros(n_a)
    li, lj = neighbor_pairs(p, h)
    for members, shape, ref in rel_of:
        in_region = regions.inside(shape, p - ref[None, :], DENSITY_TOLERANCE)  # (N_a,)
        mine = np.flatnonzero(members)
        # robots sensed by robot i that lie in i's region, i included
        count[mine] += in_region[mine]
        a_side, b_side = members[li], members[lj]
        np.add.at(count, li[a_side], in_region[lj[a_side]])
        np.add.at(count, lj[b_side], in_region[li[b_side]])
        pts = p[mine][:, None, :] + h * regions.UNIT_DISC[None, :, :]  # (M, K, 2)
        inside = regions.inside(shape, pts.reshape(-1, 2) - ref[None, :], DENSITY_TOLERANCE)
        area[mine] = np.pi * h * h * inside.reshape(len(mine), -1).mean(axis=1)
    spacing = np.sqrt(2.0 * area / (np.sqrt(3.0) * np.maximum(count, 1.0)))
    target = np.where((count > 0) & (area > 0), params.range_factor * spacing, h)
    return np.clip(target, params.range_min, h)


ADAPTIVE_LAW_BLOCK = 64  # robots per block: 64 x 81 x 2 weights (83 kB; 450 kB at 441 centres) stay in cache


def adaptive_law_step(
    params: ControllerParams, weights: FloatArray, mu: FloatArray, drive: FloatArray, decay: float,
    out: FloatArray,
) -> tuple[FloatArray, FloatArray]:
    """The network's output and one Euler step of the adaptive law (21), block by block.

    With phi_i = phi(mu_i) (eq. 19), Phi_i^T phi_i (eq. 20) uses the weights before the step; then
    out = decay Phi + phi (x) drive with decay = 1 - dt gamma k_F and drive = dt gamma (d_i + beta)
    e_is, i.e. Phi += dt gamma [phi e_s^T (d_i + beta) - k_F Phi]. ``out`` may be ``weights``
    itself. Each block of robots has its basis evaluated and its weights read once while they are in
    cache, for the output, the update and the new weights' squared norm.

    Args:
        params: The RBF centres and width.
        weights: Phi_hat, (N, n, 2).
        mu: The network's input (e_iv, e_ivr), (N, 4), m/s (eq. 18).
        drive: (N, 2).
        decay: Dimensionless.
        out: Where the new weights go, (N, n, 2).

    Returns:
        f_hat = Phi_i^T phi_i, (N, 2), and ||Phi_i||^2 after the step, (N,).
    """
    n = len(weights)
    f_hat = np.empty((n, 2))
    norm_sq = np.empty(n)
    for s in range(0, n, ADAPTIVE_LAW_BLOCK):
        e = min(n, s + ADAPTIVE_LAW_BLOCK)
        # (B, 2, n) views: contiguous rows for weights made by initial_state
        w, o = weights[s:e].transpose(0, 2, 1), out[s:e].transpose(0, 2, 1)
        ph = rbf_features_grid(params, mu[s:e])  # (B, n)
        f_hat[s:e] = np.matmul(w, ph[:, :, None])[:, :, 0]
        np.multiply(w, decay, out=o)
        o += drive[s:e, :, None] * ph[:, None, :]
        norm_sq[s:e] = np.einsum("ijk,ijk->i", o, o)
    return f_hat, norm_sq


def rbf_features(centres: FloatArray, width: float, mu: FloatArray) -> FloatArray:
    """Gaussian basis phi_k(mu_i) = exp(-||mu_i - varsigma_k||^2 / eta^2), eq. (19); (N, n)."""
    d2 = (
        np.einsum("nk,nk->n", mu, mu)[:, None]
        - 2.0 * mu @ centres.T
        + np.einsum("ck,ck->c", centres, centres)[None, :]
    )
    return cast(FloatArray, np.exp(-np.maximum(d2, 0.0) / width**2))  # numpy: Any


def rbf_features_grid(params: ControllerParams, mu: FloatArray) -> FloatArray:
    """The same basis as :func:`rbf_features` for the grid of :func:`rbf_centres`, computed by axis.

    With centres on a Cartesian grid, exp(-||mu - c||^2 / eta^2) is the product over the four axes
    of exp(-(mu_d - c_d)^2 / eta^2): 3 + 3 + 3 + 3 exponentials per robot instead of 81, in the
    centre order of :func:`rbf_centres` (itertools.product order), (N, n).
    """
    nb = np.asarray(params.rbf_neighbor_levels, dtype=np.float64)
    tr = np.asarray(params.rbf_tracking_levels, dtype=np.float64)
    w2 = params.rbf_width**2
    f = [np.exp(-((mu[:, d, None] - levels[None, :]) ** 2) / w2) for d, levels in enumerate((nb, nb, tr, tr))]
    phi = f[0][:, :, None, None, None] * f[1][:, None, :, None, None]
    phi = phi * f[2][:, None, None, :, None]
    phi = phi * f[3][:, None, None, None, :]
    return cast(FloatArray, phi.reshape(len(mu), -1))  # numpy: Any


_GroupTargets = list[tuple[NDArray[np.bool_], regions.Region, FloatArray, FloatArray]]


def _targets(obs: Observation, idx: IntArray) -> _GroupTargets:
    """Per group among the robots ``idx``: members mask (N_a,), shape, p_r (2,), v_r (2,)."""
    if obs.group is None:
        assert not isinstance(obs.shape, tuple)
        return [(np.ones(len(idx), bool), obs.shape, np.asarray(obs.ref_position),
                 np.asarray(obs.ref_velocity))]
    assert isinstance(obs.shape, tuple)
    group = obs.group[idx]
    return [(group == g, obs.shape[g], obs.ref_position[g], obs.ref_velocity[g])
            for g in np.unique(group)]


def _governed(params: ControllerParams, envelope: env.Envelope, v_r: FloatArray, v_ic: FloatArray,
              shape: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The velocity offsets v_ic and (in ``"velocity"`` shape mode) v_is scaled by the reference
    governor's lambda (swarm_mj.law.envelope, mechanism 1); a force-mode shape term is left as it is."""
    v_is = shape if params.shape_mode == "velocity" else np.zeros_like(shape)
    limit = params.envelope_share * envelope.accel_max
    lam = env.governor(envelope.terms, np.broadcast_to(v_r, shape.shape), v_is + v_ic, limit)[:, None]
    return v_ic * lam, (shape * lam if params.shape_mode == "velocity" else shape)


def _nearest(n: int, i: IntArray, dist: FloatArray) -> FloatArray:
    """Each of n robots' nearest sensed neighbour, m (inf for none), from directed pairs "i senses
    a robot ``dist`` away"."""
    nearest = np.full(n, np.inf)
    np.minimum.at(nearest, i, dist)
    return nearest


def step(
    params: ControllerParams,
    state: ControllerState,
    obs: Observation,
    dt: float,
    *,
    in_place: bool = False,
) -> tuple[ControlOutput, ControllerState]:
    """One control step: the law (20), one explicit-Euler step of the adaptive law (21) and, in
    ``"adaptive"`` range mode, one filter step of the detection ranges.

    Args:
        params: Gains and design choices.
        state: Current RBF weights and detection ranges.
        obs: What the robots sense.
        dt: Control period, s (the weights are integrated over it).
        in_place: Write the new weights into ``state.weights`` instead of a new array. The result is
            the same; a caller that never looks at the old state (the step loop) saves allocating
            and filling N x n x 2 floats per step (70 MB at 10,000 robots). By default the step is
            pure and mutates nothing.

    Returns:
        The control output and the next state.
    """
    active = obs.active
    idx = np.flatnonzero(active)
    n = len(obs.positions)
    p = obs.positions[idx]  # (N_a, 2)
    v = obs.velocities[idx]
    groups = _targets(obs, idx)
    ranges_all = state.ranges if state.ranges is not None else np.full(n, params.detection_range)
    if len(groups) == 1:
        _, shape_g, p_r, v_r = groups[0]
        shape = shape_term(params, shape_g, p - p_r[None, :])  # (N_a, 2)
    else:
        shape = np.zeros_like(p)
        v_r = np.zeros_like(v)
        for members, shape_g, p_r_g, v_r_g in groups:
            shape[members] = shape_term(params, shape_g, p[members] - p_r_g[None, :])
            v_r[members] = v_r_g

    if params.range_mode == "fixed":
        ranges = np.full(len(idx), params.detection_range)
        li, lj = neighbor_pairs(p, params.detection_range)
        apf = apf_term(params, p, li, lj)
        out_pairs = (idx[li], idx[lj])
        nearest = _nearest(len(p), np.concatenate([li, lj]),
                           np.tile(np.linalg.norm(p[li] - p[lj], axis=1), 2))

        def errors(vel: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
            return velocity_errors(params, vel, v_r, li, lj)
    else:
        ranges = ranges_all[idx]  # (N_a,)
        ui, uj = neighbor_pairs(p, float(ranges.max()) if len(ranges) else 0.0)
        dist = np.linalg.norm(p[ui] - p[uj], axis=1)
        mi, mj = dist <= ranges[ui], dist <= ranges[uj]  # i senses j / j senses i
        di = np.concatenate([ui[mi], uj[mj]])  # directed "di senses dj"
        dj = np.concatenate([uj[mi], ui[mj]])
        nearest = _nearest(len(p), di, np.concatenate([dist[mi], dist[mj]]))
        c = params.apf_c * (ranges / params.detection_range) ** 3 if params.apf_scales_with_range else None
        apf = apf_directed(params, p, di, dj, c=c, ranges=ranges)
        either = mi | mj
        out_pairs = (idx[ui[either]], idx[uj[either]])
        if params.boundary_images:
            c_all = c if c is not None else np.full(len(idx), params.apf_c)
            for members, shape_g, p_r_g, _ in groups:
                apf[members] += boundary_image_push(params, shape_g, p[members] - p_r_g[None, :],
                                                    ranges[members], c_all[members])

        def errors(vel: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
            return velocity_errors_directed(vel, v_r, di, dj)

    if obs.pillars is not None and len(obs.pillars):
        # Pillars join the robots' own APF (eq. 9-12 at the nearest surface point, pillar_push):
        # with apf_mode="velocity" they shape v_ic, which the robot shares with its neighbours
        # (eq. 13-14 about v_j - v_js - v_jc), so the consensus does not pull a robot back onto a
        # pillar that it is steering around. Bounded with the rest of the APF by apf_accel_max.
        push = pillar_push(params, p, np.asarray(obs.pillars, dtype=np.float64))
        apf = apf + (push if params.range_mode == "adaptive" else bounded(push, params.apf_accel_max))

    enveloped = params.envelope and obs.envelope is not None and len(obs.envelope.terms) > 0
    if params.apf_mode == "velocity":
        # the APF becomes part of each robot's own formation velocity v_r + v_is + v_ic, and
        # eq. (13)-(14) measure velocities about it (module docstring)
        v_ic = apf_velocity_offset(params, apf, shape if params.shape_mode == "velocity" else None,
                                   nearest)
        if enveloped:
            assert obs.envelope is not None
            v_ic, shape = _governed(params, obs.envelope, v_r, v_ic, shape)
        if params.shape_mode == "velocity":
            # robots share v_j - v_js - v_jc: a robot that moves as its own shape and APF offsets
            # ask has e_is = 0, and the neighbours inside no longer hold back one coming in
            e_v, e_vr, degree = errors(v - v_ic - shape)
        else:
            e_v, e_vr, degree = errors(v - v_ic)
        apf = np.zeros_like(apf)
    else:
        if enveloped and params.shape_mode == "velocity":
            assert obs.envelope is not None
            _, shape = _governed(params, obs.envelope, v_r, np.zeros_like(v), shape)
        e_v, e_vr, degree = errors(v)

    if obs.obstacle is not None and np.any(obs.obstacle):
        q = obs.positions[obs.obstacle]  # (N_o, 2)
        diff = p[:, None, :] - q[None, :, :]
        oi, oj = np.nonzero(np.einsum("ijk,ijk->ij", diff, diff) <= params.obstacle_range**2)
        # Bounded in both range modes: an unbounded push from a body met at close range saturated
        # the actuators and let the paper's f_i run away (fixed range, inert failures).
        apf = apf + bounded(apf_directed(params, p, oi, oj, q), params.apf_accel_max)

    if params.range_mode == "adaptive":
        apf = bounded(apf, params.apf_accel_max)
    if params.shape_mode == "velocity" and params.apf_mode != "velocity":
        e_vr = e_vr - shape  # eq. (14) about v_r + v_is
    e_s = e_v + params.beta * e_vr  # eq. (15), (N_a, 2)

    u = -params.k_v * e_s
    if params.shape_mode == "force":
        u += shape
    u += apf
    if enveloped:
        # feedback that dominates the plant's declared growth between v_i and v_c = v_i - e_ivr
        # (swarm_mj.law.envelope, mechanism 2)
        assert obs.envelope is not None
        corner = np.maximum(np.abs(v), np.abs(v - e_vr))
        u -= env.growth_gain(obs.envelope.terms, corner)[:, None] * e_vr

    everyone = len(idx) == n
    weights = state.weights if everyone else state.weights[idx]  # (N_a, n, 2)
    if params.network:
        mu = np.concatenate([e_v, e_vr], axis=1)  # (N_a, 4), eq. (18)
        drive = (dt * params.gamma) * e_s * (degree + params.beta)[:, None]  # (N_a, 2)
        target = weights if in_place else np.empty_like(weights)
        decay = 1.0 - dt * params.gamma * params.k_F
        f_hat, norm_sq = adaptive_law_step(params, weights, mu, drive, decay, target)
        u -= f_hat
        new_weights = target
    else:
        f_hat = np.zeros_like(v)
        new_weights = weights
        # no reshape: with no active robot (N_a = 0) there is nothing to infer the -1 axis from
        norm_sq = np.einsum("ijk,ijk->i", weights, weights)

    new_ranges_all = ranges_all.copy()
    if params.range_mode == "adaptive" and len(idx):
        target = adaptive_ranges(params, p, [(m, sh, pr) for m, sh, pr, _ in groups])
        alpha = min(1.0, dt / params.range_time_constant)
        new_ranges_all[idx] = ranges + alpha * (target - ranges)

    full = np.zeros((n, 2))
    out_u, out_e, out_f = full.copy(), full.copy(), full.copy()
    out_u[idx], out_e[idx], out_f[idx] = u, e_s, f_hat
    out_deg = np.zeros(n)
    out_deg[idx] = degree
    out_ranges = np.zeros(n)
    out_ranges[idx] = ranges
    out_norm = np.zeros(n)
    out_norm[idx] = norm_sq
    if everyone:
        all_weights = new_weights if params.network else state.weights
    else:
        all_weights = state.weights if in_place else state.weights.copy()
        all_weights[idx] = new_weights
    output = ControlOutput(u=out_u, e_s=out_e, f_hat=out_f, degree=out_deg, pairs=out_pairs,
                           ranges=out_ranges, weight_norm_sq=out_norm)
    return output, ControllerState(weights=all_weights, ranges=new_ranges_all)
