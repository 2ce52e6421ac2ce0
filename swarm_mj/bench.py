"""``swarm-mj bench``: what swarm_mj costs on top of MuJoCo's own floor, at several swarm sizes.

For each robot count the benchmark builds a scaled copy of the narrow-space start (the same density:
start area and circle scaled by sqrt(N / 100); no walls), warms up, and then measures per physics
step, as medians over repeats in one process:

- ``floor``: bare ``mj_step`` on the same model and state, contacts on (nothing else);
- ``loop``: the whole swarm_mj step loop (controller, plant forces, metrics, physics);
- the loop's parts, timed inside the loop (:attr:`swarm_mj.sim.RunResult.timings`);
- ``record``: writing the run's ``.rrd``, per physics step of the run.

Ratios to the floor are the headline (these machines are shared and noisy; absolute times are
context). The JSON output holds the machine, the versions and the settings.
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
from typing import Any

import mujoco
import numpy as np

from swarm_mj.atomic import write_text
from swarm_mj.config import InitialConfig, RegionConfig, RobotsConfig, Scenario, SimulationConfig
from swarm_mj.sim import Simulation

BASE_ROBOTS = 100
BASE_AREA = 40.0  # m, side of the paper's start square for 100 robots
BASE_RADIUS = 10.0  # m, the paper's circle for 100 robots


def scaled_scenario(n: int, seconds: float) -> Scenario:
    """The narrow-space start at the paper's density for n robots (no walls, one circle)."""
    k = float(np.sqrt(n / BASE_ROBOTS))
    return Scenario(
        name=f"bench_{n}",
        robots=RobotsConfig(count=n),
        initial=InitialConfig(size=(BASE_AREA * k, BASE_AREA * k)),
        regions=(RegionConfig(shape="circle", radius=BASE_RADIUS * k),),
        simulation=SimulationConfig(duration=seconds),
    )


def _floor_per_step(sim: Simulation, steps: int) -> float:
    """Seconds per bare mj_step from the simulation's current state (on a copy of its data)."""
    data = mujoco.MjData(sim.model)
    data.qpos[:] = sim.data.qpos
    data.qvel[:] = sim.data.qvel
    data.ctrl[:] = sim.data.ctrl
    mujoco.mj_forward(sim.model, data)
    start = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(sim.model, data)
    return (time.perf_counter() - start) / steps


def bench_size(n: int, seconds: float, repeats: int, warmup: float) -> dict[str, Any]:
    """Measure one robot count; returns per-step medians in seconds and ratios to the floor."""
    from swarm_mj.record import write_rrd

    scenario = scaled_scenario(n, seconds)
    t0 = time.perf_counter()
    Simulation(scenario, duration=warmup)  # first build: compile and sample the start
    build_s = time.perf_counter() - t0
    loops, floors, records, parts = [], [], [], []
    steps = int(round(seconds / scenario.simulation.timestep))
    for _ in range(repeats):
        warm = Simulation(scenario, duration=warmup)
        warm.run()
        floors.append(_floor_per_step(warm, steps))
        sim = Simulation(scenario, duration=seconds)
        result = sim.run()
        if result.status != "completed":
            raise RuntimeError(f"bench run with {n} robots stopped: {result.message}")
        loops.append(result.wall_time / steps)
        parts.append({k: v / steps for k, v in getattr(result, "timings", {}).items()})
        with tempfile.TemporaryDirectory() as tmp:
            t1 = time.perf_counter()
            write_rrd(result, Path(tmp) / "bench.rrd")
            records.append((time.perf_counter() - t1) / steps)
    floor = statistics.median(floors)
    loop = statistics.median(loops)
    record = statistics.median(records)
    part_medians = {k: statistics.median(p[k] for p in parts) for k in parts[0]} if parts[0] else {}
    return {
        "robots": n,
        "steps": steps,
        "build_s": build_s,
        "floor_s": floor,
        "loop_s": loop,
        "record_s": record,
        "parts_s": part_medians,
        "loop_over_floor": loop / floor,
        "loop_and_record_over_floor": (loop + record) / floor,
        "record_over_loop": record / loop,
        "per_robot_step_s": (loop + record) / n,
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


def run_bench(sizes: Sequence[int], seconds: float = 1.0, repeats: int = 3, warmup: float = 0.5,
              progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    rows = []
    for n in sizes:
        rows.append(bench_size(n, seconds, repeats, warmup))
        if progress:
            r = rows[-1]
            progress(f"{n} robots: loop {r['loop_over_floor']:.2f}x floor, with recording "
                     f"{r['loop_and_record_over_floor']:.2f}x")
    return {
        "machine": {"platform": platform.platform(), "processor": platform.processor(),
                    "cpus": os.cpu_count(), "python": platform.python_version()},
        "versions": {"mujoco": mujoco.__version__, "numpy": np.__version__},
        "settings": {"seconds": seconds, "repeats": repeats, "warmup": warmup,
                     "simulation": dataclasses.asdict(SimulationConfig())},
        "sizes": rows,
    }


def format_bench(doc: dict[str, Any]) -> str:
    header = ["robots", "floor us/step", "loop us/step", "loop/floor", "+record/floor", "record/loop",
              "parts (us/step)"]
    lines = []
    for r in doc["sizes"]:
        parts = ", ".join(f"{k} {v * 1e6:.0f}" for k, v in r["parts_s"].items())
        lines.append([str(r["robots"]), f"{r['floor_s'] * 1e6:.0f}", f"{r['loop_s'] * 1e6:.0f}",
                      f"{r['loop_over_floor']:.2f}", f"{r['loop_and_record_over_floor']:.2f}",
                      f"{r['record_over_loop']:.1%}", parts])
    widths = [max(len(x[k]) for x in [header, *lines]) for k in range(len(header))]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip()
                     for row in [header, *lines])


def write_bench(doc: dict[str, Any], path: str | Path) -> Path:
    return write_text(path, json.dumps(doc, indent=2))
