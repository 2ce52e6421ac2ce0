"""The adaptive neural-network shape controller of Lan et al. (2018), eq. (5)-(21).

Pure numpy, vectorised over robots, functional: :func:`step` maps (params, state, observation) to
the control input and the next state and mutates nothing. The only state is the RBF weights.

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

Decisions the paper leaves open are fields of :class:`ControllerParams`; see the README for the
evidence behind the defaults.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Literal, NamedTuple

import numpy as np
from numpy.typing import NDArray

from swarm_mj import regions
from swarm_mj.neighbors import neighbor_pairs

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
ShapeMode = Literal["velocity", "force"]


@dataclass(frozen=True)
class ControllerParams:
    """Gains and design choices of the control law.

    Attributes:
        k_g: Region gain of eq. (7). Paper: 1.4.
        k_v: Velocity-consensus gain of eq. (15), 1/s. Paper: 1.3; the default 10 gives the
            immediate velocity feedback (k_v beta = 8 1/s) that the paper's f_i needs at the
            approach speeds, which the network (time constant 1 / (gamma k_F) = 2 s) cannot supply
            in the first tenths of a second.
        beta: Weight of the region-tracking error in eq. (15). Paper: 0.8.
        k_q: APF gain of eq. (12). Paper: 2.
        gamma: Adaptation rate of eq. (21). Paper: 1.
        k_F: Leakage of eq. (21), 1/s. Paper: 0.5.
        apf_c: APF constant c of eq. (9), m^4/s^2 (so that k_q grad Psi is an acceleration).
            Not given by the paper.
        detection_range: Detection range d of §3.2, m. Not given by the paper.
        shape_mode: ``"velocity"`` or ``"force"`` (eq. 20 as written); see the module docstring.
        shape_speed_max: Bound on |v_is| in ``"velocity"`` mode, m/s.
        shape_accel_max: Bound on |k_g grad G_i| in ``"force"`` mode, m/s^2; ``inf`` applies
            eq. (7) unbounded.
        objective_scale: Scaling of the shape objective functions (see :mod:`swarm_mj.regions`).
        min_distance: Distances below this are treated as this in the APF, m; keeps eq. (9)
            finite if two robots ever coincide.
        rbf_neighbor_levels: Centre coordinates on each axis of e_iv, m/s; the centres are the grid
            of these levels on (e_iv_x, e_iv_y) times ``rbf_tracking_levels`` on (e_ivr_x, e_ivr_y).
        rbf_tracking_levels: Centre coordinates on each axis of e_ivr = v_i - v_r, m/s.
        rbf_width: Width eta of eq. (19), m/s.
        network: Whether the RBF term is used at all (False removes it and freezes the weights).
    """

    k_g: float = 1.4
    k_v: float = 10.0
    beta: float = 0.8
    k_q: float = 2.0
    gamma: float = 1.0
    k_F: float = 0.5
    apf_c: float = 4.0
    detection_range: float = 1.5
    shape_mode: ShapeMode = "velocity"
    shape_speed_max: float = 2.0
    shape_accel_max: float = 4.0
    objective_scale: regions.ObjectiveScale = "paper"
    min_distance: float = 0.05
    rbf_neighbor_levels: tuple[float, ...] = (-6.0, 0.0, 6.0)
    rbf_tracking_levels: tuple[float, ...] = (-9.0, -6.0, -3.0, 0.0, 3.0, 6.0, 9.0)
    rbf_width: float = 6.0
    network: bool = True


def rbf_centres(params: ControllerParams) -> FloatArray:
    """The RBF centres varsigma_k of eq. (19) as a grid over mu = (e_iv, e_ivr), (n, 4)."""
    nb, tr = params.rbf_neighbor_levels, params.rbf_tracking_levels
    return np.array(list(itertools.product(nb, nb, tr, tr)), dtype=np.float64)


class ControllerState(NamedTuple):
    """Explicit controller state.

    Attributes:
        weights: RBF weights Phi_hat, (N, n, 2).
    """

    weights: FloatArray


class Observation(NamedTuple):
    """What the robots sense and know at one control step.

    Attributes:
        positions: p_i, (N, 2), m.
        velocities: v_i, (N, 2), m/s.
        ref_position: p_r, (2,), m.
        ref_velocity: v_r, (2,), m/s.
        shape: The desired region at this time.
        active: Robots that run the controller and can be sensed, (N,); others are ignored.
    """

    positions: FloatArray
    velocities: FloatArray
    ref_position: FloatArray
    ref_velocity: FloatArray
    shape: regions.Shape
    active: BoolArray


class ControlOutput(NamedTuple):
    """The control input and the intermediate terms, for metrics.

    Attributes:
        u: Control input u_i of eq. (20), (N, 2), m/s^2; zero for inactive robots.
        e_s: Velocity error e_is of eq. (15), (N, 2), m/s.
        f_hat: Network estimate Phi_i^T phi(mu_i) of f_i, (N, 2), m/s^2.
        degree: Neighbour count d_i, (N,).
        pairs: Neighbour pairs (i, j) among all robots, each (P,).
    """

    u: FloatArray
    e_s: FloatArray
    f_hat: FloatArray
    degree: FloatArray
    pairs: tuple[NDArray[np.int64], NDArray[np.int64]]


def initial_state(params: ControllerParams, n_robots: int) -> ControllerState:
    """Zero RBF weights, as the paper starts."""
    n = len(rbf_centres(params))
    return ControllerState(weights=np.zeros((n_robots, n, 2)))


def _bounded(x: FloatArray, bound: float) -> FloatArray:
    """Scale each row of x (N, 2) down to norm <= bound, keeping its direction."""
    if not np.isfinite(bound):
        return x
    norm = np.linalg.norm(x, axis=1, keepdims=True)
    return x * np.minimum(1.0, bound / np.maximum(norm, 1e-300))


def shape_term(params: ControllerParams, shape: regions.Shape, rel: FloatArray) -> FloatArray:
    """Bounded region-shape term -k_g grad G_i (eq. 5-7), (N, 2).

    In ``"force"`` mode this is u_i^s of eq. (7) in m/s^2, bounded by ``shape_accel_max``; in
    ``"velocity"`` mode it is the velocity offset v_is in m/s, bounded by ``shape_speed_max``.
    """
    raw = -params.k_g * regions.potential_gradient(shape, rel, params.objective_scale)
    bound = params.shape_speed_max if params.shape_mode == "velocity" else params.shape_accel_max
    return _bounded(raw, bound)


def apf_term(
    params: ControllerParams, p: FloatArray, i: NDArray[np.int64], j: NDArray[np.int64]
) -> FloatArray:
    """Collision avoidance u_i^c = -k_q grad Psi_i (eq. 9-12) over neighbour pairs, (N, 2).

    psi_ij = c / ||p_i - p_j||^2, so -grad_i psi_ij = 2 c (p_i - p_j) / ||p_i - p_j||^4.
    """
    diff = p[i] - p[j]  # (P, 2)
    r2 = np.maximum(np.einsum("pk,pk->p", diff, diff), params.min_distance**2)
    push = (2.0 * params.k_q * params.apf_c / r2**2)[:, None] * diff  # on i; -push on j
    u = np.zeros_like(p)
    np.add.at(u, i, push)
    np.add.at(u, j, -push)
    return u


def velocity_errors(
    params: ControllerParams,
    v: FloatArray,
    v_r: FloatArray,
    i: NDArray[np.int64],
    j: NDArray[np.int64],
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Local synchronisation error e_iv (eq. 13), tracking error e_ivr (eq. 14), degree d_i."""
    n = len(v)
    dv = v[i] - v[j]  # (P, 2)
    e_v = np.zeros_like(v)
    np.add.at(e_v, i, dv)
    np.add.at(e_v, j, -dv)
    degree = np.bincount(i, minlength=n) + np.bincount(j, minlength=n)
    return e_v, v - v_r[None, :], degree.astype(np.float64)


def rbf_features(centres: FloatArray, width: float, mu: FloatArray) -> FloatArray:
    """Gaussian basis phi_k(mu_i) = exp(-||mu_i - varsigma_k||^2 / eta^2), eq. (19); (N, n)."""
    d2 = (
        np.einsum("nk,nk->n", mu, mu)[:, None]
        - 2.0 * mu @ centres.T
        + np.einsum("ck,ck->c", centres, centres)[None, :]
    )
    return np.exp(-np.maximum(d2, 0.0) / width**2)


def step(
    params: ControllerParams,
    centres: FloatArray,
    state: ControllerState,
    obs: Observation,
    dt: float,
) -> tuple[ControlOutput, ControllerState]:
    """One control step: the law (20) and one explicit-Euler step of the adaptive law (21).

    Args:
        params: Gains and design choices.
        centres: RBF centres from :func:`rbf_centres`, (n, 4).
        state: Current RBF weights.
        obs: What the robots sense.
        dt: Control period, s (the weights are integrated over it).

    Returns:
        The control output and the next state.
    """
    active = obs.active
    idx = np.flatnonzero(active)
    p = obs.positions[idx]  # (N_a, 2)
    v = obs.velocities[idx]
    li, lj = neighbor_pairs(p, params.detection_range)

    e_v, e_vr, degree = velocity_errors(params, v, obs.ref_velocity, li, lj)
    shape = shape_term(params, obs.shape, p - obs.ref_position[None, :])  # (N_a, 2)
    if params.shape_mode == "velocity":
        e_vr = e_vr - shape  # eq. (14) about v_r + v_is
    e_s = e_v + params.beta * e_vr  # eq. (15), (N_a, 2)

    u = -params.k_v * e_s
    if params.shape_mode == "force":
        u += shape
    u += apf_term(params, p, li, lj)

    weights = state.weights[idx]  # (N_a, n, 2)
    if params.network:
        mu = np.concatenate([e_v, e_vr], axis=1)  # (N_a, 4), eq. (18)
        phi = rbf_features(centres, params.rbf_width, mu)  # (N_a, n)
        f_hat = np.einsum("nk,nkc->nc", phi, weights)
        u -= f_hat
        # eq. (21): dPhi/dt = gamma [phi e_s^T (d_i + beta) - k_F Phi]
        drive = phi[:, :, None] * (e_s * (degree + params.beta)[:, None])[:, None, :]
        new_weights = weights + dt * params.gamma * (drive - params.k_F * weights)
    else:
        f_hat = np.zeros_like(v)
        new_weights = weights

    n = len(obs.positions)
    full = np.zeros((n, 2))
    out_u, out_e, out_f = full.copy(), full.copy(), full.copy()
    out_u[idx], out_e[idx], out_f[idx] = u, e_s, f_hat
    out_deg = np.zeros(n)
    out_deg[idx] = degree
    all_weights = state.weights.copy()
    all_weights[idx] = new_weights
    output = ControlOutput(u=out_u, e_s=out_e, f_hat=out_f, degree=out_deg, pairs=(idx[li], idx[lj]))
    return output, ControllerState(weights=all_weights)
