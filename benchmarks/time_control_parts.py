"""The compiled control step's parts, on captured inputs, optionally against another version of it.

    python benchmarks/time_control_parts.py 100,1000,10000 [--against OLD/compiled.py] [--repeats 20]

For each size, captures the bench's scenario as benchmarks/time_control_step.py does (the last control
step's inputs after ``--seconds``, weights in the loop's layout), then times ``compiled.step(...,
in_place=True)`` in four settings of the same params: the paper law as shipped (``full``), fixed
range mode (``fixed``), no network (``no_net``) and both (``fixed_no_net``). CPU time per call,
the median of ``--repeats`` calls, the best of ``--rounds`` rounds. With ``--against``, that file
(a copy of the compiled step from another commit, e.g. ``git show dfe7220:swarm_mj/compiled.py >
/tmp/old/compiled.py``; the layout before the subpackages, one self-contained file) is imported as a module
of its own and timed interleaved with this tree's,
round by round, so that load on a shared machine slows both alike.

The derived parts: network = full - no_net (the no-network step still reads every weight once,
for their norm, so this slightly understates the network), range rule = no_net - fixed_no_net.
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib.util
import sys
from pathlib import Path
from types import ModuleType

import numpy as np
from time_control_step import capture, median_call  # tools/ is on the path when run as a script

from swarm_mj.law import paper as ctl
from swarm_mj.law import paper_compiled as compiled

SETTINGS = ("full", "fixed", "no_net", "fixed_no_net")


def settings(params: ctl.ControllerParams) -> dict[str, ctl.ControllerParams]:
    r = dataclasses.replace
    return {"full": params, "fixed": r(params, range_mode="fixed"), "no_net": r(params, network=False),
            "fixed_no_net": r(params, network=False, range_mode="fixed")}


def load(path: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"compiled_{Path(path).parent.name}", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # numba's cache names the module its kernels belong to
    spec.loader.exec_module(module)
    return module


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("robots", help="e.g. 100,1000,10000")
    ap.add_argument("--seconds", type=float, default=0.3, help="capture after this much simulated time")
    ap.add_argument("--against", help="another compiled.py to time interleaved with this tree's")
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    versions = {"this": compiled}
    if args.against:
        versions = {"against": load(args.against), "this": compiled}
    print("robots  setting        " + "  ".join(f"{name + '_us':>12s}" for name in versions))
    for n in (int(x) for x in args.robots.split(",")):
        params, state, obs, dt = capture(n, args.seconds)
        best: dict[tuple[str, str], float] = {}
        for setting, p in settings(params).items():
            states = {name: ctl.ControllerState(state.weights.copy(order="K"), state.ranges.copy())
                      for name in versions}
            for name, module in versions.items():
                module.step(p, states[name], obs, dt, in_place=True)  # compile or load, first touch
            for _ in range(args.rounds):
                for name, module in versions.items():
                    t = median_call(module.step, p, states[name], obs, dt, args.repeats)
                    best[name, setting] = min(best.get((name, setting), np.inf), t)
            print(f"{n:6d}  {setting:13s}  " + "  ".join(f"{best[name, setting] * 1e6:12.1f}"
                                                        for name in versions), flush=True)
        for name in versions:
            net = best[name, "full"] - best[name, "no_net"]
            rule = best[name, "no_net"] - best[name, "fixed_no_net"]
            print(f"{n:6d}  {name}: network {net * 1e6:.1f} us, range rule {rule * 1e6:.1f} us, "
                  f"the rest (fixed, no network) {best[name, 'fixed_no_net'] * 1e6:.1f} us")


if __name__ == "__main__":
    sys.exit(main())
