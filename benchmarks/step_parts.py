"""The per-physics-step path, numpy reference against the compiled kernels, part by part.

Times each part of the step loop's per-physics-step work (the plant's forces, the guard, the
contact tally) both ways on one loop state, interleaved step by step so that load on a shared
machine slows both alike; prints CPU microseconds per physics step. The state is the packed bench
swarm (``swarm_mj.studies.bench.scaled_scenario(n, s, packed=True)``) after ``settle`` seconds.

    python benchmarks/step_parts.py            # 100, 1,000 and 10,000 robots
    python benchmarks/step_parts.py 100 1000
"""

from __future__ import annotations

import sys
import time

from swarm_mj.plant.kernels import speeds_within, tally_contacts
from swarm_mj.run.loop import Simulation
from swarm_mj.studies.bench import scaled_scenario


def measure(n: int, settle: float, reps: int) -> str:
    sim = Simulation(scaled_scenario(n, settle, packed=True))
    run = sim.run()  # at 1,000 robots the packed swarm diverges near t = 0.9 s: its last state then
    d, idx, plant, mass = sim.data, sim.index, sim.plant, sim.scenario.robots.mass
    qvel, qfrc, dof, owner = d.qvel, d.qfrc_applied, idx.dof, idx.geom_robot
    active, inert, damping = sim.active, sim.inert, sim.damping
    limit = sim.scenario.simulation.speed_limit

    def old_plant(t: float) -> None:  # the loop's numpy path before the kernels
        v_now = d.qvel[idx.dof]
        accel = plant.accel(t, v_now)
        if not active.all():
            accel[~active] = 0.0
            accel[inert] = -damping[inert, None] * v_now[inert]
        d.qfrc_applied[idx.dof] = mass * accel

    def new_plant(t: float) -> None:
        sim.plant_kernel.write(qfrc, qvel, dof, t, active, inert, damping)

    def old_guard(t: float) -> bool:
        return bool(d.qvel.max() <= limit and -d.qvel.min() <= limit)

    def new_guard(t: float) -> bool:
        return speeds_within(qvel, dof, limit)  # norms since issue #13's seventh session

    def old_contacts(t: float) -> None:
        if d.ncon:
            sim._contacts()
            sim._normal_force()

    def new_contacts(t: float) -> None:
        if d.ncon:
            con = d.contact
            tally_contacts(con.geom, con.efc_address, d.efc_force, owner)

    out = []
    for name, old, new in (("plant", old_plant, new_plant), ("guard", old_guard, new_guard),
                           ("contacts", old_contacts, new_contacts)):
        t_old = t_new = 0.0
        for r in range(reps):
            t = r * sim.scenario.simulation.timestep
            a = time.process_time()
            old(t)
            b = time.process_time()
            new(t)
            c = time.process_time()
            t_old += b - a
            t_new += c - b
        out.append(f"{name} {t_old / reps * 1e6:.1f} -> {t_new / reps * 1e6:.1f} us")
    return (f"{n} robots, {d.ncon} contacts ({run.status} at t = {d.time:.2f} s): "
            + "; ".join(out))


def main(argv: list[str]) -> int:
    sizes = [int(a) for a in argv] or [100, 1000, 10000]
    for n in sizes:
        # the packed swarm is in contact after about 1 s; 10,000 robots are timed near the start
        # (the kernels' cost does not depend on the state's values, only on the contact count)
        print(measure(n, 1.5 if n < 10000 else 0.02, 3000 if n < 10000 else 300), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
