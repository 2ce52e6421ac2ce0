"""Pillars: validated in the scenario, built in the MJCF, sensed by the APF, counted by the metrics."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest

from swarm_mj import load_scenario, parse_scenario, run_scenario
from swarm_mj.geometry import regions
from swarm_mj.law import paper as ctl
from swarm_mj.world.model import build_spec, compiled_model, index_model

ROOT = Path(__file__).resolve().parents[2]

PILLARS = """
robots: {count: 3, radius: 0.25, mass: 1.0, force_limit: 12.0}
initial: {size: [10.0, 10.0], min_separation: 1.0}
regions: [{start: 0.0, shape: circle, radius: 4.0}]
obstacles:
  - {center: [20.0, 5.0], radius: 0.7}
  - field: {rows: 2, cols: 3, spacing: [4.0, 3.0], radius: 0.4, origin: [30.0, -1.0], stagger: true}
"""

# One robot whose region carries it at 1 m/s along y = 0 through a pillar just off that line: the
# pillar must be got around (the region, radius 1.5 m, does not fit beside it on one side alone).
HEAD_ON = """
robots: {count: 1, radius: 0.2, mass: 1.0, force_limit: 30.0}
initial: {center: [0.0, 0.0], size: [1.0, 1.0], speed_max: 0.0, min_separation: 0.0}
reference: {position: [0.0, 0.0], velocity: [1.0, 0.0]}
regions: [{start: 0.0, shape: circle, radius: 1.5}]
obstacles:
  - {center: [8.0, 0.1], radius: 0.5}
simulation: {timestep: 0.002, control_period: 0.01, duration: 16.0}
"""


def _push_by_hand(params, p, q, radius):
    """eq. (9)-(12) at the nearest surface point, written out: 2 k_q c / s^3 along the normal."""
    d = np.asarray(p, float) - np.asarray(q, float)
    s = np.linalg.norm(d) - radius
    return 2.0 * params.k_q * params.apf_c / max(s, params.min_distance) ** 3 * d / np.linalg.norm(d)


def test_fields_expand_row_by_row_with_the_stagger():
    sc = parse_scenario(PILLARS, "p.yaml")
    assert sc.pillars() == ((20.0, 5.0, 0.7), (30.0, -1.0, 0.4), (34.0, -1.0, 0.4), (38.0, -1.0, 0.4),
                            (32.0, 2.0, 0.4), (36.0, 2.0, 0.4), (40.0, 2.0, 0.4))


def test_pillars_are_static_cylinders_of_their_radius_that_robots_touch_at_R_plus_r():
    sc = parse_scenario(PILLARS, "p.yaml")
    model = build_spec(sc, keyframe=False, place=False).compile()
    robot = model.geom("robot0/body")
    for k, (x, y, radius) in enumerate(sc.pillars()):
        body, geom = model.body(f"pillar{k}"), model.geom(f"pillar{k}/cylinder")
        assert body.jntnum[0] == 0  # static
        assert geom.type[0] == mujoco.mjtGeom.mjGEOM_CYLINDER
        assert geom.size[0] == radius
        np.testing.assert_array_equal(body.pos, [x, y, 0.0])
        # paired with robots as walls are: same contype/conaffinity and condim 1 (frictionless)
        assert geom.contype[0] & robot.conaffinity[0] and robot.contype[0] & geom.conaffinity[0]
        assert geom.condim[0] == 1
    # A robot's sphere touches a pillar exactly at centre distance R + r, from any side.
    data = mujoco.MjData(model)
    idx = index_model(model, 3, 0)
    x, y, radius = sc.pillars()[0]
    for angle in (0.0, 1.0, 2.5):
        for gap, touching in ((-0.01, True), (0.01, False)):
            dist = radius + 0.25 + gap
            data.qpos[idx.qpos] = [[x + dist * np.cos(angle), y + dist * np.sin(angle)], [0, 0], [3, 0]]
            mujoco.mj_forward(model, data)
            geoms = {frozenset(c.geom) for c in data.contact[: data.ncon]}
            pair = frozenset((model.geom("pillar0/cylinder").id, model.geom("robot0/body").id))
            assert (pair in geoms) == touching, (angle, gap)


def test_the_compiled_model_and_its_cache_key_change_with_the_pillars(tmp_path, monkeypatch):
    from swarm_mj.world import model as model_module

    monkeypatch.setenv("SWARM_MJ_CACHE", str(tmp_path))
    monkeypatch.setattr(model_module, "LARGE_SWARM", 1)  # cache even these three robots
    sc = parse_scenario(PILLARS, "p.yaml")
    moved = parse_scenario(PILLARS.replace("[20.0, 5.0]", "[21.0, 5.0]"), "p.yaml")
    assert model_module._cache_key(sc) != model_module._cache_key(moved)
    np.testing.assert_array_equal(compiled_model(sc).body("pillar0").pos, [20.0, 5.0, 0.0])
    np.testing.assert_array_equal(compiled_model(moved).body("pillar0").pos, [21.0, 5.0, 0.0])
    assert len(list(tmp_path.glob("*.mjb"))) == 2


def test_pillar_push_is_eq_9_to_12_at_the_nearest_surface_point():
    params = ctl.ControllerParams()
    pillars = np.array([[0.0, 0.0, 1.0], [10.0, 0.0, 2.0]])
    p = np.array([[1.5, 0.0], [0.0, -1.3], [0.9, 0.9], [10.0, 2.8], [5.0, 5.0]])
    push = ctl.pillar_push(params, p, pillars)
    np.testing.assert_allclose(push[0], _push_by_hand(params, p[0], pillars[0, :2], 1.0), rtol=1e-12)
    np.testing.assert_allclose(push[1], _push_by_hand(params, p[1], pillars[0, :2], 1.0), rtol=1e-12)
    np.testing.assert_allclose(push[2], _push_by_hand(params, p[2], pillars[0, :2], 1.0), rtol=1e-12)
    np.testing.assert_allclose(push[3], _push_by_hand(params, p[3], pillars[1, :2], 2.0), rtol=1e-12)
    np.testing.assert_array_equal(push[4], 0.0)  # 6.1 m from the nearest surface: not sensed
    # at 0.9 m from the surface a point obstacle (an inert robot) pushes far less than the pillar
    # whose centre is 1.9 m away: the surface is what counts
    assert np.linalg.norm(push[0]) == pytest.approx(2 * params.k_q * params.apf_c / 0.5**3)


def test_pillar_push_over_many_robots_and_pillars_equals_a_pair_by_pair_sum():
    """Across blocks of robots (PILLAR_BLOCK), against eq. (9)-(12) summed pair by pair; a robot
    centre inside a pillar (the ideal dynamics allows it) is pushed outwards, at the floor."""
    params = ctl.ControllerParams()
    rng = np.random.default_rng(0)
    p = rng.uniform(0, 60, size=(700, 2))
    pillars = np.c_[rng.uniform(0, 60, size=(200, 2)), rng.uniform(0.2, 1.0, size=200)]
    push = ctl.pillar_push(params, p, pillars)
    ref = np.zeros_like(p)
    for i in range(len(p)):
        for x, y, radius in pillars:
            d = p[i] - (x, y)
            s = np.linalg.norm(d) - radius
            if s <= params.obstacle_range:
                ref[i] += _push_by_hand(params, p[i], (x, y), radius) if s >= params.min_distance or s <= 0 \
                    else np.nan  # between 0 and the floor the APF keeps eq. (9)'s direction, |diff|/floor^4
    checked = np.all(np.isfinite(ref), axis=1)
    assert checked.sum() > 650 and np.any(np.linalg.norm(ref, axis=1) > 0)
    np.testing.assert_allclose(push[checked], ref[checked], rtol=1e-9, atol=1e-9)
    inside = np.array([[0.3, 0.0]])
    out = ctl.pillar_push(params, inside, np.array([[0.0, 0.0, 1.0]]))
    assert out[0, 0] == pytest.approx(2 * params.k_q * params.apf_c / params.min_distance**3)
    assert out[0, 1] == 0


def test_sensing_ignores_pillars_beyond_obstacle_range():
    params = ctl.ControllerParams(obstacle_range=1.0, network=False)
    p = np.array([[0.0, 0.0]])
    inside = ctl.pillar_push(params, np.array([[0.5 + 0.999, 0.0]]), np.array([[0.0, 0.0, 0.5]]))
    assert np.linalg.norm(inside) > 0
    outside = ctl.pillar_push(params, np.array([[0.5 + 1.001, 0.0]]), np.array([[0.0, 0.0, 0.5]]))
    np.testing.assert_array_equal(outside, 0.0)
    obs = ctl.Observation(p, np.zeros((1, 2)), np.zeros(2), np.zeros(2), regions.circle(3.0),
                          np.ones(1, bool))
    state = ctl.initial_state(params, 1)
    bare, _ = ctl.step(params, state, obs, 0.01)
    far, _ = ctl.step(params, state, obs._replace(pillars=np.array([[1.001 + 0.5, 0.0, 0.5]])), 0.01)
    near, _ = ctl.step(params, state, obs._replace(pillars=np.array([[0.999 + 0.5, 0.0, 0.5]])), 0.01)
    np.testing.assert_array_equal(far.u, bare.u)
    assert near.u[0, 0] < bare.u[0, 0]  # pushed away from the pillar on its +x side


def test_pillars_are_no_neighbours_and_leave_degree_pairs_and_ranges_alone():
    params = ctl.ControllerParams()
    rng = np.random.default_rng(4)
    p = rng.uniform(-3, 3, size=(12, 2))
    v = rng.normal(size=(12, 2))
    obs = ctl.Observation(p, v, np.zeros(2), np.zeros(2), regions.circle(4.0), np.ones(12, bool))
    state = ctl.initial_state(params, 12)
    pillars = np.array([[0.0, 0.0, 0.3], [2.0, 1.0, 0.5], [-2.0, -2.0, 0.4]])
    a, sa = ctl.step(params, state, obs, 0.01)
    b, sb = ctl.step(params, state, obs._replace(pillars=pillars), 0.01)
    np.testing.assert_array_equal(a.degree, b.degree)
    for x, y in zip(a.pairs, b.pairs, strict=True):
        np.testing.assert_array_equal(x, y)
    np.testing.assert_array_equal(sa.ranges, sb.ranges)  # density ignores pillars
    assert not np.array_equal(a.u, b.u)  # but the robots near them are pushed


def test_no_pillars_is_the_step_without_the_field():
    params = ctl.ControllerParams()
    rng = np.random.default_rng(5)
    p = rng.uniform(-3, 3, size=(10, 2))
    obs = ctl.Observation(p, rng.normal(size=(10, 2)), np.zeros(2), np.zeros(2), regions.circle(4.0),
                          np.ones(10, bool))
    state = ctl.initial_state(params, 10)
    a, _ = ctl.step(params, state, obs, 0.01)
    b, _ = ctl.step(params, state, obs._replace(pillars=np.zeros((0, 3))), 0.01)
    np.testing.assert_array_equal(a.u, b.u)


def test_a_pillar_out_of_every_robots_reach_leaves_a_smoke_run_unchanged():
    """The smoke run with a pillar 1 km away (a body in the model, out of every sensor's range) has
    the same trajectory, bit for bit, as the smoke run; in both dynamics. Both on the numpy step:
    the compiled step hands observations with pillars to it, and the two agree to rounding only."""
    smoke = load_scenario("smoke")
    far = load_scenario("smoke", overrides={"obstacles": "[{center: [1000.0, 1000.0], radius: 0.5}]"})
    assert far.pillars() and not smoke.pillars()
    for dynamics in ("contact", "ideal"):
        a = run_scenario(smoke, dynamics=dynamics, duration=6.0, step="numpy")
        b = run_scenario(far, dynamics=dynamics, duration=6.0, step="numpy")
        np.testing.assert_array_equal(a.positions, b.positions)
        np.testing.assert_array_equal(a.velocities, b.velocities)
        assert np.isnan(a.metrics["pillar_clearance"]).all()
        assert np.all(b.metrics["pillar_clearance"] > 1000.0)


def test_a_robot_driven_at_a_pillar_is_pushed_around_it_without_contact():
    sc = parse_scenario(HEAD_ON, "head_on.yaml")
    result = run_scenario(sc, dynamics="contact")
    assert result.status == "completed"
    m = result.metrics
    assert np.all(m["robot_wall_contacts"] == 0)
    assert np.nanmin(m["pillar_clearance"]) > 0.0
    x_pillar = 8.0
    assert result.positions[-1, 0, 0] > x_pillar + 3.0  # it got past
    # the control: without the APF (k_q = 0; it has no neighbours) the same robot hits the pillar,
    # and the contact counts as a robot-static-body contact
    blind = replace(sc, controller=replace(sc.controller, k_q=0.0))
    hit = run_scenario(blind, dynamics="contact")
    assert np.max(hit.metrics["robot_wall_contacts"]) >= 1
    assert np.nanmin(hit.metrics["pillar_clearance"]) < 0.0
    ideal = run_scenario(blind, dynamics="ideal")
    assert np.nanmin(ideal.metrics["pillar_clearance"]) < -0.3  # a point robot passes into it


def test_pillar_clearance_is_the_gap_between_body_and_surface():
    from swarm_mj.metrics.sampler import MetricSampler
    from swarm_mj.plant.forces import Plant

    sc = parse_scenario(PILLARS, "p.yaml")
    sampler = MetricSampler(sc, sc.controller, Plant("none", {}, "none", {}, np.ones(3)),
                            np.zeros(3, dtype=np.int64))
    p = np.array([[20.0, 5.0 + 0.7 + 0.25 + 0.3], [36.0, 2.0 - (0.4 + 0.25 - 0.1)], [0.0, 0.0]])
    assert sampler.pillar_clearance(p) == pytest.approx(-0.1)
    assert sampler.pillar_clearance(p[[0, 2]]) == pytest.approx(0.3)
    assert np.isnan(sampler.pillar_clearance(p[:0]))


def test_the_shipped_obstacle_scenario_uses_the_paper_scenarios_controller():
    obstacles = load_scenario(ROOT / "scenarios" / "obstacles.yaml")
    narrow = load_scenario(ROOT / "scenarios" / "narrow_space.yaml")
    assert obstacles.controller == narrow.controller == ctl.ControllerParams()
    assert len(obstacles.pillars()) >= 10


def test_pillars_are_in_the_recording_and_the_figure(tmp_path):
    pytest.importorskip("matplotlib")
    import pyarrow as pa
    from rerun.chunk import RrdReader

    from swarm_mj.outputs.figure import draw_figure
    from swarm_mj.outputs.record import PILLARS, write_rrd

    sc = parse_scenario(HEAD_ON.replace("duration: 16.0", "duration: 0.5"), "head_on.yaml")
    result = run_scenario(sc, dynamics="ideal")
    path = write_rrd(result, tmp_path / "run.rrd")
    chunks = [c for c in RrdReader(path).stream() if c.entity_path == "/" + PILLARS and c.is_static]
    assert chunks
    table = pa.Table.from_batches([chunks[0].to_record_batch()])
    centres = [c for c in table.column_names if "centers" in c]
    sizes = [c for c in table.column_names if "half_sizes" in c]
    assert np.allclose(np.asarray(table[centres[0]].to_pylist()[0]), [[8.0, 0.1]])
    assert np.allclose(np.asarray(table[sizes[0]].to_pylist()[0]), [[0.5, 0.5]])
    # the figure draws the pillar (put in view here): more pixels of the walls' colour than without
    import matplotlib.image as mpimg

    from swarm_mj.outputs.figure import WALL_RGBA

    def wall_pixels(text: str, name: str) -> int:
        run = run_scenario(parse_scenario(text, f"{name}.yaml"), dynamics="ideal", duration=0.1)
        image = mpimg.imread(draw_figure(run, tmp_path / f"{name}.png", panel_times=[0.0]))
        return int(np.sum(np.all(np.abs(image[..., :3] - np.array(WALL_RGBA[:3]) / 255.0) < 0.02, axis=-1)))

    near = HEAD_ON.replace("[8.0, 0.1]", "[1.8, 0.1]")
    bare = HEAD_ON.replace("obstacles:\n  - {center: [8.0, 0.1], radius: 0.5}\n", "")
    assert "obstacles" not in bare
    assert wall_pixels(near, "near") > wall_pixels(bare, "bare") + 100


def test_the_video_frame_draws_the_pillars():
    from swarm_mj.outputs.video import WALL_RGBA, draw_frame

    def wall_pixels(text: str) -> int:
        run = run_scenario(parse_scenario(text, "v.yaml"), dynamics="ideal", duration=0.1)
        frame = draw_frame(run, 0, np.zeros(2), 200, 200, 20.0)  # 10 m x 10 m around the origin
        return int(np.sum(np.all(frame == np.array(WALL_RGBA[:3], dtype=np.uint8), axis=-1)))

    near = HEAD_ON.replace("[8.0, 0.1]", "[1.8, 0.1]")
    bare = HEAD_ON.replace("obstacles:\n  - {center: [8.0, 0.1], radius: 0.5}\n", "")
    # a disc of 0.5 m at 20 px/m: about pi 10^2 = 314 pixels
    assert 250 < wall_pixels(near) - wall_pixels(bare) < 400


@pytest.mark.slow
@pytest.mark.parametrize("dynamics", ["contact", "ideal"])
def test_the_formation_passes_the_field_without_contact_and_refills(dynamics):
    result = run_scenario(load_scenario(ROOT / "scenarios" / "obstacles.yaml"), dynamics=dynamics)
    assert result.status == "completed", result.message
    assert not [c.expectation.text for c in result.checks if c.verdict == "FAIL"]
    # the field was met: robots came within the sensing range of a pillar's surface
    assert np.nanmin(result.metrics["pillar_clearance"]) < 1.0
