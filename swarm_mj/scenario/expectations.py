"""Expectations of a scenario: checks such as ``inside_fraction >= 0.95 at t=10``.

Pure python + numpy. Grammar (one check per string)::

    METRIC OP NUMBER [at t=T | after t=T | always | at end]

OP is one of ``>=``, ``>``, ``<=``, ``<``, ``==``. Without a time the check applies ``always``.
``at t=T`` uses the metric sample nearest to T; ``after t=T`` every sample with t >= T.
The coverage metrics (:mod:`swarm_mj.metrics.coverage`) are evaluated at the samples an ``at`` check
names, at the last sample, every 2 s and (before a merge) every 0.5 s, and hold their value in
between (:data:`swarm_mj.metrics.sampler.COVERAGE_PERIOD`).
"""

from __future__ import annotations

import operator
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Literal, cast

import numpy as np
from numpy.typing import NDArray

METRICS: dict[str, str] = {
    "inside_fraction": "fraction of live robots inside the region (5% tolerance)",
    "max_violation": "largest distance of a live robot outside the region, m",
    "min_distance": "smallest distance between two live robot centres, m",
    "control_effort": "mean over live robots of |u_i|^2 as applied (after the force limit), m^2/s^4",
    "contact_force": "total normal contact force, mean over the last control period, N",
    "robot_robot_contacts": "number of robot-robot contacts",
    "robot_wall_contacts": "number of contacts of a robot with a static body (a wall or a pillar)",
    "wall_penetrations": "number of robots whose centre is inside a wall (a point robot passed into it)",
    "pillar_clearance": "smallest gap between a live robot's body and a pillar's surface, m (negative: "
    "they overlap, which the idealised dynamics allows; NaN without pillars)",
    "mean_speed_error": "mean of |v_i - v_r| over live robots, m/s",
    "consensus_error": "RMS over live robots of |e_is| (eq. 15), m/s",
    "weight_norm": "Frobenius norm of the live robots' RBF weights, ||Phi_hat||",
    "estimation_error": "RMS over live robots of |Phi_hat^T phi - f_i|, m/s^2",
    "estimation_error_isolated": "the same over robots with no neighbour (NaN if none), m/s^2",
    "saturated_fraction": "fraction of live robots whose actuator force is at its limit on an axis",
    "live_robots": "number of robots still working (not failed)",
    "mean_sq_radius": "mean over a formation's robots of rho^2, rho their normalised radius in the region's "
    "own axes; the formation farthest from 0.5 (an even fill), -> 1 when robots crowd the rim",
    "rim_share": "share of a formation's robots with rho > 0.9 (0.19 for an even fill); the largest",
    "empty_circle": "diameter of the largest robot-free circle contained in the region, over the hexagonal "
    "spacing sqrt(2A/(sqrt(3)N)) (1.15 for a lattice); the largest over formations",
    "empty_area": "share of a region's area farther than one spacing from every robot (0 for a lattice); "
    "the largest over formations",
    "local_density": "median over live robots of 1 / the area of their Voronoi cell in their own "
    "formation's region, robots/m^2",
    "density_ratio": "in a formation of several groups, median local density of a later group's robots "
    "over the first group's (1 when they spread alike)",
    "merge_density_change": "local_density over its value just before the first merge, minus 1 (NaN before)",
    "density": "live robots inside their regions per m^2 of region (merged regions counted once)",
    "merge_time": "time the first merge event started (from the references), s (NaN before)",
    "merge_sensed_time": "first time a robot sensed a robot of another group, s (NaN before)",
    "mean_range": "mean detection range d_i of the live robots, m",
}

_OPS: dict[str, Callable[[NDArray[np.float64], float], NDArray[np.bool_]]] = {
    ">=": operator.ge,
    ">": operator.gt,
    "<=": operator.le,
    "<": operator.lt,
    "==": operator.eq,
}

_PATTERN = re.compile(
    r"^\s*(?P<metric>[a-z_]+)\s*(?P<op>>=|<=|==|>|<)\s*(?P<value>[-+0-9.eE]+)\s*"
    r"(?:(?P<when>at|after)\s+t\s*=\s*(?P<time>[-+0-9.eE]+)|(?P<always>always)|(?P<end>at\s+end))?\s*$"
)


@dataclass(frozen=True)
class Expectation:
    """A parsed check."""

    text: str
    metric: str
    op: str
    value: float
    mode: Literal["at", "after", "always", "end"]
    time: float | None


@dataclass(frozen=True)
class CheckResult:
    """The outcome of one check: ``observed`` is the worst value over the checked samples.

    ``applicable`` is False for a check that cannot fail in the run's dynamics (a contact count with
    contacts disabled) or whose metric the run's controller does not define (the paper law's
    internals under another law): it is reported as "n/a", with ``note`` saying why, and counts
    neither for nor against the run.
    """

    expectation: Expectation
    passed: bool
    observed: float | None
    observed_time: float | None
    applicable: bool = True
    note: str = ""

    @property
    def verdict(self) -> str:
        """``PASS``, ``FAIL`` or ``n/a``."""
        return "n/a" if not self.applicable else "PASS" if self.passed else "FAIL"


def parse_expectation(text: str) -> Expectation:
    """Parse one check; raises ValueError with a message saying what is allowed."""
    m = _PATTERN.match(text) if isinstance(text, str) else None
    if not m:
        raise ValueError(
            f"{text!r} is not a check; write 'METRIC OP NUMBER [at t=T | after t=T | always | at end]'"
        )
    metric = m["metric"]
    if metric not in METRICS:
        raise ValueError(f"{metric!r} is not a metric; use one of {', '.join(METRICS)}")
    try:
        value = float(m["value"])
        time = float(m["time"]) if m["time"] is not None else None
    except ValueError:
        raise ValueError(f"{text!r}: the number cannot be read") from None
    if m["when"]:
        mode: Literal["at", "after", "always", "end"] = "at" if m["when"] == "at" else "after"
    elif m["end"]:
        mode = "end"
    else:
        mode = "always"
    if time is not None and time < 0:
        raise ValueError(f"{text!r}: t must be >= 0")
    return Expectation(text=text.strip(), metric=metric, op=m["op"], value=value, mode=mode, time=time)


def evaluate(
    exp: Expectation, times: NDArray[np.float64], series: Mapping[str, NDArray[np.float64]]
) -> CheckResult:
    """Evaluate a check on the metric time series (sampled at ``times``)."""
    values = series[exp.metric]
    if len(times) == 0:
        return CheckResult(exp, False, None, None)
    if exp.mode == "at":
        assert exp.time is not None
        k = int(np.argmin(np.abs(times - exp.time)))
        if abs(times[k] - exp.time) > 0.5 * (times[1] - times[0] if len(times) > 1 else 1.0) + 1e-9:
            return CheckResult(exp, False, None, None)  # the run ended before t
        idx = np.array([k])
    elif exp.mode == "after":
        idx = np.flatnonzero(times >= cast(float, exp.time) - 1e-9)  # "after t=T" always has its T
        if len(idx) == 0:
            return CheckResult(exp, False, None, None)
    elif exp.mode == "end":
        idx = np.array([len(times) - 1])
    else:
        idx = np.arange(len(times))
    ok = _OPS[exp.op](values[idx], exp.value)
    if exp.op in (">=", ">"):
        worst = idx[int(np.argmin(values[idx]))]
    elif exp.op in ("<=", "<"):
        worst = idx[int(np.argmax(values[idx]))]
    else:
        bad = idx[~ok]
        worst = bad[0] if len(bad) else idx[0]
    return CheckResult(exp, bool(np.all(ok)), float(values[worst]), float(times[worst]))
