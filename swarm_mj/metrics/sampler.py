"""The metrics of a run, sampled once per control step from what the step loop hands over.

Pure numpy; imports neither mujoco nor rerun (contact counts and forces come in as numbers). The
names and meanings are :data:`swarm_mj.scenario.expectations.METRICS`. Coverage is per formation (a group,
or groups merged into one region; :mod:`swarm_mj.metrics.coverage`) and reduced to the worst formation.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from swarm_mj.geometry import regions
from swarm_mj.geometry.kernels import shape_row
from swarm_mj.geometry.neighbors import neighbor_pairs
from swarm_mj.law.paper import ControlOutput
from swarm_mj.law.params import ControllerParams
from swarm_mj.metrics import coverage as cv
from swarm_mj.metrics import kernels as metric_kernels
from swarm_mj.metrics.kernels import (
    F_MODEL,
    FORCE_LIMIT,
    HAVE_NORMS,
    HAVE_OUT,
    HAVE_RANGES,
    MASS,
    METRIC_RANGE,
    RADIUS,
    RESULT_NAMES,
    TOLERANCE,
    any_across,
    per_sample,
)
from swarm_mj.plant.forces import Plant
from swarm_mj.plant.kernels import DYNAMICS_KERNELS
from swarm_mj.scenario.expectations import parse_expectation
from swarm_mj.scenario.schema import Scenario
from swarm_mj.types import FloatArray, IntArray
from swarm_mj.world.walls import inside_walls, wall_bounds

INSIDE_TOLERANCE = 0.05  # fraction of the region's size (issue #2)
# The coverage metrics cost about 20 ms per evaluation at 100 robots (0.6 s at 10,000: the largest
# empty circle and the empty area), 100 times a control step's other metrics. They are evaluated
# at the samples the scenario's checks name (the sample nearest each ``at t=T``, the last sample
# for ``at end``), every COVERAGE_PERIOD of simulated time (what recordings and progress show),
# every MERGE_BEFORE_PERIOD before the first merge (the density a merge is compared with) and at
# the first sample; in between they hold their last value.
COVERAGE_PERIOD = 2.0  # s
MERGE_BEFORE_PERIOD = 0.5  # s
COVERAGE_METRICS = ("mean_sq_radius", "rim_share", "empty_circle", "empty_area", "local_density",
                    "density_ratio", "merge_density_change")
# Metrics that count contacts: in the ideal dynamics MuJoCo computes no contact, so they cannot fail
CONTACT_METRICS = ("robot_robot_contacts", "robot_wall_contacts", "contact_force")
# per_sample's grid scratch (pa, cs, cursor, order, geom, used), kept between samples of one size
_Scratch = tuple[FloatArray, IntArray, IntArray, IntArray, FloatArray, NDArray[np.bool_]]


def _rms_norm(x: FloatArray) -> float:
    """RMS of the row norms of x (K, 2); NaN when K = 0 (a mean over no robot)."""
    return float(np.sqrt(np.mean(np.sum(x**2, axis=1)))) if len(x) else float("nan")


def _farthest_from(values: list[float], centre: float) -> float:
    """The value farthest from ``centre`` (NaN if none is finite): a two-sided bound symmetric
    about ``centre`` holds for every formation exactly when it holds for this one."""
    finite = [x for x in values if np.isfinite(x)]
    return max(finite, key=lambda x: abs(x - centre)) if finite else float("nan")


@dataclass(frozen=True)
class Formation:
    """Robots that share one region at a sample.

    Attributes:
        members: Index into the live robots, (M,).
        shape: The region.
        ref: Its reference point, (2,), m.
        groups: Group of each member, (M,).
    """

    members: NDArray[np.int64]
    shape: regions.Region
    ref: FloatArray
    groups: NDArray[np.int64]


def coverage(formations: list[Formation], p: FloatArray) -> dict[str, float]:
    """Coverage metrics of the formations (live positions ``p``, (N_l, 2)), worst formation first.

    ``mean_sq_radius`` is the formation's value farthest from 0.5, the others the largest over
    formations; ``local_density`` is the median over all of them of each robot's Voronoi-cell
    density in its own formation's region (:func:`swarm_mj.metrics.coverage.cell_density`);
    ``density_ratio`` is, in a formation of several groups, the median density of a later group's
    robots over that of the first group's (the farthest from 1).
    """
    rho2, rim, lec, empty, ratios = [], [], [], [], []
    densities = []
    for f in formations:
        rel = p[f.members] - f.ref[None, :]
        rho2.append(cv.mean_sq_radius(f.shape, rel))
        rim.append(cv.rim_share(f.shape, rel))
        lec.append(cv.largest_empty_circle(f.shape, rel))
        empty.append(cv.empty_area(f.shape, rel))
        rho = cv.cell_density(f.shape, rel)  # Voronoi cells among the whole formation
        densities.append(rho)
        first = f.groups.min() if len(f.groups) else 0
        for g in np.unique(f.groups):
            if g != first:
                pair = (f.groups == g) | (f.groups == first)
                ratios.append(cv.cell_density_ratio(rho[pair], f.groups[pair] == g))
    nan = float("nan")
    finite_max: Callable[[list[float]], float] = (
        lambda xs: float(np.nanmax(xs)) if np.any(np.isfinite(xs)) else nan)
    return {
        "mean_sq_radius": _farthest_from(rho2, 0.5),
        "rim_share": finite_max(rim) if rim else nan,
        "empty_circle": finite_max(lec) if lec else nan,
        "empty_area": finite_max(empty) if empty else nan,
        "local_density": float(np.median(np.concatenate(densities))) if any(map(len, densities)) else nan,
        "density_ratio": _farthest_from(ratios, 1.0),
    }


class MetricSampler:
    """Computes one sample of every metric per control step and keeps what spans samples (the
    density before the first merge, the first time robots of two groups sensed each other, the
    coverage between its evaluations).

    Args:
        scenario: The scenario as run.
        params: The controller's parameters (its detection range bounds the minimum-distance search).
        plant: The unknown dynamics, for the network's estimation error.
        group: Group of each robot, (N,).
        compiled: Compute the per-sample metrics with :func:`swarm_mj.metrics.kernels.per_sample`
            where every region is basic (the numpy reference, :meth:`reference_values`, otherwise).
    """

    def __init__(self, scenario: Scenario, params: ControllerParams, plant: Plant,
                 group: NDArray[np.int64], compiled: bool = True) -> None:
        self.scenario = scenario
        self.params = params
        self.plant = plant
        self.group = np.ascontiguousarray(group, dtype=np.int64)
        self.compiled = compiled
        robots = scenario.robots
        # the minimum-distance search reaches the detection range, and at least two body widths
        self.metric_range = max(params.detection_range, 4.0 * robots.radius)  # m
        lo, hi = wall_bounds(scenario.walls)  # (W, 2) each
        self._wall_lo, self._wall_hi = np.ascontiguousarray(lo), np.ascontiguousarray(hi)
        self._pillars = np.array(scenario.pillars(), dtype=np.float64).reshape(-1, 3)  # (K, 3): x, y, R
        # the kernel's fixed inputs and reused buffers
        self._f_kernel = DYNAMICS_KERNELS.get(plant.dynamics)
        names = self._f_kernel[1] if self._f_kernel is not None else ()
        self._f_c = np.array([float(plant.f_params[k]) for k in names] or [0.0])
        fp = np.zeros(5)
        fp[MASS], fp[FORCE_LIMIT], fp[RADIUS] = robots.mass, robots.force_limit, robots.radius
        fp[METRIC_RANGE], fp[TOLERANCE] = self.metric_range, INSIDE_TOLERANCE
        self._fp = fp
        self._ip = np.zeros(4, dtype=np.int64)
        self._ip[F_MODEL] = self._f_kernel[0] if self._f_kernel is not None else 0
        self._none1, self._none2 = np.zeros(0), np.zeros((0, 2))
        self._no_pairs = np.zeros(0, dtype=np.int64)
        self._res = np.zeros(len(RESULT_NAMES))
        self._rows_of: tuple[regions.Region, ...] | None = None
        self._rows: tuple[FloatArray, FloatArray] | None = None
        self._label_of: tuple[int, ...] | None = None
        self._label = np.zeros(0, dtype=np.int64)
        self._scratch: _Scratch | None = None
        metric_kernels.warm_up()  # here, not in the step loop's first sample (0.1 s from the cache)
        sim = scenario.simulation
        period = sim.kept_period  # s between kept samples
        every = int(round(sim.control_period / sim.timestep)) * sim.samples_every  # physics steps
        self.coverage_every = max(1, int(round(COVERAGE_PERIOD / period)))  # samples
        self.merge_every = max(1, int(round(MERGE_BEFORE_PERIOD / period)))
        # The sample each "at t=T" check reads: the one nearest T (the earlier on a tie), with the
        # sample times the step loop writes, (k * every) * timestep.
        self.checkpoints: set[int] = set()
        for text in scenario.expect:
            exp = parse_expectation(text)
            if exp.mode == "at" and exp.time is not None and exp.metric in COVERAGE_METRICS:
                near = int(exp.time / period)
                t_exp = exp.time  # a float here: mypy does not carry the narrowing into the lambda
                self.checkpoints.add(min((near, near + 1), key=lambda j: (
                    abs(j * every * sim.timestep - t_exp), j)))
        self._coverage: dict[str, float] = {}
        self._density_before = float("nan")
        self._sensed_merge = float("nan")
        self._samples = 0

    def wall_penetrations(self, p: FloatArray) -> int:
        """Robots whose centre is inside a wall: what the idealised (point-robot) model violates.

        A body touching a wall is a robot-wall contact, counted by MuJoCo in the contact dynamics.
        """
        if len(self._wall_lo) == 0:
            return 0
        return int(np.count_nonzero(np.any(inside_walls(p, self._wall_lo, self._wall_hi), axis=1)))

    def pillar_clearance(self, p: FloatArray) -> float:
        """Smallest gap between a robot's body and a pillar's surface over the robots ``p``
        (N, 2), m: ||p_i - q_k|| - R_k - r. Negative when a body overlaps a pillar (contacts keep it
        near 0 in the contact dynamics; a point robot passes into it in the ideal one); NaN when
        there are no pillars or no robots."""
        if len(self._pillars) == 0 or len(p) == 0:
            return float("nan")
        diff = p[:, None, :] - self._pillars[None, :, :2]  # (N, K, 2)
        gap = np.sqrt(np.einsum("ijk,ijk->ij", diff, diff)) - self._pillars[None, :, 2]
        return float(gap.min()) - self.scenario.robots.radius

    def sample(self, t: float, out: ControlOutput | None, shapes: tuple[regions.Region, ...],
               refs: FloatArray, v_refs: FloatArray, p: FloatArray, v: FloatArray,
               active: NDArray[np.bool_], formation_label: tuple[int, ...],
               merge_start: float | None, contacts: tuple[int, int], contact_force: float = 0.0,
               last: bool = False, force: FloatArray | None = None,
               sensed_pairs: Callable[[], tuple[NDArray[np.int64], NDArray[np.int64]]] | None = None,
               ) -> dict[str, float]:
        """One sample of every metric.

        Args:
            t: Time, s.
            out: The paper law's internals (pairs, ranges, the network's estimate), or None for a
                controller that has none: the metrics of :data:`swarm_mj.law.api.LAW_METRICS`
                are then NaN.
            shapes: Each group's region, G shapes.
            refs: Each group's reference point, (G, 2), m.
            v_refs: Each group's reference velocity, (G, 2), m/s.
            p: All positions, (N, 2), m.
            v: All velocities, (N, 2), m/s.
            active: Live robots, (N,).
            formation_label: Per group, the label of its formation (a merged set shares one).
            merge_start: Time the first merge started, s, or None.
            contacts: Largest robot-robot and robot-static-body (walls and pillars) contact counts
                over the last period.
            contact_force: Mean total normal contact force over the last period, N.
            last: The run's last sample (coverage is then evaluated afresh).
            force: The forces the motors are asked for, (N, 2), N; default ``mass * out.u``.
            sensed_pairs: Returns the pairs the robots sense (for ``merge_sensed_time`` when ``out``
                is None).
        """
        if self._sensed_merge != self._sensed_merge and len(shapes) > 1:  # not yet sensed (NaN)
            # merge start as the robots see it: a robot senses one of another group
            pi: NDArray[np.int64] | list[int]  # (no pairs: two empty lists)
            pj: NDArray[np.int64] | list[int]
            pi, pj = out.pairs if out is not None else sensed_pairs() if sensed_pairs else ([], [])
            if len(pi) and any_across(self.group, np.asarray(pi, dtype=np.int64),
                                      np.asarray(pj, dtype=np.int64)):
                self._sensed_merge = t
        if force is None:
            assert out is not None, "a sample without the law's internals needs the motor forces"
            force = self.scenario.robots.mass * out.u  # asked of the motors, N
        r = self.values(out, shapes, refs, v_refs, p, v, active, formation_label, force)

        due = (self._samples % self.coverage_every == 0 or last or not self._coverage
               or self._samples in self.checkpoints)
        if merge_start is None and len(shapes) > 1:
            due = due or self._samples % self.merge_every == 0  # keep the before-merge value fresh
        if due:
            self._coverage = self._evaluate_coverage(shapes, refs, p, active, formation_label, merge_start)
        self._samples += 1
        return {
            "inside_fraction": r[0],
            "max_violation": r[1],
            "min_distance": r[2],
            "control_effort": r[3],
            "contact_force": float(contact_force),
            "robot_robot_contacts": float(contacts[0]),
            "robot_wall_contacts": float(contacts[1]),
            "wall_penetrations": r[4],
            "pillar_clearance": r[5],
            "mean_speed_error": r[6],
            "consensus_error": r[7],
            "weight_norm": r[8],
            "estimation_error": r[9],
            "estimation_error_isolated": r[10],
            "saturated_fraction": r[11],
            "live_robots": r[12],
            **self._coverage,
            "density": r[13],
            "merge_time": float("nan") if merge_start is None else merge_start,
            "merge_sensed_time": self._sensed_merge,
            "mean_range": r[14],
        }

    def _evaluate_coverage(self, shapes: tuple[regions.Region, ...], refs: FloatArray, p: FloatArray,
                           active: NDArray[np.bool_], formation_label: tuple[int, ...],
                           merge_start: float | None) -> dict[str, float]:
        """The coverage metrics of the live robots' formations (one per region: a merged set of
        groups counts once), with the density change since before the first merge."""
        pl, gl = p[active], self.group[active]
        label = np.asarray(formation_label)
        formation_ids = (np.zeros(0, dtype=np.int64) if not len(gl)
                         else label[:1] if len(shapes) == 1 else np.unique(label[gl]))
        forms = []
        for f in formation_ids:
            members = np.flatnonzero(label[gl] == f)
            forms.append(Formation(members, shapes[f], refs[f], gl[members]))
        cov = coverage(forms, pl)
        if merge_start is None:
            self._density_before = cov["local_density"]
            cov["merge_density_change"] = float("nan")
        else:
            cov["merge_density_change"] = cov["local_density"] / self._density_before - 1.0
        return cov

    def values(self, out: ControlOutput | None, shapes: tuple[regions.Region, ...], refs: FloatArray,
               v_refs: FloatArray, p: FloatArray, v: FloatArray, active: NDArray[np.bool_],
               formation_label: tuple[int, ...], force: FloatArray) -> list[float]:
        """The metrics of :data:`swarm_mj.metrics.kernels.RESULT_NAMES`, in that order: compiled
        where :meth:`kernel_applies`, else :meth:`reference_values` (the arguments as
        :meth:`sample` takes them; ``force`` given)."""
        rows = self._kernel_rows(shapes) if self.compiled else None
        if rows is None:
            return self.reference_values(out, shapes, refs, v_refs, p, v, active, formation_label, force)
        return self._kernel_values(out, rows, refs, v_refs, p, v, active, formation_label, force)

    def kernel_applies(self, shapes: tuple[regions.Region, ...]) -> bool:
        """Whether :meth:`values` takes the compiled path for these regions."""
        return self.compiled and self._kernel_rows(shapes) is not None

    def reference_values(self, out: ControlOutput | None, shapes: tuple[regions.Region, ...],
                         refs: FloatArray, v_refs: FloatArray, p: FloatArray, v: FloatArray,
                         active: NDArray[np.bool_], formation_label: tuple[int, ...],
                         force: FloatArray) -> list[float]:
        """The metrics of :data:`swarm_mj.metrics.kernels.RESULT_NAMES`, in that order, in numpy:
        the readable reference of the compiled kernel, and the path for compound regions (the
        arguments as :meth:`sample` takes them; ``force`` given)."""
        live = active
        # Every robot alive (most samples of most runs): the arrays themselves, no masked copies.
        take: Callable[[NDArray[Any]], NDArray[Any]] = (lambda x: x) if live.all() else (lambda x: x[live])
        pl, vl, gl = take(p), take(v), take(self.group)
        metric_range = self.metric_range
        sensed = take(out.ranges) if out is not None and out.ranges is not None else np.zeros(0)
        if len(sensed) and float(sensed.min()) >= metric_range:
            # the controller's pairs hold every pair within metric_range (each robot senses at
            # least that far), so the minimum over them, capped at metric_range, is the same
            i, j = out.pairs  # type: ignore[union-attr]
            q = p
        else:
            i, j = neighbor_pairs(pl, metric_range)
            q = pl
        # sqrt is monotonic and correctly rounded: sqrt of the smallest square is the smallest norm
        d = q[i] - q[j]  # (P, 2)
        closest = float(np.sqrt(np.min(d[:, 0] ** 2 + d[:, 1] ** 2))) if len(i) else metric_range
        min_distance = min(closest, metric_range)
        nan = float("nan")
        f_err = take(out.f_hat) - self.plant.f(vl) if out is not None else np.zeros((0, 2))
        robots = self.scenario.robots
        force = take(force)  # asked of the motors, N
        applied = np.clip(force, -robots.force_limit, robots.force_limit) / robots.mass  # m/s^2
        inside = np.zeros(len(pl), dtype=bool)
        violation = np.zeros(len(pl))
        one_group = len(shapes) == 1
        for g in ([0] if one_group else np.unique(gl)):
            mine = slice(None) if one_group else gl == g
            rel = pl[mine] - refs[g][None, :]
            inside[mine] = regions.inside(shapes[g], rel, INSIDE_TOLERANCE)
            violation[mine] = regions.violation(shapes[g], rel)
        v_r = v_refs[gl] if len(gl) else np.zeros((0, 2))

        # One formation per region: a merged set of groups counts once.
        label = np.asarray(formation_label)
        formation_ids = (np.zeros(0, dtype=np.int64) if not len(gl)
                         else label[:1] if one_group else np.unique(label[gl]))
        area = sum(shapes[f].area for f in formation_ids)
        density = float(np.count_nonzero(inside) / area) if area > 0 else float("nan")
        n_live = len(pl)
        # np.mean's own reduction and division, without its Python-level checks
        mean: Callable[[NDArray[Any]], float] = (
            (lambda x: float(np.add.reduce(x, dtype=np.float64) / n_live)) if n_live
            else (lambda x: float("nan")))
        return [
            mean(inside),
            float(np.max(violation)) if len(pl) else float("nan"),
            min_distance,
            mean(np.sum(applied**2, axis=1)) if len(applied) else 0.0,
            float(self.wall_penetrations(pl)),
            self.pillar_clearance(pl),
            mean(np.linalg.norm(vl - v_r, axis=1)),
            float(np.sqrt(mean(np.sum(take(out.e_s) ** 2, axis=1)))) if out is not None else nan,
            float(np.sqrt(np.sum(take(out.weight_norm_sq))))
            if out is not None and out.weight_norm_sq is not None else nan,
            float(np.sqrt(mean(np.sum(f_err**2, axis=1)))) if out is not None else nan,
            _rms_norm(f_err[take(out.degree) == 0]) if out is not None else nan,
            mean(np.any(np.abs(force) >= robots.force_limit, axis=1)),
            float(len(pl)),
            density,
            mean(take(out.ranges)) if out is not None and out.ranges is not None else nan,
        ]

    def _kernel_rows(self, shapes: tuple[regions.Region, ...]) -> tuple[FloatArray, FloatArray] | None:
        """The kernel's shape rows (G, 13) and areas (G,) of these regions, None when one is not
        basic (or the plant's f has no kernel); kept while the regions stay the same."""
        if shapes is self._rows_of or shapes == self._rows_of:
            return self._rows
        rows = None
        if self._f_kernel is not None and all(regions.is_basic(sh) for sh in shapes):
            scale = self.params.objective_scale
            rows = (np.array([shape_row(sh, scale) for sh in shapes], dtype=np.float64),
                    np.array([sh.area for sh in shapes], dtype=np.float64))
        self._rows_of, self._rows = shapes, rows
        return rows

    def _kernel_values(self, out: ControlOutput | None, rows: tuple[FloatArray, FloatArray],
                       refs: FloatArray, v_refs: FloatArray, p: FloatArray, v: FloatArray,
                       active: NDArray[np.bool_], formation_label: tuple[int, ...],
                       force: FloatArray) -> list[float]:
        """:meth:`reference_values` through :func:`swarm_mj.metrics.kernels.per_sample`."""
        n = len(p)
        ws = self._scratch
        if ws is None or len(ws[0]) != n or len(ws[5]) != len(rows[1]):
            cap = 4 * n + 64  # grid cells; more would only be empty
            ws = self._scratch = (np.zeros((n, 2)), np.zeros(cap + 1, dtype=np.int64),
                                  np.zeros(cap, dtype=np.int64), np.zeros(max(n, 1), dtype=np.int64),
                                  np.zeros(5), np.zeros(len(rows[1]), dtype=np.bool_))
        if formation_label != self._label_of:
            self._label_of, self._label = formation_label, np.asarray(formation_label, dtype=np.int64)
        ip = self._ip
        f64 = np.float64
        if out is not None:
            ip[HAVE_OUT], ip[HAVE_RANGES] = 1, out.ranges is not None
            ip[HAVE_NORMS] = out.weight_norm_sq is not None
            e_s, f_hat = np.ascontiguousarray(out.e_s, f64), np.ascontiguousarray(out.f_hat, f64)
            degree = np.ascontiguousarray(out.degree, f64)
            ranges = self._none1 if out.ranges is None else np.ascontiguousarray(out.ranges, f64)
            norms = (self._none1 if out.weight_norm_sq is None
                     else np.ascontiguousarray(out.weight_norm_sq, f64))
            pair_i = np.ascontiguousarray(out.pairs[0], np.int64)
            pair_j = np.ascontiguousarray(out.pairs[1], np.int64)
        else:
            ip[HAVE_OUT] = ip[HAVE_RANGES] = ip[HAVE_NORMS] = 0
            e_s = f_hat = self._none2
            degree = ranges = norms = self._none1
            pair_i = pair_j = self._no_pairs
        res = self._res
        per_sample(np.ascontiguousarray(p, f64), np.ascontiguousarray(v, f64),
                   np.ascontiguousarray(active, np.bool_), self.group, rows[0],
                   np.ascontiguousarray(refs, f64), np.ascontiguousarray(v_refs, f64), self._label,
                   rows[1], np.ascontiguousarray(force, f64), e_s, f_hat, degree, ranges, norms,
                   pair_i, pair_j, self._wall_lo, self._wall_hi, self._pillars, self._fp, ip,
                   self._f_c, *ws, res)
        return res.tolist()
