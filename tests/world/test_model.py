from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest
from shipped import SHIPPED, is_large, shipped_params

from swarm_mj import load_scenario, parse_scenario
from swarm_mj.cli.commands import main
from swarm_mj.geometry.neighbors import neighbor_pairs
from swarm_mj.world.model import build_spec, index_model, model_xml

ROOT = Path(__file__).resolve().parents[2]

WALLED = """
robots: {count: 3, radius: 0.25, mass: 2.0, force_limit: 12.0}
initial: {size: [10.0, 10.0], min_separation: 1.0}
regions: [{start: 0.0, shape: circle, radius: 4.0}]
walls:
  - {center: [20.0, 5.0], size: [2.0, 4.0]}
"""


def test_every_element_is_named_systematically():
    sc = parse_scenario(WALLED, "walled.yaml")
    model = build_spec(sc).compile()
    # world, the robots' parent "swarm", 3 robots, 1 wall
    assert model.nbody == 1 + 1 + 3 + 1 and model.njnt == 6 and model.nu == 6
    names = {mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(model.njnt)}
    assert names == {f"robot{i}/{a}" for i in range(3) for a in "xy"}
    for i in range(3):
        act = model.actuator(f"robot{i}/ux")
        np.testing.assert_array_equal(act.ctrlrange, [-12.0, 12.0])
        assert model.geom(f"robot{i}/body").size[0] == 0.25
        assert model.body(f"robot{i}").mass[0] == pytest.approx(2.0)
    wall = model.body("wall0")
    assert wall.jntnum[0] == 0  # static: no joints
    np.testing.assert_allclose(model.geom("wall0/box").size[:2], [1.0, 2.0])
    np.testing.assert_allclose(model.opt.gravity, 0.0)


def test_motor_force_is_clipped_ctrl():
    sc = parse_scenario(WALLED, "walled.yaml")
    model = build_spec(sc).compile()
    data = mujoco.MjData(model)
    idx = index_model(model, 3, 1)
    data.ctrl[idx.ctrl] = np.array([[5.0, -50.0], [12.0, 0.0], [-13.0, 1.0]])
    mujoco.mj_forward(model, data)
    np.testing.assert_array_equal(data.qfrc_actuator[idx.dof], [[5.0, -12.0], [12.0, 0.0], [-12.0, 1.0]])


def test_keyframe_holds_the_seed_start_state():
    sc = parse_scenario(WALLED, "walled.yaml")
    model = build_spec(sc).compile()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("start").id)
    idx = index_model(model, 3, 1)
    p = data.qpos[idx.qpos]
    assert np.all(np.abs(p) <= 5.0)
    assert np.min(np.linalg.norm(p[:, None] - p[None], axis=2)[np.triu_indices(3, 1)]) >= 1.0


def model_file(path: Path, tmp_path: Path) -> Path:
    """The scenario's MJCF: models/STEM.xml, or for a large scenario (not kept in git) the file
    ``swarm-mj model`` writes."""
    if not is_large(path):
        return ROOT / "models" / f"{path.stem}.xml"
    out = tmp_path / f"{path.stem}.xml"
    assert main(["model", str(path), "-o", str(out)]) == 0
    return out


@pytest.mark.parametrize("path", shipped_params())
def test_checked_in_models_equal_what_the_builder_makes(path, tmp_path):
    file = model_file(path, tmp_path)
    assert file.exists(), f"run: swarm-mj model {path} -o {file}"
    assert file.read_text() == model_xml(load_scenario(path))
    mujoco.MjModel.from_xml_path(str(file))  # and it loads as MJCF


def test_models_holds_the_small_shipped_scenarios_only():
    """models/ has the MJCF of every shipped scenario under the large size and nothing else (a
    10,000-robot file is 5 MB: it is written on demand)."""
    assert sorted(p.stem for p in (ROOT / "models").glob("*.xml")) == \
        sorted(p.stem for p in SHIPPED if not is_large(p))


@pytest.mark.parametrize("path", shipped_params())
def test_shipped_models_open_at_their_start(path, tmp_path):
    """Loaded without its keyframe (mj_resetData), a model file is the start state: no contact,
    positions equal to the keyframe's, and a light and a camera to look at it with."""
    model = mujoco.MjModel.from_xml_path(str(model_file(path, tmp_path)))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert data.ncon == 0
    n = load_scenario(path).robots.count
    idx = index_model(model, n, 0)
    np.testing.assert_allclose(data.qpos, model.key("start").qpos, atol=1e-5)  # 6 digits in the XML
    p = data.qpos[idx.qpos]  # (N, 2)
    touching = 2 * model.geom_size[idx.robot_geom, 0].max()
    # every pair within touching distance (the project's grid search, held to the dense one in
    # test_neighbors: no N x N matrix at 10,000 robots) is at least that far apart
    i, j = neighbor_pairs(p, touching)
    assert np.all(np.linalg.norm(p[i] - p[j], axis=1) >= touching)
    assert model.nlight >= 1 and model.ncam >= 1
    assert (model.vis.global_.offwidth, model.vis.global_.offheight) == (1280, 720)


def test_qpos_is_the_world_position_and_the_camera_follows_the_swarm():
    sc = parse_scenario(WALLED, "walled.yaml")
    model = build_spec(sc).compile()
    data = mujoco.MjData(model)
    idx = index_model(model, 3, 1)
    rng = np.random.default_rng(0)
    cam = model.camera("top").id
    for _ in range(3):
        p = rng.uniform(-30.0, 30.0, (3, 2))
        data.qpos[idx.qpos] = p
        mujoco.mj_forward(model, data)
        bodies = [model.body(f"robot{i}").id for i in range(3)]
        np.testing.assert_allclose(data.xpos[bodies, :2], p, atol=1e-12)
        np.testing.assert_allclose(data.cam_xpos[cam, :2], p.mean(axis=0), atol=1e-9)  # equal masses
        assert data.cam_xpos[cam, 2] > 10.0  # above the plane, looking down
        np.testing.assert_allclose(data.cam_xmat[cam].reshape(3, 3)[:, 2], [0, 0, 1], atol=1e-12)


def test_large_models_are_cached_and_the_cached_one_runs_the_same(tmp_path, monkeypatch):
    from swarm_mj.run.loop import Simulation
    from swarm_mj.studies.bench import scaled_scenario
    from swarm_mj.world.model import LARGE_SWARM, compiled_model

    monkeypatch.setenv("SWARM_MJ_CACHE", str(tmp_path))
    sc = scaled_scenario(LARGE_SWARM, 0.05)
    fresh = compiled_model(sc)
    assert len(list(tmp_path.glob("*.mjb"))) == 1
    cached = compiled_model(sc)  # loaded from the file
    assert cached.nbody == fresh.nbody and cached.nu == fresh.nu and cached.nkey == 0
    np.testing.assert_array_equal(cached.geom_size, fresh.geom_size)
    # One model for every seed: robots at the origin; the run puts them at its start, without contact.
    np.testing.assert_array_equal(cached.qpos0, 0.0)
    for seed in (0, 1):
        sim = Simulation(sc, seed=seed)
        assert sim.data.ncon == 0  # after the start state is set and mj_forward
        start = sim.positions()
        xpos = sim.data.geom_xpos[sim.index.robot_geom, :2]
        np.testing.assert_array_equal(xpos, start)  # bodies at the origin: geom position = qpos exactly
    monkeypatch.setenv("SWARM_MJ_CACHE", str(tmp_path / "empty"))
    a = Simulation(sc).run()  # cache miss: compiled from the spec
    b = Simulation(sc).run()  # cache hit: loaded from the MJB file
    np.testing.assert_array_equal(a.positions, b.positions)
    monkeypatch.setenv("SWARM_MJ_CACHE", str(tmp_path))
    other = scaled_scenario(LARGE_SWARM + 1, 0.05)
    compiled_model(other)
    assert len(list(tmp_path.glob("*.mjb"))) == 2  # another model, another file


@pytest.fixture
def small_cache(tmp_path, monkeypatch):
    """A cache in tmp_path that serves swarms from 3 robots, so that the tests compile small models."""
    from swarm_mj.world import model

    monkeypatch.setenv("SWARM_MJ_CACHE", str(tmp_path))
    monkeypatch.setattr(model, "LARGE_SWARM", 3)
    return tmp_path


def test_a_cache_entry_is_its_model_and_a_sidecar_that_vouches_for_it(small_cache):
    import hashlib
    import json

    from swarm_mj import __version__
    from swarm_mj.world.model import compiled_model

    sc = parse_scenario(WALLED, "w.yaml")
    fresh = compiled_model(sc)
    (mjb,) = small_cache.glob("*.mjb")
    meta = json.loads(mjb.with_suffix(".json").read_text())
    assert meta["sha256"] == hashlib.sha256(mjb.read_bytes()).hexdigest()
    assert meta["mujoco"] == mujoco.__version__ and meta["swarm_mj"] == __version__
    assert compiled_model(sc).nbody == fresh.nbody == 3 + 1 + 1 + 1  # robots, wall, swarm, world


@pytest.mark.parametrize("damage", ["another model", "truncated", "flipped byte", "no sidecar",
                                    "other mujoco", "other swarm_mj"])
def test_a_damaged_or_stale_entry_is_rebuilt_not_loaded(small_cache, damage):
    import json

    from swarm_mj.world.model import compiled_model

    sc = parse_scenario(WALLED, "w.yaml")
    fresh = compiled_model(sc)
    (mjb,) = small_cache.glob("*.mjb")
    sidecar = mjb.with_suffix(".json")
    good = mjb.read_bytes()
    if damage == "another model":  # a valid MJB of a different model, with the old sidecar
        other = build_spec(parse_scenario(WALLED.replace("count: 3", "count: 5"), "w.yaml"), keyframe=False)
        mujoco.mj_saveModel(other.compile(), str(mjb), None)
    elif damage == "truncated":
        mjb.write_bytes(good[: len(good) // 2])
    elif damage == "flipped byte":
        mjb.write_bytes(good[:100] + bytes([good[100] ^ 0xFF]) + good[101:])
    elif damage == "no sidecar":
        sidecar.unlink()
    else:
        meta = json.loads(sidecar.read_text())
        meta["mujoco" if damage == "other mujoco" else "swarm_mj"] = "0.0.1"
        sidecar.write_text(json.dumps(meta))
    again = compiled_model(sc)
    assert again.nbody == fresh.nbody and again.nu == fresh.nu
    np.testing.assert_array_equal(again.geom_size, fresh.geom_size)
    assert mjb.read_bytes() == good  # the entry was written again, whole
    assert json.loads(sidecar.read_text())["swarm_mj"] != "0.0.1"


def test_the_cache_can_be_turned_off(small_cache, monkeypatch):
    from swarm_mj.world.model import compiled_model

    monkeypatch.setenv("SWARM_MJ_CACHE", "off")
    assert compiled_model(parse_scenario(WALLED, "w.yaml")).nbody == 6  # robots, wall, swarm, world
    assert list(small_cache.iterdir()) == []
    assert not (Path.cwd() / "off").exists()


def test_a_signal_during_the_build_is_delivered_after_it_as_an_interrupt():
    # Raised inside the bindings' argument conversion, an interrupt became a TypeError traceback:
    # the build holds SIGINT and SIGTERM and they arrive, as KeyboardInterrupt, once it returns.
    import os
    import signal

    from swarm_mj.world.model import compiled_model

    sc = parse_scenario("robots: {count: 3}\ninitial: {size: [6.0, 6.0]}\n", "s.yaml")
    calls = []
    real = build_spec.__wrapped__  # the unheld body

    def build_and_signal(*args, **kwargs):
        os.kill(os.getpid(), signal.SIGTERM)  # arrives in the middle of the build
        calls.append("built")
        return real(*args, **kwargs)

    import swarm_mj.world.model as model_module
    from swarm_mj.cli.commands import _sigterm  # the command line's handler: SIGTERM as KeyboardInterrupt

    original, handler = model_module.build_spec, signal.signal(signal.SIGTERM, _sigterm)
    model_module.build_spec = model_module._signals_held(build_and_signal)
    try:
        with pytest.raises(KeyboardInterrupt):
            compiled_model(sc)
    finally:
        model_module.build_spec = original
        signal.signal(signal.SIGTERM, handler)
    assert calls == ["built"]  # the build ran to its end before the interrupt was raised
