"""``swarm-mj bench``: what swarm_mj costs on top of MuJoCo's own floor, at several swarm sizes.

For each robot count the benchmark builds a scaled copy of the narrow-space start (the same density:
start area and circle scaled by sqrt(N / 100); no walls) and runs it for ``warmup + seconds``. The
first ``warmup`` seconds are not timed (compiling, caches, the robots' start at up to 4 m/s); over
the rest, up to the run's last physics step, it measures, per physics step, in CPU time of this one
process:

- ``floor``: a bare ``mj_step`` on a copy of the loop's state, taken just before each of the
  loop's own steps (:class:`FloorProbe`): the same model, state, controls and contacts;
- ``loop``: the whole swarm_mj step loop (controller, plant forces, guard, metrics, physics), less
  the probe's own cost;
- the loop's parts, timed inside the loop over the whole run (:attr:`swarm_mj.run.loop.RunResult.timings`);
- ``record``: writing the run's ``.rrd``, per physics step of the run, less the fixed part that a
  file costs whatever its length (reported on its own, in ms per file; :func:`_record_costs`);
- ``end of run``: what a run costs once at its end (its last physics step, the last control step and
  sample, with the coverage it always evaluates afresh, the result's arrays and the checks), in ms
  per run, on its own: charged to the steps, a short window would weigh it as if it came every
  window. The window then holds the coverage evaluations a run makes every
  :data:`swarm_mj.metrics.sampler.COVERAGE_PERIOD` (2 s) at their own rate when ``seconds`` is a
  multiple of it (the default 2 s: one).

Ratios to the floor are the headline: floor and loop are timed interleaved in one process, so load
from other processes on a shared machine slows both alike. The real-time factor (simulated seconds
per CPU second on one core) is context, as are the absolute times. The JSON output holds the
machine, the versions, the settings and the contacts per step of the timed window.

That start has no contacts in the timed window (the APF keeps the robots apart), so its floor is
MuJoCo without contacts. ``packed=True`` (``--packed``) times a crowd in contact instead: the
robots start at rest on a hexagonal lattice 1 mm closer than their diameter, in the circle that
packing fills, and stay pressed together (1.2-1.9 contacts per robot at 1,000 and 10,000 robots
over the first 2 s), with the paper's f_i left out of the plant (see :func:`scaled_scenario`).
"""

from __future__ import annotations

import dataclasses
import json
import os
import platform
import resource
import statistics
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, cast

import mujoco
import numpy as np

from swarm_mj.files.atomic import write_text
from swarm_mj.law.params import ControllerParams
from swarm_mj.run.loop import Simulation
from swarm_mj.scenario.schema import (
    InitialConfig,
    ModelChoice,
    PlantConfig,
    RegionConfig,
    RobotsConfig,
    Scenario,
    SimulationConfig,
)
from swarm_mj.types import FloatArray

BASE_ROBOTS = 100
BASE_AREA = 40.0  # m, side of the paper's start square for 100 robots
BASE_RADIUS = 10.0  # m, the paper's circle for 100 robots
PACKED_AREA = 6.0  # m, side of the packed scenario's sampled start square for 100 robots (0.6 sqrt(N) m)
PACKED_SEPARATION = 0.45  # m, that start's minimum separation (robot diameter 0.4 m)
PACKED_SPEED = 0.5  # m/s per axis, that start's largest speed
PACKED_SPACING = 0.399  # m, the packed bench's lattice: 1 mm under the robots' diameter, all in contact
PACKED_YIELD_CLEARANCE = 0.0  # m, the packed law's apf_yield_clearance: the rim keeps the crowd pressed


def scaled_scenario(n: int, seconds: float, packed: bool = False,
                    controller: ControllerParams | None = None) -> Scenario:
    """The narrow-space start at the paper's density for n robots (no walls, one circle).

    ``controller`` replaces the default law's parameters (``swarm-mj bench --set controller.KEY=V``).

    With ``packed`` the circle is the one a hexagonal packing at the robots' own diameter fills,
    area (sqrt(3)/2) (2 r)^2 N (2.1 m for 100 robots), and the plant has the disturbance w_i but
    not the paper's f_i: the bench starts this swarm on a hexagonal lattice in contact
    (:func:`packed_start`), where the crowd's pushing knocks robots to 7-10 m/s, and there the
    paper's cubic f_i outgrows the actuators (with it, 1,000 robots ran away at t = 1.16 s). The
    loop's work is the same: the network still runs and learns what the robots meet. Run as a
    scenario of its own, the robots start PACKED_SEPARATION apart at up to PACKED_SPEED in a square
    of side 0.6 sqrt(N) m. Without a ``controller`` its law yields at every distance
    (:data:`PACKED_YIELD_CLEARANCE`): the robots just outside the circle then press the crowd
    together as the bench needs; with the default clearance they keep their push and the crowd
    relaxes out of contact (43 and 280 contacts per step at 100 and 1,000 robots after 1 s,
    against 103 and 1,100). The step's arithmetic, and so its cost, is the same either way. A
    ``controller`` given is used as it is (``swarm-mj bench --packed --set`` keeps the packed
    clearance unless ``controller.apf_yield_clearance`` is set).
    """
    k = float(np.sqrt(n / BASE_ROBOTS))
    robots = RobotsConfig(count=n)
    plant = PlantConfig()
    law = controller or ControllerParams()
    if not packed:
        initial = InitialConfig(size=(BASE_AREA * k, BASE_AREA * k))
        radius = BASE_RADIUS * k
    else:
        initial = InitialConfig(size=(PACKED_AREA * k, PACKED_AREA * k), min_separation=PACKED_SEPARATION,
                                speed_max=PACKED_SPEED)
        radius = float(np.sqrt(np.sqrt(3.0) / 2.0 * (2.0 * robots.radius) ** 2 * n / np.pi))
        plant = PlantConfig(dynamics=ModelChoice(model="none"))
        if controller is None:
            law = dataclasses.replace(law, apf_yield_clearance=PACKED_YIELD_CLEARANCE)
    return Scenario(
        name=f"bench_{n}{'_packed' if packed else ''}",
        robots=robots,
        initial=initial,
        regions=(RegionConfig(shape="circle", radius=radius),),
        simulation=SimulationConfig(duration=seconds),
        controller=law,
        plant=plant,
    )


def packed_start(n: int, spacing: float = PACKED_SPACING) -> FloatArray:
    """The n points of a hexagonal lattice of ``spacing`` (m) nearest the origin, (n, 2), m: at
    PACKED_SPACING every robot touches its neighbours, and they fill the packed scenario's circle."""
    k = int(np.ceil(np.sqrt(n))) + 2  # rows and columns each side: the disc of n points fits
    cols, rows = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1))
    points = np.stack([spacing * (cols + 0.5 * (rows % 2)), spacing * np.sqrt(3.0) / 2.0 * rows], axis=-1)
    points = points.reshape(-1, 2)
    return points[np.argsort(np.hypot(points[:, 0], points[:, 1]), kind="stable")[:n]]


class FloorProbe:
    """The bare ``mj_step`` floor, timed inside the loop: installed as ``Simulation.step_probe``, it
    copies the loop's state into a scratch ``MjData`` just before each of the loop's own steps and
    times one bare ``mj_step`` there, in CPU time of this process.

    Timing both in one process and interleaved step by step makes the ratio loop / floor immune to
    load from other processes on a shared machine (both slow down together), which separate runs
    are not. Steps before ``start`` (s of simulated time) are the warm-up and are not timed.
    """

    def __init__(self, model: mujoco.MjModel, start: float) -> None:
        self.scratch = mujoco.MjData(model)
        self.start = start
        self.floor_s = 0.0  # CPU s spent in the probe's bare steps
        self.overhead_s = 0.0  # CPU s of the probe itself (copies and bare steps), not the loop's
        self.steps = 0
        self.contacts = 0  # contacts summed over the timed steps (the loop's state before each)
        self.first_cpu: float | None = None  # process time when the timed window opened
        # process time at the last call's entry and the probe's own CPU s before it: the window
        # runs from the first call to the last (steps - 1 whole steps of the loop), so that the
        # run's end (its last step, last sample, result and checks) is not charged to its steps
        self.last_cpu: float | None = None
        self.overhead_before_last_s = 0.0

    @property
    def window_s(self) -> float:
        """CPU s of the loop from the first call to the last, less the probe's own."""
        if self.first_cpu is None or self.last_cpu is None:
            return 0.0
        return self.last_cpu - self.first_cpu - self.overhead_before_last_s

    def __call__(self, m: mujoco.MjModel, d: mujoco.MjData) -> None:
        enter = time.process_time()
        if d.time < self.start - 1e-9:
            return
        if self.first_cpu is None:
            self.first_cpu = enter
        self.last_cpu, self.overhead_before_last_s = enter, self.overhead_s
        s = self.scratch
        s.time = d.time
        s.qpos[:] = d.qpos
        s.qvel[:] = d.qvel
        s.ctrl[:] = d.ctrl
        s.qfrc_applied[:] = d.qfrc_applied
        s.qacc_warmstart[:] = d.qacc_warmstart  # the solver starts where the loop's would
        tick = time.process_time()
        mujoco.mj_step(m, s)
        tock = time.process_time()
        self.floor_s += tock - tick
        self.overhead_s += tock - enter
        self.steps += 1
        self.contacts += d.ncon


def _measure(scenario: Scenario, warmup: float, packed: bool = False) -> tuple[dict[str, Any], Any]:
    """One run of ``scenario`` with the floor probe; CPU seconds per physics step in the timed window.

    ``packed``: the robots start at rest on :func:`packed_start`'s lattice about the reference."""
    sim = Simulation(scenario)
    if packed:
        centre = np.asarray(scenario.reference.position, dtype=np.float64)
        sim.data.qpos[sim.index.qpos] = packed_start(scenario.robots.count) + centre
        sim.data.qvel[:] = 0.0
        mujoco.mj_forward(sim.model, sim.data)
    probe = FloorProbe(sim.model, warmup)
    sim.step_probe = probe
    result = sim.run()
    end = time.process_time()
    if probe.last_cpu is None or probe.steps < 2:
        why = result.message if result.status != "completed" else "--seconds is shorter than two steps"
        raise RuntimeError(f"bench run with {scenario.robots.count} robots: nothing timed ({why})")
    steps = probe.steps - 1  # whole steps of the loop between the probe's first and last calls
    # A run that diverged inside the timed window is timed up to there, and says so.
    return {"floor_s": probe.floor_s / probe.steps, "loop_s": probe.window_s / steps, "steps": steps,
            "end_of_run_s": end - probe.last_cpu - (probe.overhead_s - probe.overhead_before_last_s),
            "contacts_per_step": probe.contacts / probe.steps, "status": result.status,
            "message": result.message}, result


def _record_costs(result: Any, steps: int) -> dict[str, float]:
    """CPU seconds of writing ``result``'s ``.rrd``: per physics step of the run, and per file.

    A file's cost is a fixed part (the stream, the viewer layout, the static entities, the metric
    plots' styles: about 30 ms whatever the run's length) and a part per sample. The fixed part is
    timed by writing only the first and the last sample (``record_every`` = the sample count); the
    rest, charged per physics step, is what recording adds to the loop. A first, untimed write
    starts rerun's recording machinery (imports, the first stream: about 0.3 s once a process).
    Each file is written twice, in turn, and the faster write kept: one write each read the fixed
    part above the whole file once, with a 10,000-robot run on the machine's other core.
    """
    from swarm_mj.outputs.record import write_rrd

    samples = max(len(result.times), 1)
    whole = fixed = float("inf")
    with tempfile.TemporaryDirectory() as tmp:
        write_rrd(result, Path(tmp) / "warm.rrd", record_every=samples)
        for _ in range(2):
            t0 = time.process_time()
            write_rrd(result, Path(tmp) / "bench.rrd")
            t1 = time.process_time()
            write_rrd(result, Path(tmp) / "fixed.rrd", record_every=samples)
            t2 = time.process_time()
            whole, fixed = min(whole, t1 - t0), min(fixed, t2 - t1)
    return {"record_file_s": whole, "record_fixed_s": fixed,
            "record_s": max(whole - fixed, 0.0) / steps}


def bench_size(n: int, seconds: float, repeats: int, warmup: float, packed: bool = False,
               controller: ControllerParams | None = None) -> dict[str, Any]:
    """Measure one robot count: per-step medians (CPU s) and ratios to the floor, over repeats.

    Each repeat is one run of ``warmup + seconds`` simulated seconds; the first ``warmup`` seconds
    (compiling, caches, the robots' start at up to 4 m/s) are not timed. The ratios are
    taken within each repeat, then the median over repeats is reported.
    """
    scenario = scaled_scenario(n, warmup + seconds, packed=packed, controller=controller)
    t0 = time.perf_counter()
    Simulation(scenario)  # first build: compile (or load the cached model) and sample the start
    build_s = time.perf_counter() - t0
    rows, parts = [], []
    whole = round((warmup + seconds) / scenario.simulation.timestep)  # physics steps of one run
    for _ in range(repeats):
        row, result = _measure(scenario, warmup, packed)
        row.update(_record_costs(result, whole))
        rows.append(row)
        parts.append({k: v / whole for k, v in getattr(result, "timings", {}).items()})

    def median(key: str) -> float:
        return cast(float, statistics.median(r[key] for r in rows))  # rows: _measure's dict[str, Any]

    ratio = statistics.median(r["loop_s"] / r["floor_s"] for r in rows)
    ratio_rec = statistics.median((r["loop_s"] + r["record_s"]) / r["floor_s"] for r in rows)
    loop = median("loop_s")
    dt = scenario.simulation.timestep
    return {
        "robots": n,
        "packed": packed,
        "steps": rows[0]["steps"],
        "status": [r["status"] for r in rows],
        "messages": [r["message"] for r in rows if r["message"]],
        "build_s": build_s,
        "floor_s": median("floor_s"),
        "loop_s": loop,
        "record_s": median("record_s"),
        "record_fixed_s": median("record_fixed_s"),
        "record_file_s": median("record_file_s"),
        "end_of_run_s": median("end_of_run_s"),
        "parts_s": {k: statistics.median(p[k] for p in parts) for k in parts[0]} if parts[0] else {},
        "contacts_per_step": median("contacts_per_step"),
        "loop_over_floor": ratio,
        "loop_and_record_over_floor": ratio_rec,
        "record_over_loop": median("record_s") / loop,
        "real_time_factor": dt / loop,  # simulated s per CPU s, one core
        "real_time_factor_with_record": dt / (loop + median("record_s")),
        "per_robot_step_s": (loop + median("record_s")) / n,
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
    }


def jam_scenario(solver: str, friction: float, n: int = 400, seconds: float = 4.0) -> Scenario:
    """n robots of radius 0.2 m (50 m^2 of robot at n = 400) driven into a 4 m circle (50 m^2) with
    the APF off: a jammed crowd of about 120 contacts, for choosing the solver."""
    base = scaled_scenario(n, seconds)
    return dataclasses.replace(
        base, name=f"jam_{n}",
        regions=(RegionConfig(shape="circle", radius=4.0),),
        initial=dataclasses.replace(base.initial, size=(20.0, 20.0)),
        controller=dataclasses.replace(base.controller, k_q=0.0),
        contact=dataclasses.replace(base.contact, friction=friction),
        simulation=dataclasses.replace(base.simulation, solver=solver),  # type: ignore[arg-type]
    )


def solver_jam(solvers: Sequence[str] = ("CG", "Newton"), frictions: Sequence[float] = (0.0, 0.5),
               settle: float = 2.0) -> list[dict[str, Any]]:
    """Physics cost per step of each solver in :func:`jam_scenario`, after ``settle`` s (s)."""
    rows = []
    for friction in frictions:
        for solver in solvers:
            result = Simulation(jam_scenario(solver, friction), dynamics="contact").run()
            steps = round(float(result.times[-1]) / result.scenario.simulation.timestep)
            late = result.times > settle
            rows.append({"solver": solver, "friction": friction, "status": result.status,
                         "physics_s": result.timings["physics"] / steps,
                         "contacts": float(np.mean(result.metrics["robot_robot_contacts"][late]))})
    return rows


def run_bench(sizes: Sequence[int], seconds: float = 2.0, repeats: int = 3, warmup: float = 1.0,
              progress: Callable[[str], object] | None = None, packed: bool = False,
              controller: ControllerParams | None = None,
              overrides: dict[str, str] | None = None) -> dict[str, Any]:
    """Every size in ``sizes``; ``controller`` (from ``overrides``, kept in the JSON) replaces the
    default law's parameters."""
    rows = []
    for n in sizes:
        rows.append(bench_size(n, seconds, repeats, warmup, packed=packed, controller=controller))
        if progress:
            r = rows[-1]
            progress(f"{n} robots: loop {r['loop_over_floor']:.2f}x floor "
                     f"({r['real_time_factor']:.2f}x real time), with recording "
                     f"{r['loop_and_record_over_floor']:.2f}x ({r['real_time_factor_with_record']:.2f}x "
                     f"real time); {r['contacts_per_step']:.1f} contacts per step")
    return {
        "machine": {"platform": platform.platform(), "processor": platform.processor(),
                    "cpus": os.cpu_count(), "python": platform.python_version()},
        "versions": {"mujoco": mujoco.__version__, "numpy": np.__version__},
        "settings": {"seconds": seconds, "repeats": repeats, "warmup": warmup, "packed": packed,
                     "simulation": dataclasses.asdict(SimulationConfig()),
                     "overrides": dict(overrides or {}),
                     "controller": dataclasses.asdict(controller or ControllerParams())},
        "sizes": rows,
    }


def format_bench(doc: dict[str, Any]) -> str:
    header = ["robots", "contacts/step", "floor us/step", "loop us/step", "loop/floor", "real time x",
              "+record/floor", "real time x", "record/loop", "record fixed ms", "end of run ms",
              "parts over the whole run (us/step)"]
    lines = []
    for r in doc["sizes"]:
        parts = ", ".join(f"{k} {v * 1e6:.0f}" for k, v in r["parts_s"].items())
        lines.append([str(r["robots"]), f"{r['contacts_per_step']:.1f}", f"{r['floor_s'] * 1e6:.0f}",
                      f"{r['loop_s'] * 1e6:.0f}", f"{r['loop_over_floor']:.2f}",
                      f"{r['real_time_factor']:.2f}", f"{r['loop_and_record_over_floor']:.2f}",
                      f"{r['real_time_factor_with_record']:.2f}", f"{r['record_over_loop']:.1%}",
                      f"{r['record_fixed_s'] * 1e3:.0f}", f"{r['end_of_run_s'] * 1e3:.0f}", parts])
    widths = [max(len(x[k]) for x in [header, *lines]) for k in range(len(header))]
    table = "\n".join("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip()
                      for row in [header, *lines])
    notes = [f"  {r['robots']} robots, a repeat timed up to where it stopped: {m}"
             for r in doc["sizes"] for m in r.get("messages", [])]
    return "\n".join([table, *notes])


def write_bench(doc: dict[str, Any], path: str | Path) -> Path:
    return write_text(path, json.dumps(doc, indent=2))
