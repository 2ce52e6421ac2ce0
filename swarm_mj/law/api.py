"""The controller interface: swap the law, keep the scenario, the plant, the contacts and the checks.

Pure numpy; imports neither mujoco nor rerun. A controller is any object with two methods::

    class MyLaw:
        def reset(self, n_robots: int, robot: RobotInfo, dt: float) -> None: ...
        def step(self, sensed: Sensed, dt: float) -> NDArray:  # (N, 2) forces, N

``reset`` is called once before the first control step; ``step`` once per control period with what
the robots sense (:class:`Sensed`) and returns the force each robot's motors are asked for, in
newtons (the actuators clip it to ``robots.force_limit`` per axis). Rows of robots that are not
active are ignored (set to zero). The step loop never tells a controller the plant's unknown
dynamics f_i or the disturbance w_i: it only sees positions and velocities, as a robot would.

The sensing model. Row i of ``sensed.positions`` / ``sensed.velocities`` is robot i's own state,
which robot i knows. Robot i knows nothing of robot j unless j is within the sensing range: a law
reads another robot's row only through a pair that :meth:`Sensed.neighbors` returns (directed pairs
"i senses j", both live, ``|p_i - p_j| <= radius <= sensed.sensing_range``). The arrays hold every
robot only so that a law can be vectorised over robots; a law that indexes row j for robot i without
such a pair senses beyond its range and is not a decentralised law. Each robot also knows its own
region (``sensed.shapes[sensed.group[i]]`` about ``sensed.ref_positions[sensed.group[i]]``, moving
at ``sensed.ref_velocities[...]``) and senses obstacles (bodies that are not formation members:
robots that failed inert) through :meth:`Sensed.obstacle_pairs`, within the same range.

Optional: a controller that keeps internals the metrics read (the paper law's e_is, its network's
estimate of f_i, its weights, its detection ranges) returns them from ``internals()`` as a
:class:`swarm_mj.law.paper.ControlOutput`. For a controller without it, the metrics in
:data:`LAW_METRICS` are undefined (NaN) and a check on one reports ``n/a``, never PASS or FAIL.
An optional ``sensing_range`` attribute (m) sets the range the robots sense (default
:data:`DEFAULT_SENSING_RANGE`). An optional ``finish()`` is called once when the run ends (however
it ends), for work still in flight.

Controllers are named on the command line or in Python, never in a scenario file (a scenario runs
no code): ``paper`` and ``cheah2009`` are built in (:data:`swarm_mj.law.registry.BUILTIN`), and
``package.module:Class`` imports a class (or any callable that returns a controller) from an
importable module (:func:`swarm_mj.law.registry.load_controller`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from swarm_mj.files.inputs import InputError
from swarm_mj.geometry import regions
from swarm_mj.geometry.neighbors import neighbor_pairs
from swarm_mj.types import BoolArray, FloatArray, IntArray

Pairs = tuple[IntArray, IntArray]

DEFAULT_SENSING_RANGE = 6.0  # m: the paper law's sensing horizon (ControllerParams.sensing_horizon)
# Metrics that only a law's own internals define (ControlOutput's e_s, f_hat, weights, ranges)
LAW_METRICS = ("consensus_error", "weight_norm", "estimation_error", "estimation_error_isolated",
               "mean_range")


class ControllerError(InputError):
    """A controller spec cannot be resolved, or a controller broke the interface; one line."""


@dataclass(frozen=True)
class RobotInfo:
    """What a robot knows of its own body (nominal values from the scenario's ``robots``).

    Attributes:
        mass: Nominal mass, kg.
        radius: Body radius, m.
        force_limit: Actuator force limit per axis, N.
        plant_bound: The plant's declared growth, a bound on its unknown dynamics and disturbance
            per axis, |f_a(v) + w_a(t)| <= sum_k c_k |v_x|^px_k |v_y|^py_k (per unit mass), as rows
            (axis, c_k, px_k, py_k), K rows, m/s^2 (:mod:`swarm_mj.law.envelope`). A datasheet
            value: how fast the unknown dynamics may grow, never what they are at a given time.
            Empty when nothing is declared.
    """

    mass: float
    radius: float
    force_limit: float
    plant_bound: tuple[tuple[float, float, float, float], ...] = ()


@dataclass
class Sensed:
    """What every robot senses and knows at one control step (see the module docstring).

    Attributes:
        t: Time, s.
        positions: p_i, (N, 2), m; row i is robot i's own.
        velocities: v_i, (N, 2), m/s; row i is robot i's own.
        active: Robots that are live (controlled and sensed), (N,).
        group: Group of each robot, (N,), indexing ``shapes`` and the reference rows.
        shapes: Each group's desired region at t, relative to its reference point, G shapes.
        ref_positions: Each group's reference point p_r, (G, 2), m.
        ref_velocities: Each group's reference velocity v_r, (G, 2), m/s.
        sensing_range: How far a robot senses other robots and obstacles, m.
        inert: Robots that failed inert (bodies in the way, not formation members), (N,), or None.
        pillars: The obstacle field's pillars, (K, 3): centre x, y and radius, m; or None. A law
            must react only to the pillars within its sensing range of a robot.
    """

    t: float
    positions: FloatArray
    velocities: FloatArray
    active: BoolArray
    group: IntArray
    shapes: tuple[regions.Region, ...]
    ref_positions: FloatArray
    ref_velocities: FloatArray
    sensing_range: float = DEFAULT_SENSING_RANGE
    inert: BoolArray | None = None
    pillars: FloatArray | None = None
    _pairs: dict[float, Pairs] = field(default_factory=dict, repr=False)

    @property
    def n_robots(self) -> int:
        return len(self.positions)

    def ref_position_of(self) -> FloatArray:
        """Each robot's own reference point, (N, 2), m."""
        return self.ref_positions[self.group]

    def ref_velocity_of(self) -> FloatArray:
        """Each robot's own reference velocity, (N, 2), m/s."""
        return self.ref_velocities[self.group]

    def regions(self) -> list[tuple[IntArray, regions.Region, FloatArray, FloatArray]]:
        """Per group with live members: their indices (M,), the shape, p_r (2,) and v_r (2,)."""
        live = np.flatnonzero(self.active)
        return [(live[self.group[live] == g], self.shapes[g], self.ref_positions[g],
                 self.ref_velocities[g]) for g in np.unique(self.group[live])]

    def neighbors(self, radius: float | None = None) -> Pairs:
        """Directed pairs (i, j), "live robot i senses live robot j", |p_i - p_j| <= radius.

        Args:
            radius: m; at most (and by default) ``sensing_range``.

        Returns:
            Indices into the N robots, each (P,); every unordered pair appears as (i, j) and (j, i).
        """
        r = self.sensing_range if radius is None else min(float(radius), self.sensing_range)
        if r not in self._pairs:
            live = np.flatnonzero(self.active)
            i, j = neighbor_pairs(self.positions[live], r)
            i, j = live[i], live[j]
            self._pairs[r] = (np.concatenate([i, j]), np.concatenate([j, i]))
        return self._pairs[r]

    def obstacle_pairs(self, radius: float | None = None) -> tuple[IntArray, FloatArray]:
        """Live robots i that sense an obstacle body within radius, and the body's position.

        Args:
            radius: m; at most (and by default) ``sensing_range``.

        Returns:
            Robot indices (P,) and the sensed bodies' positions (P, 2), m.
        """
        if self.inert is None or not self.inert.any():
            return np.zeros(0, dtype=np.int64), np.zeros((0, 2))
        r = self.sensing_range if radius is None else min(float(radius), self.sensing_range)
        live = np.flatnonzero(self.active)
        q = self.positions[self.inert]  # (K, 2)
        diff = self.positions[live][:, None, :] - q[None, :, :]
        a, k = np.nonzero(np.einsum("ijk,ijk->ij", diff, diff) <= r * r)
        return live[a], q[k]


@runtime_checkable
class Controller(Protocol):
    """The interface a user's law implements (see the module docstring)."""

    def reset(self, n_robots: int, robot: RobotInfo, dt: float) -> None:
        """Prepare for N robots; ``dt`` is the control period, s."""

    def step(self, sensed: Sensed, dt: float) -> FloatArray:
        """Forces the robots' motors are asked for, (N, 2), N."""


def is_controller(obj: object) -> bool:
    """Whether ``obj`` has callable ``reset`` and ``step`` methods."""
    return callable(getattr(obj, "reset", None)) and callable(getattr(obj, "step", None))


def controller_name(obj: object) -> str:
    """A short name for tables: the ``name`` attribute, else the class name."""
    return str(getattr(obj, "name", type(obj).__name__))


def check_forces(forces: object, n: int, who: str) -> FloatArray:
    """The controller's output as a float (N, 2) array, or a one-line ControllerError."""
    arr = np.asarray(forces, dtype=np.float64)
    if arr.shape != (n, 2):
        raise ControllerError(f"{who}.step returned an array of shape {arr.shape}; it must return "
                              f"forces of shape ({n}, 2), N")
    return arr
