"""Time one control step, numpy reference against compiled, on inputs captured from a real run.

    python benchmarks/time_control_step.py 100,1000,10000 [--seconds 0.3] [--repeats 20]

For each size: runs the bench's scenario (``swarm_mj.studies.bench.scaled_scenario``) for ``--seconds`` with
the reference step, keeps the last control step's observation and state, then calls both steps on
those same inputs (``in_place=True``, as the loop does) in one process and reports CPU time per
call (the median of the repeats) and the ratio. CPU time, so that load from other processes on a
shared machine slows neither side.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from swarm_mj.law import paper as ctl
from swarm_mj.law import paper_compiled as compiled
from swarm_mj.run.loop import Simulation
from swarm_mj.studies.bench import scaled_scenario


def capture(n: int, seconds: float) -> tuple:
    sim = Simulation(scaled_scenario(n, seconds), step="numpy")
    last: list[tuple] = []

    def recording(params, state, obs, dt, *, in_place=False):
        # order="K": the loop's weight layout (a transposed (N, 2, n) array), which the kernels
        # are fastest on; a plain copy is C-ordered (N, n, 2), which they read with a stride
        weights = state.weights.copy(order="K")
        last[:] = [(params, ctl.ControllerState(weights, state.ranges.copy()), obs, dt)]
        return ctl.step(params, state, obs, dt, in_place=in_place)

    sim.controller.step_fn = recording
    sim.run()
    return last[0]


def median_call(step, params, state, obs, dt, repeats: int) -> float:
    """Median CPU seconds of ``repeats`` in-place calls of ``step`` on these inputs."""
    times = []
    for _ in range(repeats):
        t = time.process_time()
        step(params, state, obs, dt, in_place=True)
        times.append(time.process_time() - t)
    return float(np.median(times))


def per_call(step, params, state, obs, dt, repeats: int) -> float:
    state = ctl.ControllerState(state.weights.copy(order="K"), state.ranges.copy())
    step(params, state, obs, dt, in_place=True)  # JIT or cache load, first-touch of the memory
    return median_call(step, params, state, obs, dt, repeats)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("robots", help="e.g. 100,1000,10000")
    ap.add_argument("--seconds", type=float, default=0.3)
    ap.add_argument("--repeats", type=int, default=20)
    args = ap.parse_args()
    print("robots  numpy_ms  compiled_ms  ratio")
    for n in (int(x) for x in args.robots.split(",")):
        params, state, obs, dt = capture(n, args.seconds)
        a = per_call(ctl.step, params, state, obs, dt, args.repeats)
        b = per_call(compiled.step, params, state, obs, dt, args.repeats)
        print(f"{n:6d}  {a * 1e3:8.3f}  {b * 1e3:11.3f}  {a / b:5.1f}", flush=True)


if __name__ == "__main__":
    main()
