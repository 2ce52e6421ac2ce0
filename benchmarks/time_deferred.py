"""Critical path of the control step: compiled.step against compiled.step_deferred.

    python benchmarks/time_deferred.py 1000,10000 [--seconds 0.3] [--repeats 15]

On inputs captured as in benchmarks/time_control_step.py, the calling thread's CPU time per call
(time.thread_time: the deferred update's worker thread is not counted, it runs beside the
caller's physics steps), and the worker's own time per update (waited for outside the timing).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from time_control_step import capture  # tools/ is on the path when run as a script

from swarm_mj.law import paper as ctl
from swarm_mj.law import paper_compiled as compiled


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("robots")
    ap.add_argument("--seconds", type=float, default=0.3)
    ap.add_argument("--repeats", type=int, default=15)
    args = ap.parse_args()
    print("robots  step_ms  deferred_critical_ms  update_wait_ms  ratio")
    for n in (int(x) for x in args.robots.split(",")):
        params, state, obs, dt = capture(n, args.seconds)
        state = ctl.ControllerState(state.weights.copy(order="K"), state.ranges.copy())  # the loop's layout
        plain, deferred, waits = [], [], []
        compiled.step(params, state, obs, dt, in_place=True)
        compiled.step_deferred(params, state, obs, dt)
        compiled.wait()
        for _ in range(args.repeats):
            t = time.thread_time()
            compiled.step(params, state, obs, dt, in_place=True)
            plain.append(time.thread_time() - t)
            t = time.thread_time()
            compiled.step_deferred(params, state, obs, dt)
            deferred.append(time.thread_time() - t)
            t = time.perf_counter()
            compiled.wait()
            waits.append(time.perf_counter() - t)
        a, b, w = (float(np.median(x)) * 1e3 for x in (plain, deferred, waits))
        print(f"{n:6d}  {a:7.3f}  {b:20.3f}  {w:14.3f}  {a / b:5.1f}", flush=True)


if __name__ == "__main__":
    main()
