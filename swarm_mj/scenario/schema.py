"""The scenario schema: frozen dataclasses, every field with its unit, and the bound of every number.

Pure python + numpy; imports neither mujoco nor rerun. :mod:`swarm_mj.scenario.load` reads a YAML
file into this tree through the strict converter (:mod:`swarm_mj.scenario.convert`): unknown keys,
wrong types and out-of-range values raise :class:`ScenarioError`, whose one-line message names the
file, the dotted key (with its line where the YAML parser knows it), the value and what is allowed.
The shipped files are in :mod:`swarm_mj.scenario.registry`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any, Literal

from swarm_mj.files.inputs import (
    Bound,
    InputError,
)
from swarm_mj.geometry import regions
from swarm_mj.geometry.regions import RegionSchedule  # the field ``regions`` hides the module in class bodies
from swarm_mj.law.params import ControllerParams
from swarm_mj.law.presets import PRESETS as LAW_PRESETS
from swarm_mj.types import Dynamics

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
    blend. The others are compound regions (:mod:`swarm_mj.geometry.regions`), described by a signed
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
        op = self.shape  # narrowed to a compound kind by the branches above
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
        model: Model name (see :mod:`swarm_mj.plant.forces`).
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

    def schedule(self) -> RegionSchedule:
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
    move to the merged ones with a smoothstep (C1), see :mod:`swarm_mj.world.events`.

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
        expect: Checks, e.g. ``inside_fraction >= 0.95 at t=10`` (see :mod:`swarm_mj.scenario.expectations`).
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

    def schedule(self) -> RegionSchedule:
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
        "envelope_share": Bound(0, 1, lo_open=True, allowed="in (0, 1] (a share of the force limit)"),
    },
}
"""The allowed range of every numeric field, by class and field name (a tuple's elements and a
mapping's values share their field's bound). A field may instead state its own with
``dataclasses.field(metadata={"bound": Bound(...)})``, which takes precedence."""


PRESETS_OF: dict[type, dict[str, Any]] = {ControllerParams: LAW_PRESETS}
"""Sections that take ``preset: NAME``: the named instance they start from (:mod:`swarm_mj.law.presets`)."""


def field_bound(cls: type, f: dataclasses.Field[Any]) -> Bound | None:
    """The stated bound of a numeric field: its metadata's, else the table's; None if neither."""
    return f.metadata.get("bound") or BOUNDS.get(cls, {}).get(f.name)
