"""Scenario files: frozen dataclasses loaded strictly from YAML.

Pure python + numpy; imports neither mujoco nor rerun. Every field documents its unit. Unknown keys,
wrong types and out-of-range values raise :class:`ScenarioError`, whose one-line message names the
file, the dotted key (with its line where the YAML parser knows it), the value and what is allowed.
The ``scenarios/`` folder is the registry: a scenario's name is its file stem.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import math
import re
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml

from swarm_mj import regions
from swarm_mj.controller import ControllerParams
from swarm_mj.inputs import LIMITS, Bound, InputError, clip, decode_text, dotted, load_yaml, read_input, short
from swarm_mj.plant import DISTURBANCE_MODELS, DYNAMICS_MODELS

Dynamics = Literal["contact", "ideal"]
Solver = Literal["CG", "Newton", "PGS"]
ShapeKind = Literal["circle", "ellipse", "ring", "box", "polygon", "union", "intersection", "difference"]
BASIC_KINDS = ("circle", "ellipse", "ring")  # the paper's family: their parameters interpolate
COMPOUND_KINDS = ("union", "intersection", "difference")
MAX_PARTS = 16  # parts of one union / intersection / difference
MAX_SHAPE_DEPTH = 4  # levels of ``of`` (a car of wheels and a body needs 1)
MAX_POINTS = 256  # vertices of a polygon
FailureMode = Literal["vanish", "inert"]
MergeTrigger = Literal["touch", "time"]
DEFAULT_COLOR = (0.85, 0.25, 0.2)
MAX_PANELS = 16  # panels of a figure (figure_times, --panel-times)
MAX_TEXT = 200  # characters of a name or a check (they go into messages and tables)


class ScenarioError(InputError):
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
    """One entry of the region schedule, or one part of a compound region (in ``of``).

    The paper's shapes (``circle``, ``ellipse``, ``ring``) interpolate their parameters during a
    blend. The others are compound regions (:mod:`swarm_mj.regions`), described by a signed
    distance: ``box`` and ``polygon``, and ``union``, ``intersection`` and ``difference`` (the first
    part minus the others) of the parts in ``of``, composed with a smooth minimum / maximum of
    smoothing length ``smooth``. A blend to or from a compound region interpolates the two signed
    distances.

    Attributes:
        start: Time from which this shape holds, s (top level only).
        shape: ``circle`` (radius), ``ellipse`` (radii, angle), ``ring`` (inner, outer), ``box``
            (size, angle), ``polygon`` (points), ``union`` / ``intersection`` / ``difference`` (of,
            smooth).
        radius: Circle radius, m.
        radii: Ellipse radii along the region's x and y axes, m.
        angle: Ellipse or box rotation from the world x axis, degrees.
        inner: Ring inner radius, m.
        outer: Ring outer radius, m.
        blend: Duration of the smooth transition from the previous shape, s (0: a jump; top level
            only).
        center: Where a part sits relative to the reference point, m (parts in ``of``, boxes and
            polygons; a top-level circle, ellipse or ring is centred on the reference point).
        size: Box side lengths along its own axes, m.
        points: Polygon vertices relative to ``center``, m (3 to 256, a simple polygon).
        of: The parts of a union, intersection or difference (2 to 16).
        smooth: Smoothing length of the composition, m (0: sharp corners, no gradient there).
    """

    start: float = 0.0
    shape: ShapeKind = "circle"
    radius: float = 0.0
    radii: tuple[float, float] = (0.0, 0.0)
    angle: float = 0.0
    inner: float = 0.0
    outer: float = 0.0
    blend: float = 0.0
    center: tuple[float, float] = (0.0, 0.0)
    size: tuple[float, float] = (0.0, 0.0)
    points: tuple[tuple[float, float], ...] = ()
    of: tuple[RegionConfig, ...] = ()
    smooth: float = regions.SMOOTHING

    def to_shape(self) -> regions.Region:
        """The region: a basic :class:`regions.Shape` for the paper's kinds, else a compound one."""
        if self.shape == "circle":
            return regions.circle(self.radius)
        if self.shape == "ellipse":
            return regions.ellipse(self.radii[0], self.radii[1], math.radians(self.angle))
        if self.shape == "ring":
            return regions.ring(self.inner, self.outer)
        return self.to_part()

    def to_part(self) -> regions.Region:
        """This entry as a part of a compound region, placed at ``center``."""
        cx, cy = self.center
        if self.shape == "circle":
            return regions.Disc(self.radius, (cx, cy))
        if self.shape in ("ellipse", "ring"):
            basic = self.to_shape()
            assert isinstance(basic, regions.Shape)
            return regions.moved(basic, (cx, cy))
        if self.shape == "box":
            w, h = 0.5 * self.size[0], 0.5 * self.size[1]
            c, s = math.cos(math.radians(self.angle)), math.sin(math.radians(self.angle))
            corners = ((-w, -h), (w, -h), (w, h), (-w, h))
            return regions.Polygon(tuple((cx + c * x - s * y, cy + s * x + c * y) for x, y in corners))
        if self.shape == "polygon":
            return regions.Polygon(tuple((cx + x, cy + y) for x, y in self.points))
        op = typing.cast(regions.CompoundOp, self.shape)
        return regions.Compound(op, tuple(p.to_part() for p in self.of), smooth=self.smooth)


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
class PillarField:
    """A grid of equal pillars: ``rows`` along y by ``cols`` along x.

    Attributes:
        rows: Pillars along y.
        cols: Pillars along x.
        spacing: Distance between neighbouring pillar centres along x and along y, m.
        radius: Radius of every pillar, m.
        origin: Centre of the first pillar (smallest x and y), m.
        stagger: Shift every second row (odd row index) by half the x spacing, as in a staggered
            tube bank: no straight lane along x is left free.
    """

    rows: int = 1
    cols: int = 1
    spacing: tuple[float, float] = (5.0, 5.0)
    radius: float = 0.5
    origin: tuple[float, float] = (0.0, 0.0)
    stagger: bool = False

    def centres(self) -> list[tuple[float, float]]:
        """Pillar centres, row by row from the origin, m."""
        dx, dy = self.spacing
        return [(self.origin[0] + c * dx + (0.5 * dx if self.stagger and r % 2 else 0.0),
                 self.origin[1] + r * dy) for r in range(self.rows) for c in range(self.cols)]


@dataclass(frozen=True)
class ObstacleConfig:
    """One entry of ``obstacles``: a single pillar (``center`` and ``radius``) or a ``field``.

    A pillar is a static vertical cylinder (in the planar world a disc) that robots collide with
    and sense with their range sensors as an obstacle; it is not a formation member.

    Attributes:
        center: Centre of a single pillar, m.
        radius: Radius of a single pillar, m.
        field: A grid of pillars (then leave ``center`` and ``radius`` out).
    """

    center: tuple[float, float] | None = None
    radius: float = 0.0
    field: PillarField | None = None

    def pillars(self) -> list[tuple[float, float, float]]:
        """(x, y, radius) of each pillar of the entry, m."""
        if self.field is not None:
            return [(x, y, self.field.radius) for x, y in self.field.centres()]
        assert self.center is not None
        return [(self.center[0], self.center[1], self.radius)]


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
        sample_period: Time between the samples a run keeps (positions, velocities, metrics,
            recording frames), s: a whole multiple of control_period; None (the default) keeps
            every control step. Contact counts and forces are still tallied every physics step
            (a sample holds the largest count and the mean force since the one before), the guard
            still runs every physics step; the metrics and the checks read the kept samples. A
            10,000-robot run keeps 0.4 MB per sample, so long runs of large swarms need one.
    """

    timestep: float = 0.002
    control_period: float = 0.01
    duration: float = 31.0
    dynamics: Dynamics = "contact"
    solver: Solver = "CG"
    speed_limit: float = 100.0
    sample_period: float | None = None

    @property
    def samples_every(self) -> int:
        """Control steps per kept sample (1 without a sample_period)."""
        if self.sample_period is None:
            return 1
        return max(1, int(round(self.sample_period / self.control_period)))

    @property
    def kept_period(self) -> float:
        """Time between kept samples, s."""
        return self.control_period * self.samples_every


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
        obstacles: Pillars (single ones and fields); see :meth:`pillars`.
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
    obstacles: tuple[ObstacleConfig, ...] = ()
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

    def pillars(self) -> tuple[tuple[float, float, float], ...]:
        """(x, y, radius) of every pillar, m, in the order of ``obstacles`` (fields row by row)."""
        return tuple(p for entry in self.obstacles for p in entry.pillars())

    def group_of_robot(self) -> tuple[int, ...]:
        """Group index of each robot, (N,)."""
        return tuple(g for g, grp in enumerate(self.group_list()) for _ in range(grp.count))


# --- allowed ranges ----------------------------------------------------------------------------


LENGTH = 1e6  # m: positions and sizes; beyond this float64 keeps no useful resolution at robot scale
TIME = 1e12  # s: times; with timestep >= 1e-6 s step counts stay finite (the step limit is far lower)
_any_length = Bound(-LENGTH, LENGTH, unit=" m")
_size = Bound(0, LENGTH, unit=" m")
_positive_length = Bound(0, LENGTH, lo_open=True, unit=" m")
_time = Bound(0, TIME, unit=" s")
_gain = Bound(0, 1e6)
_positive = Bound(0, 1e6, lo_open=True)
DEFAULT_BOUND = Bound(-1e6, 1e6)
"""A numeric field that the table below does not list: finite and |x| <= 1e6 (a test lists every
field, so this is only a safety net for a field added since)."""

_SPEED = Bound(-1e6, 1e6, unit=" m/s")
BOUNDS: dict[type, dict[str, Bound]] = {
    RobotsConfig: {
        "count": Bound(0, math.inf, lo_open=True, limit="robots"),
        "radius": Bound(1e-3, 1e3, unit=" m"),
        "mass": Bound(1e-6, 1e6, unit=" kg"),
        "force_limit": Bound(1e-6, 1e9, unit=" N"),
    },
    InitialConfig: {
        "center": _any_length,
        "size": _positive_length,
        "speed_max": Bound(0, 1e6, unit=" m/s"),
        "min_separation": _size,
    },
    ReferenceConfig: {
        "position": _any_length, "velocity": _SPEED, "acceleration": Bound(-1e6, 1e6, unit=" m/s^2"),
    },
    RegionConfig: {
        "start": _time, "radius": _size, "radii": _size, "angle": Bound(-360, 360, unit=" degrees"),
        "inner": _size, "outer": _size, "blend": _time, "center": _any_length, "size": _size,
        "points": _any_length, "smooth": Bound(0, 1e3, unit=" m"),
    },
    WallConfig: {"center": _any_length, "size": _size},
    ObstacleConfig: {"center": _any_length, "radius": Bound(0, 1e3, unit=" m")},  # > 0: _validate_obstacles
    PillarField: {
        "rows": Bound(1, math.inf, limit="obstacles", allowed="an integer >= 1"),
        "cols": Bound(1, math.inf, limit="obstacles", allowed="an integer >= 1"),
        "spacing": Bound(0, LENGTH, lo_open=True, unit=" m"),
        "radius": Bound(0, 1e3, lo_open=True, unit=" m"),
        "origin": _any_length,
    },
    ModelChoice: {"params": DEFAULT_BOUND},
    ContactConfig: {"friction": Bound(0, 1e3), "solref": Bound(-1e6, 1e6), "solimp": Bound(-1e6, 1e6)},
    SimulationConfig: {
        "timestep": Bound(1e-6, 1.0, unit=" s"),
        "control_period": Bound(1e-6, 1e3, unit=" s"),
        "duration": Bound(0, TIME, lo_open=True, unit=" s"),
        "speed_limit": Bound(0, 1e9, lo_open=True, unit=" m/s"),
        "sample_period": Bound(1e-6, 1e3, unit=" s"),
    },
    GroupConfig: {
        "count": Bound(0, math.inf, lo_open=True, limit="robots"),
        "color": Bound(0, 1, allowed="in [0, 1]"),
    },
    FailEvent: {
        "time": _time,
        "robots": Bound(-math.inf, math.inf),  # indices: checked against robots.count below
        "fraction": Bound(0, 1, allowed="in (0, 1]"),
        "damping": Bound(0, 1e6, unit=" 1/s"),
    },
    MergeEvent: {
        "time": _time,
        "radius": Bound(0, LENGTH, allowed="> 0 (or 0 for the groups' total area), at most 1e+06 m"),
        "velocity": _SPEED,
        "blend": _time,
    },
    Scenario: {"seed": Bound(0, 2**63 - 1, allowed="an integer in [0, 2**63 - 1]"), "figure_times": _time},
    ControllerParams: {
        "k_g": _gain, "k_v": _gain, "beta": _gain, "k_q": _gain, "gamma": _gain, "k_F": _gain,
        "apf_c": _gain,
        "detection_range": _positive_length,
        "range_factor": Bound(0, 1e3, lo_open=True),
        "sensing_horizon": _positive_length,
        "range_min": _positive_length,
        "range_time_constant": Bound(0, TIME, lo_open=True, unit=" s"),
        "apf_accel_max": Bound(0, 1e6, lo_open=True, inf_ok=True, unit=" m/s^2"),
        "obstacle_range": _positive_length,
        "shape_speed_max": Bound(0, 1e6, lo_open=True, inf_ok=True, unit=" m/s"),
        "apf_taper": Bound(0, 1, hi_open=True, allowed="in [0, 1) (a fraction of the detection range)"),
        "apf_speed_gain": Bound(0, 1e6, lo_open=True, unit=" s"),
        "apf_speed_max": Bound(0, 1e6, lo_open=True, unit=" m/s"),
        "apf_yield_clearance": Bound(0, LENGTH, unit=" m"),
        "boundary_image_factor": Bound(0, 100, lo_open=True),  # image distance / gap (2: the mirror image)
        "shape_accel_max": Bound(0, 1e6, lo_open=True, inf_ok=True, unit=" m/s^2"),
        "min_distance": Bound(1e-6, LENGTH, unit=" m"),
        "rbf_neighbor_levels": _SPEED,
        "rbf_tracking_levels": _SPEED,
        "rbf_width": Bound(1e-6, 1e6, unit=" m/s"),
    },
}
"""The allowed range of every numeric field, by class and field name (a tuple's elements and a
mapping's values share their field's bound). A field may instead state its own with
``dataclasses.field(metadata={"bound": Bound(...)})``, which takes precedence."""


def field_bound(cls: type, f: dataclasses.Field[Any]) -> Bound | None:
    """The stated bound of a numeric field: its metadata's, else the table's; None if neither."""
    return f.metadata.get("bound") or BOUNDS.get(cls, {}).get(f.name)


# --- strict conversion --------------------------------------------------------------------------


class _Located:
    """Finds the line of a dotted key in the composed YAML, for error messages."""

    def __init__(self, root: yaml.Node | None) -> None:
        self._root = root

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


class _Converter:
    def __init__(self, file: str, located: _Located) -> None:
        self.file = file
        self.located = located

    def fail(self, path: tuple[str | int, ...], message: str) -> ScenarioError:
        line = self.located.line(path) if path else None
        where = f"{self.file}:{line}" if line else self.file
        key = f" {dotted(path)}:" if path else ""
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
                return self._raise(path, f"{short(value)} is not allowed; use one of {options}")
            return value
        if tp is bool:
            if not isinstance(value, bool):
                return self._raise(path, f"{short(value)} is not a boolean; use true or false")
            return value
        if tp is int:
            if isinstance(value, bool) or not isinstance(value, int):
                return self._raise(path, f"{short(value)} is not an integer")
            return value
        if tp is float:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                return self._raise(path, f"{short(value)} is not a number{_float_hint(value)}")
            try:
                value = float(value)
            except OverflowError:  # an integer of hundreds of digits
                return self._raise(path, f"{short(value)} is too large for a number (at most about 1.8e308)")
            if math.isnan(value):
                return self._raise(path, "NaN is not allowed; give a number")
            return value
        if tp is str:
            if not isinstance(value, str):
                return self._raise(path, f"{short(value)} is not a string")
            return value
        if origin is tuple:
            args = typing.get_args(tp)
            if not isinstance(value, list):
                return self._raise(path, f"{short(value)} is not a list")
            if len(args) == 2 and args[1] is Ellipsis:
                return tuple(self.convert(args[0], v, (*path, i)) for i, v in enumerate(value))
            if len(value) != len(args):
                return self._raise(path, f"{short(value)} must be a list of {len(args)} values")
            pairs = enumerate(zip(args, value, strict=True))
            return tuple(self.convert(a, v, (*path, i)) for i, (a, v) in pairs)
        if origin is dict:
            if not isinstance(value, dict):
                return self._raise(path, f"{short(value)} is not a mapping")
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
            raise self.fail(path, f"expected a mapping of keys, got a {kind} ({short(value)})")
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


_LOOKS_LIKE_FLOAT = re.compile(r"^([-+]?[0-9][0-9_]*)(\.[0-9_]*)?[eE]([-+]?)([0-9]+)$")


def _float_hint(value: Any) -> str:
    """YAML 1.1 reads 1e-3 and 1.0e3 as text (a float needs a dot and a signed exponent): say so."""
    m = _LOOKS_LIKE_FLOAT.match(value) if isinstance(value, str) else None
    if not m:
        return ""
    return f" (YAML reads it as text; write {m[1]}{m[2] or '.0'}e{m[3] or '+'}{m[4]})"


def _require(cond: bool, conv: _Converter, path: tuple[str | int, ...], message: str) -> None:
    if not cond:
        raise conv.fail(path, message)


def _check_bounds(obj: Any, conv: _Converter, path: tuple[str | int, ...]) -> None:
    """Every number of a converted dataclass tree against its field's :class:`Bound`."""
    cls = type(obj)
    for f in dataclasses.fields(obj):
        if not f.init or f.name == "source":
            continue
        value = getattr(obj, f.name)
        at = (*path, f.name)
        bound = field_bound(cls, f) or DEFAULT_BOUND
        if dataclasses.is_dataclass(value):
            _check_bounds(value, conv, at)
        elif isinstance(value, tuple):
            for k, x in enumerate(value):
                if dataclasses.is_dataclass(x):
                    _check_bounds(x, conv, (*at, k))
                elif isinstance(x, tuple):  # a list of points
                    for kk, y in enumerate(x):
                        _check_number(y, bound, conv, (*at, k, kk))
                else:
                    _check_number(x, bound, conv, (*at, k))
        elif isinstance(value, dict):
            for key, x in value.items():
                _check_number(x, bound, conv, (*at, key))
        else:
            _check_number(value, bound, conv, at)


def _check_number(x: Any, bound: Bound, conv: _Converter, path: tuple[str | int, ...]) -> None:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return
    problem = bound.problem(x)
    if problem:
        raise conv.fail(path, f"{short(x)} {problem}")


def _check_limits(s: Scenario, conv: _Converter, where: tuple[str | int, ...] | None = None) -> None:
    """What the scenario asks for against :data:`swarm_mj.inputs.LIMITS` (steps, centres, walls,
    memory). ``where`` names the key to blame for the run's length (a flag such as --duration)."""
    sim = s.simulation
    length: tuple[str | int, ...] = ("simulation", "duration") if where is None else where
    steps = sim.duration / sim.timestep
    if LIMITS["steps"].exceeded(steps):
        raise conv.fail(length, LIMITS["steps"].refusal(
            f"{sim.duration:g} s at timestep {sim.timestep:g} s is {steps:.3g} physics steps"))
    nb, tr = len(s.controller.rbf_neighbor_levels), len(s.controller.rbf_tracking_levels)
    centres = nb * nb * tr * tr
    if LIMITS["rbf_centres"].exceeded(centres):
        key = "rbf_neighbor_levels" if nb >= tr else "rbf_tracking_levels"
        raise conv.fail(("controller", key), LIMITS["rbf_centres"].refusal(
            f"{nb} neighbour and {tr} tracking levels make {nb}^2 x {tr}^2 = {centres} RBF centres"))
    if LIMITS["walls"].exceeded(len(s.walls)):
        raise conv.fail(("walls",), LIMITS["walls"].refusal(f"{len(s.walls)} walls"))
    parts = estimate_memory(s)
    total = sum(parts.values())
    if LIMITS["memory_mb"].exceeded(total / 1e6):
        blame = {"recorded samples": length,
                 "RBF network": ("controller", "rbf_tracking_levels"),
                 "model": ("robots", "count"),
                 "neighbour pairs": ("controller", "detection_range"),
                 "compiled kernels": ("robots", "count")}
        biggest = max(parts, key=lambda k: parts[k])
        detail = ", ".join(f"{name} {size / 1e6:.0f} MB" for name, size in parts.items())
        raise conv.fail(blame[biggest], LIMITS["memory_mb"].refusal(
            f"the run needs about {total / 1e6:.0f} MB ({detail}; {s.robots.count} robots)"))


@functools.lru_cache(maxsize=1)
def kernels_load() -> float:
    """Bytes that loading swarm_mj's cached numba kernels adds to a process, by numba's version.

    Measured as the peak growth of a 2-robot, 0.05 s run (``tests/test_hostile.py``'s method):
    39-51 MB with numba 0.68.1, 25 MB with 0.60.0 (the lowest release pyproject allows). Read from
    the installed package's metadata: the configuration does not import numba.
    """
    from importlib.metadata import PackageNotFoundError, version

    try:
        major_minor = tuple(int(x) for x in version("numba").split(".")[:2])
    except (PackageNotFoundError, ValueError):
        return 52e6
    return 28e6 if major_minor <= (0, 60) else 52e6


def estimate_memory(s: Scenario) -> dict[str, float]:
    """Bytes a run of the scenario needs at its peak, by part: an upper bound within about 2x of
    what runs measured (tests/test_hostile.py checks both sides; the README has the figures).

    - Recorded samples: every kept sample (every control step, or every ``sample_period``) keeps
      positions, velocities, ranges and two flags of every robot (42 bytes, written once into the
      run's arrays) and about 26 metrics: 50 bytes per robot and 5 kB per sample.
    - RBF network: weights (N, n, 2) and features (N, n) with their temporaries: 48 bytes per robot
      and centre.
    - Model: MuJoCo's model and data, about 20 kB per robot.
    - Neighbour pairs: at most every robot within reach of another, at the densest packing of
      discs of the robots' radius (2 sqrt(3) r^2 per robot); about 100 bytes per pair.
    - Compiled kernels: loading numba's cached machine code adds to a process once, whatever the
      scenario (the plant's, the metrics' and the control step's kernels): :func:`kernels_load`.
    """
    n = s.robots.count
    sim, c = s.simulation, s.controller
    kept = sim.duration / sim.kept_period
    samples = math.floor(kept + 1e-9) + 1 + (abs(kept - round(kept)) > 1e-6)  # and the last step's
    groups = max(1, len(s.groups))
    centres = len(c.rbf_neighbor_levels) ** 2 * len(c.rbf_tracking_levels) ** 2
    reach = max(c.detection_range, c.obstacle_range,
                c.sensing_horizon if c.range_mode == "adaptive" else 0.0)
    per_robot = math.pi * reach**2 / (2.0 * math.sqrt(3.0) * s.robots.radius**2)
    pairs = n * min(n, per_robot)
    return {
        "recorded samples": samples * (50.0 * n + 400.0 * groups + 5000.0),
        "RBF network": 48.0 * n * centres + 200.0 * centres,
        "model": 20e3 * (n + len(s.walls) + _pillar_count(s)),
        "neighbour pairs": 100.0 * pairs,
        "compiled kernels": kernels_load(),
    }


def _validate(s: Scenario, conv: _Converter) -> None:
    """Range and consistency checks that types alone cannot express."""
    _check_bounds(s, conv, ())
    texts = [(("name",), s.name), *((("expect", k), e) for k, e in enumerate(s.expect)),
             *((("groups", k, "name"), g.name) for k, g in enumerate(s.groups))]
    for at, text in texts:
        _require(len(text) <= MAX_TEXT, conv, at,
                 f"{short(text)} is {len(text)} characters; at most {MAX_TEXT}")
    _require(len(s.figure_times) <= MAX_PANELS, conv, ("figure_times",),
             f"{len(s.figure_times)} times; a figure has at most {MAX_PANELS} panels")
    for k, t in enumerate(s.figure_times):
        _require(t <= s.simulation.duration, conv, ("figure_times", k),
                 f"{t!r} is after the end of the run (simulation.duration {s.simulation.duration!r})")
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
    if sim.sample_period is not None:
        every = sim.sample_period / sim.control_period
        _require(sim.sample_period >= sim.control_period - 1e-12 and abs(every - round(every)) < 1e-6,
                 conv, ("simulation", "sample_period"),
                 f"{sim.sample_period!r} must be a whole multiple of control_period ({sim.control_period!r})")
        _require(sim.sample_period <= sim.duration, conv, ("simulation", "sample_period"),
                 f"{sim.sample_period!r} must not exceed duration ({sim.duration!r})")
    con = s.contact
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
                 f"{short(choice.model)} is unknown; use one of {', '.join(sorted(registry))}")
        defaults = registry[choice.model][1]
        for key in choice.params:
            _require(key in defaults, conv, ("plant", part, "params", key),
                     f"unknown parameter of {choice.model!r}; allowed: {', '.join(defaults) or 'none'}")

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

    _validate_obstacles(s, conv)

    from swarm_mj.expectations import parse_expectation  # local: expectations imports config types

    for k, text in enumerate(s.expect):
        try:
            check = parse_expectation(text)
        except ValueError as err:
            raise conv.fail(("expect", k), str(err)) from None
        _require(math.isfinite(check.value), conv, ("expect", k), f"{text!r}: the threshold must be finite")
        _require(check.time is None or check.time <= sim.duration + 1e-9, conv, ("expect", k),
                 f"{text!r}: t={check.time} is after the end of the run ({sim.duration} s)")
    _check_limits(s, conv)


def _pillar_count(s: Scenario) -> int:
    """Pillars of the scenario, counted without expanding its fields."""
    return sum(e.field.rows * e.field.cols if e.field is not None else 1 for e in s.obstacles)


def _validate_obstacles(s: Scenario, conv: _Converter) -> None:
    """Each entry is one pillar or one field; no pillar overlaps a start area (robots would start
    inside it) and a field's pillars do not overlap one another."""
    for k, entry in enumerate(s.obstacles):
        at: tuple[str | int, ...] = ("obstacles", k)
        if entry.field is not None:
            _require(entry.center is None and entry.radius == 0.0, conv, at,
                     "give either center and radius (one pillar) or field, not both")
            f = entry.field
            min_gap = min(f.spacing[0] if f.cols > 1 or (f.stagger and f.rows > 1) else math.inf,
                          f.spacing[1] if f.rows > 1 else math.inf)
            _require(min_gap > 2.0 * f.radius, conv, (*at, "field", "spacing"),
                     f"{list(f.spacing)!r} must exceed the pillars' diameter ({2.0 * f.radius:g} m)")
        else:
            _require(entry.center is not None, conv, (*at, "center"),
                     "a pillar needs center and radius (or give field)")
            _require(entry.radius > 0, conv, (*at, "radius"),
                     f"{entry.radius!r}: a pillar needs radius > 0 (or give field)")
    # Counted before the fields are expanded (a field of 1000 x 1000 is refused, not built).
    n_pillars = _pillar_count(s)
    if LIMITS["obstacles"].exceeded(n_pillars):
        raise conv.fail(("obstacles",), LIMITS["obstacles"].refusal(f"{n_pillars} pillars"))
    entry_of = [k for k, e in enumerate(s.obstacles) for _ in e.pillars()]
    for (x, y, r), k in zip(s.pillars(), entry_of, strict=True):
        for g in s.group_list():
            cx, cy = g.initial.center
            hx, hy = g.initial.size[0] / 2, g.initial.size[1] / 2
            # distance from the pillar's centre to the start rectangle
            dx, dy = max(abs(x - cx) - hx, 0.0), max(abs(y - cy) - hy, 0.0)
            _require(math.hypot(dx, dy) >= r + s.robots.radius, conv, ("obstacles", k),
                     f"the pillar at [{x:g}, {y:g}] (radius {r:g} m) overlaps the start area")


def _validate_group(s: Scenario, g: GroupConfig, base: tuple[str | int, ...], conv: _Converter) -> None:
    """Initial state, reference and region schedule of one group (base: its path prefix)."""
    sim = s.simulation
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
        _require(r.start <= sim.duration, conv, (*at, "start"),
                 f"{r.start!r} is after the end of the run (simulation.duration {sim.duration!r})")
        _require(r.shape not in BASIC_KINDS or r.center == (0.0, 0.0), conv, (*at, "center"),
                 f"{list(r.center)!r}: a top-level {r.shape} is centred on the reference point; "
                 "place it inside a union (of: [...]) to move it")
        _validate_shape(r, at, conv, 0)
        # The region must hold the robots at their size (hexagonal packing of their discs).
        area = r.to_shape().area
        need = g.count * 2.0 * math.sqrt(3.0) * s.robots.radius**2
        _require(area >= need, conv, (*at, "shape"),
                 f"region of {area:.3g} m^2 cannot hold {g.count} robots of radius "
                 f"{s.robots.radius} m (needs at least {need:.3g} m^2)")


def _validate_shape(r: RegionConfig, at: tuple[str | int, ...], conv: _Converter, depth: int) -> None:
    """The keys of one region entry or part (``depth``: levels of ``of`` above it)."""
    if r.shape == "circle":
        _require(r.radius > 0, conv, (*at, "radius"), f"{r.radius!r} must be > 0 for a circle")
    elif r.shape == "ellipse":
        _require(min(r.radii) > 0, conv, (*at, "radii"), f"{list(r.radii)!r} must both be > 0")
    elif r.shape == "ring":
        _require(0 < r.inner < r.outer, conv, (*at, "inner"),
                 f"{r.inner!r} must satisfy 0 < inner < outer ({r.outer!r})")
    elif r.shape == "box":
        _require(min(r.size) > 0, conv, (*at, "size"), f"{list(r.size)!r} must both be > 0 for a box")
    elif r.shape == "polygon":
        _require(3 <= len(r.points) <= MAX_POINTS, conv, (*at, "points"),
                 f"{len(r.points)} points; a polygon has 3 to {MAX_POINTS} ([[x, y], ...] in m)")
        problem = regions.polygon_problem(r.points)
        _require(not problem, conv, (*at, "points"), f"{problem}; give a simple polygon's vertices in order")
    else:
        _require(2 <= len(r.of) <= MAX_PARTS, conv, (*at, "of"),
                 f"{len(r.of)} parts; a {r.shape} needs 2 to {MAX_PARTS} shapes in of: [...]")
        _require(depth < MAX_SHAPE_DEPTH, conv, (*at, "of"),
                 f"nested {depth + 1} levels deep; compound shapes nest at most {MAX_SHAPE_DEPTH} levels")
        for k, part in enumerate(r.of):
            where = (*at, "of", k)
            _require(part.start == 0.0, conv, (*where, "start"),
                     f"{part.start!r}: a part has no start of its own (set it on the top-level entry)")
            _require(part.blend == 0.0, conv, (*where, "blend"),
                     f"{part.blend!r}: a part has no blend of its own (set it on the top-level entry)")
            _validate_shape(part, where, conv, depth + 1)
    if r.shape not in COMPOUND_KINDS:
        _require(not r.of, conv, (*at, "of"), f"only a union, intersection or difference has parts, "
                 f"not a {r.shape}")
    if r.shape != "polygon":
        _require(not r.points, conv, (*at, "points"), f"only a polygon has points, not a {r.shape}")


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
                     f"{short(fe.group)} is not a group; groups: {', '.join(names)}")
        else:
            me, at = ev.merge, (*base, "merge")
            assert me is not None
            _require(len(me.groups) >= 2, conv, (*at, "groups"), "name at least two groups")
            for j, gname in enumerate(me.groups):
                _require(gname in names, conv, (*at, "groups", j),
                         f"{short(gname)} is not a group; groups: {', '.join(names)}")
                _require(gname not in merged, conv, (*at, "groups", j),
                         f"{gname!r} already merges in an earlier event")
                merged.add(gname)
            _require(0.0 <= me.time <= duration, conv, (*at, "time"),
                     f"{me.time!r} must be within the run (0 to {duration!r} s)")


def _apply_override(doc: dict[str, Any], key: str, raw: str, file: str) -> None:
    """Set a dotted key (``controller.k_v``) of the parsed document to a YAML-parsed value."""
    flag = f"--set {clip(key, 60)}"
    parts = key.split(".")
    if not all(parts):
        raise ScenarioError(f"{file}: {flag}={clip(raw, 40)}: the key must be dotted names like "
                            "controller.k_v")
    try:
        value, _ = load_yaml(raw, flag)
    except InputError as err:
        raise ScenarioError(f"{file}: {err}") from None
    node: Any = doc
    for depth, part in enumerate(parts[:-1]):
        if isinstance(node, list):  # a list element by index: events.0.fail.mode
            if not part.isdigit() or int(part) >= len(node):
                raise ScenarioError(f"{file}: {flag}: {clip(part, 40)} is not an index of the list "
                                    f"(0 to {len(node) - 1})")
            node = node[int(part)]
        elif isinstance(node, dict):
            if not isinstance(node.get(part, {}), (dict, list)):
                raise ScenarioError(f"{file}: {flag}: {clip(part, 40)} is not a section")
            node = node.setdefault(part, {})
        else:
            section = clip(".".join(parts[:depth]), 60)
            raise ScenarioError(f"{file}: {flag}: {section} is a value, not a section")
    if isinstance(node, list):
        last = parts[-1]
        if not last.isdigit() or int(last) >= len(node):
            raise ScenarioError(f"{file}: {flag}: {clip(last, 40)} is not an index of the list")
        node[int(last)] = value
    elif isinstance(node, dict):
        node[parts[-1]] = value
    else:
        raise ScenarioError(f"{file}: {flag}: {clip('.'.join(parts[:-1]), 60)} is a value, not a section")


def parse_scenario(
    text: str, file: str = "<string>", overrides: dict[str, str] | None = None
) -> Scenario:
    """Parse and validate scenario YAML text. Raises :class:`ScenarioError`.

    Args:
        text: The YAML text.
        file: Its name, for messages.
        overrides: Dotted keys and YAML values applied before validation (``--set``).
    """
    size = LIMITS["file_bytes"]
    if size.exceeded(len(text)):
        raise ScenarioError(f"{file}: {size.refusal(f'{len(text)} characters')}")
    try:
        doc, root = load_yaml(text, file)
    except InputError as err:
        raise ScenarioError(str(err)) from None
    located = _Located(root)
    conv = _Converter(file, located)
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
    """Load a scenario from a YAML file, or a shipped one by name (``"smoke"``, see
    :func:`scenario_path`). Raises :class:`ScenarioError` with a one-line message.

    The file must be a regular file within ``SWARM_MJ_MAX_FILE_BYTES`` (a FIFO is refused, not
    waited on) and UTF-8 text.
    """
    path = scenario_path(path) if isinstance(path, str) else Path(path)
    try:
        text = decode_text(read_input(path, LIMITS["file_bytes"], "scenario file"), path)
    except InputError as err:
        raise ScenarioError(str(err)) from None
    return parse_scenario(text, str(path), overrides)


def check_run(scenario: Scenario, seed: int | None = None, duration: float | None = None,
              dynamics: str | None = None,
              flags: tuple[str, str, str] = ("seed", "duration", "dynamics")) -> None:
    """Check a seed, duration and dynamics that replace the scenario's (``--seed``, ``--duration``).

    Args:
        scenario: A validated scenario.
        seed: The replacing seed, or None.
        duration: The replacing duration, s, or None.
        dynamics: The replacing dynamics, or None.
        flags: How the three are named in messages.

    Raises:
        ScenarioError: Naming the flag, the value and what is allowed (or the limit it breaks).
    """
    seed_flag, duration_flag, dynamics_flag = flags
    if seed is not None:
        if isinstance(seed, bool) or not isinstance(seed, int):
            raise ScenarioError(f"{seed_flag}: {short(seed)} is not an integer")
        problem = BOUNDS[Scenario]["seed"].problem(seed)
        if problem:
            raise ScenarioError(f"{seed_flag}: {short(seed)} {problem}")
    if dynamics is not None and dynamics not in typing.get_args(Dynamics):
        options = ", ".join(repr(a) for a in typing.get_args(Dynamics))
        raise ScenarioError(f"{dynamics_flag}: {short(dynamics)} is not allowed; use one of {options}")
    if duration is not None:
        if isinstance(duration, bool) or not isinstance(duration, (int, float)):
            raise ScenarioError(f"{duration_flag}: {short(duration)} is not a number of seconds")
        try:
            problem = BOUNDS[SimulationConfig]["duration"].problem(float(duration))
        except OverflowError:
            problem = "is too large for a number"
        if problem:
            raise ScenarioError(f"{duration_flag}: {short(duration)} {problem}")
        longer = dataclasses.replace(scenario, simulation=dataclasses.replace(
            scenario.simulation, duration=float(duration)))
        _check_limits(longer, _Converter(duration_flag, _Located(None)), ())


# --- run summaries as input (rerun-from) --------------------------------------------------------

RunStatus = Literal["completed", "diverged", "interrupted"]


@dataclass(frozen=True)
class RunRecord:
    """What ``rerun-from`` reads from one entry of a ``run --summary`` file (other keys are ignored).

    Attributes:
        scenario_text: The scenario's YAML, validated like a file.
        seed: Seed of the run.
        dynamics: ``contact`` or ``ideal``.
        duration: Simulated time, s.
        status: How the run ended.
        final_metrics: Final value of each metric (null where undefined).
        scenario: Scenario name.
        overrides: The run's ``--set`` overrides, dotted key to YAML text.
        controller: The run's ``--controller`` spec ("" for the paper law).
        step: The paper law's control step the run used (``--step``; summaries written before the
            flag existed were all ``compiled`` or older numpy-step runs, which reproduce only to
            rounding on the compiled step).
    """

    scenario_text: str
    seed: int
    dynamics: Dynamics
    duration: float
    status: RunStatus
    final_metrics: dict[str, float | None]
    scenario: str = ""
    overrides: dict[str, str] = field(default_factory=dict)
    controller: str = ""
    step: Literal["compiled", "numpy", "deferred"] = "compiled"


BOUNDS[RunRecord] = {
    "seed": BOUNDS[Scenario]["seed"],
    "duration": BOUNDS[SimulationConfig]["duration"],
    "final_metrics": Bound(-math.inf, math.inf, allowed="a finite number or null"),
}


def load_summary(path: str | Path) -> list[tuple[RunRecord, Scenario]]:
    """Read and validate a ``run --summary`` file: every entry and its scenario, before any run.

    Raises:
        ScenarioError: Naming the file, the entry and key (``[2].dynamics``), the value and what is
            allowed; the scenario text's own errors name ``FILE[k].scenario_text`` and its line.
    """
    import json

    file = str(path)
    try:
        text = decode_text(read_input(path, LIMITS["results_bytes"], "summary file"), path)
        doc = json.loads(text)
    except InputError as err:
        raise ScenarioError(str(err)) from None
    except json.JSONDecodeError as err:
        raise ScenarioError(f"{file}:{err.lineno}: not a JSON summary: {err.msg}") from None
    except RecursionError:
        raise ScenarioError(f"{file}: not a JSON summary: nested too deeply") from None
    except ValueError as err:  # an integer of more than 4300 digits
        raise ScenarioError(f"{file}: not a JSON summary: {clip(str(err))}") from None
    entries = doc if isinstance(doc, list) else [doc]
    if not entries:
        raise ScenarioError(f"{file}: the summary lists no runs")
    if LIMITS["runs"].exceeded(len(entries)):
        raise ScenarioError(f"{file}: {LIMITS['runs'].refusal(f'{len(entries)} runs')}")
    conv = _Converter(file, _Located(None))
    names = [f.name for f in dataclasses.fields(RunRecord)]
    required = [f.name for f in dataclasses.fields(RunRecord)
                if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
    out = []
    for k, entry in enumerate(entries):
        base: tuple[str | int, ...] = (k,) if isinstance(doc, list) else ()
        if not isinstance(entry, dict):
            raise conv.fail(base, f"expected a run's summary (a mapping), got a {type(entry).__name__}")
        missing = [key for key in required if key not in entry]
        if missing:
            raise ScenarioError(f"{file}: entry {k} lacks {', '.join(missing)}; write summaries with "
                                "'swarm-mj run --summary'")
        record = conv.dataclass(RunRecord, {key: entry[key] for key in names if key in entry}, base)
        _check_bounds(record, conv, base)
        overrides = {"name": json.dumps(record.scenario), **record.overrides}
        scenario = parse_scenario(record.scenario_text, f"{file}[{k}].scenario_text", overrides)
        at = f"{file}: {dotted(base) + '.' if base else ''}"
        check_run(scenario, record.seed, record.duration, record.dynamics,
                  flags=(f"{at}seed", f"{at}duration", f"{at}dynamics"))
        out.append((record, scenario))
    return out


# The shipped scenarios are package data: swarm_mj/scenarios is a link to the repository's top-level
# scenarios/ folder, which the wheel build follows and copies (pyproject package-data).
SCENARIO_DIR = Path(__file__).resolve().parent / "scenarios"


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


