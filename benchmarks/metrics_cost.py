"""One sample of the metrics, numpy reference against the compiled kernel, in CPU time.

Runs the bench's narrow-space start (``swarm_mj.studies.bench.scaled_scenario(n, seconds)``) and keeps the
inputs of its last few samples, then times ``MetricSampler.sample`` on them with the numpy path
(``compiled=False``, the code before metric_kernels) and the compiled one, interleaved batch by
batch in one process so that load on a shared machine slows both alike. Coverage is not due in
the timed calls (it is evaluated every 2 s of simulated time); its cost per evaluation on the last
sample is printed after, once with numpy's nearest-neighbour searches (``neighbors.nearest_distance``,
``coverage.reference_knn_radius``, ``coverage.disc_share_reference``: the searches before the
kernels) and once with the compiled ones.
Prints CPU microseconds per sample (one control step) and per physics step, and milliseconds per
coverage evaluation.

    python benchmarks/metrics_cost.py                 # 100, 1,000 and 10,000 robots
    python benchmarks/metrics_cost.py 100 1000
"""

from __future__ import annotations

import statistics
import sys
import time

import numpy as np

from swarm_mj.geometry.neighbors import nearest_distance
from swarm_mj.metrics import coverage as cv
from swarm_mj.metrics.sampler import MetricSampler
from swarm_mj.run.loop import Simulation
from swarm_mj.studies.bench import scaled_scenario

SECONDS = 0.5  # simulated before the samples are taken, s
KEEP = 3  # samples kept from the end of the run


def capture(n: int) -> tuple[Simulation, list[tuple[object, ...]]]:
    sim = Simulation(scaled_scenario(n, SECONDS))
    kept: list[tuple[object, ...]] = []
    original = sim.metrics.sample

    def recording(*args: object, **kwargs: object) -> dict[str, float]:
        kept.append((args, dict(kwargs)))
        del kept[:-KEEP]
        return original(*args, **kwargs)

    sim.metrics.sample = recording  # type: ignore[method-assign]
    assert sim.run().status == "completed"
    return sim, kept


def measure(n: int, reps: int) -> str:
    sim, kept = capture(n)
    samplers = {name: MetricSampler(sim.scenario, sim.params, sim.plant, sim.group, compiled=c)
                for name, c in (("numpy", False), ("compiled", True))}
    for s in samplers.values():
        s.coverage_every = 10**9  # only the first call below evaluates coverage
        s.checkpoints = set()
        args, kwargs = kept[0]
        s.sample(*args, **{**kwargs, "last": False})
    batch = max(1, 2000 // n)
    times: dict[str, list[float]] = {name: [] for name in samplers}
    for _ in range(reps):
        for name, s in samplers.items():
            for args, kwargs in kept:
                kw = {**kwargs, "last": False}
                t0 = time.process_time()
                for _ in range(batch):
                    s.sample(*args, **kw)
                times[name].append((time.process_time() - t0) / batch)
    every = sim.control_every
    per = {name: statistics.median(ts) * 1e6 for name, ts in times.items()}
    # coverage (evaluated every COVERAGE_PERIOD of simulated time): numpy's searches against the kernels
    args, _ = kept[-1]
    t, _, shapes, refs, _, p, _, active, label, merge_start = args[:10]
    cov = {}
    compiled = (cv.nearest_distance, cv.kth_nearest, cv.disc_shares)
    for name, searches in (("numpy", NUMPY_SEARCHES), ("compiled", compiled)):
        cv.nearest_distance, cv.kth_nearest, cv.disc_shares = searches
        try:
            cv._grid.cache_clear()  # each evaluation builds its grid (then shared by its two metrics)
            t0 = time.process_time()
            samplers["compiled"]._evaluate_coverage(shapes, refs, p, active, label, merge_start)
            cov[name] = (time.process_time() - t0) * 1e3
        finally:
            cv.nearest_distance, cv.kth_nearest, cv.disc_shares = compiled
    return (f"{n:>6} robots | per sample: numpy {per['numpy']:7.1f} us "
            f"({per['numpy'] / every:6.1f} per physics step), "
            f"compiled {per['compiled']:6.1f} us ({per['compiled'] / every:5.1f}), "
            f"x{per['numpy'] / per['compiled']:.1f} | coverage: numpy {cov['numpy']:7.0f} ms, "
            f"compiled {cov['compiled']:5.0f} ms")


def _numpy_nearest(points, sites, cell, cap=None):  # type: ignore[no-untyped-def]
    d = nearest_distance(points, sites, cell)
    return d if cap is None else np.minimum(d, cap)


NUMPY_SEARCHES = (_numpy_nearest, lambda p, k: cv.reference_knn_radius(p, k),
                  lambda shape, p, r_k, disc: cv.disc_share_reference(shape, p, r_k))


def main(argv: list[str]) -> int:
    sizes = [int(a) for a in argv] or [100, 1000, 10000]
    for n in sizes:
        print(measure(n, reps=15 if n < 10000 else 5), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
