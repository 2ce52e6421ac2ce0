"""The plant's f_i and w_i against the formulas of the paper's §4, typed here from its text.

Paper, §4: "The disturbances are set as w_i(t) = tau_i [0.1 cos(5t) sin(6t) + 0.2 sin(9t),
0.1 cos(3t) sin(6t) + 0.2 (cos(8t))^2]^T, where tau_i is a random number between 0 and 1. The
unknown nonlinear dynamics are defined as f_i(t) = [0.02 v_ix^2 + 0.1 v_iy^3, 0.01 v_ix +
0.03 v_ix^2 v_iy^2]^T."

The references below are written with ``math`` on scalars, one robot at a time, not with the
package's vectorised code.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from swarm_mj import load_scenario
from swarm_mj.plant.forces import DISTURBANCE_MODELS, DYNAMICS_MODELS, Plant

# velocities chosen so that every term matters and no two powers coincide (|v| != 0, 1)
VELOCITIES = [(1.5, -2.0), (-0.7, 3.0), (2.5, 0.4), (-3.2, -1.3)]
# times chosen so that a wrong frequency in any of the five harmonics changes w
TIMES = [0.0, 0.3, 1.1, 2.7, 7.45]
TAU = [0.0, 0.25, 0.9, 0.6]


def paper_f(vx: float, vy: float) -> tuple[float, float]:
    return 0.02 * vx**2 + 0.1 * vy**3, 0.01 * vx + 0.03 * vx**2 * vy**2


def paper_w(t: float, tau: float) -> tuple[float, float]:
    return (tau * (0.1 * math.cos(5 * t) * math.sin(6 * t) + 0.2 * math.sin(9 * t)),
            tau * (0.1 * math.cos(3 * t) * math.sin(6 * t) + 0.2 * math.cos(8 * t) ** 2))


def paper_plant(tau=TAU, **w_params) -> Plant:
    return Plant("paper", {}, "paper", w_params, np.asarray(tau, dtype=float))


def test_f_is_the_papers_section_4_dynamics_at_chosen_velocities():
    v = np.array(VELOCITIES)
    f = paper_plant().f(v)
    assert f.shape == (len(v), 2)
    for (vx, vy), fi in zip(VELOCITIES, f, strict=True):
        assert fi.tolist() == pytest.approx(paper_f(vx, vy), rel=1e-14, abs=0.0)


def test_f_hand_values():
    # v = (2, -1): f = (0.02*4 + 0.1*(-1), 0.01*2 + 0.03*4*1) = (-0.02, 0.14)
    # v = (-1, 2): f = (0.02*1 + 0.1*8,   -0.01 + 0.03*1*4)  = (0.82, 0.11)
    f = paper_plant(tau=[0.5, 0.5]).f(np.array([[2.0, -1.0], [-1.0, 2.0]]))
    np.testing.assert_allclose(f, [[-0.02, 0.14], [0.82, 0.11]], rtol=1e-12)


@pytest.mark.parametrize("t", TIMES)
def test_w_is_the_papers_section_4_disturbance_at_chosen_times(t):
    w = paper_plant().w(t)
    assert w.shape == (len(TAU), 2)
    for tau, wi in zip(TAU, w, strict=True):
        assert wi.tolist() == pytest.approx(paper_w(t, tau), rel=1e-13, abs=1e-15)


def test_w_hand_values():
    # t = pi/2: cos(5t) = 0, sin(9t) = 1, cos(3t) = 0, cos(8t) = 1 -> w = tau (0.2, 0.2)
    np.testing.assert_allclose(paper_plant(tau=[1.0, 0.5]).w(math.pi / 2), [[0.2, 0.2], [0.1, 0.1]],
                               atol=1e-15)
    # t = pi/12: cos(5t) = cos(75 deg), sin(6t) = 1, sin(9t) = sin(135 deg), cos(3t) = cos(45 deg),
    # cos(8t) = cos(120 deg) = -1/2
    s2 = math.sqrt(2.0) / 2.0
    wx = 0.1 * (math.sqrt(6) - math.sqrt(2)) / 4 + 0.2 * s2
    wy = 0.1 * s2 + 0.2 * 0.25
    np.testing.assert_allclose(paper_plant(tau=[1.0]).w(math.pi / 12), [[wx, wy]], rtol=1e-13)


def test_w_is_bounded_by_w_M_and_scales_with_amplitude():
    # |w_i| <= w_M (eq. 2): each component of the bracket is at most 0.1 + 0.2 in magnitude
    ts = np.linspace(0.0, 20.0, 2001)
    w = np.array([paper_plant(tau=[1.0]).w(t)[0] for t in ts])
    assert np.abs(w).max() <= 0.3 + 1e-12
    assert w[:, 1].min() >= -0.1 - 1e-12  # the y bracket's cos^2 term is never negative
    half = paper_plant(tau=[1.0], amplitude=0.5)
    np.testing.assert_allclose(half.w(1.1), 0.5 * np.array([paper_w(1.1, 1.0)]), rtol=1e-13)


def test_accel_is_f_plus_w_and_the_other_models_are_what_they_say():
    v = np.array(VELOCITIES)
    for t in (0.3, 2.7):
        expected = [np.add(paper_f(*vi), paper_w(t, tau)) for vi, tau in zip(VELOCITIES, TAU, strict=True)]
        np.testing.assert_allclose(paper_plant().accel(t, v), expected, rtol=1e-13, atol=1e-15)
    tau = np.array([0.3, 0.8, 0.1, 0.5])
    drag = Plant("linear_drag", {"c": 0.7}, "none", {}, tau)
    np.testing.assert_allclose(drag.accel(1.0, v), -0.7 * v, rtol=1e-15)
    np.testing.assert_allclose(Plant("linear_drag", {}, "none", {}, tau).f(v), -0.1 * v, rtol=1e-15)
    free = Plant("none", {}, "none", {}, tau)
    for out in (free.f(v), free.w(1.0), free.accel(1.0, v)):
        assert out.shape == v.shape
        np.testing.assert_array_equal(out, 0.0)
    # coefficients override the paper's one by one
    scaled = Plant("paper", {"c_yyy": 0.0}, "none", {}, tau)
    np.testing.assert_allclose(scaled.f(v)[:, 0], 0.02 * v[:, 0] ** 2, rtol=1e-14)
    assert set(DYNAMICS_MODELS) == {"paper", "linear_drag", "none"}
    assert set(DISTURBANCE_MODELS) == {"paper", "none"}


def test_shipped_scenarios_use_the_papers_plant():
    from pathlib import Path

    sc = load_scenario(Path(__file__).resolve().parents[2] / "scenarios" / "narrow_space.yaml")
    pl = sc.plant
    plant = Plant(pl.dynamics.model, pl.dynamics.params, pl.disturbance.model, pl.disturbance.params,
                  np.array([0.4]))
    np.testing.assert_allclose(plant.f(np.array([[1.5, -2.0]])), [paper_f(1.5, -2.0)], rtol=1e-14)
    np.testing.assert_allclose(plant.w(1.1), [paper_w(1.1, 0.4)], rtol=1e-13)
