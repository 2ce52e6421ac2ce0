"""A plain swarm law for swarm_mj: region attraction + repulsion + velocity consensus, in numpy."""
import numpy as np

from swarm_mj.geometry import regions


class SimpleController:
    """Track v_r + a pull into the region + a push from neighbours, and agree with neighbours."""

    sensing_range = 3.0  # m: the robots sense nothing farther

    def reset(self, n_robots, robot, dt):
        self.mass = robot.mass  # kg, nominal

    def step(self, sensed, dt):
        p, v = sensed.positions, sensed.velocities  # (N, 2) each; row i is robot i's own state
        target = sensed.ref_velocity_of().copy()  # each robot's region velocity v_r, m/s
        for members, shape, p_r, _ in sensed.regions():  # pull toward the region, at most 2 m/s
            pull = -2.0 * regions.potential_gradient(shape, p[members] - p_r)
            size = np.maximum(np.linalg.norm(pull, axis=1, keepdims=True), 1e-9)
            target[members] += pull * np.minimum(1.0, 2.0 / size)
        i, j = sensed.neighbors(1.4)  # push apart neighbours within 1.4 m
        d = p[i] - p[j]
        dist = np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
        np.add.at(target, i, 0.6 * (1.4 - dist) * d / dist)
        i, j = sensed.neighbors()  # velocity consensus with every robot sensed
        consensus = np.zeros_like(v)
        np.add.at(consensus, i, v[j] - v[i])
        count = np.maximum(np.bincount(i, minlength=len(v)), 1)[:, None]
        return self.mass * (8.0 * (target - v) + 2.0 * consensus / count)  # forces, N
