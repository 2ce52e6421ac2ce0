"""Compiled kernels of the per-physics-step path: the plant's forces, the guard and the contacts.

Each physics step (2 ms) the step loop writes the plant's unknown forces m (f_i(v) + w_i(t)) into
``data.qfrc_applied``, checks every speed against ``simulation.speed_limit`` and tallies the
contacts. Written with numpy (:meth:`swarm_mj.plant.forces.Plant.accel`, boolean masks, ``ufunc``
reductions) that is about 25 µs of Python and temporary arrays per step at 100 robots, as much as
MuJoCo's own step. These kernels do the same arithmetic in one pass over MuJoCo's arrays, in place,
with no allocation. :mod:`swarm_mj.plant.forces` stays the readable reference;
``tests/plant/test_plant_kernels.py`` holds the two equal to 1e-12 for every named model.

Pure numpy and numba: nothing here imports mujoco (the step loop passes MuJoCo's arrays in).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numba import njit
from numpy.typing import NDArray

from swarm_mj import _jit_cache  # noqa: F401  (before any @njit: the kernels' cache stamp)
from swarm_mj.plant.forces import Plant
from swarm_mj.types import BoolArray, FloatArray, IntArray

_AnyInts = NDArray[np.integer[Any]]  # MuJoCo's contact fields are int32, the robots' tables int64

# Named models of swarm_mj.plant.forces, as the kernel's switch values, and the order of their coefficients.
DYNAMICS_KERNELS: dict[str, tuple[int, tuple[str, ...]]] = {
    "paper": (0, ("c_xx", "c_yyy", "c_x", "c_xxyy")),
    "linear_drag": (1, ("c",)),
    "none": (2, ()),
}
DISTURBANCE_KERNELS: dict[str, tuple[int, tuple[str, ...]]] = {
    "paper": (0, ("amplitude",)),
    "none": (1, ()),
}


@njit(cache=True, nogil=True)
def unknown_dynamics(f_model: int, f_c: FloatArray, vx: float, vy: float
                     ) -> tuple[float, float]:  # pragma: no cover - compiled; tested against the reference
    """f_i(v) of one robot, m/s^2 (:data:`swarm_mj.plant.forces.DYNAMICS_MODELS`, as the switch values and
    coefficients of :data:`DYNAMICS_KERNELS`); the metrics' kernel reads it too."""
    if f_model == 0:  # paper_dynamics
        # v_y^3 as two products: libm's pow costs 7x the whole rest of the loop here
        # (185 against 25 us at 10,000 robots); it differs from numpy's by an ulp or two
        return f_c[0] * (vx * vx) + f_c[1] * (vy * vy * vy), f_c[2] * vx + f_c[3] * (vx * vx) * (vy * vy)
    if f_model == 1:  # linear_drag
        return -f_c[0] * vx, -f_c[0] * vy
    return 0.0, 0.0


@njit(cache=True, nogil=True)
def _write_forces(qfrc: FloatArray, qvel: FloatArray, dof: IntArray, t: float, mass: float, f_model: int,
                  f_c: FloatArray, w_model: int, w_c: FloatArray, tau: FloatArray, active: BoolArray,
                  inert: BoolArray, damping: FloatArray
                  ) -> None:  # pragma: no cover - compiled; tested against the reference
    """qfrc[dof[i]] = mass (f_i(v_i) + w_i(t)) for live robots, -mass damping_i v_i for inert ones,
    0 for the others (see :meth:`swarm_mj.plant.forces.Plant.accel` and the step loop's failure rules)."""
    wx = 0.0
    wy = 0.0
    if w_model == 0:  # paper_disturbance: the same products in the same order
        wx = 0.1 * math.cos(5 * t) * math.sin(6 * t) + 0.2 * math.sin(9 * t)
        wy = 0.1 * math.cos(3 * t) * math.sin(6 * t) + 0.2 * math.cos(8 * t) ** 2
    for i in range(dof.shape[0]):
        jx = dof[i, 0]
        jy = dof[i, 1]
        vx = qvel[jx]
        vy = qvel[jy]
        if inert[i]:  # a passive body: viscous damping only, 1/s
            ax = -damping[i] * vx
            ay = -damping[i] * vy
        elif not active[i]:  # failed: no drive, no disturbance
            ax = 0.0
            ay = 0.0
        else:
            fx, fy = unknown_dynamics(f_model, f_c, vx, vy)
            if w_model == 0:
                s = w_c[0] * tau[i]
                ax = fx + s * wx
                ay = fy + s * wy
            else:
                ax = fx + 0.0
                ay = fy + 0.0
        qfrc[jx] = mass * ax
        qfrc[jy] = mass * ay


@njit(cache=True, nogil=True)
def speeds_within(qvel: FloatArray, dof: IntArray,
                  limit: float) -> bool:  # pragma: no cover - compiled; tested against the reference
    """True when every robot's speed ||v_i|| (its dofs ``dof`` (N, 2) in ``qvel``, m/s) is at most
    ``limit``; False on NaN (which fails the comparison). The step loop's guard of
    ``simulation.speed_limit``, every physics step; the same test as ``np.all(np.hypot(vx, vy) <=
    limit)`` up to the rounding of the square."""
    ok = True
    limit_sq = limit * limit
    for i in range(dof.shape[0]):  # no early exit: a branch-free and over the robots vectorises
        vx = qvel[dof[i, 0]]
        vy = qvel[dof[i, 1]]
        ok &= vx * vx + vy * vy <= limit_sq
    return ok


@njit(cache=True, nogil=True)
def tally_contacts(geom: _AnyInts, efc_address: _AnyInts, efc_force: FloatArray,
                   geom_robot: _AnyInts) -> tuple[int, int, float]:  # pragma: no cover - compiled
    """Robot-robot contacts, other contacts (robot-wall) and their total normal force, N.

    Args:
        geom: ``data.contact.geom``, (ncon, 2) geom ids (a strided view of MuJoCo's contacts).
        efc_address: ``data.contact.efc_address``, (ncon,), -1 for an excluded contact.
        efc_force: ``data.efc_force``; a frictionless condim-1 contact has one row, its normal force.
        geom_robot: Robot of each geom, -1 for walls, (ngeom,).
    """
    n = geom.shape[0]
    robot_robot = 0
    force = 0.0
    for c in range(n):
        if geom_robot[geom[c, 0]] >= 0 and geom_robot[geom[c, 1]] >= 0:
            robot_robot += 1
        row = efc_address[c]
        if row >= 0:
            force += efc_force[row]
    return robot_robot, n - robot_robot, force


class PlantKernel:
    """The plant of one run, compiled: writes m (f_i(v) + w_i(t)) into MuJoCo's applied forces.

    Args:
        plant: The reference plant (its model names, full parameters and tau).
        mass: Robot mass, kg.
    """

    def __init__(self, plant: Plant, mass: float) -> None:
        f_model, f_names = DYNAMICS_KERNELS[plant.dynamics]
        w_model, w_names = DISTURBANCE_KERNELS[plant.disturbance]
        self.f_model, self.w_model = f_model, w_model
        self.f_c = np.array([float(plant.f_params[k]) for k in f_names] or [0.0])
        self.w_c = np.array([float(plant.w_params[k]) for k in w_names] or [0.0])
        self.tau = np.ascontiguousarray(plant.tau, dtype=np.float64)
        self.mass = float(mass)

    def write(self, qfrc: FloatArray, qvel: FloatArray, dof: NDArray[np.int64], t: float,
              active: NDArray[np.bool_], inert: NDArray[np.bool_], damping: FloatArray) -> None:
        """Overwrite ``qfrc[dof]`` with the forces at time t (s) and velocities ``qvel[dof]``.

        Args:
            qfrc: ``data.qfrc_applied``, (nv,), N.
            qvel: ``data.qvel``, (nv,), m/s.
            dof: Each robot's x and y dof, (N, 2).
            t: Time, s.
            active: Robots alive, (N,); the others get no drive and no disturbance.
            inert: Failed robots left as passive bodies, (N,): viscous damping only.
            damping: Their damping rate, 1/s, (N,).
        """
        _write_forces(qfrc, qvel, dof, t, self.mass, self.f_model, self.f_c, self.w_model, self.w_c,
                      self.tau, active, inert, damping)


def warm_up() -> None:
    """Load (or, the first time, compile) every kernel with the argument types the step loop
    passes, so that a run's timings and its first physics step do not include it (about 0.3 s
    from numba's cache in a fresh process)."""
    qvel = np.zeros(2)
    dof = np.zeros((1, 2), dtype=np.int64)
    one = np.ones(1)
    _write_forces(np.zeros(2), qvel, dof, 0.0, 1.0, 0, np.zeros(4), 0, one, one,
                  np.ones(1, dtype=bool), np.zeros(1, dtype=bool), one)
    speeds_within(qvel, dof, 1.0)
    geom = np.zeros((4, 2), dtype=np.int32)
    efc = np.zeros(4, dtype=np.int32)
    robot = np.zeros(1, dtype=np.int64)
    tally_contacts(geom[::2], efc[::2], qvel, robot)  # strided, as data.contact's fields are
    tally_contacts(geom[:1], efc[:1], qvel, robot)  # one contact: numpy calls that view contiguous
