"""Why merging's density checks, when they read the k = 6 density, read what they read (the
study in README "Merging"; the checks now read Voronoi cells, ``coverage.cell_density``).

    # runs saved with `swarm-mj run merging --save`:
    python benchmarks/merging_density.py RUN.npz [RUN.npz ...]
    python benchmarks/merging_density.py --references [--starts 8]

For each saved run, at its last sample (the merged circle) and just before the merge event (each
group in its own circle), it prints what the checks' former estimator (swarm_mj.metrics.coverage.knn_density,
k = 6, edge-corrected) reads per robot class, against estimators that do not read the local order:
Voronoi cells clipped to the region (robots per area, on a 5 cm grid) and the k = 1 and k = 12
densities. "Outer row" is the robots within 0.9 hexagonal spacings of the rim. psi6 is the usual
bond-orientational order |mean_j exp(6 i theta_ij)| over the six nearest (1 on a hexagonal
lattice, about 0.3-0.4 on a random fill).

``--references`` reads the same estimator on even fills of the merged circle (100 robots, radius
5 sqrt 5 m) with group B the 20 lowest robots (a cap, where the swarm's B ends): a hexagonal
lattice, a centroidal Voronoi tessellation (Lloyd's iteration from random starts, every cell of
about the same area) and a sunflower; and the merged-over-before change for the tessellation (80 in
the 10 m circle and 20 in the 5 m circle before).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from swarm_mj.geometry import regions
from swarm_mj.metrics import coverage as cv
from swarm_mj.scenario.load import parse_scenario

FloatArray = NDArray[np.float64]
OUTER = 0.9  # spacings from the rim within which a robot counts as the outer row
MERGED_RADIUS = 5.0 * np.sqrt(5.0)  # m


def _grid(radius: float, step: float) -> FloatArray:
    xs = np.arange(-radius, radius, step) + 0.5 * step
    x, y = np.meshgrid(xs, xs)
    g = np.stack([x.ravel(), y.ravel()], axis=1)
    return g[np.hypot(g[:, 0], g[:, 1]) <= radius]


def voronoi_density(rel: FloatArray, radius: float, step: float = 0.05) -> FloatArray:
    """1 / area of each robot's Voronoi cell clipped to the circle, robots per m^2, (N,)."""
    g = _grid(radius, step)
    own = np.empty(len(g), dtype=np.int64)
    for s in range(0, len(g), 4096):
        own[s:s + 4096] = np.argmin(((g[s:s + 4096, None, :] - rel[None, :, :]) ** 2).sum(-1), axis=1)
    return 1.0 / np.maximum(np.bincount(own, minlength=len(rel)) * step * step, 1e-12)


def psi6(p: FloatArray) -> FloatArray:
    """Bond-orientational order of each robot over its six nearest, (N,)."""
    d = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=-1)
    np.fill_diagonal(d, np.inf)
    v = p[np.argsort(d, axis=1)[:, :6]] - p[:, None, :]
    return np.abs(np.exp(6j * np.arctan2(v[..., 1], v[..., 0])).mean(axis=1))


def _ratio(x: FloatArray, b: NDArray[np.bool_]) -> float:
    return float(np.median(x[b]) / np.median(x[~b]))


def merged(rel: FloatArray, is_b: NDArray[np.bool_], radius: float) -> str:
    """One line on the merged circle: B over A by each estimator, and the k = 6 reading per class."""
    shape = regions.circle(radius)
    nominal = len(rel) / shape.area
    k6 = cv.knn_density(rel, 6, shape) / nominal
    outer = (radius - np.hypot(rel[:, 0], rel[:, 1])) < OUTER * cv.spacing(shape, len(rel))
    order = psi6(rel)
    parts = [f"B/A: voronoi {_ratio(voronoi_density(rel, radius), is_b):.2f}"]
    parts += [f"k={k} {_ratio(cv.knn_density(rel, k, shape), is_b):.2f}" for k in (1, 6, 12)]
    for name, m in (("A", ~is_b), ("B", is_b)):
        parts.append(f"{name}: outer {np.count_nonzero(m & outer)}/{np.count_nonzero(m)} "
                     f"k6/nominal outer {np.median(k6[m & outer]):.2f} inner {np.median(k6[m & ~outer]):.2f} "
                     f"psi6 {np.median(order[m]):.2f}")
    return " | ".join(parts)


def saved_run(path: Path) -> str:
    """The study's lines for one run saved with ``--save`` (its scenario travels in the file)."""
    with np.load(path, allow_pickle=False) as z:
        summary = json.loads(str(z["summary"]))
        times, pos, ref, region = z["times"], z["positions"], z["ref_positions"], z["region"]
        merge_time = z["metric_merge_time"]
    sc = parse_scenario(summary["scenario_text"], str(path))
    group = np.asarray(sc.group_of_robot())
    groups = sc.group_list()
    is_b = group == 1
    end = merged(pos[-1] - ref[-1], is_b, float(region[-1, 0]))
    lines = [f"{path.name} at t = {times[-1]:.1f} s: {end}"]
    started = np.flatnonzero(np.isfinite(merge_time))
    if len(started):
        k = started[0] - 1  # the last sample before the merge event
        nominal, dens, outer = 0.0, [], 0
        for g, grp in enumerate(groups):
            r = grp.regions[0]
            shape = regions.circle(r.radius)
            p_r = np.asarray(grp.reference.position) + times[k] * np.asarray(grp.reference.velocity)
            rel = pos[k][group == g] - p_r
            dens.append(cv.knn_density(rel, 6, shape))
            nominal = grp.count / shape.area  # the same for both groups (equal density)
            outer += int(np.count_nonzero(r.radius - np.hypot(rel[:, 0], rel[:, 1])
                                          < OUTER * cv.spacing(shape, grp.count)))
        pooled = np.sort(np.concatenate(dens)) / nominal
        after = cv.median_density(pos[-1] - ref[-1], 6, regions.circle(float(region[-1, 0]))) / nominal
        mid = len(pooled) // 2
        lines.append(f"  before (t = {times[k]:.2f} s): A {np.median(dens[0]) / nominal:.2f}, "
                     f"B {np.median(dens[1]) / nominal:.2f}, pooled {np.median(pooled):.2f} of nominal, "
                     f"outer rows {outer}/{len(pooled)}, the pooled values about the median "
                     f"{np.round(pooled[mid - 4:mid + 4], 2).tolist()}; merged {after:.2f}, "
                     f"change {after / np.median(pooled) - 1:+.2f}")
    return "\n".join(lines)


def lloyd(n: int, radius: float, rng: np.random.Generator, iterations: int = 300) -> FloatArray:
    """A centroidal Voronoi tessellation of the disc by Lloyd's iteration from a random start, (n, 2)."""
    g = _grid(radius, radius / 60.0)
    p = g[rng.choice(len(g), n, replace=False)]
    for _ in range(iterations):
        own = np.argmin(((g[:, None, :] - p[None, :, :]) ** 2).sum(-1), axis=1)
        count = np.maximum(np.bincount(own, minlength=n), 1)
        p = np.stack([np.bincount(own, g[:, 0], n), np.bincount(own, g[:, 1], n)], axis=1) / count[:, None]
    return p


def hex_fill(n: int, radius: float) -> FloatArray:
    """The hexagonal lattice clipped to the disc that holds about n points (bisection on the spacing)."""
    lo, hi = 0.3, 5.0
    pts = np.zeros((0, 2))
    for _ in range(40):
        a = 0.5 * (lo + hi)
        m = int(radius / a) + 2
        i, j = np.meshgrid(np.arange(-2 * m, 2 * m + 1), np.arange(-2 * m, 2 * m + 1))
        pts = np.stack([a * (i + 0.5 * j), a * np.sqrt(3.0) / 2.0 * j], axis=-1).reshape(-1, 2)
        pts = pts[np.hypot(pts[:, 0], pts[:, 1]) <= radius]
        lo, hi = (a, hi) if len(pts) > n else (lo, a)
    return pts


def sunflower(n: int, radius: float) -> FloatArray:
    k = np.arange(n) + 0.5
    theta = np.pi * (3.0 - np.sqrt(5.0)) * k
    return radius * np.sqrt(k / n)[:, None] * np.stack([np.cos(theta), np.sin(theta)], axis=1)


def references(starts: int) -> list[str]:
    def cap(p: FloatArray) -> NDArray[np.bool_]:
        b = np.zeros(len(p), dtype=bool)
        b[np.argsort(p[:, 1])[:20]] = True
        return b

    shape = regions.circle(MERGED_RADIUS)
    lines = []
    fills = (("hexagonal lattice", hex_fill(100, MERGED_RADIUS)),
             ("sunflower", sunflower(100, MERGED_RADIUS)))
    for name, p in fills:
        lines.append(f"{name} ({len(p)}): " + merged(p, cap(p), MERGED_RADIUS))
    for s in range(starts):
        rng = np.random.default_rng(s)
        m, a, b = lloyd(100, MERGED_RADIUS, rng), lloyd(80, 10.0, rng), lloyd(20, 5.0, rng)
        before = np.median(np.concatenate([cv.knn_density(a, 6, regions.circle(10.0)),
                                           cv.knn_density(b, 6, regions.circle(5.0))]))
        change = cv.median_density(m, 6, shape) / before - 1.0
        row = merged(m, cap(m), MERGED_RADIUS)
        lines.append(f"Lloyd start {s}: {row} | merged over before {change:+.2f}")
    return lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="*", type=Path, help="runs of merging saved with --save")
    ap.add_argument("--references", action="store_true", help="the even reference fills")
    ap.add_argument("--starts", type=int, default=8, help="random starts of Lloyd's iteration")
    args = ap.parse_args(argv)
    for path in args.runs:
        print(saved_run(path), flush=True)
    if args.references:
        for line in references(args.starts):
            print(line, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
