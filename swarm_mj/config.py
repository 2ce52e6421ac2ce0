"""Scenario files: frozen dataclasses loaded strictly from YAML.

Pure python + numpy; imports neither mujoco nor rerun. Every field documents its unit. Unknown keys,
wrong types and out-of-range values raise :class:`ScenarioError`, whose one-line message names the
file, the dotted key (with its line where the YAML parser knows it), the value and what is allowed.
The ``scenarios/`` folder is the registry: a scenario's name is its file stem.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml

from swarm_mj import regions
from swarm_mj.controller import ControllerParams
from swarm_mj.plant import DISTURBANCE_MODELS, DYNAMICS_MODELS

Dynamics = Literal["contact", "ideal"]
Solver = Literal["CG", "Newton", "PGS"]
ShapeKind = Literal["circle", "ellipse", "ring"]
FailureMode = Literal["vanish", "inert"]
MergeTrigger = Literal["touch", "time"]
DEFAULT_COLOR = (0.85, 0.25, 0.2)


class ScenarioError(ValueError):
    """A scenario file or value is invalid; the message is one line meant for the user."""


@dataclass(frozen=True)
class RobotsConfig:
    """The robots: identical planar point masses with a spherical body.

    Attributes:
        count: Number of robots N.
        radius: Body radius, m (contact distance between two robots is twice this).
        mass: Mass, kg.
        force_limit: Actuator force limit per axis, N (the motor's ctrlrange is +-force_limit).
    """

    count: int = 100
    radius: float = 0.2
    mass: float = 1.0
    force_limit: float = 30.0


@dataclass(frozen=True)
class InitialConfig:
    """Random initial state, drawn from the scenario's seed.

    Attributes:
        center: Centre of the start area, m (world frame).
        size: Side lengths of the rectangular start area, m.
        speed_max: Each velocity component is uniform in [-speed_max, speed_max], m/s.
        min_separation: Minimum distance between robot centres at the start, m (rejection sampling).
    """

    center: tuple[float, float] = (0.0, 0.0)
    size: tuple[float, float] = (40.0, 40.0)
    speed_max: float = 4.0
    min_separation: float = 0.6


@dataclass(frozen=True)
class ReferenceConfig:
    """The reference point p_r of eq. (4): p_r(t) = p0 + v0 t + a t^2 / 2.

    Attributes:
        position: p_r(0), m.
        velocity: v_r(0), m/s.
        acceleration: a_r (constant), m/s^2.
    """

    position: tuple[float, float] = (0.0, 0.0)
    velocity: tuple[float, float] = (5.0, 0.0)
    acceleration: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class RegionConfig:
    """One entry of the region schedule.

    Attributes:
        start: Time from which this shape holds, s.
        shape: ``circle`` (radius), ``ellipse`` (radii, angle) or ``ring`` (inner, outer).
        radius: Circle radius, m.
        radii: Ellipse radii along the region's x and y axes, m.
        angle: Ellipse rotation from the world x axis, degrees.
        inner: Ring inner radius, m.
        outer: Ring outer radius, m.
        blend: Duration of the smooth transition from the previous shape, s (0: a jump).
    """

    start: float = 0.0
    shape: ShapeKind = "circle"
    radius: float = 0.0
    radii: tuple[float, float] = (0.0, 0.0)
    angle: float = 0.0
    inner: float = 0.0
    outer: float = 0.0
    blend: float = 0.0

    def to_shape(self) -> regions.Shape:
        if self.shape == "circle":
            return regions.circle(self.radius)
        if self.shape == "ellipse":
            return regions.ellipse(self.radii[0], self.radii[1], math.radians(self.angle))
        return regions.ring(self.inner, self.outer)


@dataclass(frozen=True)
class WallConfig:
    """A static box wall.

    Attributes:
        center: Centre, m.
        size: Full side lengths along x and y, m.
    """

    center: tuple[float, float] = (0.0, 0.0)
    size: tuple[float, float] = (1.0, 1.0)


@dataclass(frozen=True)
class ModelChoice:
    """A named model of the plant with parameters (no expressions are evaluated).

    Attributes:
        model: Model name (see :mod:`swarm_mj.plant`).
        params: Parameters overriding the model's defaults.
    """

    model: str = "paper"
    params: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class PlantConfig:
    """The unknown part of eq. (2): forces the simulator applies and the controller never sees.

    Attributes:
        dynamics: f_i(v); default: the paper's §4 polynomial.
        disturbance: w_i(t); default: the paper's §4 trigonometric disturbance.
    """

    dynamics: ModelChoice = ModelChoice()
    disturbance: ModelChoice = ModelChoice()


@dataclass(frozen=True)
class ContactConfig:
    """MuJoCo's contact model for robots and walls; it matters only in the contact dynamics.

    Attributes:
        friction: Sliding friction coefficient between bodies; 0 keeps contacts frictionless
            (condim 1, as the paper's robots have no friction model), > 0 uses condim 3.
        solref: MuJoCo's (timeconst s, dampratio) of the contact spring-damper; a smaller
            timeconst is a harder contact (it must be at least twice simulation.timestep).
        solimp: MuJoCo's impedance (dmin, dmax, width m, midpoint, power); dmin and dmax near 1
            are hard contacts.
    """

    friction: float = 0.0
    solref: tuple[float, float] = (0.02, 1.0)
    solimp: tuple[float, float, float, float, float] = (0.9, 0.95, 0.001, 0.5, 2.0)


@dataclass(frozen=True)
class SimulationConfig:
    """Time stepping and physics options.

    Attributes:
        timestep: Physics time step, s.
        control_period: Time between controller updates, s (a whole multiple of timestep).
        duration: Simulated time, s.
        dynamics: ``contact`` (robot-robot and robot-wall contacts) or ``ideal`` (contacts off).
        solver: MuJoCo constraint solver.
        speed_limit: A robot faster than this is treated as a diverged run, m/s.
    """

    timestep: float = 0.002
    control_period: float = 0.01
    duration: float = 31.0
    dynamics: Dynamics = "contact"
    solver: Solver = "CG"
    speed_limit: float = 100.0


@dataclass(frozen=True)
class GroupConfig:
    """A group of robots with its own start area, reference and region schedule.

    Attributes:
        name: Group name, used by events (unique).
        count: Robots in the group; the groups' counts add up to ``robots.count``. Robots are
            numbered group by group in the order of the file.
        color: RGB colour of the group's robots, each in [0, 1].
        initial: The group's random initial state.
        reference: The group's reference point.
        regions: The group's region schedule; the first entry must start at 0.
    """

    name: str = ""
    count: int = 0
    color: tuple[float, float, float] = DEFAULT_COLOR
    initial: InitialConfig = InitialConfig()
    reference: ReferenceConfig = ReferenceConfig()
    regions: tuple[RegionConfig, ...] = (RegionConfig(shape="circle", radius=10.0),)

    def schedule(self) -> regions.RegionSchedule:
        return regions.RegionSchedule(
            tuple(
                regions.ScheduleEntry(start=r.start, shape=r.to_shape(), blend=r.blend)
                for r in self.regions
            )
        )


@dataclass(frozen=True)
class FailEvent:
    """Robots fail at a time: give ``robots`` or ``fraction`` (chosen from the seed).

    Attributes:
        time: When they fail, s.
        robots: Indices of the robots that fail.
        fraction: Fraction of the robots still working (in ``group``, if given) that fail, in (0, 1];
            the count is rounded to the nearest whole robot and the robots are drawn from the seed.
        group: Draw only from this group ("" for all robots).
        mode: ``vanish`` (gone from the world: no contacts, not sensed) or ``inert`` (actuators
            dead; the body stays, is sensed as an obstacle and, with contacts, must be got around).
        damping: Linear damping on an inert body, 1/s (its drive's unknown dynamics f_i and the
            disturbance w_i no longer act; rolling friction brings it to rest).
    """

    time: float = 0.0
    robots: tuple[int, ...] = ()
    fraction: float = 0.0
    group: str = ""
    mode: FailureMode = "vanish"
    damping: float = 1.0


@dataclass(frozen=True)
class MergeEvent:
    """Groups join into one circular region with one reference.

    At the merge time t_m the merged circle's centre is the area-weighted mean of the groups'
    region centres (the swarm's centre of mass when each region is evenly filled); it then moves at
    ``velocity``. Over ``blend`` seconds each group's reference point, reference velocity and region
    move to the merged ones with a smoothstep (C1), see :mod:`swarm_mj.events`.

    Attributes:
        groups: Names of the groups that merge (at least two).
        trigger: ``touch`` (when the groups' regions first touch) or ``time``.
        time: Merge time for ``trigger: time``, s.
        radius: Radius of the merged circle, m; 0 gives the circle of the groups' total area (equal
            density when the groups had equal densities).
        velocity: Velocity of the merged reference, m/s.
        blend: Duration of the transition, s.
    """

    groups: tuple[str, ...] = ()
    trigger: MergeTrigger = "touch"
    time: float = 0.0
    radius: float = 0.0
    velocity: tuple[float, float] = (5.0, 0.0)
    blend: float = 4.0


@dataclass(frozen=True)
class EventConfig:
    """One event of the scenario: exactly one of ``fail`` or ``merge``.

    Attributes:
        fail: Robots fail.
        merge: Groups merge.
    """

    fail: FailEvent | None = None
    merge: MergeEvent | None = None


@dataclass(frozen=True)
class Scenario:
    """A whole scenario file.

    Attributes:
        name: Scenario name (defaults to the file stem).
        description: Free text.
        seed: Seed of the initial state and of the disturbance factors tau_i.
        robots: The robots.
        initial: Random initial state.
        reference: Reference point.
        regions: Region schedule; the first entry must start at 0.
        walls: Static walls.
        controller: Control law gains and design choices.
        plant: Unknown dynamics and disturbance.
        contact: MuJoCo's contact parameters (friction, solref, solimp).
        simulation: Time stepping and physics.
        groups: Groups of robots, each with its own initial state, reference and regions; when
            given, the top-level ``initial``, ``reference`` and ``regions`` must be left out.
        events: Failures and merges.
        expect: Checks, e.g. ``inside_fraction >= 0.95 at t=10`` (see :mod:`swarm_mj.expectations`).
        figure_times: Times of the four panels of ``--figure``, s (default: evenly spaced).
    """

    name: str = ""
    description: str = ""
    seed: int = 0
    robots: RobotsConfig = RobotsConfig()
    initial: InitialConfig = InitialConfig()
    reference: ReferenceConfig = ReferenceConfig()
    regions: tuple[RegionConfig, ...] = (RegionConfig(shape="circle", radius=10.0),)
    walls: tuple[WallConfig, ...] = ()
    controller: ControllerParams = ControllerParams()
    plant: PlantConfig = PlantConfig()
    contact: ContactConfig = ContactConfig()
    simulation: SimulationConfig = SimulationConfig()
    groups: tuple[GroupConfig, ...] = ()
    events: tuple[EventConfig, ...] = ()
    expect: tuple[str, ...] = ()
    figure_times: tuple[float, ...] = ()
    source: str = field(default="", compare=False)
    """The YAML text this scenario was loaded from (recorded in summaries)."""

    def schedule(self) -> regions.RegionSchedule:
        """The region schedule of the first group (of all robots without groups)."""
        return self.group_list()[0].schedule()

    def group_list(self) -> tuple[GroupConfig, ...]:
        """The groups; without ``groups``, one group "all" of every robot from the top-level keys."""
        if self.groups:
            return self.groups
        return (GroupConfig(name="all", count=self.robots.count, initial=self.initial,
                            reference=self.reference, regions=self.regions),)

    def group_of_robot(self) -> tuple[int, ...]:
        """Group index of each robot, (N,)."""
        return tuple(g for g, grp in enumerate(self.group_list()) for _ in range(grp.count))


# --- strict conversion --------------------------------------------------------------------------


class _Located:
    """Finds the line of a dotted key in the YAML text, for error messages."""

    def __init__(self, text: str) -> None:
        try:
            self._root: yaml.Node | None = yaml.compose(text, Loader=yaml.SafeLoader)
        except yaml.YAMLError:
            self._root = None

    def line(self, path: tuple[str | int, ...]) -> int | None:
        node = self._root
        line = None
        for part in path:
            if isinstance(node, yaml.MappingNode):
                match = [(k, v) for k, v in node.value if getattr(k, "value", None) == part]
                if not match:
                    return line
                key_node, node = match[0]
                line = key_node.start_mark.line + 1
            elif isinstance(node, yaml.SequenceNode) and isinstance(part, int):
                if part >= len(node.value):
                    return line
                node = node.value[part]
                line = node.start_mark.line + 1
            else:
                return line
        return line


def _key_text(key: str) -> str:
    """A key as it goes into a one-line message: odd keys (spaces, newlines, empty) are quoted."""
    return key if key.isidentifier() else repr(key)


class _Converter:
    def __init__(self, file: str, located: _Located) -> None:
        self.file = file
        self.located = located

    def fail(self, path: tuple[str | int, ...], message: str) -> ScenarioError:
        dotted = ".".join(_key_text(p) if isinstance(p, str) else f"[{p}]" for p in path).replace(".[", "[")
        line = self.located.line(path) if path else None
        where = f"{self.file}:{line}" if line else self.file
        key = f" {dotted}:" if dotted else ""
        return ScenarioError(f"{where}:{key} {message}")

    def convert(self, tp: Any, value: Any, path: tuple[str | int, ...]) -> Any:
        origin = typing.get_origin(tp)
        if origin is types.UnionType:
            inner = [a for a in typing.get_args(tp) if a is not type(None)]
            return None if value is None else self.convert(inner[0], value, path)
        if dataclasses.is_dataclass(tp):
            return self.dataclass(tp, value, path)
        if origin is Literal:
            allowed = typing.get_args(tp)
            if value not in allowed:
                options = ", ".join(repr(a) for a in allowed)
                return self._raise(path, f"{value!r} is not allowed; use one of {options}")
            return value
        if tp is bool:
            if not isinstance(value, bool):
                return self._raise(path, f"{value!r} is not a boolean; use true or false")
            return value
        if tp is int:
            if isinstance(value, bool) or not isinstance(value, int):
                return self._raise(path, f"{value!r} is not an integer")
            return value
        if tp is float:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                return self._raise(path, f"{value!r} is not a number")
            value = float(value)
            if math.isnan(value):
                return self._raise(path, "NaN is not allowed; give a number")
            return value
        if tp is str:
            if not isinstance(value, str):
                return self._raise(path, f"{value!r} is not a string")
            return value
        if origin is tuple:
            args = typing.get_args(tp)
            if not isinstance(value, list):
                return self._raise(path, f"{value!r} is not a list")
            if len(args) == 2 and args[1] is Ellipsis:
                return tuple(self.convert(args[0], v, (*path, i)) for i, v in enumerate(value))
            if len(value) != len(args):
                return self._raise(path, f"{value!r} must be a list of {len(args)} values")
            pairs = enumerate(zip(args, value, strict=True))
            return tuple(self.convert(a, v, (*path, i)) for i, (a, v) in pairs)
        if origin is dict:
            if not isinstance(value, dict):
                return self._raise(path, f"{value!r} is not a mapping")
            _, vt = typing.get_args(tp)
            return {str(k): self.convert(vt, v, (*path, str(k))) for k, v in value.items()}
        raise TypeError(f"unsupported field type {tp!r}")  # a bug in this module, not user input

    def _raise(self, path: tuple[str | int, ...], message: str) -> Any:
        raise self.fail(path, message)

    def dataclass(self, cls: Any, value: Any, path: tuple[str | int, ...]) -> Any:
        if value is None:
            value = {}
        if not isinstance(value, dict):
            kind = type(value).__name__
            raise self.fail(path, f"expected a mapping of keys, got a {kind} ({value!r:.40})")
        hints = typing.get_type_hints(cls)
        names = [f.name for f in dataclasses.fields(cls) if f.init and f.name != "source"]
        kwargs = {}
        for key, raw in value.items():
            if key not in names:
                hint = difflib.get_close_matches(str(key), names, n=1)
                suggestion = f"did you mean {hint[0]!r}? " if hint else ""
                raise self.fail((*path, str(key)), f"unknown key; {suggestion}allowed: {', '.join(names)}")
            kwargs[key] = self.convert(hints[key], raw, (*path, key))
        return cls(**kwargs)


def _require(cond: bool, conv: _Converter, path: tuple[str | int, ...], message: str) -> None:
    if not cond:
        raise conv.fail(path, message)


def _validate(s: Scenario, conv: _Converter) -> None:
    """Range and consistency checks that types alone cannot express."""
    positive = [
        (("robots", "count"), s.robots.count),
        (("robots", "radius"), s.robots.radius),
        (("robots", "mass"), s.robots.mass),
        (("robots", "force_limit"), s.robots.force_limit),
        (("simulation", "timestep"), s.simulation.timestep),
        (("simulation", "control_period"), s.simulation.control_period),
        (("simulation", "duration"), s.simulation.duration),
        (("simulation", "speed_limit"), s.simulation.speed_limit),
        (("controller", "detection_range"), s.controller.detection_range),
        (("controller", "rbf_width"), s.controller.rbf_width),
        (("controller", "min_distance"), s.controller.min_distance),
        (("controller", "range_factor"), s.controller.range_factor),
        (("controller", "sensing_horizon"), s.controller.sensing_horizon),
        (("controller", "range_min"), s.controller.range_min),
        (("controller", "range_time_constant"), s.controller.range_time_constant),
        (("controller", "obstacle_range"), s.controller.obstacle_range),
        (("controller", "apf_speed_gain"), s.controller.apf_speed_gain),
        (("controller", "apf_speed_max"), s.controller.apf_speed_max),
        (("controller", "boundary_image_factor"), s.controller.boundary_image_factor),
    ]
    for path, value in positive:
        _require(value > 0 and math.isfinite(value), conv, path,
                 f"{value!r} must be a positive finite number")
    _require(s.controller.shape_speed_max > 0, conv, ("controller", "shape_speed_max"),
             f"{s.controller.shape_speed_max!r} must be > 0 (.inf for no bound)")
    _require(s.controller.shape_accel_max > 0, conv, ("controller", "shape_accel_max"),
             f"{s.controller.shape_accel_max!r} must be > 0 (.inf for no bound)")
    for name in ("k_g", "k_v", "beta", "k_q", "gamma", "k_F", "apf_c"):
        value = getattr(s.controller, name)
        _require(value >= 0 and math.isfinite(value), conv, ("controller", name),
                 f"{value!r} must be a finite number >= 0")
    _require(0.0 <= s.controller.apf_taper < 1.0, conv, ("controller", "apf_taper"),
             f"{s.controller.apf_taper!r} must be in [0, 1) (a fraction of the detection range)")
    _require(len(s.controller.rbf_neighbor_levels) > 0, conv, ("controller", "rbf_neighbor_levels"),
             "needs at least one level")
    _require(len(s.controller.rbf_tracking_levels) > 0, conv, ("controller", "rbf_tracking_levels"),
             "needs at least one level")
    _require(s.controller.range_min <= s.controller.sensing_horizon, conv, ("controller", "range_min"),
             f"{s.controller.range_min!r} must not exceed sensing_horizon ({s.controller.sensing_horizon!r})")
    sim = s.simulation
    ratio = sim.control_period / sim.timestep
    _require(sim.timestep <= sim.control_period, conv, ("simulation", "timestep"),
             f"{sim.timestep!r} must not exceed control_period ({sim.control_period!r})")
    _require(abs(ratio - round(ratio)) < 1e-6, conv, ("simulation", "control_period"),
             f"{sim.control_period!r} must be a whole multiple of timestep ({sim.timestep!r})")
    con = s.contact
    _require(con.friction >= 0 and math.isfinite(con.friction), conv, ("contact", "friction"),
             f"{con.friction!r} must be a finite number >= 0")
    _require(con.solref[0] >= 2 * sim.timestep and con.solref[1] > 0, conv, ("contact", "solref"),
             f"{list(con.solref)!r} must be [timeconst >= 2 x timestep ({2 * sim.timestep:g} s), "
             "dampratio > 0]")
    dmin, dmax, width, mid, power = con.solimp
    _require(0 < dmin <= dmax < 1 and width > 0 and 0 < mid < 1 and power >= 1, conv,
             ("contact", "solimp"), f"{list(con.solimp)!r} must be [dmin, dmax, width, midpoint, power] "
             "with 0 < dmin <= dmax < 1, width > 0, 0 < midpoint < 1, power >= 1")

    if s.groups:
        total = sum(g.count for g in s.groups)
        _require(total == s.robots.count, conv, ("robots", "count"),
                 f"{s.robots.count!r} must equal the sum of the groups' counts ({total})")
        seen: set[str] = set()
        for k, g in enumerate(s.groups):
            _require(bool(g.name), conv, ("groups", k), "a group needs a name")
            _require(g.name not in seen, conv, ("groups", k, "name"), f"{g.name!r} is used twice")
            seen.add(g.name)
            _require(g.count > 0, conv, ("groups", k, "count"), f"{g.count!r} must be > 0")
            for c, x in enumerate(g.color):
                _require(0.0 <= x <= 1.0, conv, ("groups", k, "color", c), f"{x!r} must be in [0, 1]")
            _validate_group(s, g, ("groups", k), conv)
    else:
        _validate_group(s, s.group_list()[0], (), conv)

    # Start areas must hold their robots at the required separation.
    for k, g in enumerate(s.group_list()):
        sep = max(g.initial.min_separation, 2.0 * s.robots.radius)
        start_area = g.initial.size[0] * g.initial.size[1]
        # A random sequential packing jams near 55% coverage; refuse beyond 40%.
        disc_cover = g.count * math.pi * (sep / 2.0) ** 2
        base = ("groups", k, "initial") if s.groups else ("initial",)
        _require(disc_cover <= 0.4 * start_area, conv, (*base, "size"),
                 f"{list(g.initial.size)!r} m is too small for {g.count} robots at "
                 f"{sep} m separation (need at least {disc_cover / 0.4:.3g} m^2)")

    _validate_events(s, conv)

    models = (("dynamics", DYNAMICS_MODELS), ("disturbance", DISTURBANCE_MODELS))
    for part, registry in models:
        choice: ModelChoice = getattr(s.plant, part)
        _require(choice.model in registry, conv, ("plant", part, "model"),
                 f"{choice.model!r} is unknown; use one of {', '.join(sorted(registry))}")
        defaults = registry[choice.model][1]
        for key, val in choice.params.items():
            _require(key in defaults, conv, ("plant", part, "params", key),
                     f"unknown parameter of {choice.model!r}; allowed: {', '.join(defaults) or 'none'}")
            _require(math.isfinite(val), conv, ("plant", part, "params", key), f"{val!r} must be finite")

    # Walls must not overlap a start area (robots would start inside them).
    for k, w in enumerate(s.walls):
        _require(min(w.size) > 0, conv, ("walls", k, "size"), f"{list(w.size)!r} must be > 0")
        for g in s.group_list():
            cx, cy = g.initial.center
            hx, hy = g.initial.size[0] / 2, g.initial.size[1] / 2
            overlap_x = abs(w.center[0] - cx) < hx + w.size[0] / 2 + s.robots.radius
            overlap_y = abs(w.center[1] - cy) < hy + w.size[1] / 2 + s.robots.radius
            _require(not (overlap_x and overlap_y), conv, ("walls", k, "center"),
                     f"{list(w.center)!r}: the wall overlaps the start area")

    from swarm_mj.expectations import parse_expectation  # local: expectations imports config types

    for k, text in enumerate(s.expect):
        try:
            check = parse_expectation(text)
        except ValueError as err:
            raise conv.fail(("expect", k), str(err)) from None
        _require(check.time is None or check.time <= sim.duration + 1e-9, conv, ("expect", k),
                 f"{text!r}: t={check.time} is after the end of the run ({sim.duration} s)")


def _validate_group(s: Scenario, g: GroupConfig, base: tuple[str | int, ...], conv: _Converter) -> None:
    """Initial state, reference and region schedule of one group (base: its path prefix)."""
    sim = s.simulation
    for name in ("speed_max", "min_separation"):
        value = getattr(g.initial, name)
        _require(value >= 0 and math.isfinite(value), conv, (*base, "initial", name),
                 f"{value!r} must be a finite number >= 0")
    for k, v in enumerate(g.initial.size):
        _require(v > 0 and math.isfinite(v), conv, (*base, "initial", "size", k), f"{v!r} must be positive")
    for section, obj in (("initial", g.initial), ("reference", g.reference)):
        for f in dataclasses.fields(obj):
            val = getattr(obj, f.name)
            if isinstance(val, tuple):
                for k, x in enumerate(val):
                    _require(math.isfinite(x), conv, (*base, section, f.name, k), f"{x!r} must be finite")

    _require(len(g.regions) > 0, conv, (*base, "regions"), "needs at least one region")
    _require(g.regions[0].start == 0.0, conv, (*base, "regions", 0, "start"),
             f"{g.regions[0].start!r}: the first region must start at 0")
    for k, r in enumerate(g.regions):
        at = (*base, "regions", k)
        if k > 0:
            prev = g.regions[k - 1]
            _require(r.start >= prev.start + prev.blend, conv, (*at, "start"),
                     f"{r.start!r} must not be before the previous region's start + blend "
                     f"({prev.start + prev.blend!r})")
        _require(r.blend >= 0, conv, (*at, "blend"), f"{r.blend!r} must be >= 0")
        _require(r.start <= sim.duration, conv, (*at, "start"),
                 f"{r.start!r} is after the end of the run (simulation.duration {sim.duration!r})")
        if r.shape == "circle":
            _require(r.radius > 0, conv, (*at, "radius"), f"{r.radius!r} must be > 0 for a circle")
        elif r.shape == "ellipse":
            _require(min(r.radii) > 0, conv, (*at, "radii"), f"{list(r.radii)!r} must both be > 0")
        else:
            _require(0 < r.inner < r.outer, conv, (*at, "inner"),
                     f"{r.inner!r} must satisfy 0 < inner < outer ({r.outer!r})")
        # The region must hold the robots at their size (hexagonal packing of their discs).
        area = r.to_shape().area
        need = g.count * 2.0 * math.sqrt(3.0) * s.robots.radius**2
        _require(area >= need, conv, (*at, "shape"),
                 f"region of {area:.3g} m^2 cannot hold {g.count} robots of radius "
                 f"{s.robots.radius} m (needs at least {need:.3g} m^2)")


def _validate_events(s: Scenario, conv: _Converter) -> None:
    names = [g.name for g in s.group_list()]
    duration = s.simulation.duration
    merged: set[str] = set()
    for k, ev in enumerate(s.events):
        base: tuple[str | int, ...] = ("events", k)
        _require((ev.fail is None) != (ev.merge is None), conv, base,
                 "an event is one mapping with exactly one key: fail or merge")
        if ev.fail is not None:
            fe, at = ev.fail, (*base, "fail")
            _require(0.0 <= fe.time <= duration, conv, (*at, "time"),
                     f"{fe.time!r} must be within the run (0 to {duration!r} s)")
            _require(bool(fe.robots) != (fe.fraction > 0), conv, at,
                     "give exactly one of robots (a list of indices) or fraction (in (0, 1])")
            _require(fe.fraction <= 1.0, conv, (*at, "fraction"), f"{fe.fraction!r} must be in (0, 1]")
            for j, r in enumerate(fe.robots):
                _require(0 <= r < s.robots.count, conv, (*at, "robots", j),
                         f"{r!r} is not a robot index (0 to {s.robots.count - 1})")
            _require(fe.group == "" or fe.group in names, conv, (*at, "group"),
                     f"{fe.group!r} is not a group; groups: {', '.join(names)}")
            _require(fe.damping >= 0 and math.isfinite(fe.damping), conv, (*at, "damping"),
                     f"{fe.damping!r} must be a finite number >= 0")
        else:
            me, at = ev.merge, (*base, "merge")
            assert me is not None
            _require(len(me.groups) >= 2, conv, (*at, "groups"), "name at least two groups")
            for j, gname in enumerate(me.groups):
                _require(gname in names, conv, (*at, "groups", j),
                         f"{gname!r} is not a group; groups: {', '.join(names)}")
                _require(gname not in merged, conv, (*at, "groups", j),
                         f"{gname!r} already merges in an earlier event")
                merged.add(gname)
            _require(me.radius >= 0 and math.isfinite(me.radius), conv, (*at, "radius"),
                     f"{me.radius!r} must be > 0 (or 0 for the groups' total area)")
            _require(me.blend >= 0 and math.isfinite(me.blend), conv, (*at, "blend"),
                     f"{me.blend!r} must be a finite number >= 0")
            _require(0.0 <= me.time <= duration, conv, (*at, "time"),
                     f"{me.time!r} must be within the run (0 to {duration!r} s)")
            for j, x in enumerate(me.velocity):
                _require(math.isfinite(x), conv, (*at, "velocity", j), f"{x!r} must be finite")


def _apply_override(doc: dict[str, Any], key: str, raw: str, file: str) -> None:
    """Set a dotted key (``controller.k_v``) of the parsed document to a YAML-parsed value."""
    parts = key.split(".")
    if not all(parts):
        raise ScenarioError(f"{file}: --set {key}={raw}: the key must be dotted names like controller.k_v")
    try:
        value = yaml.safe_load(raw)
    except yaml.YAMLError:
        raise ScenarioError(f"{file}: --set {key}={raw}: the value is not valid YAML") from None
    node: Any = doc
    for part in parts[:-1]:
        if isinstance(node, list):  # a list element by index: events.0.fail.mode
            if not part.isdigit() or int(part) >= len(node):
                raise ScenarioError(f"{file}: --set {key}: {part} is not an index of the list "
                                    f"(0 to {len(node) - 1})")
            node = node[int(part)]
            continue
        if not isinstance(node.get(part, {}), (dict, list)):
            raise ScenarioError(f"{file}: --set {key}: {part} is not a section")
        node = node.setdefault(part, {})
    if isinstance(node, list):
        last = parts[-1]
        if not last.isdigit() or int(last) >= len(node):
            raise ScenarioError(f"{file}: --set {key}: {last} is not an index of the list")
        node[int(last)] = value
    else:
        node[parts[-1]] = value


def parse_scenario(
    text: str, file: str = "<string>", overrides: dict[str, str] | None = None
) -> Scenario:
    """Parse and validate scenario YAML text. Raises :class:`ScenarioError`.

    Args:
        text: The YAML text.
        file: Its name, for messages.
        overrides: Dotted keys and YAML values applied before validation (``--set``).
    """
    located = _Located(text)
    conv = _Converter(file, located)
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f"{file}:{mark.line + 1}" if mark else file
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        raise ScenarioError(f"{where}: not valid YAML: {problem}") from None
    if doc is None:
        raise ScenarioError(f"{file}: the file is empty; a scenario is a YAML mapping of sections")
    if not isinstance(doc, dict):
        raise ScenarioError(f"{file}: expected a YAML mapping of sections, got a {type(doc).__name__}")
    for key, raw in (overrides or {}).items():
        _apply_override(doc, key, raw, file)
    if doc.get("groups"):
        for key in ("initial", "reference", "regions"):
            if key in doc:
                line = located.line((key,))
                where = f"{file}:{line}" if line else file
                raise ScenarioError(f"{where}: {key}: not allowed with groups; give each group its own")
    scenario = conv.dataclass(Scenario, doc, ())
    if not scenario.name:
        scenario = dataclasses.replace(scenario, name=Path(file).stem)
    _validate(scenario, conv)
    return dataclasses.replace(scenario, source=text)


def load_scenario(path: str | Path, overrides: dict[str, str] | None = None) -> Scenario:
    """Load a scenario from a YAML file. Raises :class:`ScenarioError` with a one-line message."""
    path = Path(path)
    if not path.exists():
        raise ScenarioError(f"{path}: no such file")
    if path.is_dir():
        raise ScenarioError(f"{path}: is a directory, not a scenario file")
    try:
        raw = path.read_bytes()
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise ScenarioError(f"{path}: not a text file (it is not valid UTF-8)") from None
    except OSError as err:
        raise ScenarioError(f"{path}: cannot be read: {err.strerror}") from None
    if "\x00" in text:
        raise ScenarioError(f"{path}: not a text file (it holds NUL bytes)")
    return parse_scenario(text, str(path), overrides)


SCENARIO_DIR = Path(__file__).resolve().parent.parent / "scenarios"


def scenario_path(name_or_path: str) -> Path:
    """A path as given, or the shipped scenario of that name (``narrow_space``)."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") or p.exists() or "/" in name_or_path:
        return p
    candidate = SCENARIO_DIR / f"{name_or_path}.yaml"
    if candidate.exists():
        return candidate
    names = sorted(x.stem for x in SCENARIO_DIR.glob("*.yaml"))
    raise ScenarioError(
        f"{name_or_path}: no such scenario file or shipped scenario; shipped: {', '.join(names)}"
    )


