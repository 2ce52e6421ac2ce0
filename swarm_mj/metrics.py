"""The metrics of a run, sampled once per control step from what the step loop hands over.

Pure numpy; imports neither mujoco nor rerun (contact counts and forces come in as numbers). The
names and meanings are :data:`swarm_mj.expectations.METRICS`. Coverage is per formation (a group,
or groups merged into one region; :mod:`swarm_mj.coverage`) and reduced to the worst formation.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from swarm_mj import coverage as cv
from swarm_mj import regions
from swarm_mj.config import Scenario
from swarm_mj.controller import ControllerParams, ControlOutput
from swarm_mj.expectations import parse_expectation
from swarm_mj.neighbors import neighbor_pairs
from swarm_mj.plant import Plant
from swarm_mj.walls import inside_walls, wall_bounds

FloatArray = NDArray[np.float64]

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
    formations; ``local_density`` is the median over all of them of each robot's k-nearest density
    among its own formation; ``density_ratio`` is, in a formation of several groups, the median
    density of a later group's robots over that of the first group's (the farthest from 1).
    """
    rho2, rim, lec, empty, ratios = [], [], [], [], []
    densities = []
    for f in formations:
        rel = p[f.members] - f.ref[None, :]
        rho2.append(cv.mean_sq_radius(f.shape, rel))
        rim.append(cv.rim_share(f.shape, rel))
        lec.append(cv.largest_empty_circle(f.shape, rel))
        empty.append(cv.empty_area(f.shape, rel))
        if len(rel) > cv.DENSITY_K:
            densities.append(cv.knn_density(rel, shape=f.shape))
        first = f.groups.min() if len(f.groups) else 0
        for g in np.unique(f.groups):
            if g != first:
                pair = (f.groups == g) | (f.groups == first)
                ratios.append(cv.density_ratio(rel[pair], f.groups[pair] == g, shape=f.shape))
    nan = float("nan")
    finite_max = (lambda xs: float(np.nanmax(xs)) if np.any(np.isfinite(xs)) else nan)
    return {
        "mean_sq_radius": _farthest_from(rho2, 0.5),
        "rim_share": finite_max(rim) if rim else nan,
        "empty_circle": finite_max(lec) if lec else nan,
        "empty_area": finite_max(empty) if empty else nan,
        "local_density": float(np.median(np.concatenate(densities))) if densities else nan,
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
    """

    def __init__(self, scenario: Scenario, params: ControllerParams, plant: Plant,
                 group: NDArray[np.int64]) -> None:
        self.scenario = scenario
        self.params = params
        self.plant = plant
        self.group = group
        self._wall_lo, self._wall_hi = wall_bounds(scenario.walls)  # (W, 2) each
        self._pillars = np.array(scenario.pillars(), dtype=np.float64).reshape(-1, 3)  # (K, 3): x, y, R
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
                self.checkpoints.add(min((near, near + 1), key=lambda j: (
                    abs(j * every * sim.timestep - exp.time), j)))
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
                controller that has none: the metrics of :data:`swarm_mj.control_api.LAW_METRICS`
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
        live = active
        # Every robot alive (most samples of most runs): the arrays themselves, no masked copies.
        take = (lambda x: x) if live.all() else (lambda x: x[live])
        pl, vl, gl = take(p), take(v), take(self.group)
        radius = self.scenario.robots.radius
        metric_range = max(self.params.detection_range, 4.0 * radius)
        sensed = take(out.ranges) if out is not None and out.ranges is not None else np.zeros(0)
        if len(sensed) and float(sensed.min()) >= metric_range:
            # the controller's pairs hold every pair within metric_range (each robot senses at
            # least that far), so the minimum over them, capped at metric_range, is the same
            i, j = out.pairs
            q = p
        else:
            i, j = neighbor_pairs(pl, metric_range)
            q = pl
        # sqrt is monotonic and correctly rounded: sqrt of the smallest square is the smallest norm
        d = q[i] - q[j]  # (P, 2)
        closest = float(np.sqrt(np.min(d[:, 0] ** 2 + d[:, 1] ** 2))) if len(i) else metric_range
        min_distance = min(closest, metric_range)
        if np.isnan(self._sensed_merge) and len(shapes) > 1:
            # merge start as the robots see it: a robot senses one of another group
            pi, pj = out.pairs if out is not None else sensed_pairs() if sensed_pairs else ([], [])
            if len(pi) and np.any(self.group[pi] != self.group[pj]):
                self._sensed_merge = t
        nan = float("nan")
        f_err = take(out.f_hat) - self.plant.f(vl) if out is not None else np.zeros((0, 2))
        robots = self.scenario.robots
        force = robots.mass * take(out.u) if force is None else take(force)  # asked of the motors, N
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

        due = (self._samples % self.coverage_every == 0 or last or not self._coverage
               or self._samples in self.checkpoints)
        if merge_start is None and len(shapes) > 1:
            due = due or self._samples % self.merge_every == 0  # keep the before-merge value fresh
        if due:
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
            self._coverage = cov
        self._samples += 1
        n_live = len(pl)
        # np.mean's own reduction and division, without its Python-level checks
        mean = ((lambda x: float(np.add.reduce(x, dtype=np.float64) / n_live)) if n_live
                else (lambda x: float("nan")))
        return {
            "inside_fraction": mean(inside),
            "max_violation": float(np.max(violation)) if len(pl) else float("nan"),
            "min_distance": min_distance,
            "control_effort": mean(np.sum(applied**2, axis=1)) if len(applied) else 0.0,
            "contact_force": float(contact_force),
            "robot_robot_contacts": float(contacts[0]),
            "robot_wall_contacts": float(contacts[1]),
            "wall_penetrations": float(self.wall_penetrations(pl)),
            "pillar_clearance": self.pillar_clearance(pl),
            "mean_speed_error": mean(np.linalg.norm(vl - v_r, axis=1)),
            "consensus_error": float(np.sqrt(mean(np.sum(take(out.e_s) ** 2, axis=1))))
            if out is not None else nan,
            "weight_norm": float(np.sqrt(np.sum(take(out.weight_norm_sq))))
            if out is not None and out.weight_norm_sq is not None else nan,
            "estimation_error": float(np.sqrt(mean(np.sum(f_err**2, axis=1)))) if out is not None else nan,
            "estimation_error_isolated": _rms_norm(f_err[take(out.degree) == 0]) if out is not None else nan,
            "saturated_fraction": mean(np.any(np.abs(force) >= robots.force_limit, axis=1)),
            "live_robots": float(len(pl)),
            **self._coverage,
            "density": density,
            "merge_time": float("nan") if merge_start is None else merge_start,
            "merge_sensed_time": self._sensed_merge,
            "mean_range": mean(take(out.ranges)) if out is not None and out.ranges is not None else nan,
        }
