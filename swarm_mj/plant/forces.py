"""The plant's unknown dynamics f_i(v) and disturbance w_i(t) of eq. (2).

Pure numpy. The simulator applies these as forces; the controller never sees them. Models are named
(no expression evaluation of scenario text): a scenario picks one by name and sets its parameters.

Both return accelerations in m/s^2 (eq. 2 is written per unit mass); the step loop multiplies by the
robot's mass to get the force it writes into MuJoCo.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import cast

import numpy as np

from swarm_mj.types import FloatArray


def paper_dynamics(v: FloatArray, coeffs: Mapping[str, float]) -> FloatArray:
    """The paper's §4 unknown dynamics, generalised by coefficients (defaults are the paper's):

    f_i = [c_xx v_x^2 + c_yyy v_y^3,  c_x v_x + c_xxyy v_x^2 v_y^2]

    Args:
        v: Velocities (N, 2), m/s.
        coeffs: ``c_xx`` (0.02), ``c_yyy`` (0.1), ``c_x`` (0.01), ``c_xxyy`` (0.03).

    Returns:
        (N, 2) accelerations, m/s^2.
    """
    vx, vy = v[:, 0], v[:, 1]
    fx = coeffs["c_xx"] * vx**2 + coeffs["c_yyy"] * vy**3
    fy = coeffs["c_x"] * vx + coeffs["c_xxyy"] * vx**2 * vy**2
    return np.stack([fx, fy], axis=1)


def linear_drag(v: FloatArray, coeffs: Mapping[str, float]) -> FloatArray:
    """Linear drag f_i = -c v (``c`` in 1/s)."""
    return -coeffs["c"] * v


def no_dynamics(v: FloatArray, coeffs: Mapping[str, float]) -> FloatArray:
    """f_i = 0: the plant is a pure double integrator."""
    return np.zeros_like(v)


DynamicsFn = Callable[[FloatArray, Mapping[str, float]], FloatArray]
DYNAMICS_MODELS: dict[str, tuple[DynamicsFn, dict[str, float]]] = {
    "paper": (paper_dynamics, {"c_xx": 0.02, "c_yyy": 0.1, "c_x": 0.01, "c_xxyy": 0.03}),
    "linear_drag": (linear_drag, {"c": 0.1}),
    "none": (no_dynamics, {}),
}


def paper_disturbance(t: float, tau: FloatArray, coeffs: Mapping[str, float]) -> FloatArray:
    """The paper's §4 disturbance, scaled by ``amplitude`` (1.0 = the paper's):

    w_i(t) = tau_i [0.1 cos(5t) sin(6t) + 0.2 sin(9t),  0.1 cos(3t) sin(6t) + 0.2 cos(8t)^2]

    Args:
        t: Time, s.
        tau: Per-robot random factor in [0, 1), (N,).
        coeffs: ``amplitude``.

    Returns:
        (N, 2) accelerations, m/s^2.
    """
    wx = 0.1 * np.cos(5 * t) * np.sin(6 * t) + 0.2 * np.sin(9 * t)
    wy = 0.1 * np.cos(3 * t) * np.sin(6 * t) + 0.2 * np.cos(8 * t) ** 2
    # np.cos of a float: Any in numpy's stubs
    return cast(FloatArray, coeffs["amplitude"] * tau[:, None] * np.array([wx, wy])[None, :])


def no_disturbance(t: float, tau: FloatArray, coeffs: Mapping[str, float]) -> FloatArray:
    """w_i = 0."""
    return np.zeros((len(tau), 2))


DISTURBANCE_MODELS: dict[
    str, tuple[Callable[[float, FloatArray, Mapping[str, float]], FloatArray], dict[str, float]]
] = {
    "paper": (paper_disturbance, {"amplitude": 1.0}),
    "none": (no_disturbance, {}),
}


# The declared growth of each model: rows (axis, |coefficient|, power of |v_x|, power of |v_y|) of a
# bound |f_axis(v)| <= sum_k |c_k| |v_x|^px_k |v_y|^py_k, per unit mass (m/s^2). It is what a robot's
# designer can know of the unknown dynamics (how fast they grow, not what they are at this instant),
# and what the law's actuator envelope (swarm_mj.law.envelope) is computed from.
GrowthFn = Callable[[Mapping[str, float]], list[tuple[int, float, int, int]]]
DYNAMICS_GROWTH: dict[str, GrowthFn] = {
    "paper": lambda c: [(0, abs(c["c_xx"]), 2, 0), (0, abs(c["c_yyy"]), 0, 3),
                        (1, abs(c["c_x"]), 1, 0), (1, abs(c["c_xxyy"]), 2, 2)],
    "linear_drag": lambda c: [(0, abs(c["c"]), 1, 0), (1, abs(c["c"]), 0, 1)],
    "none": lambda c: [],
}
# |w_x| <= 0.3 amplitude and |w_y| <= 0.3 amplitude for the paper's disturbance (tau < 1)
DISTURBANCE_BOUND: dict[str, Callable[[Mapping[str, float]], float]] = {
    "paper": lambda c: 0.3 * abs(c["amplitude"]),
    "none": lambda c: 0.0,
}


class Plant:
    """The unknown part of eq. (2) for one run: f_i(v) + w_i(t), as accelerations."""

    def __init__(
        self,
        dynamics: str,
        dynamics_params: Mapping[str, float],
        disturbance: str,
        disturbance_params: Mapping[str, float],
        tau: FloatArray,
    ) -> None:
        self._f, f_defaults = DYNAMICS_MODELS[dynamics]
        self._w, w_defaults = DISTURBANCE_MODELS[disturbance]
        self.dynamics = dynamics  # the models' names and full parameters, for the compiled kernel
        self.disturbance = disturbance
        self.f_params: dict[str, float] = {**f_defaults, **dynamics_params}
        self.w_params: dict[str, float] = {**w_defaults, **disturbance_params}
        self.tau = tau  # (N,)

    def f(self, v: FloatArray) -> FloatArray:
        """Unknown dynamics f_i(v), (N, 2), m/s^2."""
        return self._f(v, self.f_params)

    def w(self, t: float) -> FloatArray:
        """Disturbance w_i(t), (N, 2), m/s^2."""
        return self._w(t, self.tau, self.w_params)

    def declared_bound(self) -> FloatArray:
        """The plant's declared bound on |f_i(v) + w_i(t)| per axis, as rows (axis, coefficient,
        power of |v_x|, power of |v_y|), (K, 4), m/s^2 (see :data:`DYNAMICS_GROWTH`): the
        disturbance's bound is a row of powers 0 on each axis."""
        rows = [*DYNAMICS_GROWTH[self.dynamics](self.f_params)]
        w = DISTURBANCE_BOUND[self.disturbance](self.w_params)
        if w > 0.0:
            rows += [(0, w, 0, 0), (1, w, 0, 0)]
        return np.array([r for r in rows if r[1] > 0.0], dtype=np.float64).reshape(-1, 4)

    def accel(self, t: float, v: FloatArray) -> FloatArray:
        """f_i(v) + w_i(t), (N, 2), m/s^2 (the readable reference of the step loop's compiled
        :class:`swarm_mj.plant.kernels.PlantKernel`)."""
        return self._f(v, self.f_params) + self._w(t, self.tau, self.w_params)
