"""What a controller costs per control step, through the controller interface.

Usage::

    nice -n 10 python benchmarks/controller_cost.py            # narrow_space, 100 robots, 3 s, 3 repeats

Runs the scenario in contact dynamics under the paper law, the cheah2009 baseline and the README's
example controller (``examples/simple_controller.py``), alternating them, and prints per control
period the median over repeats of the step loop's ``control`` time (sensing, events and the law),
its ``physics`` time (the mj_step calls) and the whole loop's wall time, in ms. Run from the
repository root.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from swarm_mj import load_scenario
from swarm_mj.run.loop import Simulation


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="narrow_space")
    ap.add_argument("--seconds", type=float, default=3.0, help="simulated seconds per run")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "examples"))
    from simple_controller import SimpleController

    sc = load_scenario(args.scenario)
    laws = (("paper", None), ("cheah2009", "cheah2009"), ("SimpleController", SimpleController))
    rows: dict[str, list[tuple[float, float, float]]] = {}
    for _ in range(args.repeats):
        for name, law in laws:
            result = Simulation(sc, dynamics="contact", duration=args.seconds, controller=law).run()
            steps = len(result.times)
            rows.setdefault(name, []).append((result.timings["control"] / steps * 1e3,
                                              result.timings["physics"] / steps * 1e3,
                                              result.wall_time / steps * 1e3))
    print(f"{args.scenario}, {sc.robots.count} robots, {args.seconds:g} s, median of {args.repeats}")
    for name, values in rows.items():
        control, physics, loop = np.median(np.array(values), axis=0)
        print(f"{name:18s} control {control:.3f} ms/step  physics {physics:.3f} ms  loop {loop:.3f} ms")


if __name__ == "__main__":
    main()
