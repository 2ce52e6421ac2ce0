"""Scenario events at run time: robot failures and the merging of groups' regions.

Pure numpy; imports neither mujoco nor rerun. :class:`Formations` owns every group's reference
point and region over time. A merge replaces the references and regions of its groups by one
circle with one reference:

- **Trigger.** ``touch``: at the first control step where two of the groups' regions touch. The
  test uses each region's bounding circle (radius max(a, b) about its reference point), which is
  exact for circles (a compound region's: the circle about its reference point that holds its
  box). Since regions follow their references, the merge time does not depend on where
  the robots are (nor on the seed). ``time``: at a given time.
- **Merged circle.** Radius R_M (0 in the file: the circle of the groups' total area). Its centre
  starts at the area-weighted mean c of the groups' reference points at the merge time t_m, the
  swarm's centre of mass when each region is evenly filled, so no robot is asked to travel further
  than needed on average. It moves as p_M(t) = c + v_M (t - t_m).
- **Smoothing.** Over ``blend`` seconds, with s = smoothstep((t - t_m) / blend) (C1, zero slope at
  both ends), group g's reference is p_g' = (1 - s) p_g + s p_M, its reference velocity the exact
  derivative v_g' = (1 - s) v_g + s v_M + (ds/dt) (p_M - p_g), and its region the parameter
  interpolation of its own shape towards the merged circle (``Shape.lerp``; a compound region
  blends its signed distance, :func:`swarm_mj.geometry.regions.lerp`). Objective functions
  and their gradients therefore stay continuous.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from swarm_mj.geometry import regions
from swarm_mj.scenario.schema import FailEvent, MergeEvent, Scenario
from swarm_mj.types import FloatArray, IntArray


def smoothstep_rate(x: float) -> float:
    """d smoothstep(x) / dx: 6 x (1 - x) on [0, 1], else 0."""
    return 6.0 * x * (1.0 - x) if 0.0 < x < 1.0 else 0.0


def choose_failures(event: FailEvent, index: int, seed: int, alive: NDArray[np.bool_],
                    group: IntArray, group_names: tuple[str, ...]) -> IntArray:
    """Robots that fail in ``event`` (the ``index``-th event of the scenario), (K,).

    A fraction is drawn among the working robots (of ``event.group`` if given) with a generator
    seeded by (seed, index), so the choice depends only on the seed and not on the run.
    """
    if event.robots:
        chosen = np.asarray(event.robots, dtype=np.int64)
        return chosen[alive[chosen]]
    candidates = alive.copy()
    if event.group:
        candidates &= group == group_names.index(event.group)
    pool = np.flatnonzero(candidates)
    k = int(round(event.fraction * len(pool)))
    rng = np.random.default_rng([seed, 1000 + index])
    return np.sort(rng.choice(pool, size=k, replace=False)).astype(np.int64)


@dataclass
class _Merge:
    event: MergeEvent
    members: tuple[int, ...]
    start: float | None = None
    centre: FloatArray | None = None
    shape: regions.Shape | None = None


class Formations:
    """References and regions of every group over time, with merges.

    Call :meth:`update` once per control step (in increasing time) before reading
    :meth:`references` and :meth:`shapes`.
    """

    def __init__(self, scenario: Scenario) -> None:
        self.groups = scenario.group_list()
        self.names = tuple(g.name for g in self.groups)
        self._schedules = [g.schedule() for g in self.groups]
        # each group's p_r(0), v_r(0) and a_r as (x, y) floats, once (read every control step)
        self._motion = [tuple((float(x[0]), float(x[1])) for x in
                              (g.reference.position, g.reference.velocity, g.reference.acceleration))
                        for g in self.groups]
        self._merges = [
            _Merge(ev.merge, tuple(self.names.index(n) for n in ev.merge.groups))
            for ev in scenario.events if ev.merge is not None
        ]

    def own_reference(self, g: int, t: float) -> tuple[FloatArray, FloatArray]:
        """Group g's own p_r(t), v_r(t) of eq. (4), (2,) each."""
        p, v = self._own_xy(g, t)
        return np.array(p), np.array(v)

    def _own_xy(self, g: int, t: float) -> tuple[tuple[float, float], tuple[float, float]]:
        """Eq. (4) per component in Python floats (a quarter of the time of 2-vector numpy)."""
        (px, py), (vx, vy), (ax, ay) = self._motion[g]
        return (px + vx * t + 0.5 * ax * t * t, py + vy * t + 0.5 * ay * t * t), (vx + ax * t, vy + ay * t)

    @property
    def merge_start(self) -> float | None:
        """Time the first merge started, s (None before)."""
        starts = [m.start for m in self._merges if m.start is not None]
        return min(starts) if starts else None

    def update(self, t: float) -> None:
        """Start the merges whose trigger holds at time t."""
        for m in self._merges:
            if m.start is not None:
                continue
            if m.event.trigger == "time":
                due = t >= m.event.time - 1e-9
            else:
                due = self._touching(m.members, t)
            if due:
                self._start(m, t)

    def _touching(self, members: tuple[int, ...], t: float) -> bool:
        for a in members:
            for b in members:
                if a < b:
                    pa, _ = self.own_reference(a, t)
                    pb, _ = self.own_reference(b, t)
                    sa, sb = self._schedules[a].shape_at(t), self._schedules[b].shape_at(t)
                    if np.linalg.norm(pa - pb) <= regions.reach(sa) + regions.reach(sb):
                        return True
        return False

    def _start(self, m: _Merge, t: float) -> None:
        areas = np.array([self._schedules[g].shape_at(t).area for g in m.members])
        centres = np.array([self.own_reference(g, t)[0] for g in m.members])
        m.start = t
        m.centre = areas @ centres / areas.sum()
        radius = m.event.radius or math.sqrt(areas.sum() / math.pi)
        m.shape = regions.circle(radius)

    def _merge_of(self, g: int) -> _Merge | None:
        for m in self._merges:
            if g in m.members and m.start is not None:
                return m
        return None

    def blend_fraction(self, g: int, t: float) -> tuple[float, float]:
        """(s, ds/dt) of group g's transition into its merged region; (0, 0) when not merging."""
        m = self._merge_of(g)
        if m is None or m.start is None:
            return 0.0, 0.0
        if m.event.blend <= 0.0:
            return 1.0, 0.0
        x = (t - m.start) / m.event.blend
        return regions.smoothstep(x), smoothstep_rate(x) / m.event.blend

    def merged_reference(self, m: _Merge, t: float) -> tuple[FloatArray, FloatArray]:
        assert m.start is not None and m.centre is not None
        v = np.asarray(m.event.velocity, dtype=np.float64)
        return m.centre + v * (t - m.start), v

    def reference(self, g: int, t: float) -> tuple[FloatArray, FloatArray]:
        """Group g's reference point and velocity at time t, (2,) each."""
        p, v = self.own_reference(g, t)
        m = self._merge_of(g)
        if m is None:
            return p, v
        s, rate = self.blend_fraction(g, t)
        pm, vm = self.merged_reference(m, t)
        return (1 - s) * p + s * pm, (1 - s) * v + s * vm + rate * (pm - p)

    def shape(self, g: int, t: float) -> regions.Region:
        own = self._schedules[g].shape_at(t)
        m = self._merge_of(g)
        if m is None:
            return own
        assert m.shape is not None
        s, _ = self.blend_fraction(g, t)
        return regions.lerp(own, m.shape, s) if s < 1.0 else m.shape

    def references(self, t: float) -> tuple[FloatArray, FloatArray]:
        """All groups' reference points and velocities, (G, 2) each."""
        if all(m.start is None for m in self._merges):  # no group merging: each its own eq. (4)
            pv = [self._own_xy(g, t) for g in range(len(self.groups))]
            return np.array([p for p, _ in pv]), np.array([v for _, v in pv])
        refs = [self.reference(g, t) for g in range(len(self.groups))]  # arrays, not pv's float pairs
        return np.array([p for p, _ in refs]), np.array([v for _, v in refs])

    def shapes(self, t: float) -> tuple[regions.Region, ...]:
        return tuple(self.shape(g, t) for g in range(len(self.groups)))

    def formation_of_group(self) -> tuple[int, ...]:
        """A label per group: groups of one started merge share the label of their first group."""
        label = list(range(len(self.groups)))
        for m in self._merges:
            if m.start is not None:
                for g in m.members:
                    label[g] = m.members[0]
        return tuple(label)
