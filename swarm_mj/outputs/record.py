"""A run as a rerun recording (``.rrd``): the only module that imports rerun.

It owns the entity-path scheme and the viewer layout (the constants below). Everything that changes
over time is sent in columns (``send_columns``) on the duration timeline :data:`TIMELINE`, in
blocks of at most :data:`BLOCK_BYTES` per column; what never changes is logged once as static.

Entity paths::

    world/walls          Boxes2D, static                    walls (centre, full size), m
    world/pillars        Ellipses2D, static                 pillars (centre, radius), m
    world/robots         Points2D over sim_time             robot centres, m; radii static; colour by
                                                            robot, grey while inactive (logged when
                                                            the active set changes)
    world/velocities     Arrows2D over sim_time             v * VELOCITY_ARROW_SECONDS, from each robot
    world/reference      Points2D over sim_time             p_r
    world/follow         Transform3D over sim_time          translation (p_r, 0): the frame of the view
                                                            that follows the formation (it holds no data)
    world/region         LineStrips2D over sim_time         region boundary: outer and (if any) inner
                                                            ellipse, BOUNDARY_POINTS samples each
    metrics/<name>       Scalars over sim_time              each series of RunResult.metrics
    events               TextLog, at the last sample        why the run stopped, if it did not complete
    info/scenario        TextDocument, static               the scenario's YAML text
    info/metadata        TextDocument, static               seed, dynamics, status, checks, versions

The layout (:func:`blueprint`) puts two 2-D views on top: the world with fixed bounds holding the
whole run (the walls stay put and the swarm never leaves the frame), and a view whose origin is the
frame ``world/follow`` at p_r, so it follows the formation at a readable scale (rerun draws the
world relative to a view's origin); beside them the run's texts, and under them one
plot per kind and unit of metric (:data:`METRIC_VIEWS`), each with a y range computed from the run
after its start transient (:data:`Y_RANGE_AFTER`). It uses only blueprint APIs present in rerun-sdk
0.41 to 0.46 (``ScalarAxis``, ``PlotLegend``, ``VisualBounds2D``, panel ``state``), and asks for
the paused time panel only where the SDK has it.

Reproducibility: the recording id is derived from the scenario name, seed and dynamics, the
``log_time`` and ``log_tick`` timelines are off, the wall-clock start-time property is not sent and
nothing time-dependent (such as the run's wall time) is written. The data content of two recordings
of one run is therefore identical. The bytes are not: rerun 0.41 stamps every row and chunk with a
time-based id (TUID), gives the blueprint store and its views random ids and writes the blueprint's
rows with ``log_time``, and none of it can be seeded or switched off from the SDK.
"""

from __future__ import annotations

import errno
import gc
import inspect
import os
import shutil
import sys
import uuid
from collections.abc import Callable
from importlib import metadata
from pathlib import Path
from typing import Any, NamedTuple, cast

import mujoco
import numpy as np
import rerun as rr
import rerun.blueprint as rrb
import yaml
from numpy.typing import NDArray

from swarm_mj.files.atomic import atomic_path, captured_stderr, os_error_in, reason
from swarm_mj.geometry import regions
from swarm_mj.outputs.figure import (
    BOUNDARY_POINTS,
    INACTIVE_RGBA,
    compound_outline,
    region_boundaries,
    region_objects,
    run_bounds,
    run_colors,
)
from swarm_mj.run.loop import RunResult

APPLICATION_ID = "swarm_mj"
TIMELINE = "sim_time"  # duration timeline, s of simulated time

WORLD = "world"
WALLS = "world/walls"
PILLARS = "world/pillars"
PILLAR_LINE_RADIUS = 0.08  # m, half the width of a pillar's outline
ROBOTS = "world/robots"
VELOCITIES = "world/velocities"
REFERENCE = "world/reference"
FOLLOW = "world/follow"
REGION = "world/region"
METRICS = "metrics"
EVENTS = "events"
SCENARIO_TEXT = "info/scenario"
METADATA = "info/metadata"

BLOCK_BYTES = 4 * 2**20  # per column and send_columns call: a few MB; one huge call is slower
VELOCITY_ARROW_SECONDS = 0.2  # an arrow is the distance covered in this time, m
REGION_LINE_RADIUS = 0.05  # m
ARROW_RADIUS = 0.03  # m
REFERENCE_RADIUS = 0.3  # m
# The viewer's background is dark: light colours for what the paper-style figure draws in black.
REFERENCE_RGBA = (255, 200, 40, 255)  # amber
REGION_RGBA = (235, 235, 235, 255)  # near white
WALL_RGBA = (150, 150, 165, 255)  # light grey
VIEW_MARGIN = 0.05  # of the span, around the world bounds and the plots' y ranges
FOLLOW_MARGIN = 1.3  # the following view spans this many times the region's largest semi-axis
# The y range of a plot covers the values from this time on (s; at most a tenth of the run): at t = 0
# robots far outside the region give errors and efforts 10-100x their later values, which would
# flatten the rest. The viewer still holds every sample (scroll or double-click to see them).
Y_RANGE_AFTER = 1.0

# The metric plots: (title, metrics), one plot per kind and unit; merge_time and merge_sensed_time
# (single instants) are in the run's text instead.
SINGLE_INSTANTS = frozenset({"merge_time", "merge_sensed_time"})
METRIC_VIEWS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("formation (fractions)", ("inside_fraction", "saturated_fraction", "mean_sq_radius", "rim_share",
                               "empty_area")),
    ("coverage: largest empty circle (spacings)", ("empty_circle",)),
    ("density (robots/m²)", ("density", "local_density")),
    ("density ratios", ("density_ratio", "merge_density_change")),
    ("distances (m)", ("min_distance", "max_violation", "mean_range", "pillar_clearance")),
    ("velocity errors (m/s)", ("mean_speed_error", "consensus_error")),
    ("estimation errors (m/s²)", ("estimation_error", "estimation_error_isolated")),
    ("effort (m²/s⁴) and ‖Φ̂‖", ("control_effort", "weight_norm")),
    ("contact force (N)", ("contact_force",)),
    ("contacts (count)", ("robot_robot_contacts", "robot_wall_contacts", "wall_penetrations")),
    ("live robots", ("live_robots",)),
)
# Fractions are read on [0, FRACTION_TOP] whatever the run's values; mean_sq_radius starts far above 1
# while robots approach, and its interesting part is its fall to 0.5 (an even fill).
FRACTION_VIEWS = frozenset({"formation (fractions)"})
FRACTION_TOP = 1.2
GRID_COLUMNS = 6  # the 11 metric plots in two rows under the world
# Line colours by position within a plot (a plot's series never share one): Okabe-Ito, which stays
# distinct for colour-blind readers and on a dark background.
SERIES_RGB = ((86, 180, 233), (230, 159, 0), (0, 158, 115), (240, 228, 66), (204, 121, 167),
              (213, 94, 0), (0, 114, 178))


def series_color(name: str, run: int = 0) -> tuple[int, int, int]:
    """The line colour of metric ``name`` of the ``run``-th run in a recording."""
    for _, names in METRIC_VIEWS:
        if name in names:
            return SERIES_RGB[(names.index(name) + run * len(names)) % len(SERIES_RGB)]
    return SERIES_RGB[run % len(SERIES_RGB)]

# Whether this rerun-sdk's blueprint can open the viewer paused (see time_panel).
TIME_PANEL_HAS_PLAY_STATE = "play_state" in inspect.signature(rrb.TimePanel).parameters

class EntityPaths(NamedTuple):
    """Where one run's data goes. A comparison puts each run under ``world/<label>/...``."""

    world: str = WORLD
    robots: str = ROBOTS
    velocities: str = VELOCITIES
    reference: str = REFERENCE
    follow: str = FOLLOW
    region: str = REGION
    metrics: str = METRICS
    events: str = EVENTS
    scenario_text: str = SCENARIO_TEXT
    metadata: str = METADATA


DEFAULT_PATHS = EntityPaths()


def entity_paths(label: str | None = None) -> EntityPaths:
    """The default paths, or those of the run ``label`` in a comparison recording."""
    if label is None:
        return EntityPaths()
    return EntityPaths(
        world=f"{WORLD}/{label}",
        robots=f"{WORLD}/{label}/robots",
        velocities=f"{WORLD}/{label}/velocities",
        reference=f"{WORLD}/{label}/reference",
        follow=f"{WORLD}/{label}/follow",
        region=f"{WORLD}/{label}/region",
        metrics=f"{METRICS}/{label}",
        events=f"{EVENTS}/{label}",
        scenario_text=SCENARIO_TEXT,
        metadata=f"info/{label}/metadata",
    )


# Fixed namespace of swarm_mj's recording ids (uuid5 of name, seed and dynamics under it).
_RECORDING_NAMESPACE = uuid.UUID("6f1c2a8e-5b0d-4f7e-9a51-2d3c4b5a6e70")


def recording_id(name: str, seed: int, dynamics: str) -> str:
    """The deterministic recording id of a scenario run: a UUID5 of its name, seed and dynamics."""
    return str(uuid.uuid5(_RECORDING_NAMESPACE, f"{name}\x1f{seed}\x1f{dynamics}"))


def time_panel() -> rrb.TimePanel:
    """The time panel on :data:`TIMELINE`, collapsed to its play bar (the streams list would take a
    third of the window), paused at the start where this rerun's blueprint can say so.

    rerun-sdk 0.41-0.45 store the play state in the blueprint (``play_state``); 0.46 moved it out of
    the blueprint (its ``TimePanel`` takes ``state=`` for the panel's own expanded/collapsed state),
    so there the viewer's own default applies.
    """
    if TIME_PANEL_HAS_PLAY_STATE:
        # rerun-sdk 0.41-0.45 only: the installed one's stubs may lack play_state
        return rrb.TimePanel(timeline=TIMELINE, play_state="paused",  # type: ignore[call-arg, unused-ignore]
                             state="collapsed")
    return rrb.TimePanel(timeline=TIMELINE, state="collapsed")


def _side_panels() -> tuple[rrb.BlueprintPanel, rrb.SelectionPanel]:
    """The blueprint tree and the selection panel start collapsed, leaving the width to the views."""
    return rrb.BlueprintPanel(state="collapsed"), rrb.SelectionPanel(state="collapsed")


def _padded(lo: float, hi: float) -> tuple[float, float]:
    if not hi > lo:
        lo, hi = lo - 0.5, hi + 0.5
    pad = VIEW_MARGIN * (hi - lo)
    return lo - pad, hi + pad


def follow_bounds(results: list[RunResult]) -> tuple[tuple[float, float], tuple[float, float]]:
    """x and y ranges, m, around p_r that hold the region at all times, with :data:`FOLLOW_MARGIN`."""
    reach = 1.0
    for result in results:
        region = np.asarray(result.region, dtype=np.float64).reshape(-1, 5)
        if len(region):
            reach = max(reach, float(np.nanmax(region[:, :2])))
    half = FOLLOW_MARGIN * reach
    return (-half, half), (-half, half)


def world_bounds(results: list[RunResult]) -> tuple[tuple[float, float], tuple[float, float]]:
    """x and y ranges, m, holding every robot, region boundary and wall of the runs at all times.

    The 2-D view keeps these fixed bounds rather than following the reference: the walls stay put
    and the whole path is in frame, at the price of a smaller swarm when it travels far (zoom in
    the viewer; double-click returns to these bounds).
    """
    return run_bounds(*results, margin=VIEW_MARGIN)


def y_range(results: list[RunResult], title: str, names: tuple[str, ...]) -> tuple[float, float] | None:
    """The y range of one metric plot: its finite values after :data:`Y_RANGE_AFTER`, padded, from 0
    (or below, for merge_density_change); the fractions on a fixed range; None without data."""
    values = []
    for result in results:
        t = np.asarray(result.times, dtype=np.float64)
        if len(t) == 0:
            continue
        after = t >= min(Y_RANGE_AFTER, 0.1 * float(t[-1]))
        for name in names:
            if name in result.metrics:
                v = np.asarray(result.metrics[name], dtype=np.float64)[after]
                values.append(v[np.isfinite(v)])
    v = np.concatenate(values) if values else np.zeros(0)
    if len(v) == 0:
        return None
    if title in FRACTION_VIEWS:
        return (-VIEW_MARGIN, FRACTION_TOP)
    return _padded(min(0.0, float(v.min())), float(v.max()))


# Where a legend may go, in order of preference (falling series leave the top right empty most often).
LEGEND_CORNERS = ("RightTop", "LeftTop", "RightBottom", "LeftBottom")
LEGEND_WIDTH = 0.45  # of the plot's width, about what a legend of metric names covers
LEGEND_ROW = 0.13  # of the plot's height per legend entry, in a plot about 230 px high


def legend_corner(results: list[RunResult], names: tuple[str, ...], bounds: tuple[float, float] | None,
                  entries: int) -> str:
    """The corner of a plot whose legend box (``entries`` rows) covers the fewest of its samples."""
    if bounds is None:
        return LEGEND_CORNERS[0]
    lo, hi = bounds
    height = min(0.9, LEGEND_ROW * entries + 0.04)
    covered = dict.fromkeys(LEGEND_CORNERS, 0)
    for result in results:
        t = np.asarray(result.times, dtype=np.float64)
        if len(t) < 2:
            continue
        x = (t - t[0]) / (t[-1] - t[0])  # (T,) in [0, 1]
        for name in names:
            y = (np.asarray(result.metrics.get(name, []), dtype=np.float64) - lo) / (hi - lo)  # (T,)
            if y.shape != x.shape:
                continue
            right, top = x >= 1 - LEGEND_WIDTH, y >= 1 - height
            left, bottom = x <= LEGEND_WIDTH, y <= height
            covered["RightTop"] += int(np.sum(right & top))
            covered["LeftTop"] += int(np.sum(left & top))
            covered["RightBottom"] += int(np.sum(right & bottom))
            covered["LeftBottom"] += int(np.sum(left & bottom))
    return min(LEGEND_CORNERS, key=lambda c: (covered[c], LEGEND_CORNERS.index(c)))


def metric_views(results: list[RunResult], prefixes: list[str]) -> list[rrb.TimeSeriesView]:
    """One plot per entry of :data:`METRIC_VIEWS` that the runs have data for; ``prefixes`` are the
    runs' metric paths (``metrics`` or ``metrics/<label>``)."""
    present = set().union(*(r.metrics for r in results)) if results else set()
    views = []
    for title, names in METRIC_VIEWS:
        shown = tuple(n for n in names if n in present)
        if not shown:
            continue
        bounds = y_range(results, title, shown)
        entries = len(shown) * len(prefixes)
        corner = legend_corner(results, shown, bounds, entries)
        views.append(rrb.TimeSeriesView(
            name=title, origin=METRICS,
            contents=[f"{prefix}/{n}" for prefix in prefixes for n in shown],
            axis_y=rrb.ScalarAxis(range=bounds, zoom_lock=False) if bounds else None,
            # In the corner its data leaves emptiest; a plot of one series is named by its title
            # and needs no legend over its data.
            plot_legend=rrb.PlotLegend(corner=getattr(rrb.Corner2D, corner), visible=entries > 1),
        ))
    return views


def _texts(label: str = "") -> rrb.Tabs:
    meta = METADATA if not label else entity_paths(label).metadata
    return rrb.Tabs(
        rrb.TextDocumentView(name="run", origin=meta),
        rrb.TextDocumentView(name="scenario", origin=SCENARIO_TEXT),
        rrb.TextLogView(name="events", origin=EVENTS),
    )


def blueprint(result: RunResult | None = None) -> rrb.Blueprint:
    """The viewer layout, paused: two 2-D views, the world with fixed bounds that hold the whole run
    and one that follows the reference point (its frame ``world/follow``) with bounds that hold the
    region, beside the run's texts, above a grid of metric plots (one per kind and unit, each with
    a y range that the start does not flatten). Without a result the views keep the viewer's
    automatic ranges."""
    results = [result] if result is not None else []
    world = follow = None
    if results:
        x, y = world_bounds(results)
        world = rrb.VisualBounds2D(x_range=x, y_range=y)
        x, y = follow_bounds(results)
        follow = rrb.VisualBounds2D(x_range=x, y_range=y)
    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Horizontal(
                rrb.Spatial2DView(name="whole run (m)", origin=WORLD, contents=f"{WORLD}/**",
                                  visual_bounds=world),
                # Its origin is the frame at p_r, so the world is drawn relative to the reference.
                rrb.Spatial2DView(name="following p_r (m, relative)", origin=FOLLOW,
                                  contents=f"{WORLD}/**", visual_bounds=follow),
                _texts(),
                column_shares=[5, 3, 2],
            ),
            rrb.Grid(*metric_views(results, [METRICS]), grid_columns=GRID_COLUMNS),
            row_shares=[2, 3],
        ),
        time_panel(),
        *_side_panels(),
    )


def _sample_indices(n: int, every: int) -> NDArray[np.intp]:
    """Every ``every``-th of n samples, always keeping the last one."""
    idx = np.arange(0, n, every, dtype=np.intp)
    if n and idx[-1] != n - 1:
        idx = np.append(idx, n - 1)
    return idx


def _send_blocks(
    rec: rr.RecordingStream,
    entity: str,
    times: NDArray[np.float64],
    bytes_per_row: int,
    columns: Callable[[slice], Any],
) -> None:
    """send_columns over ``times`` in blocks of at most BLOCK_BYTES; ``columns(rows)`` builds one block."""
    rows = max(1, BLOCK_BYTES // max(bytes_per_row, 1))
    for start in range(0, len(times), rows):
        block = slice(start, start + rows)
        rec.send_columns(entity, indexes=[rr.TimeColumn(TIMELINE, duration=times[block])],
                         columns=columns(block), strict=True)


def _metadata_text(result: RunResult, samples: int, every: int) -> str:
    sc = result.scenario
    summary = result.summary()
    info = {
        "scenario": sc.name,
        "description": sc.description,
        "seed": sc.seed,
        "dynamics": sc.simulation.dynamics,
        "status": result.status,
        "message": result.message,
        "passed": result.passed,
        "robots": sc.robots.count,
        "simulated_time_s": summary["simulated_time"],
        "samples": {"run": int(len(result.times)), "recorded": samples, "record_every": every},
        "checks": [{"check": c["check"], "passed": c["passed"], "observed": c["observed"]}
                   for c in summary["checks"]],
        "versions": {
            "swarm_mj": summary["versions"]["swarm_mj"],
            "mujoco": mujoco.__version__,
            "rerun": metadata.version("rerun-sdk"),
            "numpy": np.__version__,
        },
    }
    return cast(str, yaml.safe_dump(info, sort_keys=False, allow_unicode=True))  # pyyaml: untyped


def _log_static(rec: rr.RecordingStream, result: RunResult, samples: int, every: int,
                paths: EntityPaths = DEFAULT_PATHS, label: str = "", run: int = 0) -> None:
    sc = result.scenario
    n = sc.robots.count

    def static(entity: str, archetype: Any) -> None:
        rec.log(entity, archetype, static=True, strict=True)

    if sc.walls:
        static(WALLS, rr.Boxes2D(centers=[w.center for w in sc.walls], sizes=[w.size for w in sc.walls],
                                 colors=WALL_RGBA))
    pillars = sc.pillars()
    if pillars:  # outlines in the walls' colour (Ellipses2D has no fill in rerun 0.41-0.46)
        static(PILLARS, rr.Ellipses2D(centers=[(x, y) for x, y, _ in pillars],
                                      half_sizes=[(r, r) for _, _, r in pillars], colors=WALL_RGBA,
                                      line_radii=PILLAR_LINE_RADIUS))
    static(paths.scenario_text, rr.TextDocument(sc.source, media_type=rr.MediaType.TEXT))
    static(paths.metadata, rr.TextDocument(_metadata_text(result, samples, every),
                                           media_type=rr.MediaType.TEXT))
    static(paths.robots, rr.Points2D.from_fields(radii=sc.robots.radius, show_labels=False,
                                                 labels=[f"robot{i}" for i in range(n)]))
    static(paths.velocities, rr.Arrows2D.from_fields(radii=ARROW_RADIUS))
    static(paths.reference, rr.Points2D.from_fields(radii=REFERENCE_RADIUS, colors=REFERENCE_RGBA,
                                                    labels="p_r", show_labels=False))
    static(paths.region, rr.LineStrips2D.from_fields(radii=REGION_LINE_RADIUS, colors=REGION_RGBA))
    for name in result.metrics:
        static(f"{paths.metrics}/{name}", rr.SeriesLines(names=f"{label} {name}".strip(),
                                                         colors=series_color(name, run)))


def _log_series(rec: rr.RecordingStream, result: RunResult, idx: NDArray[np.intp],
                paths: EntityPaths = DEFAULT_PATHS) -> None:
    n = result.scenario.robots.count
    t = np.asarray(result.times, dtype=np.float64)[idx]  # (S,)
    pos = np.asarray(result.positions, dtype=np.float32)[idx]  # (S, N, 2)
    vel = np.asarray(result.velocities, dtype=np.float32)[idx] * np.float32(VELOCITY_ARROW_SECONDS)
    active = np.asarray(result.active, dtype=bool)[idx]  # (S, N)

    def per_row(rows: NDArray[Any]) -> NDArray[np.int64]:
        return np.full(len(rows), n, dtype=np.int64)  # N items in each row of a block

    _send_blocks(rec, paths.robots, t, 8 * n, lambda b: rr.Points2D.columns(
        positions=pos[b].reshape(-1, 2)).partition(per_row(pos[b])))
    _send_blocks(rec, paths.velocities, t, 16 * n, lambda b: rr.Arrows2D.columns(
        origins=pos[b].reshape(-1, 2), vectors=vel[b].reshape(-1, 2)).partition(per_row(pos[b])))

    # Colours only where the active set changes (latest-at fills the rows between).
    changed = np.flatnonzero(np.r_[True, np.any(active[1:] != active[:-1], axis=1)])
    palette = run_colors(result.scenario, n)[None]  # (1, N, 4)
    colours = np.where(active[changed][:, :, None], palette, np.array(INACTIVE_RGBA, np.uint8))
    _send_blocks(rec, paths.robots, t[changed], 4 * n, lambda b: rr.Points2D.columns(
        colors=colours[b].reshape(-1, 4)).partition(per_row(colours[b])))
    _send_blocks(rec, paths.velocities, t[changed], 4 * n, lambda b: rr.Arrows2D.columns(
        colors=colours[b].reshape(-1, 4)).partition(per_row(colours[b])))

    ref = np.asarray(result.ref_positions, dtype=np.float64)[idx]  # (S, 2)
    ref32 = ref.astype(np.float32)
    _send_blocks(rec, paths.reference, t, 8, lambda b: rr.Points2D.columns(positions=ref32[b]))
    ref3 = np.c_[ref, np.zeros(len(ref))].astype(np.float32)  # (S, 3)
    _send_blocks(rec, paths.follow, t, 12, lambda b: rr.Transform3D.columns(translation=ref3[b]))

    objects = region_objects(result)
    if objects is not None:  # a compound region: its own outlines, a varying number of strips per row
        _log_compound_regions(rec, result, idx, t, objects, paths)
        g_regions = None
    # Every group's region (one group: the run's region); outer and, with a hole, inner boundary.
    else:
        g_regions = getattr(result, "group_regions", None)
    if objects is None:
        _log_basic_regions(rec, result, idx, t, ref, g_regions, paths)

    for name, series in result.metrics.items():
        values = np.asarray(series, dtype=np.float64)[idx]  # (S,)
        # An undefined sample (NaN: no robot alive, no merge yet) is logged as an empty batch, which
        # clears the series there (a gap in the plot) and, unlike NaN, compares equal to itself, so
        # `rerun rrd compare` of two runs with the same inputs finds them equal.
        defined = np.isfinite(values)

        def scalar_block(b: slice, v: NDArray[np.float64] = values, ok: NDArray[np.bool_] = defined) -> Any:
            return rr.Scalars.columns(scalars=v[b][ok[b]]).partition(ok[b].astype(np.int64))

        _send_blocks(rec, f"{paths.metrics}/{name}", t, 8, scalar_block)


def _log_basic_regions(rec: rr.RecordingStream, result: RunResult, idx: NDArray[np.intp],
                       t: NDArray[np.float64], ref: NDArray[np.float64], g_regions: Any,
                       paths: EntityPaths) -> None:
    """Ellipses from the 5-column region arrays: outer and, with a hole, inner boundary."""
    if g_regions is not None and np.asarray(g_regions).ndim == 3 and np.asarray(g_regions).shape[1] > 1:
        g_refs = np.asarray(result.group_refs, dtype=np.float64)[idx]
        parts = [region_boundaries(np.asarray(g_regions)[idx, g], g_refs[:, g])
                 for g in range(np.asarray(g_regions).shape[1])]
    else:
        parts = [region_boundaries(np.asarray(result.region)[idx], ref)]
    curves = np.stack([c for outer, inner, _ in parts for c in (outer, inner)], axis=1)  # (S, 2G, P+1, 2)
    keep = np.stack([k for _, _, has in parts for k in (np.ones_like(has), has)], axis=1)  # (S, 2G)
    strips_per_row = keep.sum(axis=1).astype(np.int64)

    def region_block(b: slice) -> Any:
        strips = curves[b][keep[b]].astype(np.float32)  # (strips in the block, P+1, 2)
        return rr.LineStrips2D.columns(strips=strips).partition(strips_per_row[b])

    _send_blocks(rec, paths.region, t, curves.shape[1] * 8 * (BOUNDARY_POINTS + 1), region_block)


def _log_compound_regions(rec: rr.RecordingStream, result: RunResult, idx: NDArray[np.intp],
                          t: NDArray[np.float64], objects: tuple[tuple[Any, ...], ...],
                          paths: EntityPaths) -> None:
    """Every group's region as its boundary polylines (ellipses sampled as the basic ones are)."""
    g_refs = np.asarray(result.group_refs, dtype=np.float64).reshape(len(result.times), -1, 2)[idx]
    rows: list[list[NDArray[np.float32]]] = []
    for r, k in enumerate(idx):
        strips: list[NDArray[np.float32]] = []
        for g, region in enumerate(objects[k]):
            centre = g_refs[r, g]
            if regions.is_basic(region):
                outer, inner, has = region_boundaries(np.array([regions.parameters(region)]), centre[None])
                loops = [outer[0], inner[0]] if has[0] else [outer[0]]
                strips.extend(loop.astype(np.float32) for loop in loops)
            else:
                strips.extend((centre + loop).astype(np.float32) for loop in compound_outline(region))
        rows.append(strips)
    counts = np.array([len(row) for row in rows], dtype=np.int64)
    points = max(1, max((sum(len(s) for s in row) for row in rows), default=1))

    def block(b: slice) -> Any:
        strips = [s for row in rows[b] for s in row]
        return rr.LineStrips2D.columns(strips=strips).partition(counts[b])

    _send_blocks(rec, paths.region, t, 8 * points, block)


def _log_event(rec: rr.RecordingStream, result: RunResult, paths: EntityPaths = DEFAULT_PATHS) -> None:
    """Why the run stopped early, at its last sample (t = 0 if it has none)."""
    if result.status == "completed":
        return
    t_end = np.asarray(result.times[-1:] if len(result.times) else [0.0], dtype=np.float64)
    level = "ERROR" if result.status == "diverged" else "WARN"
    text = result.message or result.status
    _send_blocks(rec, paths.events, t_end, len(text),
                 lambda b: rr.TextLog.columns(text=[text], level=[level]))


def estimated_bytes(result: RunResult, record_every: int = 1) -> int:
    """About how large the recording of ``result`` is, bytes: float32 positions and velocity arrows
    (16 bytes per robot and sample; rerun does not compress them), the region's boundary strips (a
    compound region's outline points) and 8 bytes per metric and sample, plus the blueprint and
    texts."""
    samples = len(_sample_indices(len(result.times), record_every))
    n = result.positions.shape[1] if result.positions.ndim == 3 else 0
    groups = np.asarray(getattr(result, "group_regions", np.zeros((0, 1, 5)))).shape[1] or 1
    region_bytes = groups * 2 * 8 * (BOUNDARY_POINTS + 1)
    objects = region_objects(result)
    if objects:  # compound outlines: float32 points, as many as the longest of a few samples holds
        rows = [objects[k] for k in {0, len(objects) // 2, len(objects) - 1}]
        region_bytes = max(sum(8 * len(loop) for r in row if not regions.is_basic(r)
                               for loop in compound_outline(r)) + region_bytes for row in rows)
    per_sample = 16 * n + region_bytes + 8 * len(result.metrics) + 8
    return samples * per_sample + 256 * 1024


def _check_room(path: Path, needed: int) -> None:
    """Refuse, as a full disk, a recording that cannot fit where it is to go.

    rerun 0.46's file sink can block for good inside ``save`` when the disk fills under it (seen in
    the full-disk tests), so a write that is sure to fail is not started. Half the estimate is the
    bar: the estimate is close to the real size, and a disk that fills during the write is still
    reported by the sink's own error path.
    """
    try:
        free = shutil.disk_usage(path.parent if str(path.parent) else Path(".")).free
    except OSError:
        return  # the folder's own error comes from the write itself
    if free < needed // 2:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))  # as the write itself would say


def _write(path: str | Path, rec_id: str, name: str, layout: rrb.Blueprint,
           runs: list[tuple[RunResult, EntityPaths, str]], record_every: int) -> Path:
    """One recording file holding ``runs``; written under a temporary name, then renamed."""
    if record_every < 1:
        raise ValueError(f"record_every must be >= 1, got {record_every!r}")
    path = Path(path)
    _check_room(path, sum(estimated_bytes(result, record_every) for result, _, _ in runs))
    with atomic_path(path) as tmp:
        # rerun's file sink runs in a native thread: a failed write (a full disk) surfaces as its log
        # lines on fd 2 and, at best, a RuntimeError from flush. Gather both into one OSError.
        with captured_stderr() as log:
            # send_properties=False: the default properties carry the wall-clock start time.
            rec = rr.RecordingStream(APPLICATION_ID, recording_id=rec_id, send_properties=False)
            sink_error: RuntimeError | None = None
            try:
                rec.set_log_time_enabled(False)
                rec.set_log_tick_enabled(False)
                try:
                    rec.save(tmp, default_blueprint=layout)
                except RuntimeError as err:  # "Failed to encode LogMsg: Failed to write: ..."
                    sink_error = err
                if sink_error is None:
                    rec.send_recording_name(name)
                    for run, (result, paths, label) in enumerate(runs):
                        idx = _sample_indices(len(result.times), record_every)
                        _log_static(rec, result, len(idx), record_every, paths, label, run)
                        if len(idx):
                            _log_series(rec, result, idx, paths)
                        _log_event(rec, result, paths)
                    try:
                        rec.flush()
                    except RuntimeError as err:  # "File-writer thread shut down prematurely"
                        sink_error = err
            finally:
                rec.disconnect()
                del rec  # dropped here, so that what it logs on the way out is collected too
                if sink_error is not None:
                    gc.collect()  # a failed save leaves a buffered sink in a cycle; it warns when freed
        sink_failed = sink_error is not None or any(
            marker in log.text for marker in ("file_sink", "Failed to write", "Failed to flush"))
        if sink_failed:
            found = os_error_in(f"{sink_error or ''} {log.text}")
            raise found or OSError(errno.EIO, reason(sink_error or RuntimeError(log.text)))
        if log.text:
            sys.stderr.write(log.text)  # warnings of a write that succeeded
    return path


def write_rrd(result: RunResult, path: str | Path, record_every: int = 1) -> Path:
    """Write a run as one rerun recording file, headless (no viewer is started).

    The file is written under a temporary name next to ``path`` and renamed when complete, so
    ``path`` is either the previous file or the whole new one. The viewer layout of
    :func:`blueprint` is stored in the file.

    Args:
        result: The run.
        path: Output ``.rrd`` file.
        record_every: Record every k-th sample (the last sample is always recorded).

    Returns:
        The path written.

    Raises:
        ValueError: ``record_every`` is below 1.
    """
    sc = result.scenario
    dynamics = sc.simulation.dynamics
    return _write(path, recording_id(sc.name, sc.seed, dynamics),
                  f"{sc.name or 'scenario'} (seed {sc.seed}, {dynamics})", blueprint(result),
                  [(result, DEFAULT_PATHS, "")], record_every)


def comparison_blueprint(labels: list[str], runs: list[RunResult] | None = None) -> rrb.Blueprint:
    """Side-by-side 2-D views, one per run (walls in each, the same fixed bounds), above the metric
    plots of :func:`blueprint`, each holding every run's series."""
    results = list(runs or [])
    bounds = None
    if results:
        x, y = world_bounds(results)
        bounds = rrb.VisualBounds2D(x_range=x, y_range=y)
    views = [rrb.Spatial2DView(name=label, origin=WORLD, contents=[f"{WORLD}/{label}/**", f"{WALLS}/**",
                                                                                f"{PILLARS}/**"],
                               visual_bounds=bounds)
             for label in labels]
    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Horizontal(*views),
            rrb.Grid(*metric_views(results, [f"{METRICS}/{label}" for label in labels]),
                     grid_columns=GRID_COLUMNS),
            row_shares=[2, 3],
        ),
        time_panel(),
        *_side_panels(),
    )


def write_comparison_rrd(runs: dict[str, RunResult], path: str | Path, record_every: int = 1) -> Path:
    """Write several runs of one scenario (e.g. ``{"contact": ..., "ideal": ...}``) into one file.

    Each run goes under ``world/<label>/...``, ``metrics/<label>/...`` and ``events/<label>``; the
    walls and the scenario text are shared. Written atomically, like :func:`write_rrd`.
    """
    if not runs:
        raise ValueError("no runs to record")
    first = next(iter(runs.values())).scenario
    return _write(path, recording_id(first.name, first.seed, "+".join(runs)),
                  f"{first.name} (seed {first.seed}): {' vs '.join(runs)}",
                  comparison_blueprint(list(runs), list(runs.values())),
                  [(result, entity_paths(label), label) for label, result in runs.items()], record_every)
