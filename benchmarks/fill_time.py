"""How long a formation takes to fill the room a shape change opens (the study behind
scenarios/narrow_space_10k.yaml's holds, README "Narrow space at 10,000 robots").

    swarm-mj run narrow_space --seed 0 --save ns.npz
    python benchmarks/fill_time.py ns.npz --complete 15 --until 20 --every 0.1

For a run saved with ``--save``, it recomputes the largest empty circle of the formation (in
spacings, ``swarm_mj.metrics.coverage.largest_empty_circle``, the check ``empty_circle``) at every
``--every`` seconds of kept samples from ``--complete`` (when the new shape is complete) to
``--until``, on the region the run recorded at each sample, and prints the fill time: from
``--complete`` to the first sample from which it stays at or under ``--bound`` spacings up to
``--until`` (the run's own ``metric_empty_circle`` is evaluated only every 2 s). One region per
run (the saved arrays hold the first group's), a circle or an ellipse.
"""

from __future__ import annotations

import argparse

from swarm_mj.geometry import regions
from swarm_mj.metrics import coverage as cv
from swarm_mj.outputs.arrays import load_run


def fill_time(path: str, complete: float, until: float, every: float, bound: float,
              verbose: bool = False) -> float | None:
    """Seconds from ``complete`` until the empty circle stays <= ``bound``; None if it never does."""
    run = load_run(path)
    times, positions, region = run.times, run.positions, run.region
    refs, active = run.ref_positions, run.active
    stride = max(1, int(round(every / (times[1] - times[0]))))
    settled: float | None = None
    for k in range(0, len(times), stride):
        t = float(times[k])
        if t < complete - 1e-9 or t > until + 1e-9:
            continue
        a, b, _, _, angle = region[k]  # m, m, the inner radii (none here), rad
        lec = cv.largest_empty_circle(regions.ellipse(a, b, angle), positions[k][active[k]] - refs[k])
        if verbose:
            print(f"  t = {t:8.2f} s  a = {a:7.2f} m  b = {b:7.2f} m  empty circle {lec:5.2f}")
        if lec > bound:
            settled = None
        elif settled is None:
            settled = t
    return None if settled is None else settled - complete


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="arrays saved with swarm-mj run --save")
    ap.add_argument("--complete", type=float, required=True, help="time the new shape is complete, s")
    ap.add_argument("--until", type=float, required=True, help="last time read, s (the check's)")
    ap.add_argument("--every", type=float, default=0.5, help="seconds between the samples read")
    ap.add_argument("--bound", type=float, default=1.8, help="empty-circle bound, spacings")
    ap.add_argument("--verbose", action="store_true", help="print every sample read")
    args = ap.parse_args()
    for path in args.runs:
        t = fill_time(path, args.complete, args.until, args.every, args.bound, args.verbose)
        print(f"{path}: " + ("not filled by --until" if t is None else f"filled {t:.2f} s after the shape"
                             f" was complete (empty circle <= {args.bound:g} from then to {args.until:g} s)"))


if __name__ == "__main__":
    main()
