"""The step loop: the controller in MuJoCo's plain step loop, metrics, and the run result.

Each control step reads qpos/qvel, computes u (a pure-numpy function of what the robots sense) and
writes ``data.ctrl``; each physics step writes the plant's unknown forces m (f_i(v) + w_i(t)) into
``data.qfrc_applied`` and calls ``mj_step``. No MuJoCo callbacks are used.
"""

from __future__ import annotations

import time as wallclock
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import mujoco
import numpy as np
from numpy.typing import NDArray

from swarm_mj import controller as ctl
from swarm_mj import regions
from swarm_mj.config import Dynamics, Scenario
from swarm_mj.expectations import METRICS, CheckResult, evaluate, parse_expectation
from swarm_mj.initial import sample_initial_state
from swarm_mj.model import ModelIndex, build_spec, index_model
from swarm_mj.neighbors import neighbor_pairs
from swarm_mj.plant import Plant

FloatArray = NDArray[np.float64]
Status = Literal["completed", "diverged", "interrupted"]
ProgressFn = Callable[[float, float, dict[str, float]], None]

INSIDE_TOLERANCE = 0.05  # fraction of the region's size (issue #2)
_WARNINGS = (
    (mujoco.mjtWarning.mjWARN_BADQACC, "MuJoCo reported a bad acceleration"),
    (mujoco.mjtWarning.mjWARN_CNSTRFULL, "MuJoCo's constraint arena overflowed"),
    (mujoco.mjtWarning.mjWARN_CONTACTFULL, "MuJoCo's contact buffer overflowed"),
)


@dataclass
class RunResult:
    """Everything a run produced, sampled at every control step.

    Attributes:
        scenario: The scenario as run (with the seed and dynamics applied).
        times: Sample times, (T,), s.
        positions: (T, N, 2), m.
        velocities: (T, N, 2), m/s.
        ref_positions: Reference point p_r, (T, 2), m.
        region: Region parameters (a, b, a_in, b_in, angle) of :class:`swarm_mj.regions.Shape`,
            relative to p_r, (T, 5), m and rad.
        active: Robots alive (running and sensed), (T, N).
        metrics: Metric name -> (T,) series (see :data:`swarm_mj.expectations.METRICS`).
        checks: Outcome of each of the scenario's expectations.
        status: ``completed``, ``diverged`` or ``interrupted``.
        message: Why the run stopped early, or "".
        wall_time: Wall-clock seconds of the step loop.
    """

    scenario: Scenario
    times: FloatArray
    positions: FloatArray
    velocities: FloatArray
    ref_positions: FloatArray
    region: FloatArray
    active: NDArray[np.bool_]
    metrics: dict[str, FloatArray]
    checks: list[CheckResult] = field(default_factory=list)
    status: Status = "completed"
    message: str = ""
    wall_time: float = 0.0

    @property
    def passed(self) -> bool:
        """True when the run completed and every expectation held."""
        return self.status == "completed" and all(c.passed for c in self.checks)

    def window_means(self, window: float = 5.0) -> dict[str, list[float]]:
        """Mean of every metric over consecutive windows [0, w), [w, 2w), ... of simulated time."""
        if len(self.times) == 0:
            return {}
        bins = np.floor(self.times / window + 1e-9).astype(np.int64)
        out = {}
        for name, series in self.metrics.items():
            finite = np.isfinite(series)  # NaN marks a sample where the metric is undefined
            counts = np.bincount(bins[finite], minlength=bins[-1] + 1)
            sums = np.bincount(bins[finite], weights=series[finite], minlength=bins[-1] + 1)
            means = np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)
            out[name] = [_json_number(x) for x in means]
        return out

    def summary(self) -> dict[str, Any]:
        """A JSON-ready summary: enough to repeat the run (scenario text, seed, versions)."""
        from swarm_mj import __version__

        sim = self.scenario.simulation
        final = {k: _json_number(v[-1]) for k, v in self.metrics.items()} if len(self.times) else {}
        return {
            "scenario": self.scenario.name,
            "seed": self.scenario.seed,
            "dynamics": sim.dynamics,
            "status": self.status,
            "message": self.message,
            "passed": self.passed,
            "simulated_time": float(self.times[-1]) if len(self.times) else 0.0,
            "wall_time": self.wall_time,
            "checks": [
                {"check": c.expectation.text, "passed": c.passed, "observed": c.observed,
                 "observed_time": c.observed_time}
                for c in self.checks
            ],
            "final_metrics": final,
            "window_means": self.window_means(),
            "versions": {"swarm_mj": __version__, "mujoco": mujoco.__version__, "numpy": np.__version__},
            "scenario_text": self.scenario.source,
        }


def _json_number(x: float) -> float | None:
    """A metric value for JSON: rounded, and None where undefined (JSON has no NaN)."""
    return round(float(x), 6) if np.isfinite(x) else None


def _rms_norm(x: FloatArray) -> float:
    """RMS of the row norms of x (K, 2); NaN when K = 0 (a mean over no robot)."""
    return float(np.sqrt(np.mean(np.sum(x**2, axis=1)))) if len(x) else float("nan")


class Simulation:
    """One run of a scenario in MuJoCo, stepped by :meth:`run`.

    Args:
        scenario: The scenario.
        dynamics: ``contact`` or ``ideal``; overrides ``simulation.dynamics``.
        seed: Overrides the scenario's seed.
        duration: Overrides ``simulation.duration``, s.
    """

    def __init__(
        self,
        scenario: Scenario,
        dynamics: Dynamics | None = None,
        seed: int | None = None,
        duration: float | None = None,
    ) -> None:
        sim = scenario.simulation
        sim = replace(sim, dynamics=dynamics or sim.dynamics, duration=duration or sim.duration)
        scenario = replace(scenario, seed=scenario.seed if seed is None else seed, simulation=sim)
        self.scenario = scenario
        self.model = build_spec(scenario).compile()
        if sim.dynamics == "ideal":
            self.model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
        self.data = mujoco.MjData(self.model)
        n = scenario.robots.count
        self.index: ModelIndex = index_model(self.model, n, len(scenario.walls))
        start = sample_initial_state(scenario)
        self.data.qpos[self.index.qpos] = start.positions
        self.data.qvel[self.index.dof] = start.velocities
        mujoco.mj_forward(self.model, self.data)

        pl = scenario.plant
        self.plant = Plant(pl.dynamics.model, pl.dynamics.params, pl.disturbance.model,
                           pl.disturbance.params, start.tau)
        self.params = scenario.controller
        self.centres = ctl.rbf_centres(self.params)
        self.state = ctl.initial_state(self.params, n)
        self.schedule = scenario.schedule()
        self.active = np.ones(n, dtype=bool)
        self.control_every = int(round(sim.control_period / sim.timestep))
        walls = scenario.walls
        self._wall_lo = np.array([[w.center[0] - w.size[0] / 2, w.center[1] - w.size[1] / 2] for w in walls])
        self._wall_hi = np.array([[w.center[0] + w.size[0] / 2, w.center[1] + w.size[1] / 2] for w in walls])

    # --- what the robots know ------------------------------------------------------------------

    def reference(self, t: float) -> tuple[FloatArray, FloatArray]:
        """p_r(t) and v_r(t) of eq. (4) for a constant a_r."""
        ref = self.scenario.reference
        p0, v0, a = (np.asarray(x, dtype=np.float64) for x in (ref.position, ref.velocity, ref.acceleration))
        return p0 + v0 * t + 0.5 * a * t * t, v0 + a * t

    def positions(self) -> FloatArray:
        return self.data.qpos[self.index.qpos]  # (N, 2)

    def velocities(self) -> FloatArray:
        return self.data.qvel[self.index.dof]  # (N, 2)

    # --- metrics -------------------------------------------------------------------------------

    def _wall_overlaps(self, p: FloatArray) -> int:
        if len(self._wall_lo) == 0:
            return 0
        nearest = np.clip(p[:, None, :], self._wall_lo[None], self._wall_hi[None])  # (N, W, 2)
        gap = np.linalg.norm(p[:, None, :] - nearest, axis=2)
        return int(np.count_nonzero(np.any(gap < self.scenario.robots.radius, axis=1)))

    def _contacts(self) -> tuple[int, int]:
        ncon = self.data.ncon
        if ncon == 0:
            return 0, 0
        owner = self.index.geom_robot[self.data.contact.geom[:ncon]]  # (ncon, 2)
        robot_robot = int(np.count_nonzero(np.all(owner >= 0, axis=1)))
        return robot_robot, ncon - robot_robot

    def _sample(self, t: float, out: ctl.ControlOutput, shape: regions.Shape, p_r: FloatArray,
                v_r: FloatArray, p: FloatArray, v: FloatArray, contacts: tuple[int, int]) -> dict[str, float]:
        live = self.active
        pl, vl = p[live], v[live]
        rel = pl - p_r[None, :]
        radius = self.scenario.robots.radius
        metric_range = max(self.params.detection_range, 4.0 * radius)
        i, j = neighbor_pairs(pl, metric_range)
        min_distance = float(np.min(np.linalg.norm(pl[i] - pl[j], axis=1))) if len(i) else metric_range
        f_err = out.f_hat[live] - self.plant.f(vl)
        robots = self.scenario.robots
        force = robots.mass * out.u[live]  # what the motors are asked for, N
        return {
            "inside_fraction": float(np.mean(regions.inside(shape, rel, INSIDE_TOLERANCE))),
            "max_violation": float(np.max(regions.violation(shape, rel))),
            "min_distance": min_distance,
            "robot_robot_contacts": float(contacts[0]),
            "robot_wall_contacts": float(contacts[1]),
            "wall_penetrations": float(self._wall_overlaps(pl)),
            "mean_speed_error": float(np.mean(np.linalg.norm(vl - v_r[None, :], axis=1))),
            "consensus_error": float(np.sqrt(np.mean(np.sum(out.e_s[live] ** 2, axis=1)))),
            "weight_norm": float(np.linalg.norm(self.state.weights)),
            "estimation_error": float(np.sqrt(np.mean(np.sum(f_err**2, axis=1)))),
            "estimation_error_isolated": _rms_norm(f_err[out.degree[live] == 0]),
            "saturated_fraction": float(np.mean(np.any(np.abs(force) >= robots.force_limit, axis=1))),
        }

    def _divergence(self, t: float, p: FloatArray, v: FloatArray) -> str:
        limit = self.scenario.simulation.speed_limit
        speed = np.linalg.norm(v, axis=1)
        bad = np.flatnonzero(~np.isfinite(speed) | ~np.all(np.isfinite(p), axis=1) | (speed > limit))
        for warning, text in _WARNINGS:
            stat = self.data.warning[int(warning)]
            if stat.number > 0:
                where = ""
                if warning == mujoco.mjtWarning.mjWARN_BADQACC:
                    robot = np.flatnonzero(np.any(self.index.dof == stat.lastinfo, axis=1))
                    where = f" at robot {robot[0]}" if len(robot) else ""
                return (f"diverged at t={t:.3f} s: {text}{where} (MuJoCo then resets the state; the "
                        "recording stops at the last good sample); likely cause: the unknown dynamics "
                        "f_i outgrew the control authority")
        if len(bad) == 0:
            return ""
        robots = ", ".join(str(k) for k in bad[:5]) + (" ..." if len(bad) > 5 else "")
        fastest = float(np.nanmax(np.where(np.isfinite(speed[bad]), speed[bad], np.inf)))
        return (f"diverged at t={t:.3f} s: robot(s) {robots} reached {fastest:.3g} m/s "
                f"(simulation.speed_limit {limit:g}); likely cause: the unknown dynamics f_i outgrew "
                "the control authority (raise robots.force_limit or the network's gain)")

    # --- the loop ------------------------------------------------------------------------------

    def run(self, progress: ProgressFn | None = None, progress_every: float = 2.0) -> RunResult:
        """Step to the end (or until divergence / Ctrl-C) and return the result."""
        sc = self.scenario
        m, d, idx = self.model, self.data, self.index
        dt = sc.simulation.timestep
        n_steps = int(round(sc.simulation.duration / dt))
        mass = sc.robots.mass
        control_dt = sc.simulation.control_period
        times: list[float] = []
        pos: list[FloatArray] = []
        vel: list[FloatArray] = []
        refs: list[FloatArray] = []
        shapes: list[tuple[float, float, float, float, float]] = []
        alive: list[NDArray[np.bool_]] = []
        series: dict[str, list[float]] = {k: [] for k in METRICS}
        status: Status = "completed"
        message = ""
        contacts = [0, 0]
        started = wallclock.perf_counter()
        last_report = started
        # MuJoCo prints warnings to stderr by default; the run reports them in its own message.
        previous_handler = mujoco.get_mju_user_warning()
        mujoco.set_mju_user_warning(lambda text: None)
        try:
            for k in range(n_steps + 1):
                t = k * dt
                if k % self.control_every == 0:
                    p, v = self.positions().copy(), self.velocities().copy()
                    message = self._divergence(t, p, v)
                    if message:
                        status = "diverged"
                        break
                    p_r, v_r = self.reference(t)
                    shape = self.schedule.shape_at(t)
                    obs = ctl.Observation(p, v, p_r, v_r, shape, self.active)
                    out, new_state = ctl.step(self.params, self.centres, self.state, obs, control_dt)
                    sample = self._sample(t, out, shape, p_r, v_r, p, v, (contacts[0], contacts[1]))
                    self.state = new_state
                    d.ctrl[idx.ctrl] = mass * out.u
                    times.append(t)
                    pos.append(p)
                    vel.append(v)
                    refs.append(p_r)
                    shapes.append((shape.a, shape.b, shape.a_in, shape.b_in, shape.angle))
                    alive.append(self.active.copy())
                    for key, value in sample.items():
                        series[key].append(value)
                    contacts = [0, 0]
                    now = wallclock.perf_counter()
                    if progress is not None and now - last_report >= progress_every:
                        progress(t, sc.simulation.duration, sample)
                        last_report = now
                if k == n_steps:
                    break
                v_now = d.qvel[idx.dof]
                d.qfrc_applied[idx.dof] = mass * self.plant.accel(t, v_now)
                mujoco.mj_step(m, d)
                if d.ncon:
                    rr, rw = self._contacts()
                    contacts[0] = max(contacts[0], rr)
                    contacts[1] = max(contacts[1], rw)
        except KeyboardInterrupt:
            status = "interrupted"
            message = f"interrupted at t={times[-1] if times else 0.0:.3f} s"
        finally:
            mujoco.set_mju_user_warning(previous_handler)
        wall = wallclock.perf_counter() - started
        n = sc.robots.count
        result = RunResult(
            scenario=sc,
            times=np.asarray(times),
            positions=np.asarray(pos).reshape(-1, n, 2),
            velocities=np.asarray(vel).reshape(-1, n, 2),
            ref_positions=np.asarray(refs).reshape(-1, 2),
            region=np.asarray(shapes).reshape(-1, 5),
            active=np.asarray(alive).reshape(-1, n),
            metrics={k: np.asarray(v) for k, v in series.items()},
            status=status,
            message=message,
            wall_time=wall,
        )
        result.checks = [evaluate(parse_expectation(e), result.times, result.metrics) for e in sc.expect]
        return result


def run_scenario(
    scenario: Scenario,
    dynamics: Dynamics | None = None,
    seed: int | None = None,
    duration: float | None = None,
    progress: ProgressFn | None = None,
) -> RunResult:
    """Build the model, run the scenario and evaluate its expectations."""
    return Simulation(scenario, dynamics=dynamics, seed=seed, duration=duration).run(progress)
