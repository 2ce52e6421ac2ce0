"""The compiled per-physics-step kernels against their readable numpy references.

``swarm_mj.plant.forces.Plant.accel`` (with the step loop's failure rules), the guard's
``qvel.max() <= limit and -qvel.min() <= limit`` and the loop's contact counts and normal force
(``Simulation._contacts``, ``Simulation._normal_force``) are the references.
"""

from __future__ import annotations

import itertools

import mujoco
import numpy as np
import pytest

from swarm_mj import load_scenario
from swarm_mj.plant.forces import DISTURBANCE_MODELS, DYNAMICS_MODELS, Plant
from swarm_mj.plant.kernels import (
    DISTURBANCE_KERNELS,
    DYNAMICS_KERNELS,
    PlantKernel,
    speeds_within,
    tally_contacts,
)
from swarm_mj.run.loop import Simulation

# Parameters off the defaults, so that a coefficient read from the wrong slot shows.
PARAMS = {"paper": {"c_xx": 0.03, "c_yyy": -0.07, "c_x": 0.2, "c_xxyy": 0.011},
          "linear_drag": {"c": 0.35}, "none": {}}
W_PARAMS = {"paper": {"amplitude": 1.7}, "none": {}}


def _reference_forces(plant, mass, t, v, active, inert, damping):
    """The step loop's numpy rule before the kernel: m (f + w), zero for the failed, damping inert."""
    accel = plant.accel(t, v)
    accel[~active] = 0.0
    accel[inert] = -damping[inert, None] * v[inert]
    return mass * accel


def test_every_named_model_has_a_kernel():
    assert set(DYNAMICS_KERNELS) == set(DYNAMICS_MODELS)
    assert set(DISTURBANCE_KERNELS) == set(DISTURBANCE_MODELS)


@pytest.mark.parametrize(("dynamics", "disturbance"),
                         list(itertools.product(DYNAMICS_MODELS, DISTURBANCE_MODELS)))
@pytest.mark.parametrize("defaults", [True, False])
def test_the_kernel_writes_the_reference_forces(dynamics, disturbance, defaults):
    rng = np.random.default_rng(7)
    n, mass = 64, 1.3
    tau = rng.uniform(0.0, 1.0, n)
    plant = Plant(dynamics, {} if defaults else PARAMS[dynamics], disturbance,
                  {} if defaults else W_PARAMS[disturbance], tau)
    kernel = PlantKernel(plant, mass)
    # dofs scattered over a longer qvel (as if other joints sat between the robots'), in both orders
    nv = 3 * n
    dof = rng.permutation(nv)[: 2 * n].reshape(n, 2).astype(np.int64)
    active = np.ones(n, dtype=bool)
    inert = np.zeros(n, dtype=bool)
    damping = np.zeros(n)
    for t in (0.0, 0.37, 2.9, 31.25):
        qvel = rng.normal(0.0, 3.0, nv)
        qvel[dof[0]] = (0.0, -0.0)
        qvel[dof[1]] = (40.0, -25.0)  # where the cubic terms dominate
        qfrc = np.full(nv, np.nan)
        kernel.write(qfrc, qvel, dof, t, active, inert, damping)
        want = _reference_forces(plant, mass, t, qvel[dof], active, inert, damping)
        np.testing.assert_allclose(qfrc[dof], want, rtol=1e-12, atol=1e-300)
        others = np.setdiff1d(np.arange(nv), dof.ravel())
        assert np.all(np.isnan(qfrc[others]))  # only the robots' dofs are written


def test_failed_robots_get_no_drive_and_inert_ones_their_damping():
    rng = np.random.default_rng(3)
    n, mass = 40, 2.0
    plant = Plant("paper", {}, "paper", {}, rng.uniform(0.0, 1.0, n))
    kernel = PlantKernel(plant, mass)
    dof = np.arange(2 * n, dtype=np.int64).reshape(n, 2)
    active = rng.uniform(size=n) < 0.5
    inert = ~active & (rng.uniform(size=n) < 0.5)
    damping = np.where(inert, rng.uniform(0.5, 4.0, n), 0.0)
    qvel = rng.normal(0.0, 2.0, 2 * n)
    qfrc = np.zeros(2 * n)
    kernel.write(qfrc, qvel, dof, 1.234, active, inert, damping)
    f = qfrc.reshape(n, 2)
    v = qvel.reshape(n, 2)
    assert np.all(f[~active & ~inert] == 0.0)
    np.testing.assert_allclose(f[inert], -mass * damping[inert, None] * v[inert], rtol=1e-15)
    np.testing.assert_allclose(f, _reference_forces(plant, mass, 1.234, v, active, inert, damping),
                               rtol=1e-12, atol=1e-300)


@pytest.mark.parametrize("bad", [None, (3.0, 4.0), (-3.0, -4.0), (3.0, 4.0 + 1e-12), (3.6, 3.6),
                                 (np.nan, 0.0), (0.0, np.inf), (-np.inf, 0.0)])
def test_the_guard_bounds_each_robots_speed(bad):
    limit = 5.0
    rng = np.random.default_rng(1)
    qvel = rng.uniform(-0.7 * limit, 0.7 * limit, 200)  # every norm within 0.99 of the limit
    dof = rng.permutation(200).reshape(100, 2)  # any layout of the robots' dofs
    if bad is not None:
        qvel[dof[61]] = bad
    reference = bool(np.all(np.hypot(qvel[dof[:, 0]], qvel[dof[:, 1]]) <= limit))
    assert speeds_within(qvel, dof, limit) is reference
    # exactly 5 m/s passes; 3.6 on both axes (each within the limit, 5.09 in norm), NaN and inf fail
    assert reference is (bad is None or bad in [(3.0, 4.0), (-3.0, -4.0)])


def test_contact_tally_matches_the_loops_reference_on_robot_and_wall_contacts():
    sim = Simulation(load_scenario("tight_gap"), dynamics="contact")
    m, d, idx = sim.model, sim.data, sim.index
    r = load_scenario("tight_gap").robots.radius
    p = np.array([[-8.0 + 3.0 * i, 0.0] for i in range(12)])  # apart: no contact
    p[1] = p[0] + (1.5 * r, 0.0)  # overlapping pairs
    p[3] = p[2] + (0.0, 1.9 * r)
    p[5] = (24.0 + 0.5 * r, 2.0 + 0.2 * r)  # into the upper wall
    p[6] = (25.0, -2.0 - 0.5 * r)  # into the lower wall
    p[7] = p[6] + (1.2 * r, 0.0)  # and into a robot at the wall
    d.qpos[idx.qpos] = p
    d.qvel[:] = 0.0
    mujoco.mj_forward(m, d)
    assert d.ncon == 6
    rr, rw, force = tally_contacts(d.contact.geom, d.contact.efc_address, d.efc_force, idx.geom_robot)
    assert (rr, rw) == sim._contacts() == (3, 3)
    assert force > 0.0
    assert force == pytest.approx(sim._normal_force(), rel=1e-12)
