from __future__ import annotations

import numpy as np
import pytest

from swarm_mj import load_scenario, run_scenario
from swarm_mj.geometry import regions
from swarm_mj.law.api import RobotInfo, Sensed
from swarm_mj.law.cheah2009 import Cheah2009Controller, Cheah2009Params, interaction, region_error


def test_region_error_is_eq_7_for_a_circle_zero_inside_and_pointing_out():
    rng = np.random.default_rng(0)
    radius, k = 4.0, 1.7
    q = rng.uniform(-9, 9, (200, 2))
    got = region_error(Cheah2009Params(k_region=k), regions.circle(radius), q)
    # f = (|q|^2 - R^2) / (2R) (the unit-gradient scaling of eq. 36), grad f = q / R
    f = (np.sum(q**2, axis=1) - radius**2) / (2 * radius)
    want = k * np.maximum(0.0, f)[:, None] * q / radius
    assert np.allclose(got, want, rtol=1e-12, atol=1e-12)
    inside = np.linalg.norm(q, axis=1) <= radius
    assert inside.any() and (~inside).any()
    assert np.all(got[inside] == 0.0)
    assert np.all(np.einsum("nk,nk->n", got[~inside], q[~inside]) > 0)  # x'_r = -alpha xi points in


def test_interaction_is_eq_12_and_the_pair_forces_cancel():
    r = 1.5
    p = np.array([[0.0, 0.0], [1.0, 0.0]])
    i, j = np.array([0, 1]), np.array([1, 0])
    rho = interaction(2.0, r, p, i, p[j])
    # g = r^2 - d^2 = 1.25, d g / d(p_0 - p_1) = -2 (p_0 - p_1) = (2, 0): rho_0 = k g (2, 0)
    assert np.allclose(rho, [[2.0 * 1.25 * 2.0, 0.0], [-2.0 * 1.25 * 2.0, 0.0]])
    rng = np.random.default_rng(1)
    p = rng.uniform(-3, 3, (40, 2))
    a, b = np.nonzero(np.linalg.norm(p[:, None] - p[None, :], axis=2) <= 2 * r)
    keep = a != b
    rho = interaction(1.0, r, p, a[keep], p[b[keep]])
    assert np.allclose(rho.sum(axis=0), 0.0, atol=1e-9)  # bidirectional: sum_i Delta rho_i = 0
    far = np.array([[0.0, 0.0], [r + 1e-9, 0.0]])
    assert np.all(interaction(1.0, r, far, i, far[j]) == 0.0)  # nothing at or beyond r


def test_on_the_papers_own_plant_the_sliding_vector_vanishes_and_the_estimates_converge():
    # Cheah et al.'s eq. (34), M x'' + beta x' = u, with M = 1 kg and beta = 0.5 N s/m, one robot in a
    # circle moving along the paper's path x_o = (t, 2 sin t): the regressor Y = [x''_r, x'_r] is then
    # exact, so eq. (20)-(21) must drive s_i to zero and, the path exciting both columns, theta_hat
    # to [M, beta] from the paper's initial [0.5, 0].
    mass, beta, dt = 1.0, 0.5, 0.002
    law = Cheah2009Controller(Cheah2009Params(min_distance=0.3, adapt_rate=2.0))
    law.reset(1, RobotInfo(mass, 0.1, 1e6), dt)
    p, v = np.array([[0.0, 0.0]]), np.array([[1.0, 2.0]])
    s_norm, inside = [], []
    for k in range(int(40.0 / dt)):
        t = k * dt
        p_o, v_o = np.array([[t, 2 * np.sin(t)]]), np.array([[1.0, 2 * np.cos(t)]])
        sensed = Sensed(t, p, v, np.ones(1, bool), np.zeros(1, dtype=np.int64), (regions.circle(1.5),),
                        p_o, v_o)
        u = law.step(sensed, dt)
        s_norm.append(float(np.linalg.norm(v - v_o)))  # no region or pair term inside: s = v - v_o
        inside.append(float(np.linalg.norm(p - p_o)) <= 1.5)
        v = v + dt * (u - beta * v) / mass
        p = p + dt * v
    assert all(inside)
    assert max(s_norm[-5000:]) < 0.01  # the last 10 s
    assert law.theta[0] == pytest.approx([mass, beta], abs=0.05)


def test_the_baseline_forms_the_smoke_swarm_and_reports_no_network_metrics():
    # 12 robots, a third of them inside at the start, gather into the moving 3 m circle and follow it
    # through the ellipse and back (on the boundary a robot pressed by its neighbours sits where the
    # region's pull balances their push, a little outside, so the share inside is not always 1)
    result = run_scenario(load_scenario("smoke"), dynamics="ideal", controller="cheah2009")
    assert result.status == "completed"
    inside, t = result.metrics["inside_fraction"], result.times
    assert inside[0] < 0.5 and result.metrics["max_violation"][0] > 3.0
    assert np.mean(inside[t >= 4.0]) > 0.85
    assert np.max(result.metrics["max_violation"][t >= 4.0]) < 1.0  # m, against a 3 m region
    assert np.all(np.isnan(result.metrics["estimation_error"]))
