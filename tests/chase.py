"""A closed loop of two robots and a shrinking region, for tests of the control law (no MuJoCo)."""

from __future__ import annotations

import numpy as np

from swarm_mj.geometry import regions
from swarm_mj.law import paper as ctl


def chase(params, step, rate=1.7, seconds=2.5, dt=0.01):
    """Closest approach of two robots 1.1 m apart on a line through a circle whose boundary sweeps
    in at ``rate`` m/s, the front one just inside, the other just outside (the circle's return in
    narrow_space at 1,000 robots); exact double-integrator steps, no network, no MuJoCo."""
    p = np.array([[4.0, 0.0], [5.1, 0.0]])
    v = np.array([[-rate, 0.0], [-rate, 0.0]])
    state = ctl.initial_state(params, 2)
    closest = np.inf
    for k in range(int(round(seconds / dt))):
        obs = ctl.Observation(p, v, np.zeros(2), np.zeros(2), regions.circle(4.5 - rate * k * dt),
                              np.ones(2, bool))
        out, state = step(params, state, obs, dt)
        u = np.clip(out.u, -30.0, 30.0)  # the actuators' bound, m/s^2 for 1 kg
        p, v = p + v * dt + 0.5 * u * dt * dt, v + u * dt
        closest = min(closest, float(np.linalg.norm(p[0] - p[1])))
    return closest
