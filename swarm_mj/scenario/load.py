"""Loading scenarios: parse YAML, convert strictly, validate what types cannot express, apply
``--set`` overrides; and the checks of a seed, duration or dynamics that replace a scenario's.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from pathlib import Path
from typing import Any

import numpy as np

from swarm_mj.files.inputs import (
    LIMITS,
    InputError,
    clip,
    decode_text,
    load_yaml,
    read_input,
    short,
)
from swarm_mj.geometry import regions
from swarm_mj.law.envelope import bound
from swarm_mj.plant.forces import DISTURBANCE_MODELS, DYNAMICS_MODELS, Plant
from swarm_mj.scenario.budget import check_limits, pillar_count
from swarm_mj.scenario.convert import Converter, Located, check_bounds, require
from swarm_mj.scenario.registry import scenario_path
from swarm_mj.scenario.schema import (
    BASIC_KINDS,
    BOUNDS,
    COMPOUND_KINDS,
    MAX_PANELS,
    MAX_PARTS,
    MAX_POINTS,
    MAX_SHAPE_DEPTH,
    MAX_TEXT,
    GroupConfig,
    ModelChoice,
    RegionConfig,
    Scenario,
    ScenarioError,
    SimulationConfig,
)
from swarm_mj.types import Dynamics, FloatArray


def _validate(s: Scenario, conv: Converter) -> None:
    """Range and consistency checks that types alone cannot express."""
    check_bounds(s, conv, ())
    texts = [(("name",), s.name), *((("expect", k), e) for k, e in enumerate(s.expect)),
             *((("groups", k, "name"), g.name) for k, g in enumerate(s.groups))]
    for at, text in texts:
        require(len(text) <= MAX_TEXT, conv, at,
                 f"{short(text)} is {len(text)} characters; at most {MAX_TEXT}")
    require(len(s.figure_times) <= MAX_PANELS, conv, ("figure_times",),
             f"{len(s.figure_times)} times; a figure has at most {MAX_PANELS} panels")
    for k, t in enumerate(s.figure_times):
        require(t <= s.simulation.duration, conv, ("figure_times", k),
                 f"{t!r} is after the end of the run (simulation.duration {s.simulation.duration!r})")
    require(len(s.controller.rbf_neighbor_levels) > 0, conv, ("controller", "rbf_neighbor_levels"),
             "needs at least one level")
    require(len(s.controller.rbf_tracking_levels) > 0, conv, ("controller", "rbf_tracking_levels"),
             "needs at least one level")
    require(s.controller.range_min <= s.controller.sensing_horizon, conv, ("controller", "range_min"),
             f"{s.controller.range_min!r} must not exceed sensing_horizon ({s.controller.sensing_horizon!r})")
    sim = s.simulation
    ratio = sim.control_period / sim.timestep
    require(sim.timestep <= sim.control_period, conv, ("simulation", "timestep"),
             f"{sim.timestep!r} must not exceed control_period ({sim.control_period!r})")
    require(abs(ratio - round(ratio)) < 1e-6, conv, ("simulation", "control_period"),
             f"{sim.control_period!r} must be a whole multiple of timestep ({sim.timestep!r})")
    if sim.sample_period is not None:
        every = sim.sample_period / sim.control_period
        require(sim.sample_period >= sim.control_period - 1e-12 and abs(every - round(every)) < 1e-6,
                 conv, ("simulation", "sample_period"),
                 f"{sim.sample_period!r} must be a whole multiple of control_period ({sim.control_period!r})")
        require(sim.sample_period <= sim.duration, conv, ("simulation", "sample_period"),
                 f"{sim.sample_period!r} must not exceed duration ({sim.duration!r})")
    con = s.contact
    require(con.solref[0] >= 2 * sim.timestep and con.solref[1] > 0, conv, ("contact", "solref"),
             f"{list(con.solref)!r} must be [timeconst >= 2 x timestep ({2 * sim.timestep:g} s), "
             "dampratio > 0]")
    dmin, dmax, width, mid, power = con.solimp
    require(0 < dmin <= dmax < 1 and width > 0 and 0 < mid < 1 and power >= 1, conv,
             ("contact", "solimp"), f"{list(con.solimp)!r} must be [dmin, dmax, width, midpoint, power] "
             "with 0 < dmin <= dmax < 1, width > 0, 0 < midpoint < 1, power >= 1")

    if s.groups:
        total = sum(g.count for g in s.groups)
        require(total == s.robots.count, conv, ("robots", "count"),
                 f"{s.robots.count!r} must equal the sum of the groups' counts ({total})")
        seen: set[str] = set()
        for k, g in enumerate(s.groups):
            require(bool(g.name), conv, ("groups", k), "a group needs a name")
            require(g.name not in seen, conv, ("groups", k, "name"), f"{g.name!r} is used twice")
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
        require(disc_cover <= 0.4 * start_area, conv, (*base, "size"),
                 f"{list(g.initial.size)!r} m is too small for {g.count} robots at "
                 f"{sep} m separation (need at least {disc_cover / 0.4:.3g} m^2)")

    _validate_events(s, conv)

    models = (("dynamics", DYNAMICS_MODELS), ("disturbance", DISTURBANCE_MODELS))
    for part, registry in models:
        choice: ModelChoice = getattr(s.plant, part)
        require(choice.model in registry, conv, ("plant", part, "model"),
                 f"{short(choice.model)} is unknown; use one of {', '.join(sorted(registry))}")
        defaults = registry[choice.model][1]
        for key in choice.params:
            require(key in defaults, conv, ("plant", part, "params", key),
                     f"unknown parameter of {choice.model!r}; allowed: {', '.join(defaults) or 'none'}")

    check_reference_speeds(s, conv)

    # Walls must not overlap a start area (robots would start inside them).
    for k, w in enumerate(s.walls):
        require(min(w.size) > 0, conv, ("walls", k, "size"), f"{list(w.size)!r} must be > 0")
        for g in s.group_list():
            cx, cy = g.initial.center
            hx, hy = g.initial.size[0] / 2, g.initial.size[1] / 2
            overlap_x = abs(w.center[0] - cx) < hx + w.size[0] / 2 + s.robots.radius
            overlap_y = abs(w.center[1] - cy) < hy + w.size[1] / 2 + s.robots.radius
            require(not (overlap_x and overlap_y), conv, ("walls", k, "center"),
                     f"{list(w.center)!r}: the wall overlaps the start area")

    _validate_obstacles(s, conv)

    from swarm_mj.scenario.expectations import parse_expectation  # local: expectations imports config types

    for k, text in enumerate(s.expect):
        try:
            check = parse_expectation(text)
        except ValueError as err:
            raise conv.fail(("expect", k), str(err)) from None
        require(math.isfinite(check.value), conv, ("expect", k), f"{text!r}: the threshold must be finite")
        require(check.time is None or check.time <= sim.duration + 1e-9, conv, ("expect", k),
                 f"{text!r}: t={check.time} is after the end of the run ({sim.duration} s)")
    check_limits(s, conv)


def check_reference_speeds(s: Scenario, conv: Converter) -> None:
    """Refuse a reference velocity that no law can hold: one at which the plant's declared bound
    (:meth:`swarm_mj.plant.forces.Plant.declared_bound`) asks more than ``robots.force_limit`` per
    axis. A robot moving with its region there could not be braked (swarm_mj.law.envelope). Checked
    for each group's reference over the run (it may accelerate) and each merge's velocity."""
    pl = s.plant
    terms = Plant(pl.dynamics.model, pl.dynamics.params, pl.disturbance.model, pl.disturbance.params,
                  np.ones(1)).declared_bound()
    if not len(terms):
        return
    limit = s.robots.force_limit / s.robots.mass  # m/s^2
    times = np.linspace(0.0, s.simulation.duration, 65)
    cases: list[tuple[tuple[str | int, ...], FloatArray]] = []
    for k, g in enumerate(s.group_list()):
        at: tuple[str | int, ...] = ("reference", "velocity")
        if s.groups:
            at = ("groups", k, *at)
        v0, acc = np.asarray(g.reference.velocity, float), np.asarray(g.reference.acceleration, float)
        cases.append((at, v0[None, :] + times[:, None] * acc[None, :]))
    for k, ev in enumerate(s.events):
        if ev.merge is not None:
            cases.append((("events", k, "merge", "velocity"), np.asarray(ev.merge.velocity, float)[None, :]))
    for at, v in cases:
        need = bound(terms, v).max(axis=1)
        worst = int(np.argmax(need))
        require(need[worst] <= limit, conv, at,
                 f"at {v[worst, 0]:g}, {v[worst, 1]:g} m/s the plant's declared bound is "
                 f"{need[worst] * s.robots.mass:.3g} N per axis, over robots.force_limit "
                 f"({s.robots.force_limit:g} N): no law can hold a robot moving with its region there")


def _validate_obstacles(s: Scenario, conv: Converter) -> None:
    """Each entry is one pillar or one field; no pillar overlaps a start area (robots would start
    inside it) and a field's pillars do not overlap one another."""
    for k, entry in enumerate(s.obstacles):
        at: tuple[str | int, ...] = ("obstacles", k)
        if entry.field is not None:
            require(entry.center is None and entry.radius == 0.0, conv, at,
                     "give either center and radius (one pillar) or field, not both")
            f = entry.field
            min_gap = min(f.spacing[0] if f.cols > 1 or (f.stagger and f.rows > 1) else math.inf,
                          f.spacing[1] if f.rows > 1 else math.inf)
            require(min_gap > 2.0 * f.radius, conv, (*at, "field", "spacing"),
                     f"{list(f.spacing)!r} must exceed the pillars' diameter ({2.0 * f.radius:g} m)")
        else:
            require(entry.center is not None, conv, (*at, "center"),
                     "a pillar needs center and radius (or give field)")
            require(entry.radius > 0, conv, (*at, "radius"),
                     f"{entry.radius!r}: a pillar needs radius > 0 (or give field)")
    # Counted before the fields are expanded (a field of 1000 x 1000 is refused, not built).
    n_pillars = pillar_count(s)
    if LIMITS["obstacles"].exceeded(n_pillars):
        raise conv.fail(("obstacles",), LIMITS["obstacles"].refusal(f"{n_pillars} pillars"))
    entry_of = [k for k, e in enumerate(s.obstacles) for _ in e.pillars()]
    for (x, y, r), k in zip(s.pillars(), entry_of, strict=True):
        for g in s.group_list():
            cx, cy = g.initial.center
            hx, hy = g.initial.size[0] / 2, g.initial.size[1] / 2
            # distance from the pillar's centre to the start rectangle
            dx, dy = max(abs(x - cx) - hx, 0.0), max(abs(y - cy) - hy, 0.0)
            require(math.hypot(dx, dy) >= r + s.robots.radius, conv, ("obstacles", k),
                     f"the pillar at [{x:g}, {y:g}] (radius {r:g} m) overlaps the start area")


def _validate_group(s: Scenario, g: GroupConfig, base: tuple[str | int, ...], conv: Converter) -> None:
    """Initial state, reference and region schedule of one group (base: its path prefix)."""
    sim = s.simulation
    require(len(g.regions) > 0, conv, (*base, "regions"), "needs at least one region")
    require(g.regions[0].start == 0.0, conv, (*base, "regions", 0, "start"),
             f"{g.regions[0].start!r}: the first region must start at 0")
    for k, r in enumerate(g.regions):
        at = (*base, "regions", k)
        if k > 0:
            prev = g.regions[k - 1]
            require(r.start >= prev.start + prev.blend, conv, (*at, "start"),
                     f"{r.start!r} must not be before the previous region's start + blend "
                     f"({prev.start + prev.blend!r})")
        require(r.start <= sim.duration, conv, (*at, "start"),
                 f"{r.start!r} is after the end of the run (simulation.duration {sim.duration!r})")
        require(r.shape not in BASIC_KINDS or r.center == (0.0, 0.0), conv, (*at, "center"),
                 f"{list(r.center)!r}: a top-level {r.shape} is centred on the reference point; "
                 "place it inside a union (of: [...]) to move it")
        _validate_shape(r, at, conv, 0)
        # The region must hold the robots at their size (hexagonal packing of their discs).
        area = r.to_shape().area
        need = g.count * 2.0 * math.sqrt(3.0) * s.robots.radius**2
        require(area >= need, conv, (*at, "shape"),
                 f"region of {area:.3g} m^2 cannot hold {g.count} robots of radius "
                 f"{s.robots.radius} m (needs at least {need:.3g} m^2)")


def _validate_shape(r: RegionConfig, at: tuple[str | int, ...], conv: Converter, depth: int) -> None:
    """The keys of one region entry or part (``depth``: levels of ``of`` above it)."""
    if r.shape == "circle":
        require(r.radius > 0, conv, (*at, "radius"), f"{r.radius!r} must be > 0 for a circle")
    elif r.shape == "ellipse":
        require(min(r.radii) > 0, conv, (*at, "radii"), f"{list(r.radii)!r} must both be > 0")
    elif r.shape == "ring":
        require(0 < r.inner < r.outer, conv, (*at, "inner"),
                 f"{r.inner!r} must satisfy 0 < inner < outer ({r.outer!r})")
    elif r.shape == "box":
        require(min(r.size) > 0, conv, (*at, "size"), f"{list(r.size)!r} must both be > 0 for a box")
    elif r.shape == "polygon":
        require(3 <= len(r.points) <= MAX_POINTS, conv, (*at, "points"),
                 f"{len(r.points)} points; a polygon has 3 to {MAX_POINTS} ([[x, y], ...] in m)")
        problem = regions.polygon_problem(r.points)
        require(not problem, conv, (*at, "points"), f"{problem}; give a simple polygon's vertices in order")
    else:
        require(2 <= len(r.of) <= MAX_PARTS, conv, (*at, "of"),
                 f"{len(r.of)} parts; a {r.shape} needs 2 to {MAX_PARTS} shapes in of: [...]")
        require(depth < MAX_SHAPE_DEPTH, conv, (*at, "of"),
                 f"nested {depth + 1} levels deep; compound shapes nest at most {MAX_SHAPE_DEPTH} levels")
        for k, part in enumerate(r.of):
            where = (*at, "of", k)
            require(part.start == 0.0, conv, (*where, "start"),
                     f"{part.start!r}: a part has no start of its own (set it on the top-level entry)")
            require(part.blend == 0.0, conv, (*where, "blend"),
                     f"{part.blend!r}: a part has no blend of its own (set it on the top-level entry)")
            _validate_shape(part, where, conv, depth + 1)
    if r.shape not in COMPOUND_KINDS:
        require(not r.of, conv, (*at, "of"), f"only a union, intersection or difference has parts, "
                 f"not a {r.shape}")
    if r.shape != "polygon":
        require(not r.points, conv, (*at, "points"), f"only a polygon has points, not a {r.shape}")


def _validate_events(s: Scenario, conv: Converter) -> None:
    names = [g.name for g in s.group_list()]
    duration = s.simulation.duration
    merged: set[str] = set()
    for k, ev in enumerate(s.events):
        base: tuple[str | int, ...] = ("events", k)
        require((ev.fail is None) != (ev.merge is None), conv, base,
                 "an event is one mapping with exactly one key: fail or merge")
        if ev.fail is not None:
            fe, at = ev.fail, (*base, "fail")
            require(0.0 <= fe.time <= duration, conv, (*at, "time"),
                     f"{fe.time!r} must be within the run (0 to {duration!r} s)")
            require(bool(fe.robots) != (fe.fraction > 0), conv, at,
                     "give exactly one of robots (a list of indices) or fraction (in (0, 1])")
            require(fe.fraction <= 1.0, conv, (*at, "fraction"), f"{fe.fraction!r} must be in (0, 1]")
            for j, r in enumerate(fe.robots):
                require(0 <= r < s.robots.count, conv, (*at, "robots", j),
                         f"{r!r} is not a robot index (0 to {s.robots.count - 1})")
            require(fe.group == "" or fe.group in names, conv, (*at, "group"),
                     f"{short(fe.group)} is not a group; groups: {', '.join(names)}")
        else:
            me, at = ev.merge, (*base, "merge")
            assert me is not None
            require(len(me.groups) >= 2, conv, (*at, "groups"), "name at least two groups")
            for j, gname in enumerate(me.groups):
                require(gname in names, conv, (*at, "groups", j),
                         f"{short(gname)} is not a group; groups: {', '.join(names)}")
                require(gname not in merged, conv, (*at, "groups", j),
                         f"{gname!r} already merges in an earlier event")
                merged.add(gname)
            require(0.0 <= me.time <= duration, conv, (*at, "time"),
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
    located = Located(root)
    conv = Converter(file, located)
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
    scenario: Scenario = conv.dataclass(Scenario, doc, ())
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
        check_limits(longer, Converter(duration_flag, Located(None)), ())
