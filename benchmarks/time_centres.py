"""The compiled control step with other RBF centres (a study of issue #13), on captured inputs.

    python benchmarks/time_centres.py 100,1000,10000 \
        --candidate "A:rbf_tracking_levels=[-6,0,6];rbf_width=9" [--candidate ...] [--repeats 20]

Each candidate is a name and ``;``-separated ``FIELD=YAML`` overrides of ``ControllerParams``
(applied with ``dataclasses.replace``); the defaults are always timed too, as ``base``. For each
size and candidate the bench's scenario is run on the numpy step with that candidate's params, and
the last control step's inputs after ``--seconds`` are captured as benchmarks/time_control_step.py does
(each candidate's own weights, in the loop's layout). Then ``compiled.step(..., in_place=True)`` is
timed with the network on (``full``) and off (``no_net``), candidates interleaved round by round
so that load on a shared machine slows all alike: CPU time per call, the median of ``--repeats``
calls, the best of ``--rounds`` rounds. network = full - no_net (the no-network step still reads
every weight once, for their norm).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys

import numpy as np
import yaml
from time_control_step import median_call  # tools/ is on the path when run as a script

from swarm_mj.law import paper as ctl
from swarm_mj.law import paper_compiled as compiled
from swarm_mj.run.loop import Simulation
from swarm_mj.studies.bench import scaled_scenario


def parse_candidate(text: str) -> tuple[str, dict[str, object]]:
    """``"A:rbf_width=9;rbf_tracking_levels=[-6,0,6]"`` -> ("A", {"rbf_width": 9.0, ...})."""
    name, _, rest = text.partition(":")
    fields = {f.name: f for f in dataclasses.fields(ctl.ControllerParams)}
    overrides: dict[str, object] = {}
    for item in filter(None, (s.strip() for s in rest.split(";"))):
        key, sep, value = item.partition("=")
        if not sep or key not in fields:
            sys.exit(f"--candidate {text}: write NAME:FIELD=VALUE;..., FIELD one of ControllerParams'")
        parsed = yaml.safe_load(value)
        overrides[key] = tuple(float(v) for v in parsed) if isinstance(parsed, list) else float(parsed)
    return name, overrides


def capture(n: int, seconds: float, overrides: dict[str, object]) -> tuple:
    """The last control step's inputs of the bench's scenario run with these params."""
    scenario = scaled_scenario(n, seconds)
    scenario = dataclasses.replace(scenario, controller=dataclasses.replace(scenario.controller, **overrides))
    sim = Simulation(scenario, step="numpy")
    last: list[tuple] = []

    def recording(params, state, obs, dt, *, in_place=False):
        weights = state.weights.copy(order="K")  # the loop's layout, as time_control_step.py keeps it
        last[:] = [(params, ctl.ControllerState(weights, state.ranges.copy()), obs, dt)]
        return ctl.step(params, state, obs, dt, in_place=in_place)

    sim.controller.step_fn = recording
    sim.run()
    return last[0]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("robots", help="e.g. 100,1000,10000")
    ap.add_argument("--candidate", action="append", default=[], metavar="NAME:FIELD=VALUE;...")
    ap.add_argument("--seconds", type=float, default=0.3, help="capture after this much simulated time")
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    candidates = dict([("base", {}), *(parse_candidate(c) for c in args.candidate)])
    print("robots  candidate  centres   full_us  no_net_us  network_us")
    for n in (int(x) for x in args.robots.split(",")):
        inputs = {name: capture(n, args.seconds, o) for name, o in candidates.items()}
        best: dict[tuple[str, bool], float] = {}
        for params, state, obs, dt in inputs.values():
            for net in (True, False):
                p = dataclasses.replace(params, network=net)
                compiled.step(p, state, obs, dt, in_place=True)  # compile or load, first touch
        for _ in range(args.rounds):
            for name, (params, state, obs, dt) in inputs.items():
                for net in (True, False):
                    p = dataclasses.replace(params, network=net)
                    t = median_call(compiled.step, p, state, obs, dt, args.repeats)
                    best[name, net] = min(best.get((name, net), np.inf), t)
        for name, (params, *_) in inputs.items():
            full, bare = best[name, True] * 1e6, best[name, False] * 1e6
            print(f"{n:6d}  {name:9s}  {len(ctl.rbf_centres(params)):7d}  {full:8.1f}  {bare:9.1f}  "
                  f"{full - bare:10.1f}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
