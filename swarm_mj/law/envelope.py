"""The actuator envelope: the velocities at which a robot's actuators can still hold the plant.

Pure numpy. The paper's f_i grows without bound (like v_x^2 v_y^2 and v_y^3), the actuators do not
(``robots.force_limit`` per axis). Once |f_i(v)| passes the force limit nothing can brake the robot,
and its speed escapes in finite time. The law never sees f_i or w_i; what it may know is the plant's
*declared growth*, a bound that a robot's designer knows like a datasheet value:

    |f_a(v) + w_a(t)| <= rho_a(v) = sum_k c_k |v_x|^px_k |v_y|^py_k      (per axis a, m/s^2)

given as rows (axis, c_k, px_k, py_k) (:meth:`swarm_mj.plant.forces.Plant.declared_bound`). From it
and the force limit the law keeps each robot inside the set it can hold, with two mechanisms
(``ControllerParams.envelope``):

1. **A reference governor.** The velocity a robot is asked to move at, v_c = v_r + v_is + v_ic,
   has its offsets scaled by the largest lambda in [0, 1] (found by bisection, :func:`governor`)
   such that max_a rho_a(v_c) <= eta a_max, with a_max = force_limit / mass and
   eta = ``envelope_share``: the plant may take at most that share of the actuators at the velocity
   the robot is asked for, the rest is left to feedback.
2. **Feedback that dominates the plant's growth.** u_i gets the term -L_i e_ivr, with
   e_ivr = v_i - v_c and L_i the Frobenius norm of the bound on the plant's Jacobian at the corner
   of the box that holds v_i and v_c (:func:`growth_gain`). Then |f(v_i) - f(v_c)| <= L_i |e_ivr|,
   and the tracking error obeys d|e|/dt <= -k |e| + |f(v_c) - f_hat| (k = k_v beta for a robot with
   no neighbours): it stays within |f(v_c) - f_hat| / k of the governed command instead of meeting
   the saddle-node at which a fixed gain k loses a fast robot (with k = 8 1/s and v_x = 6.5 m/s, no
   v_y above 1.6 m/s had an equilibrium). At the cruise of the paper's scenarios (v = (5, 0) m/s)
   L_i is 0.2 1/s against k_v beta = 8 1/s, so the law is unchanged where it already held.

Both use only the declared bound, never f_i(t) or w_i(t): nothing is cancelled, only the gain and
the command are shaped by how fast the unknown dynamics may grow.
"""

from __future__ import annotations

from typing import NamedTuple, cast

import numpy as np

from swarm_mj.types import FloatArray

GOVERNOR_ITERATIONS = 30  # bisection steps: lambda to 2^-30 of the offset


class Envelope(NamedTuple):
    """What a robot knows of its actuators and of the plant's growth.

    Attributes:
        terms: The declared bound's rows (axis, coefficient, power of |v_x|, power of |v_y|), (K, 4);
            coefficients in m/s^2 per (m/s)^(px + py).
        accel_max: The actuators' limit per axis over the mass, m/s^2.
    """

    terms: FloatArray
    accel_max: float


def bound(terms: FloatArray, v: FloatArray) -> FloatArray:
    """rho_a(v) per axis, (N, 2), m/s^2, for velocities v (N, 2), m/s."""
    ax, ay = np.abs(v[:, 0]), np.abs(v[:, 1])
    rho = np.zeros_like(v)
    for axis, c, px, py in terms:
        rho[:, int(axis)] += c * ax ** int(px) * ay ** int(py)
    return rho


def growth_gain(terms: FloatArray, corner: FloatArray) -> FloatArray:
    """L: the Frobenius norm of the bound on d rho / dv at the box corner (|v_x|, |v_y|), (N,), 1/s.

    ``corner`` (N, 2) holds non-negative components; rho's partial derivatives grow with each of
    them, so L bounds the plant's Jacobian on the whole box (N.B. on any segment inside it).
    """
    ax, ay = corner[:, 0], corner[:, 1]
    jac = np.zeros((len(corner), 2, 2))
    for axis, c, px, py in terms:
        a, px_i, py_i = int(axis), int(px), int(py)
        if px_i > 0:
            jac[:, a, 0] += c * px_i * ax ** (px_i - 1) * ay**py_i
        if py_i > 0:
            jac[:, a, 1] += c * py_i * ax**px_i * ay ** (py_i - 1)
    return cast(FloatArray, np.sqrt(np.einsum("nab,nab->n", jac, jac)))  # numpy: Any


def governor(terms: FloatArray, v_r: FloatArray, offset: FloatArray, limit: float) -> FloatArray:
    """lambda in [0, 1] per robot, (N,): the largest found by bisection with
    max_a rho_a(v_r + lambda offset) <= limit (1 where the whole offset is within it; 0 where
    neither it nor the reference is, and no point between them was found: the robot is then asked
    for v_r, which a scenario can ask only where it is feasible, see ``check_reference_speeds``).

    Args:
        terms: The declared bound (see :class:`Envelope`).
        v_r: Reference velocity of each robot, (N, 2), m/s.
        offset: The shape and APF velocity offsets, (N, 2), m/s.
        limit: eta a_max, m/s^2.
    """
    lam = np.ones(len(v_r))
    over = bound(terms, v_r + offset).max(axis=1, initial=0.0) > limit
    if not over.any():
        return lam
    base, off = v_r[over], offset[over]
    lo, hi = np.zeros(len(base)), np.ones(len(base))
    for _ in range(GOVERNOR_ITERATIONS):
        mid = 0.5 * (lo + hi)
        ok = bound(terms, base + mid[:, None] * off).max(axis=1, initial=0.0) <= limit
        lo, hi = np.where(ok, mid, lo), np.where(ok, hi, mid)
    lam[over] = lo
    return lam
