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
:class:`swarm_mj.controller.ControlOutput`. For a controller without it, the metrics in
:data:`LAW_METRICS` are undefined (NaN) and a check on one reports ``n/a``, never PASS or FAIL.
An optional ``sensing_range`` attribute (m) sets the range the robots sense (default
:data:`DEFAULT_SENSING_RANGE`). An optional ``finish()`` is called once when the run ends (however
it ends), for work still in flight.

Controllers are named on the command line or in Python, never in a scenario file (a scenario runs
no code): ``paper`` and ``cheah2009`` are built in (:data:`BUILTIN`), and ``package.module:Class``
imports a class (or any callable that returns a controller) from an importable module.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from swarm_mj import controller as ctl
from swarm_mj import regions
from swarm_mj.inputs import InputError, clip
from swarm_mj.neighbors import neighbor_pairs

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
IntArray = NDArray[np.int64]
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
    """

    mass: float
    radius: float
    force_limit: float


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
    shapes: tuple[regions.Shape, ...]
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

    def regions(self) -> list[tuple[IntArray, regions.Shape, FloatArray, FloatArray]]:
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


StepFn = Callable[..., tuple[ctl.ControlOutput, ctl.ControllerState]]
StepName = Literal["compiled", "numpy", "deferred"]
STEPS: tuple[StepName, ...] = ("compiled", "numpy", "deferred")


def control_step(name: StepName) -> StepFn:
    """The paper law's control step called ``name``; numba is imported only for ``"compiled"``."""
    if name == "numpy":
        return ctl.step
    if name in ("compiled", "deferred"):
        from swarm_mj import compiled

        return compiled.step if name == "compiled" else compiled.step_deferred
    raise ValueError(f"step {name!r}: use one of {', '.join(STEPS)}")


class PaperController:
    """Lan et al. (2018), eq. (5)-(21): :func:`swarm_mj.controller.step` behind the interface.

    Args:
        params: Gains and design choices; None takes the scenario's ``controller`` section (the step
            loop passes it through :meth:`configure`).
        step_fn: The step function, with the signature of :func:`swarm_mj.controller.step`
            (``step(params, state, obs, dt, *, in_place)``): :func:`swarm_mj.compiled.step` or
            :func:`swarm_mj.controller.step`. None takes the step loop's choice (``step=`` of
            :class:`swarm_mj.sim.Simulation`, compiled by default).
    """

    name = "paper"
    sensing_range = DEFAULT_SENSING_RANGE

    def __init__(self, params: ctl.ControllerParams | None = None, step_fn: StepFn | None = None) -> None:
        self.params = params
        self.step_fn = step_fn
        self.state: ctl.ControllerState | None = None
        self.mass = 1.0
        self._out: ctl.ControlOutput | None = None

    def configure(self, params: ctl.ControllerParams) -> None:
        """Take the scenario's parameters unless the constructor was given its own."""
        if self.params is None:
            self.params = params

    def reset(self, n_robots: int, robot: RobotInfo, dt: float) -> None:
        self.params = self.params or ctl.ControllerParams()
        self.sensing_range = self.params.sensing_horizon
        self.state = ctl.initial_state(self.params, n_robots)
        if self.step_fn is None:
            self.step_fn = control_step("compiled")
        # the compiled steps load their kernels now, outside the step loop and its timings
        getattr(self.step_fn, "warm_up", lambda params: None)(self.params)
        self.mass = robot.mass
        self._out = None

    def step(self, sensed: Sensed, dt: float) -> FloatArray:
        assert self.params is not None and self.state is not None, "reset() first"
        inert = sensed.inert if sensed.inert is not None and sensed.inert.any() else None
        if len(sensed.shapes) == 1:
            obs = ctl.Observation(sensed.positions, sensed.velocities, sensed.ref_positions[0],
                                  sensed.ref_velocities[0], sensed.shapes[0], sensed.active,
                                  obstacle=inert, pillars=sensed.pillars)
        else:
            obs = ctl.Observation(sensed.positions, sensed.velocities, sensed.ref_positions,
                                  sensed.ref_velocities, sensed.shapes, sensed.active,
                                  group=sensed.group, obstacle=inert, pillars=sensed.pillars)
        out, self.state = self.step_fn(self.params, self.state, obs, dt, in_place=True)
        self._out = out
        return self.mass * out.u

    def internals(self) -> ctl.ControlOutput | None:
        """The last step's e_is, f_hat, pairs, ranges and weight norms (for the metrics)."""
        return self._out

    def finish(self) -> None:
        """Wait for a deferred weight update still in flight (``step="deferred"``)."""
        getattr(self.step_fn, "wait", lambda: None)()


def _cheah2009() -> Any:
    from swarm_mj.cheah2009 import Cheah2009Controller

    return Cheah2009Controller()


BUILTIN: dict[str, Callable[[], Any]] = {
    "paper": PaperController,
    "cheah2009": _cheah2009,
}

ControllerLike = Any  # a controller object, a zero-argument factory, a class, or a spec string


def is_controller(obj: object) -> bool:
    """Whether ``obj`` has callable ``reset`` and ``step`` methods."""
    return callable(getattr(obj, "reset", None)) and callable(getattr(obj, "step", None))


def load_controller(spec: str, flag: str = "--controller") -> Any:
    """A new controller from a built-in name or ``package.module:Class``.

    Raises:
        ControllerError: One line naming the flag and the spec: module not found, no such class,
            the class cannot be built without arguments, or the object is not a controller.
    """
    spec = spec.strip()
    if spec in BUILTIN:
        return BUILTIN[spec]()
    module_name, sep, attr = spec.partition(":")
    if not sep or not module_name or not attr:
        raise ControllerError(f"{flag} {clip(spec, 60)!r}: use a built-in name ({', '.join(BUILTIN)}) "
                              "or package.module:Class")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        raise ControllerError(f"{flag} {clip(spec, 60)}: module {clip(err.name or module_name, 60)!r} "
                              "not found (is it on PYTHONPATH?)") from None
    except Exception as err:  # the user's module raised while importing: one line, not a traceback
        raise ControllerError(f"{flag} {clip(spec, 60)}: importing {module_name!r} failed "
                              f"({type(err).__name__}: {clip(str(err), 80)})") from None
    target: Any = module
    for part in attr.split("."):
        if not hasattr(target, part):
            names = sorted(n for n in vars(module) if not n.startswith("_"))
            raise ControllerError(f"{flag} {clip(spec, 60)}: {module_name!r} has no {attr!r} "
                                  f"(it has: {clip(', '.join(names), 80)})")
        target = getattr(target, part)
    return make_controller(target, f"{flag} {clip(spec, 60)}")


def make_controller(obj: ControllerLike, what: str = "controller") -> Any:
    """A controller from an object, a class or zero-argument factory, or a spec string."""
    if isinstance(obj, str):
        return load_controller(obj)
    if not is_controller(obj) or isinstance(obj, type):
        if not callable(obj):
            raise ControllerError(f"{what}: {type(obj).__name__} is not a controller (it needs "
                                  "reset(n_robots, robot, dt) and step(sensed, dt) methods)")
        try:
            obj = obj()
        except Exception as err:
            raise ControllerError(f"{what}: calling it without arguments failed "
                                  f"({type(err).__name__}: {clip(str(err), 80)})") from None
    if not is_controller(obj):
        raise ControllerError(f"{what}: {type(obj).__name__} is not a controller (it needs "
                              "reset(n_robots, robot, dt) and step(sensed, dt) methods)")
    return obj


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
