"""Baseline: the region-based shape controller of Cheah, Hou and Slotine (2009).

C. C. Cheah, S. P. Hou, J. J. E. Slotine, "Region-based shape control for a swarm of robots",
Automatica 45(10), 2406-2411, 2009 (ref. [17] of Lan et al. 2018). No neural network: an adaptive
controller on a regressor of the robot's dynamics. Pure numpy, vectorised over robots. Per robot i::

    Delta xi_i   = sum_l k_l max(0, f_l(Delta x_il)) (d f_l / d Delta x_il)^T           (4)-(7)
    g_ij         = r^2 - ||x_i - x_j||^2 <= 0         (minimum distance r)                (8)
    Delta rho_i  = sum_{j in N_i} k_ij max(0, g_ij) (d g_ij / d Delta x_ij)^T             (11)-(12)
    x'_ri        = x'_o - alpha Delta xi_i - gamma Delta rho_i = x'_o - Delta eps_i        (13)-(14)
    x''_ri       = x''_o - d(Delta eps_i)/dt                                              (15)
    s_i          = x'_i - x'_ri                        (sliding vector)                   (16)
    u_i          = -K_s s_i - k_p Delta eps_i + Y_i(x'_ri, x''_ri) theta_hat_i             (20)
    theta_hat_i' = -L Y_i^T s_i                                                            (21)

with the regressor of the paper's own simulation, eq. (34)-(35): M x'' + beta x' = u, so
Y_i = [x''_ri, x'_ri] (2 x 2) and theta_i = [M_i, beta_i].

What the baseline knows. The robot's nominal mass (its initial estimate of M is half of it, as the
paper starts at 0.5 kg for 1 kg), its region and reference, and the robots it senses. It does not
know the plant of Lan et al.: its unknown f_i (quadratic and cubic in v) and disturbance w_i are
not linear in [M, beta], so the regressor is mis-specified against this plant; the adaptive law
only fits the best mass and linear damping it can, and the feedback K_s s_i does the rest. That is
the baseline as published, applied to the paper's experiments.

Decisions the paper leaves open (README "Baseline: Cheah, Hou and Slotine 2009"):

- The objective functions f_l are the project's (:func:`swarm_mj.geometry.regions.objectives`) in the
  ``unit_gradient`` scaling (f_l about the signed distance to the boundary, m): the paper's
  examples write them in m^2 for regions 1.5 m across; at 10-18 m the m^2 form makes the region
  term grow with the cube of the distance.
- |Delta eps_i| is bounded by ``offset_speed_max`` (m/s). The paper has no bound; without one a
  robot 20 m out is asked for alpha x 20 m = 60 m/s, while the paper's f_i already needs the
  whole 30 N actuator at |v_y| = 6.7 m/s (0.1 v_y^3 = 30 m/s^2 for 1 kg). The paper law here has
  the same bound (2 m/s) on its shape offset.
- x''_ri: x''_o and d(Delta eps_i)/dt by a backward difference over the control period (zero at the
  first step); the paper gives no way to compute them.
- The minimum distance r: by default the spacing of a hexagonal lattice of the N robots in the
  first region, sqrt(2 A / (sqrt(3) N)) (the designer's choice for the mission), times
  ``min_distance_factor``; N_i is every robot sensed within r (the pairs beyond r add nothing).
- Obstacles (robots that failed inert) enter Delta rho_i like neighbours, one-sided.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

import numpy as np
from numpy.typing import NDArray

from swarm_mj.geometry import regions
from swarm_mj.law.api import RobotInfo, Sensed
from swarm_mj.law.paper import bounded
from swarm_mj.types import FloatArray


@dataclass(frozen=True)
class Cheah2009Params:
    """Gains of the baseline (see the module docstring for the equations).

    The values are the paper's where its §4 gives them and they carry over (K_s, k_p, k_ij, k_l, L,
    the initial estimates); alpha and gamma are rescaled from the paper's 1.5 m regions and 0.3 m
    spacing to these scenarios (README), chosen on seeds 20-29, not on the seeds of the README's
    table.

    Attributes:
        k_s: K_si = k_s I of eq. (20), N s/m. Paper: 30.
        k_p: k_p of eq. (20), N s/m. Paper: 1.
        alpha: alpha_i of eq. (13), 1/s (with f_l in m). Paper: 70 (for f_l in m^2, r = 1.5 m).
        k_region: k_l of eq. (4), dimensionless. Paper: 1.
        gamma: gamma of eq. (13), 1/(m^2 s). Paper: 150 at r = 0.3 m; scaled here as
            150 (0.3 / r)^3 when None, which keeps gamma Delta rho_i the paper's function of
            ||Delta x_ij|| / r.
        k_pair: k_ij of eq. (11), dimensionless. Paper: 1.
        min_distance: r of eq. (8), m; None: the lattice spacing of the robots in the first region.
        min_distance_factor: Multiplies the default r.
        adapt_rate: L_i = adapt_rate I of eq. (21), SI units (kg s^2/m^2 on M, kg s/m^2 on beta).
            Paper: 0.05.
        mass_estimate: Initial estimate of M_i over the nominal mass. Paper: 0.5 (0.5 kg for 1 kg).
        damping_estimate: Initial estimate of beta_i, N s/m. Paper: 0.
        offset_speed_max: Bound on |Delta eps_i|, m/s (not in the paper; see the module docstring).
    """

    k_s: float = 30.0
    k_p: float = 1.0
    alpha: float = 3.0
    k_region: float = 1.0
    gamma: float | None = None
    k_pair: float = 1.0
    min_distance: float | None = None
    min_distance_factor: float = 1.0
    adapt_rate: float = 0.05
    mass_estimate: float = 0.5
    damping_estimate: float = 0.0
    offset_speed_max: float = 2.0


def region_error(params: Cheah2009Params, shape: regions.Region, rel: FloatArray) -> FloatArray:
    """Delta xi_i of eq. (7): sum_l k_l max(0, f_l) grad f_l, (N, 2), m (0 inside the region)."""
    return params.k_region * regions.potential_gradient(shape, rel, "unit_gradient")


def interaction(k_pair: float, r: float, p: FloatArray, i: NDArray[np.int64], q: FloatArray) -> FloatArray:
    """Delta rho_i of eq. (12) for pairs "robot i senses body at q", (N, 2), m^3.

    With g = r^2 - ||d||^2 (eq. 8) and d = p_i - q, d g / d d = -2 d, so each pair adds
    -2 k_ij max(0, r^2 - ||d||^2) d: it points at the neighbour, and x'_ri = ... - gamma Delta rho_i
    moves robot i away from it.
    """
    d = p[i] - q  # (P, 2)
    g = np.maximum(0.0, r * r - np.einsum("pk,pk->p", d, d))
    out = np.zeros_like(p)
    np.add.at(out, i, -2.0 * k_pair * g[:, None] * d)
    return out


class Cheah2009Controller:
    """The baseline behind :mod:`swarm_mj.law.api` (eq. 4-21 and 34-35 of Cheah et al. 2009).

    Args:
        params: Its gains; the defaults are the README's.
    """

    name = "cheah2009"

    def __init__(self, params: Cheah2009Params | None = None) -> None:
        self.params = params or Cheah2009Params()
        self.sensing_range = 6.0  # m; only pairs within r matter, and r is well below this
        self.theta: FloatArray = np.zeros((0, 2))  # (N, 2): [M_hat, beta_hat] per robot
        self.r = float("nan")
        self.gamma = float("nan")
        self._eps_prev: FloatArray | None = None
        self._vo_prev: FloatArray | None = None

    def reset(self, n_robots: int, robot: RobotInfo, dt: float) -> None:
        pr = self.params
        self.n = n_robots
        self.theta = np.tile([pr.mass_estimate * robot.mass, pr.damping_estimate], (n_robots, 1))
        self.r = float("nan") if pr.min_distance is None else pr.min_distance
        self._eps_prev = None
        self._vo_prev = None

    def _choose_r(self, sensed: Sensed) -> None:
        """r (default: the lattice spacing of the live robots over the regions' mean area per group)
        and gamma, once, at the first step."""
        if not np.isfinite(self.r):
            area = float(np.mean([sh.area for sh in sensed.shapes]))
            per_group = max(1, int(np.count_nonzero(sensed.active)) // len(sensed.shapes))
            self.r = self.params.min_distance_factor * regions.expected_spacing(area, per_group)
        g = self.params.gamma
        self.gamma = 150.0 * (0.3 / self.r) ** 3 if g is None else g

    def step(self, sensed: Sensed, dt: float) -> FloatArray:
        pr = self.params
        if not np.isfinite(self.gamma):
            self._choose_r(sensed)
        p, v = sensed.positions, sensed.velocities  # (N, 2): each robot's own
        v_o = sensed.ref_velocity_of()  # (N, 2), x'_o of each robot's region
        xi = np.zeros_like(p)
        for members, shape, p_r, _ in sensed.regions():
            xi[members] = region_error(pr, shape, p[members] - p_r[None, :])  # eq. (7)
        i, j = sensed.neighbors(self.r)
        rho = interaction(pr.k_pair, self.r, p, i, p[j])  # eq. (12)
        oi, oq = sensed.obstacle_pairs(self.r)
        if len(oi):
            rho += interaction(pr.k_pair, self.r, p, oi, oq)
        eps = bounded(pr.alpha * xi + self.gamma * rho, pr.offset_speed_max)  # Delta eps_i, (14)
        x_r_dot = v_o - eps  # eq. (14)
        if self._eps_prev is None or self._vo_prev is None:
            x_r_ddot = np.zeros_like(p)
        else:
            x_r_ddot = (v_o - self._vo_prev) / dt - (eps - self._eps_prev) / dt  # eq. (15)
        self._eps_prev, self._vo_prev = eps, v_o
        s = v - x_r_dot  # eq. (16)
        # Y_i theta_i = M_i x''_ri + beta_i x'_ri (eq. 35): Y_i = [x''_ri, x'_ri], (N, 2, 2)
        y = np.stack([x_r_ddot, x_r_dot], axis=2)
        u = -pr.k_s * s - pr.k_p * eps + np.einsum("nkc,nc->nk", y, self.theta)  # eq. (20)
        live = sensed.active
        theta_dot = -pr.adapt_rate * np.einsum("nkc,nk->nc", y, s)  # eq. (21)
        self.theta[live] += dt * theta_dot[live]
        u[~live] = 0.0
        return cast(FloatArray, u)  # einsum: Any
