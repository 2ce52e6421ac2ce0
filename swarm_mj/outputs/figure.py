"""Paper-style figures of a run, and the drawing geometry the figure and the recording share.

Importing this module needs only numpy. :func:`draw_figure` needs matplotlib, an optional extra
(``pip install 'swarm_mj[plot]'``), imported when it is called.

:func:`draw_figure` takes a :class:`swarm_mj.run.loop.RunResult` or the object that
:func:`swarm_mj.outputs.arrays.load_run` returns: it only reads ``times``, ``positions``, ``ref_positions``,
``region``, ``active`` and ``scenario.name`` / ``scenario.robots.radius`` / ``scenario.walls`` /
``scenario.pillars()``.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from swarm_mj.files.atomic import atomic_path
from swarm_mj.types import FloatArray

BOUNDARY_POINTS = 64  # samples per boundary ellipse (the strip repeats the first one to close)
TRAIL_SECONDS = 3.0  # s of trajectory drawn behind each robot
PANELS = 4
FIGSIZE = (10.0, 9.0)  # in
DPI = 100
MARGIN = 2.0  # m around the swarm and region in each panel
INACTIVE_RGBA = (150, 150, 150, 160)
WALL_RGBA = (90, 90, 90, 255)
REGION_RGBA = (40, 40, 40, 255)
REFERENCE_RGBA = (0, 0, 0, 255)


def robot_colors(n: int) -> NDArray[np.uint8]:
    """A distinct, deterministic colour per robot: hues spread round the HSV wheel, (N, 4) RGBA."""
    hue = (np.arange(n) * 0.618033988749895) % 1.0  # golden-ratio steps keep neighbours apart
    sat, val = 0.75, 0.9
    k = (np.array([5.0, 3.0, 1.0])[None, :] + hue[:, None] * 6.0) % 6.0  # (N, 3)
    rgb = val - val * sat * np.clip(np.minimum(k, 4.0 - k), 0.0, 1.0)
    rgba = np.empty((n, 4), dtype=np.uint8)
    rgba[:, :3] = np.round(rgb * 255.0).astype(np.uint8)
    rgba[:, 3] = 255
    return rgba


def run_colors(scenario: Any, n: int) -> NDArray[np.uint8]:
    """Robot colours, (N, 4) RGBA: the group's colour when the scenario has several groups (as the
    paper's red and blue formations), else a distinct colour per robot."""
    groups = scenario.group_list() if hasattr(scenario, "group_list") else ()
    if len(groups) > 1:
        rgb = np.array([g.color for g in groups for _ in range(g.count)], dtype=np.float64)
        rgba = np.full((len(rgb), 4), 255, dtype=np.uint8)
        rgba[:, :3] = np.round(np.clip(rgb, 0.0, 1.0) * 255.0).astype(np.uint8)
        return rgba
    return robot_colors(n)


def region_boundaries(
    region: FloatArray, ref_positions: FloatArray, points: int = BOUNDARY_POINTS
) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """World-frame boundary ellipses of the region at each sample.

    Args:
        region: (a, b, a_in, b_in, angle) per sample, (T, 5), m and rad.
        ref_positions: p_r per sample, (T, 2), m.
        points: Samples per ellipse.

    Returns:
        outer: Closed outer boundary, (T, points + 1, 2), m.
        inner: Closed inner boundary, (T, points + 1, 2), m (meaningless where ``has_inner`` is False).
        has_inner: Whether the region has a hole at each sample, (T,).
    """
    region = np.asarray(region, dtype=np.float64).reshape(-1, 5)
    ref = np.asarray(ref_positions, dtype=np.float64).reshape(-1, 2)
    theta = np.linspace(0.0, 2.0 * np.pi, points + 1)
    theta[-1] = 0.0  # close the strip exactly
    ct, st = np.cos(theta)[None, :], np.sin(theta)[None, :]  # (1, P)
    ca, sa = np.cos(region[:, 4])[:, None], np.sin(region[:, 4])[:, None]  # (T, 1)

    def ellipse(rx: FloatArray, ry: FloatArray) -> FloatArray:
        qx, qy = rx[:, None] * ct, ry[:, None] * st  # (T, P) in the region's axes
        return np.stack([ref[:, :1] + ca * qx - sa * qy, ref[:, 1:] + sa * qx + ca * qy], axis=2)

    has_inner = (region[:, 2] > 0.0) & (region[:, 3] > 0.0)
    return ellipse(region[:, 0], region[:, 1]), ellipse(region[:, 2], region[:, 3]), has_inner


def region_objects(result: Any) -> tuple[tuple[Any, ...], ...] | None:
    """Each group's region object at each sample (T tuples of G), when the run has a compound region.

    A :class:`swarm_mj.run.loop.RunResult` holds them (``group_shapes``); for a run loaded from arrays
    they are replayed from the scenario's text (kept in the arrays) with its schedule and events
    (references and regions depend only on time, never on the robots). None when every region is
    a basic ellipse, which the 5-column region arrays describe exactly.
    """
    held: tuple[tuple[Any, ...], ...] | None = getattr(result, "group_shapes", None)
    if held is not None:
        return held
    from swarm_mj.files.inputs import InputError
    from swarm_mj.geometry import regions
    from swarm_mj.scenario.load import parse_scenario
    from swarm_mj.world.events import Formations

    scenario = getattr(result, "scenario", None)
    if scenario is not None and not hasattr(scenario, "group_list"):
        try:  # a saved run keeps the scenario's text
            scenario = parse_scenario(getattr(scenario, "source", ""), "saved run")
        except InputError:
            return None
    if scenario is None:
        return None

    kinds = {r.shape for g in scenario.group_list() for r in g.regions}
    if kinds <= {"circle", "ellipse", "ring"}:
        return None
    formations = Formations(scenario)
    out = []
    for t in np.asarray(result.times, dtype=np.float64):
        formations.update(float(t))
        out.append(formations.shapes(float(t)))
    return tuple(out) if any(not regions.is_basic(r) for row in out for r in row) else None


@lru_cache(maxsize=512)
def compound_outline(region: Any, cells: int = 160) -> tuple[FloatArray, ...]:
    """Closed boundary polylines of a compound region relative to p_r, each (K, 2), m (cached)."""
    from swarm_mj.geometry import regions

    return tuple(regions.outline(region, cells))


def run_bounds(*results: Any, margin: float = 0.05) -> tuple[tuple[float, float], tuple[float, float]]:
    """x and y ranges, m, holding every robot, region boundary and wall of the runs at all times,
    padded by ``margin`` of each span on both sides ((-1, 1) each without any data)."""
    lo, hi = np.full(2, np.inf), np.full(2, -np.inf)
    for result in results:
        pts = [np.asarray(result.positions, dtype=np.float64).reshape(-1, 2)]
        if len(result.times):
            outer, _, _ = region_boundaries(result.region, result.ref_positions, 16)
            pts.append(outer.reshape(-1, 2))
        for w in result.scenario.walls:
            pts.append(np.asarray(w.center) + 0.5 * np.array([[-1, -1], [1, 1]]) * np.asarray(w.size))
        xy = np.concatenate(pts)
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        if len(xy):
            lo, hi = np.minimum(lo, xy.min(axis=0)), np.maximum(hi, xy.max(axis=0))
    if not np.all(np.isfinite(lo)):
        lo, hi = np.full(2, -1.0), np.full(2, 1.0)
    hi = np.maximum(hi, lo + 1e-6)
    pad = margin * (hi - lo)
    return (float(lo[0] - pad[0]), float(hi[0] + pad[0])), (float(lo[1] - pad[1]), float(hi[1] + pad[1]))


def _panel_indices(times: FloatArray, panel_times: Sequence[float] | None) -> NDArray[np.intp]:
    if len(times) == 0:
        raise ValueError("the run has no samples to draw")
    if panel_times is None:
        wanted = np.linspace(times[0], times[-1], PANELS)
    else:
        wanted = np.asarray(panel_times, dtype=np.float64).reshape(-1)
        if len(wanted) == 0:
            raise ValueError("panel_times is empty")
        step = float(np.median(np.diff(times))) if len(times) > 1 else 0.0
        outside = (wanted < times[0] - step) | (wanted > times[-1] + step)
        if np.any(outside):
            raise ValueError(f"panel times {wanted[outside].tolist()} lie outside the run, which covers "
                             f"t = {times[0]:g} .. {times[-1]:g} s")
    k = np.clip(np.searchsorted(times, wanted), 1, max(len(times) - 1, 1))
    if len(times) == 1:
        return np.zeros(len(wanted), dtype=np.intp)
    nearer_left = np.abs(wanted - times[k - 1]) <= np.abs(times[k] - wanted)
    return np.where(nearer_left, k - 1, k).astype(np.intp)


def _is_basic(region: Any) -> bool:
    from swarm_mj.geometry import regions

    return regions.is_basic(region)


def draw_figure(result: Any, path: str | Path, panel_times: Sequence[float] | None = None,
                *, dpi: int = DPI) -> Path:
    """Draw the swarm at a few instants, one panel each (2 columns), and save the image.

    Each panel shows the robots (circles of the robot radius; coloured while active, grey when not),
    their trajectories over the last :data:`TRAIL_SECONDS`, the region boundary around the reference
    point, the walls and the pillars, in metres with equal aspect. All panels share one scale.

    Args:
        result: A :class:`swarm_mj.run.loop.RunResult` or the object
            :func:`swarm_mj.outputs.arrays.load_run` returns.
        path: Output image; the format follows the suffix (``.png`` if none).
        panel_times: Instants to draw, s; each panel shows the nearest sample. Default: four evenly
            spaced over the run.
        dpi: Pixels per inch; the image is :data:`FIGSIZE` times this.

    Returns:
        The path written.

    Raises:
        RuntimeError: matplotlib is not installed.
        ValueError: The run is empty or a panel time lies outside it.
    """
    try:
        import matplotlib
    except ImportError as exc:
        raise RuntimeError("the figure needs matplotlib: pip install 'swarm_mj[plot]'") from exc
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.patches import Circle, Rectangle

    path = Path(path)
    times = np.asarray(result.times, dtype=np.float64)
    positions = np.asarray(result.positions, dtype=np.float64)  # (T, N, 2)
    active = np.asarray(result.active, dtype=bool)  # (T, N)
    ref = np.asarray(result.ref_positions, dtype=np.float64)  # (T, 2)
    scenario = result.scenario
    radius = float(scenario.robots.radius)
    walls = [(np.asarray(w.center, dtype=np.float64), np.asarray(w.size, dtype=np.float64))
             for w in scenario.walls]
    pillars = scenario.pillars() if hasattr(scenario, "pillars") else ()  # (x, y, R), m
    indices = _panel_indices(times, panel_times)
    g_regions = getattr(result, "group_regions", None)  # (T, G, 5) when the run has groups
    g_refs = getattr(result, "group_refs", None)  # (T, G, 2)
    if g_regions is None or g_refs is None or np.asarray(g_regions).size == 0:
        per_group = [(np.asarray(result.region), ref)]
    else:
        g_regions, g_refs = np.asarray(g_regions), np.asarray(g_refs, dtype=np.float64)
        per_group = [(g_regions[:, g], g_refs[:, g]) for g in range(g_regions.shape[1])]
    boundaries = [(*region_boundaries(reg, pr), pr) for reg, pr in per_group]  # (outer, inner, has, ref)
    objects = region_objects(result)  # compound regions: drawn from their own outlines
    n = positions.shape[1]
    colours = run_colors(result.scenario, n) / 255.0
    grey = np.array(INACTIVE_RGBA) / 255.0

    # One scale for every panel: the largest half-extent (robots, trails, region) plus a margin.
    views = []
    for k in indices:
        k0 = int(np.searchsorted(times, times[k] - TRAIL_SECONDS))
        pts = np.concatenate([positions[k0 : k + 1].reshape(-1, 2), *(b[0][k] for b in boundaries)])
        pts = pts[np.all(np.isfinite(pts), axis=1)]
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        views.append((k0, (lo + hi) / 2.0, (hi - lo) / 2.0))
    half = np.max([v[2] for v in views], axis=0) + MARGIN
    half = np.maximum(half, half.max() * np.array([1.0, 0.6]))  # keep panels from becoming slivers

    ncols = 1 if len(indices) == 1 else 2
    nrows = int(np.ceil(len(indices) / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=FIGSIZE, dpi=dpi, squeeze=False, layout="constrained")
    try:
        for ax, k, (k0, centre, _) in zip(axes.flat, indices, views, strict=False):
            for centre_w, size_w in walls:
                ax.add_patch(Rectangle(tuple(centre_w - size_w / 2.0), size_w[0], size_w[1],
                                       facecolor=np.array(WALL_RGBA) / 255.0, edgecolor="none", zorder=1))
            if pillars:  # discs of their radius, in the walls' colour
                ax.add_collection(PatchCollection([Circle((x, y), r) for x, y, r in pillars],
                                                  facecolors=np.array(WALL_RGBA) / 255.0,
                                                  edgecolors="none", zorder=1))
            trails = np.swapaxes(positions[k0 : k + 1], 0, 1)  # (N, L, 2)
            ax.add_collection(LineCollection(list(trails), colors=colours, linewidths=0.6, alpha=0.6,
                                             zorder=2))
            for g, (outer, inner, has_inner, group_ref) in enumerate(boundaries):
                if objects is not None and not _is_basic(objects[k][g]):
                    for loop in compound_outline(objects[k][g]):
                        ax.plot(group_ref[k, 0] + loop[:, 0], group_ref[k, 1] + loop[:, 1],
                                color=np.array(REGION_RGBA) / 255.0, lw=1.2, ls="--", zorder=3)
                    ax.plot(*group_ref[k], marker="+", color=np.array(REFERENCE_RGBA) / 255.0, ms=8,
                            zorder=5)
                    continue
                ax.plot(outer[k, :, 0], outer[k, :, 1], color=np.array(REGION_RGBA) / 255.0, lw=1.2,
                        ls="--", zorder=3)
                if has_inner[k]:
                    ax.plot(inner[k, :, 0], inner[k, :, 1], color=np.array(REGION_RGBA) / 255.0,
                            lw=1.2, ls="--", zorder=3)
                ax.plot(*group_ref[k], marker="+", color=np.array(REFERENCE_RGBA) / 255.0, ms=8, zorder=5)
            face = np.where(active[k][:, None], colours, grey[None, :])
            circles = [Circle((float(x), float(y)), radius) for x, y in positions[k]]
            ax.add_collection(PatchCollection(circles, facecolors=face, edgecolors="black",
                                              linewidths=0.3, zorder=4))
            ax.set_xlim(centre[0] - half[0], centre[0] + half[0])
            ax.set_ylim(centre[1] - half[1], centre[1] + half[1])
            ax.set_aspect("equal", adjustable="box")
            ax.set_title(f"t = {times[k]:.1f} s")
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
        for ax in axes.flat[len(indices):]:
            ax.set_visible(False)
        if getattr(scenario, "name", ""):
            fig.suptitle(scenario.name)
        fmt = path.suffix.lstrip(".").lower() or "png"
        with atomic_path(path) as tmp, open(tmp, "xb") as fh:
            fig.savefig(fh, format=fmt, dpi=dpi)
    finally:
        plt.close(fig)
    return path
