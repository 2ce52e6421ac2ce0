"""The law's named presets: the paper as written and the shipped law, selectable from a scenario."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from swarm_mj import PRESETS, ControllerParams, ScenarioError, load_scenario, parse_scenario
from swarm_mj.geometry import regions
from swarm_mj.law import paper as ctl
from swarm_mj.law import paper_compiled as compiled
from swarm_mj.law.presets import PAPER_LITERAL, SHIPPED, differences, format_differences


def test_shipped_is_the_default_law():
    assert SHIPPED == ControllerParams()
    assert load_scenario("smoke").controller == SHIPPED  # a scenario without a controller section


def test_paper_literal_is_the_paper_as_written():
    p = PAPER_LITERAL
    assert (p.k_g, p.k_v, p.beta, p.k_q, p.gamma, p.k_F) == (1.4, 1.3, 0.8, 2.0, 1.0, 0.5)  # §4
    assert p.shape_mode == "force" and p.apf_mode == "force"  # eq. (20): both terms in u_i
    assert p.shape_accel_max == math.inf  # eq. (7) unbounded
    assert p.range_mode == "fixed"
    assert not (p.boundary_images or p.apf_outside_yields or p.apf_scales_with_range)
    assert p.apf_taper == 0.0 and p.network


def test_differences_lists_exactly_the_fields_that_differ():
    diff = differences(SHIPPED, PAPER_LITERAL)
    names = [name for name, _, _ in diff]
    for f in dataclasses.fields(ControllerParams):
        same = getattr(SHIPPED, f.name) == getattr(PAPER_LITERAL, f.name)
        assert (f.name in names) != same, f.name
    assert differences(SHIPPED, SHIPPED) == []
    table = format_differences()
    assert all(name in table for name in names) and "rbf_width" not in table


def test_paper_literals_force_law_is_eq_20_with_the_network_at_zero():
    """With zero weights and no neighbours, u_i = -k_v e_is - k_g grad G_i (eq. 15, 20)."""
    params = PAPER_LITERAL
    shape = regions.circle(2.0)
    p = np.array([[5.0, 0.0], [0.0, -7.0]])  # far apart: no APF, no consensus
    v = np.array([[0.5, -0.2], [0.0, 1.0]])
    v_r = np.array([1.0, 0.0])
    obs = ctl.Observation(p, v, np.zeros(2), v_r, shape, np.ones(2, bool))
    out, _ = ctl.step(params, ctl.initial_state(params, 2), obs, 0.01)
    grad = regions.potential_gradient(shape, p, params.objective_scale)  # eq. (6), p_r = 0
    expected = -params.k_v * params.beta * (v - v_r) - params.k_g * grad
    np.testing.assert_allclose(out.u, expected, rtol=1e-12, atol=1e-12)


def test_the_compiled_step_matches_the_reference_under_paper_literal():
    rng = np.random.default_rng(100)
    params = PAPER_LITERAL
    p = rng.uniform(-6.0, 6.0, (30, 2))
    v = rng.uniform(-2.0, 2.0, (30, 2))
    obs = ctl.Observation(p, v, np.zeros(2), np.array([1.0, 0.0]), regions.ellipse(4.0, 2.0),
                          np.ones(30, bool))
    state = ctl.initial_state(params, 30)
    state = ctl.ControllerState(rng.normal(0.0, 0.3, state.weights.shape))
    ref, ref_state = ctl.step(params, state, obs, 0.01)
    got, got_state = compiled.step(params, state, obs, 0.01)
    np.testing.assert_allclose(got.u, ref.u, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(got_state.weights, ref_state.weights, rtol=1e-10, atol=1e-12)


SCENARIO = """
robots: {count: 4, radius: 0.2, mass: 1.0, force_limit: 30.0}
initial: {center: [0.0, 0.0], size: [8.0, 8.0], speed_max: 0.5, min_separation: 1.0}
regions: [{start: 0.0, shape: circle, radius: 3.0}]
controller: {preset: paper_literal, k_v: 2.0}
simulation: {duration: 0.2}
"""


def test_a_scenario_picks_a_preset_and_overrides_its_values():
    s = parse_scenario(SCENARIO, "p.yaml")
    assert s.controller == dataclasses.replace(PAPER_LITERAL, k_v=2.0)


def test_the_command_lines_set_picks_a_preset():
    s = load_scenario("smoke", {"controller.preset": "paper_literal"})
    assert s.controller.shape_mode == "force" and s.controller.k_v == 1.3
    assert load_scenario("smoke", {"controller.preset": "shipped"}).controller.shape_mode == "velocity"


def test_an_unknown_preset_is_one_line_naming_the_key_and_the_choices():
    bad = SCENARIO.replace("paper_literal", "paper_literally")
    with pytest.raises(ScenarioError, match=r"p\.yaml:5: controller\.preset: 'paper_literally' is not a "
                       r"preset; use one of 'shipped', 'paper_literal'"):
        parse_scenario(bad, "p.yaml")


def test_presets_are_public_and_named():
    assert set(PRESETS) == {"shipped", "paper_literal"}
    assert PRESETS["paper_literal"] is PAPER_LITERAL


def test_the_presets_command_prints_every_difference(capsys):
    from swarm_mj.cli import main

    assert main(["presets"]) == 0
    out = capsys.readouterr().out
    assert "shipped, paper_literal" in out
    for name, shipped, literal in differences(SHIPPED, PAPER_LITERAL):
        row = next(line for line in out.splitlines() if line.startswith(name + " "))
        assert repr(shipped) in row and repr(literal) in row
