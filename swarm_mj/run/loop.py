"""The step loop: the controller in MuJoCo's plain step loop, metrics, and the run result.

Each control step reads qpos/qvel, asks the controller (:mod:`swarm_mj.law.api`; by default the
paper's law, compiled) for forces from what the robots sense and writes them into ``data.ctrl``;
each physics step writes the plant's unknown forces m (f_i(v) + w_i(t)) into
``data.qfrc_applied``, calls ``mj_step``, checks every speed and tallies the contacts. The
per-physics-step work runs in compiled kernels (:mod:`swarm_mj.plant.kernels`) on MuJoCo's arrays,
in place; :mod:`swarm_mj.plant.forces` is their readable reference. No MuJoCo callbacks are used.
"""

from __future__ import annotations

import mmap
import time as wallclock
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

import mujoco
import numpy as np
from numpy.typing import NDArray

from swarm_mj.geometry import regions
from swarm_mj.law import api, paper_controller, registry
from swarm_mj.metrics.sampler import CONTACT_METRICS, MetricSampler
from swarm_mj.plant.forces import Plant
from swarm_mj.plant.kernels import PlantKernel, speeds_within, tally_contacts, warm_up
from swarm_mj.scenario.expectations import METRICS, CheckResult, Expectation, evaluate, parse_expectation
from swarm_mj.scenario.load import check_run
from swarm_mj.scenario.schema import FailEvent, Scenario
from swarm_mj.types import Dynamics, FloatArray, IntArray, RunStatus, StepName
from swarm_mj.world.events import Formations, choose_failures
from swarm_mj.world.initial import sample_initial_state
from swarm_mj.world.model import ModelIndex, compiled_model, index_model

ProgressFn = Callable[[float, float, dict[str, float]], None]

_WARNINGS = (
    (mujoco.mjtWarning.mjWARN_BADQACC, "MuJoCo reported a bad acceleration"),
    (mujoco.mjtWarning.mjWARN_CNSTRFULL, "MuJoCo's constraint arena overflowed"),
    (mujoco.mjtWarning.mjWARN_CONTACTFULL, "MuJoCo's contact buffer overflowed"),
)


@dataclass
class RunResult:
    """Everything a run produced, sampled at every control step (or every ``simulation.sample_period``).

    Attributes:
        scenario: The scenario as run (with the seed and dynamics applied).
        times: Sample times, (T,), s: every kept sample and the last control step.
        positions: (T, N, 2), m.
        velocities: (T, N, 2), m/s.
        ref_positions: Reference point p_r, (T, 2), m.
        region: Region parameters (a, b, a_in, b_in, angle) of :class:`swarm_mj.geometry.regions.Shape`,
            relative to p_r, (T, 5), m and rad.
        active: Robots alive (running and sensed), (T, N).
        group: Group index of each robot, (N,) (see ``scenario.group_list()`` for names, colours).
        group_regions: Each group's region (a, b, a_in, b_in, angle), (T, G, 5); ``region`` is group 0's.
        group_refs: Each group's reference point, (T, G, 2), m; ``ref_positions`` is group 0's.
        group_shapes: Each group's region at each sample, T tuples of G regions, when any region of
            the run is compound (None otherwise); ``region`` and ``group_regions`` then hold, for
            a compound region, its bounding circle (r, r, 0, 0, 0), r = :func:`regions.reach`.
        inert: Robots that failed inert (passive bodies), (T, N).
        ranges: Detection range d_i of each live robot, (T, N), m (0 when not live).
        metrics: Metric name -> (T,) series (see :data:`swarm_mj.scenario.expectations.METRICS`).
        checks: Outcome of each of the scenario's expectations.
        status: ``completed``, ``diverged`` or ``interrupted``.
        message: Why the run stopped early, or "".
        wall_time: Wall-clock seconds of the step loop.
        cpu_time: CPU seconds of this process during the step loop (all its threads): on a shared
            machine the steadier measure of what the loop costs.
        timings: Wall-clock seconds spent in each part of the loop: ``control`` (sensing, events and
            the control law), ``metrics``, ``plant`` (the unknown forces) and ``physics`` (mj_step).
    """

    scenario: Scenario
    times: FloatArray
    positions: FloatArray
    velocities: FloatArray
    ref_positions: FloatArray
    region: FloatArray
    active: NDArray[np.bool_]
    metrics: dict[str, FloatArray]
    group: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    group_regions: FloatArray = field(default_factory=lambda: np.zeros((0, 1, 5)))
    group_refs: FloatArray = field(default_factory=lambda: np.zeros((0, 1, 2)))
    group_shapes: tuple[tuple[regions.Region, ...], ...] | None = None
    inert: NDArray[np.bool_] = field(default_factory=lambda: np.zeros((0, 0), dtype=bool))
    ranges: FloatArray = field(default_factory=lambda: np.zeros((0, 0)))
    checks: list[CheckResult] = field(default_factory=list)
    status: RunStatus = "completed"
    message: str = ""
    wall_time: float = 0.0
    cpu_time: float = 0.0
    timings: dict[str, float] = field(default_factory=dict)

    def __repr__(self) -> str:
        """One short line (the arrays would print as tens of thousands of characters)."""
        sc = self.scenario
        end = f"{float(self.times[-1]):.2f}" if len(self.times) else "-"
        held = sum(c.passed for c in self.checks)
        return (f"RunResult(scenario={sc.name!r}, seed={sc.seed}, dynamics={sc.simulation.dynamics!r}, "
                f"status={self.status!r}, passed={self.passed}, robots={self.positions.shape[1]}, "
                f"samples={len(self.times)}, t_end={end} s, checks={held}/{len(self.checks)} held, "
                f"metrics={len(self.metrics)})")

    @property
    def passed(self) -> bool:
        """True when the run completed and every expectation held."""
        return self.status == "completed" and all(c.passed for c in self.checks if c.applicable)

    def window_means(self, window: float = 5.0) -> dict[str, list[float | None]]:
        """Mean of every metric over consecutive windows [0, w), [w, 2w), ... of simulated time
        (None for a window without a defined value)."""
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
        from swarm_mj._version import __version__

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
            "cpu_time": round(self.cpu_time, 6),
            "timings": {part: round(seconds, 6) for part, seconds in self.timings.items()},
            "checks": [
                {"check": c.expectation.text, "passed": c.passed if c.applicable else "n/a",
                 "observed": c.observed,
                 "observed_time": c.observed_time}
                for c in self.checks
            ],
            "final_metrics": final,
            "window_means": self.window_means(),
            "versions": {"swarm_mj": __version__, "mujoco": mujoco.__version__, "numpy": np.__version__},
            "scenario_text": self.scenario.source,
        }


def _sample_buffer(shape: tuple[int, ...], dtype: type) -> NDArray[Any]:
    """An uninitialised array for the kept samples, in memory that refuses transparent huge pages.

    numpy asks the kernel for huge pages for arrays of 4 MiB or more; where the kernel then
    compacts memory to find one at the first write (Linux's default ``defrag = madvise``), writing
    a row of positions cost 0.9 ms at 10,000 robots against 0.3 ms with ordinary pages (the samples
    are written once, in order, and rarely read: huge pages gain them nothing). An anonymous map
    with ``MADV_NOHUGEPAGE`` where the platform has it, else ``np.empty``.
    """
    count = int(np.prod(shape))
    advice = getattr(mmap, "MADV_NOHUGEPAGE", None)
    if advice is None or count == 0:
        return np.empty(shape, dtype=dtype)
    pages = mmap.mmap(-1, count * np.dtype(dtype).itemsize)  # zero-filled, touched only when written
    pages.madvise(advice)
    return np.frombuffer(pages, dtype=dtype, count=count).reshape(shape)


class _SampleStore:
    """The kept samples' per-robot arrays, written in place as the run goes.

    Allocated for the most samples the run can keep (:func:`_sample_buffer`: a page is only
    touched when a sample is written to it, so a run that stops early costs what it kept); the
    result's arrays are the first ``count`` rows. Appending per-sample arrays to lists and stacking
    them at the end cost a second copy of every sample and, at 10,000 robots, 1.6 ms of CPU a
    sample at the run's end (0.25 s for 151 samples).
    """

    def __init__(self, capacity: int, n: int) -> None:
        self.positions = _sample_buffer((capacity, n, 2), np.float64)  # m
        self.velocities = _sample_buffer((capacity, n, 2), np.float64)  # m/s
        self.ranges = _sample_buffer((capacity, n), np.float64)  # m, the law's detection ranges (0 without)
        self.active = _sample_buffer((capacity, n), np.bool_)
        self.inert = _sample_buffer((capacity, n), np.bool_)
        self.count = 0

    def kept(self) -> tuple[FloatArray, FloatArray, FloatArray, NDArray[np.bool_], NDArray[np.bool_]]:
        k = self.count
        return (self.positions[:k], self.velocities[:k], self.ranges[:k], self.active[:k],
                self.inert[:k])


def _frozen(a: NDArray[Any]) -> NDArray[Any]:
    """A read-only view of ``a`` (no copy)."""
    view = a.view()
    view.flags.writeable = False
    return view


def _json_number(x: float) -> float | None:
    """A metric value for JSON: rounded, and None where undefined (JSON has no NaN)."""
    return round(float(x), 6) if np.isfinite(x) else None


class Simulation:
    """One run of a scenario in MuJoCo, stepped by :meth:`run`.

    Args:
        scenario: The scenario.
        dynamics: ``contact`` or ``ideal``; overrides ``simulation.dynamics``.
        seed: Overrides the scenario's seed.
        duration: Overrides ``simulation.duration``, s.
        step: The paper law's control step: ``"compiled"`` (:func:`swarm_mj.law.paper_compiled.step`, numba),
            ``"numpy"`` (:func:`swarm_mj.law.paper.step`, the readable reference) or ``"deferred"``
            (:func:`swarm_mj.law.paper_compiled.step_deferred`: the weight update beside the next physics
            steps, bit-identical to ``"compiled"``); the same law. It applies to a
            :class:`~swarm_mj.law.paper_controller.PaperController` built without a step function of its own.
        controller: The control law (:mod:`swarm_mj.law.api`): a controller object, a class or
            zero-argument factory, or a spec (``paper``, ``cheah2009``, ``package.module:Class``);
            None is the paper's law with the scenario's ``controller`` parameters.
    """

    def __init__(
        self,
        scenario: Scenario,
        dynamics: Dynamics | None = None,
        seed: int | None = None,
        duration: float | None = None,
        step: StepName = "compiled",
        controller: registry.ControllerLike | None = None,
    ) -> None:
        check_run(scenario, seed, duration, dynamics)  # overrides get the file's checks and limits
        sim = scenario.simulation
        sim = replace(sim, dynamics=dynamics or sim.dynamics, duration=duration or sim.duration)
        scenario = replace(scenario, seed=scenario.seed if seed is None else seed, simulation=sim)
        self.scenario = scenario
        self.model = compiled_model(scenario)
        if sim.dynamics == "ideal":
            self.model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
        self.data = mujoco.MjData(self.model)
        self._warning_counts = self.data.warning.number  # (mjNWARNING,), a view that MuJoCo updates
        self._fatal_warnings = tuple(int(w) for w, _ in _WARNINGS)
        n = scenario.robots.count
        self.index: ModelIndex = index_model(self.model, n, len(scenario.walls))
        start = sample_initial_state(scenario)
        self.data.qpos[self.index.qpos] = start.positions
        self.data.qvel[self.index.dof] = start.velocities
        mujoco.mj_forward(self.model, self.data)

        pl = scenario.plant
        self.plant = Plant(pl.dynamics.model, pl.dynamics.params, pl.disturbance.model,
                           pl.disturbance.params, start.tau)
        self.plant_kernel = PlantKernel(self.plant, scenario.robots.mass)
        warm_up()
        self.params = scenario.controller
        self.controller = registry.make_controller(
            paper_controller.PaperController if controller is None else controller)
        if isinstance(self.controller, paper_controller.PaperController) and self.controller.step_fn is None:
            self.controller.step_fn = paper_controller.control_step(step)
        if hasattr(self.controller, "configure"):  # the paper law takes the scenario's parameters
            self.controller.configure(self.params)
        self.controller_name = api.controller_name(self.controller)
        self.controller.reset(n, api.RobotInfo(scenario.robots.mass, scenario.robots.radius,
                                               scenario.robots.force_limit,
                                               tuple(map(tuple, self.plant.declared_bound().tolist()))),
                              sim.control_period)
        self.sensing_range = float(getattr(self.controller, "sensing_range", api.DEFAULT_SENSING_RANGE))
        self._internals = getattr(self.controller, "internals", None)
        self.formations = Formations(scenario)
        self.group = np.asarray(scenario.group_of_robot(), dtype=np.int64)  # (N,)
        self.active = np.ones(n, dtype=bool)
        # (K, 3): centre x, y and radius of each pillar, m; None without pillars (the step is then
        # exactly what it was before pillars existed)
        pillars = scenario.pillars()
        self.pillars = np.array(pillars, dtype=np.float64).reshape(-1, 3) if pillars else None
        self.inert = np.zeros(n, dtype=bool)
        self.damping = np.zeros(n)  # 1/s, on inert bodies
        self._failures: list[tuple[int, FailEvent]] = [
            (k, ev.fail) for k, ev in enumerate(scenario.events) if ev.fail is not None
        ]
        self.metrics = MetricSampler(scenario, self.params, self.plant, self.group)
        self.control_every = int(round(sim.control_period / sim.timestep))
        # Called with (model, data) just before every mj_step; the bench times the bare floor there.
        self.step_probe: Callable[[mujoco.MjModel, mujoco.MjData], None] | None = None

    # --- what the robots know ------------------------------------------------------------------

    def reference(self, t: float) -> tuple[FloatArray, FloatArray]:
        """p_r(t) and v_r(t) of eq. (4) of the first group (of all robots without groups)."""
        return self.formations.reference(0, t)

    # --- events --------------------------------------------------------------------------------

    def _fail_due(self, t: float) -> None:
        """Apply the failures due at time t (their robots stop being controlled and sensed)."""
        if not self._failures:
            return
        due = [(k, ev) for k, ev in self._failures if t >= ev.time - 1e-9]
        if not due:
            return
        self._failures = [(k, ev) for k, ev in self._failures if t < ev.time - 1e-9]
        names = self.formations.names
        for k, ev in due:
            chosen = choose_failures(ev, k, self.scenario.seed, self.active, self.group, names)
            self.active[chosen] = False
            if ev.mode == "inert":
                self.inert[chosen] = True
                self.damping[chosen] = ev.damping
            else:  # gone from the world: no contacts, at rest, no forces
                geoms = self.index.robot_geom[chosen]
                self.model.geom_contype[geoms] = 0
                self.model.geom_conaffinity[geoms] = 0
                self.data.qvel[self.index.dof[chosen].ravel()] = 0.0
            self.data.ctrl[self.index.ctrl[chosen].ravel()] = 0.0

    def positions(self, out: FloatArray | None = None) -> FloatArray:
        """A copy of every robot's position, (N, 2), m; into ``out`` when given."""
        return np.take(self.data.qpos, self.index.qpos, out=out)

    def velocities(self, out: FloatArray | None = None) -> FloatArray:
        """A copy of every robot's velocity, (N, 2), m/s; into ``out`` when given."""
        return np.take(self.data.qvel, self.index.dof, out=out)

    # --- metrics -------------------------------------------------------------------------------

    def _normal_force(self) -> float:
        """Total normal force of the current contacts, N (frictionless condim-1 rows: one each): the
        readable reference of :func:`swarm_mj.plant.kernels.tally_contacts`."""
        ncon = self.data.ncon
        rows = self.data.contact.efc_address[:ncon]
        return float(np.sum(self.data.efc_force[rows[rows >= 0]]))

    def _contacts(self) -> tuple[int, int]:
        """Robot-robot contacts and the others: a robot against a static body (a wall or a pillar,
        whose geoms map to no robot)."""
        ncon = self.data.ncon
        if ncon == 0:
            return 0, 0
        owner = self.index.geom_robot[self.data.contact.geom[:ncon]]  # (ncon, 2)
        robot_robot = int(np.count_nonzero(np.all(owner >= 0, axis=1)))
        return robot_robot, ncon - robot_robot

    def _warned(self) -> bool:
        """Whether MuJoCo raised one of the warnings that end a run (:data:`_WARNINGS`)."""
        counts = self._warning_counts
        for w in self._fatal_warnings:  # three scalar reads: a quarter of a fancy index and any()
            if counts[w]:
                return True
        return False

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
                f"(simulation.speed_limit {limit:g}){self._margin(t, v, bad)}; likely cause: the "
                "unknown dynamics f_i outgrew the control authority (raise robots.force_limit or the "
                "network's gain)")

    def _margin(self, t: float, v: FloatArray, bad: IntArray) -> str:
        """The actuator margin of the fastest finite robot among ``bad``: its force limit per axis
        less the plant's push on it (m |f_i(v) + w_i(t)| on its larger axis), N."""
        finite = bad[np.all(np.isfinite(v[bad]), axis=1)]
        if not len(finite):
            return ""
        k = int(finite[np.argmax(np.linalg.norm(v[finite], axis=1))])
        mass, limit = self.scenario.robots.mass, self.scenario.robots.force_limit
        push = mass * float(np.max(np.abs(self.plant.f(v[k : k + 1])[0] + self.plant.w(t)[k])))
        return (f"; robot {k} at {np.linalg.norm(v[k]):.3g} m/s: the plant pushes it with {push:.3g} N "
                f"against {limit:g} N per axis (actuator margin {limit - push:.3g} N)")

    def _check(self, exp: Expectation, result: RunResult) -> CheckResult:
        """Evaluate one expectation; a contact metric in the ideal dynamics, or a metric of the law's
        internals that the controller does not provide, is not applicable."""
        checked = evaluate(exp, result.times, result.metrics)
        if exp.metric in CONTACT_METRICS and self.scenario.simulation.dynamics == "ideal":
            return replace(checked, passed=False, applicable=False,
                           note=f"cannot fail in the {self.scenario.simulation.dynamics} dynamics")
        if exp.metric in api.LAW_METRICS and self._internals is None:
            return replace(checked, passed=False, applicable=False, observed=None, observed_time=None,
                           note=f"the controller {self.controller_name} does not provide it")
        return checked

    # --- the loop ------------------------------------------------------------------------------

    def run(self, progress: ProgressFn | None = None, progress_every: float = 2.0) -> RunResult:
        """Step to the end (or until divergence / Ctrl-C) and return the result."""
        sc = self.scenario
        m, d, idx = self.model, self.data, self.index
        dt = sc.simulation.timestep
        n_steps = int(round(sc.simulation.duration / dt))
        control_dt = sc.simulation.control_period
        speed_limit = sc.simulation.speed_limit  # m/s
        # MuJoCo's arrays, held once: views of buffers that stay put for the data's lifetime
        qvel, qfrc = d.qvel, d.qfrc_applied  # (nv,) m/s and N
        dof = np.ascontiguousarray(idx.dof, dtype=np.int64)  # (N, 2)
        geom_robot = np.ascontiguousarray(idx.geom_robot, dtype=np.int64)  # (ngeom,)
        write_forces = self.plant_kernel.write
        times: list[float] = []
        refs: list[FloatArray] = []
        shapes: list[list[tuple[float, float, float, float, float]]] = []
        regions_seen: list[tuple[regions.Region, ...]] = []
        compound = False
        n_groups = len(self.formations.groups)
        samples_every = sc.simulation.samples_every  # control steps per kept sample
        # every samples_every-th control step and the last: at most this many samples
        store = _SampleStore(n_steps // self.control_every // samples_every + 2, sc.robots.count)
        series: dict[str, list[float]] = {k: [] for k in METRICS}
        status: RunStatus = "completed"
        message = ""
        contacts = [0, 0]
        impulse = 0.0  # N s of normal contact force since the last sample
        sample_index = 0  # control step of the last kept sample
        clock = wallclock.perf_counter
        # read-only views of the loop's own per-robot state, made once: the failures change active
        # and inert in place, which the views show
        active_view, group_view, inert_view = _frozen(self.active), _frozen(self.group), _frozen(self.inert)
        spent = {"control": 0.0, "metrics": 0.0, "plant": 0.0, "physics": 0.0}  # s, per part of the loop
        started = wallclock.perf_counter()
        cpu_started = wallclock.process_time()
        last_report = started
        # MuJoCo prints warnings to stderr by default; the run reports them in its own message.
        previous_handler = mujoco.get_mju_user_warning()
        mujoco.set_mju_user_warning(lambda text: None)
        try:
            for k in range(n_steps + 1):
                t = k * dt
                if k % self.control_every == 0:
                    tick = clock()
                    control_index = k // self.control_every
                    # a sample every samples_every control steps, and at the run's last control step
                    keep = control_index % samples_every == 0 or k + self.control_every > n_steps
                    # copies (index arrays): a kept sample's straight into its row of the store
                    # (never written again); the others fresh, as a controller may keep them
                    if keep:
                        p = self.positions(out=store.positions[store.count])
                        v = self.velocities(out=store.velocities[store.count])
                    else:
                        p, v = self.positions(), self.velocities()
                    # MuJoCo's warnings and, at the start, the positions and speeds (the speeds are
                    # guarded every physics step, below); the message only on a fault
                    if k == 0 or self._warned():
                        message = self._divergence(t, p, v)
                        if message:
                            status = "diverged"
                            break
                    self._fail_due(t)
                    self.formations.update(t)
                    p_refs, v_refs = self.formations.references(t)  # (G, 2) each
                    group_shapes = self.formations.shapes(t)
                    # read-only views: a law cannot change what is recorded or the loop's own state
                    sensed = api.Sensed(t, _frozen(p), _frozen(v), active_view, group_view, group_shapes,
                                        _frozen(p_refs), _frozen(v_refs), self.sensing_range, inert_view,
                                        pillars=self.pillars)
                    forces = api.check_forces(self.controller.step(sensed, control_dt), len(p),
                                              self.controller_name)
                    if not self.active.all():  # failed robots are not driven
                        forces = np.where(self.active[:, None], forces, 0.0)
                    d.ctrl[idx.ctrl] = forces
                    tock = clock()
                    spent["control"] += tock - tick
                    if keep:
                        out = self._internals() if self._internals is not None else None
                        periods = control_index - sample_index  # control periods since the last sample
                        mean_force = impulse / (control_dt * periods) if periods else 0.0  # N
                        sample = self.metrics.sample(
                            t, out, group_shapes, p_refs, v_refs, p, v, self.active,
                            self.formations.formation_of_group(), self.formations.merge_start,
                            (contacts[0], contacts[1]), mean_force, last=k + self.control_every > n_steps,
                            force=forces, sensed_pairs=sensed.neighbors)
                        times.append(t)
                        refs.append(p_refs)
                        shapes.append([regions.parameters(sh) for sh in group_shapes])
                        regions_seen.append(group_shapes)
                        compound = compound or not all(regions.is_basic(sh) for sh in group_shapes)
                        row = store.count
                        store.active[row] = self.active
                        store.inert[row] = self.inert
                        store.ranges[row] = (out.ranges if out is not None and out.ranges is not None
                                             else 0.0)
                        store.count += 1
                        for key, value in sample.items():
                            series[key].append(value)
                        contacts = [0, 0]
                        impulse = 0.0
                        sample_index = control_index
                        now = wallclock.perf_counter()
                        spent["metrics"] += now - tock
                        if progress is not None and now - last_report >= progress_every:
                            progress(t, sc.simulation.duration, sample)
                            last_report = now
                if k == n_steps:
                    break
                tick = clock()
                # m (f_i(v) + w_i(t)); failed robots: no drive, no disturbance; inert ones damped
                write_forces(qfrc, qvel, dof, t, self.active, self.inert, self.damping)
                tock = clock()
                spent["plant"] += tock - tick
                if self.step_probe is not None:  # outside the loop's own timings
                    self.step_probe(m, d)
                    tock = clock()
                try:
                    mujoco.mj_step(m, d)
                except mujoco.FatalError as err:  # e.g. the contact arena exhausted by a runaway
                    status = "diverged"
                    message = (f"diverged at t={t + dt:.3f} s: MuJoCo stopped ({err}); the recording "
                               "stops at the last good sample; likely cause: a robot ran away")
                    break
                # The guard every physics step, not only every control step: a runaway f_i can go
                # from 9 to 59,000 m/s in 20 ms, and MuJoCo's broadphase then exhausts its arena.
                # Every robot's speed (one compiled pass over the dofs, no allocation); NaN fails.
                if not speeds_within(qvel, dof, speed_limit):
                    status = "diverged"
                    message = self._divergence(t + dt, self.positions(), self.velocities()) or (
                        f"diverged at t={t + dt:.3f} s: a speed beyond simulation.speed_limit "
                        f"{speed_limit:g} m/s")
                    break
                if d.ncon:
                    con = d.contact
                    rr, rw, normal = tally_contacts(con.geom, con.efc_address, d.efc_force, geom_robot)
                    contacts[0] = max(contacts[0], rr)
                    contacts[1] = max(contacts[1], rw)
                    impulse += normal * dt
                spent["physics"] += clock() - tock
        except KeyboardInterrupt:
            status = "interrupted"
        finally:
            mujoco.set_mju_user_warning(previous_handler)
            getattr(self.controller, "finish", lambda: None)()  # work still in flight
        # A Ctrl-C can land between a sample's parts (its time, its rows, its metrics): keep the
        # samples that are whole, so that every array of the result has one row per time.
        whole = min(len(times), len(refs), len(shapes), len(regions_seen), store.count,
                    *(len(values) for values in series.values()))
        sampled: tuple[list[Any], ...] = (times, refs, shapes, regions_seen, *series.values())
        for parts in sampled:
            del parts[whole:]
        store.count = whole
        if status == "interrupted":
            message = f"interrupted at t={times[-1] if times else 0.0:.3f} s"
        wall = wallclock.perf_counter() - started
        cpu = wallclock.process_time() - cpu_started
        group_refs = np.asarray(refs).reshape(-1, n_groups, 2)
        group_regions = np.asarray(shapes).reshape(-1, n_groups, 5)
        positions, velocities, kept_ranges, alive, inert = store.kept()
        result = RunResult(
            scenario=sc,
            times=np.asarray(times),
            positions=positions,
            velocities=velocities,
            ref_positions=group_refs[:, 0],
            region=group_regions[:, 0],
            active=alive,
            metrics={k: np.asarray(v) for k, v in series.items()},
            group=self.group.copy(),
            group_regions=group_regions,
            group_refs=group_refs,
            group_shapes=tuple(regions_seen) if compound else None,
            inert=inert,
            ranges=kept_ranges,
            status=status,
            message=message,
            wall_time=wall,
            cpu_time=cpu,
            timings=spent,
        )
        result.checks = [self._check(parse_expectation(e), result) for e in sc.expect]
        return result


def run_scenario(
    scenario: Scenario,
    dynamics: Dynamics | None = None,
    seed: int | None = None,
    duration: float | None = None,
    progress: ProgressFn | None = None,
    step: StepName = "compiled",
    controller: registry.ControllerLike | None = None,
) -> RunResult:
    """Build the model, run the scenario and evaluate its expectations.

    ``controller`` is the law and ``step`` the paper law's control step (see :class:`Simulation`).
    """
    return Simulation(scenario, dynamics=dynamics, seed=seed, duration=duration, step=step,
                      controller=controller).run(progress)
