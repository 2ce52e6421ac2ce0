"""The MuJoCo model of a scenario, built only through ``mujoco.MjSpec``.

Robots are planar point masses: a body at the world origin with two world-aligned slide joints
(so qpos is (x, y) and qvel is (v_x, v_y)), a sphere geom and one motor per axis whose ctrlrange is
the actuator force limit. Walls are boxes on static bodies of their own (geoms of the world body
would be paired with every robot each step). No gravity; the plane is not modelled because motion
is planar by construction.

Names are systematic: ``robot{i}`` (body), ``robot{i}/x`` and ``robot{i}/y`` (joints),
``robot{i}/body`` (geom), ``robot{i}/ux`` and ``robot{i}/uy`` (actuators), ``wall{k}`` and
``wall{k}/box``.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
from numpy.typing import NDArray

from swarm_mj.atomic import atomic_path, write_text
from swarm_mj.config import Scenario
from swarm_mj.initial import sample_initial_state

LARGE_SWARM = 1000  # robots from which the compiled model is cached and the arena sized explicitly
CACHE_FORMAT = 1  # bump when build_spec changes what it builds
WALL_HALF_HEIGHT = 0.5  # m; walls are boxes tall enough to meet the robots' spheres at z = 0
WALL_RGBA = (0.45, 0.45, 0.5, 1.0)
_SOLVERS = {"CG": mujoco.mjtSolver.mjSOL_CG, "Newton": mujoco.mjtSolver.mjSOL_NEWTON,
            "PGS": mujoco.mjtSolver.mjSOL_PGS}


def build_spec(scenario: Scenario, keyframe: bool = True) -> mujoco.MjSpec:
    """Build the model of a scenario. Pure: the same scenario gives the same spec.

    Args:
        scenario: The scenario.
        keyframe: Add the seed's start state as keyframe ``start`` (for the viewer and ``models/``);
            the simulation sets its state itself and leaves it out, so one model serves every seed.
    """
    spec = mujoco.MjSpec()
    spec.modelname = scenario.name or "swarm"
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.option.timestep = scenario.simulation.timestep
    spec.option.solver = _SOLVERS[scenario.simulation.solver]
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    r = scenario.robots
    # The largest force the plant may need is bounded by the speed limit; keep the viewer scaled.
    spec.stat.extent = float(max(scenario.initial.size) * 2)
    if r.count >= LARGE_SWARM:
        # The default arena is sized for worst cases and reserves tens of GB at 10,000 bodies; the
        # broadphase needs about 4 nbody^2 bytes of stack (NOTES: 1 GB worked at 10,000).
        bodies = r.count + len(scenario.walls) + 1
        spec.memory = max(256 * 2**20, 8 * bodies**2 + 50_000 * bodies)  # bytes

    colours = [(*g.color, 1.0) for g in scenario.group_list() for _ in range(g.count)]
    con = scenario.contact
    # Frictionless condim-1 contacts unless the scenario asks for friction (contacts take the larger
    # condim of a pair, so robots and walls get the same settings).
    contact = {
        "condim": 3 if con.friction > 0 else 1,
        "friction": [con.friction if con.friction > 0 else 1.0, 0.005, 0.0001],
        "solref": list(con.solref),
        "solimp": list(con.solimp),
    }
    for i in range(r.count):
        body = spec.worldbody.add_body(name=f"robot{i}")
        body.add_joint(name=f"robot{i}/x", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
        body.add_joint(name=f"robot{i}/y", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 1, 0])
        body.add_geom(
            name=f"robot{i}/body",
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            size=[r.radius, 0, 0],
            mass=r.mass,
            **contact,
            rgba=list(colours[i]),  # the robot's group colour
        )
        for axis in ("x", "y"):
            act = spec.add_actuator(name=f"robot{i}/u{axis}", target=f"robot{i}/{axis}",
                                    trntype=mujoco.mjtTrn.mjTRN_JOINT)
            act.set_to_motor()
            act.ctrlrange = [-r.force_limit, r.force_limit]
            act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE

    for k, w in enumerate(scenario.walls):
        body = spec.worldbody.add_body(name=f"wall{k}", pos=[w.center[0], w.center[1], 0.0])
        body.add_geom(
            name=f"wall{k}/box",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[w.size[0] / 2, w.size[1] / 2, WALL_HALF_HEIGHT],
            **contact,
            rgba=list(WALL_RGBA),
        )

    if keyframe:  # the seed's start state, so the file opens in MuJoCo's viewer as the run starts
        start = sample_initial_state(scenario)
        spec.add_key(name="start", qpos=start.positions.ravel().tolist(),
                     qvel=start.velocities.ravel().tolist())
    return spec


def _cache_key(scenario: Scenario) -> str:
    """Everything the compiled model depends on (not the seed: the model has no keyframe)."""
    sim = scenario.simulation
    colours = [g.color for g in scenario.group_list()] + [g.count for g in scenario.group_list()]
    parts = (CACHE_FORMAT, mujoco.__version__, scenario.name, scenario.robots, scenario.walls,
             scenario.contact, sim.timestep, sim.solver, scenario.initial.size, colours)
    return hashlib.sha256(repr(parts).encode()).hexdigest()[:20]


CACHE_OFF = "off"  # SWARM_MJ_CACHE=off: compile every time, read and write no cache


def cache_dir() -> Path | None:
    """Where compiled models are cached: $SWARM_MJ_CACHE, else ~/.cache/swarm_mj; None when the
    variable is ``off``."""
    setting = os.environ.get("SWARM_MJ_CACHE", "")
    if setting.strip().lower() == CACHE_OFF:
        return None
    return Path(setting or Path.home() / ".cache" / "swarm_mj")


def _versions() -> dict[str, object]:
    from swarm_mj import __version__

    return {"cache_format": CACHE_FORMAT, "mujoco": mujoco.__version__, "swarm_mj": __version__}


def _load_cached(path: Path, key: str) -> mujoco.MjModel | None:
    """The cached model at ``path`` if its entry checks out, else None (missing, stale or corrupt).

    An entry is the MJB file and a JSON sidecar with its SHA-256, its size, the cache key and the
    versions that wrote it. The model is loaded from the very bytes that were hashed.
    """
    try:
        meta = json.loads(path.with_suffix(".json").read_text())
        data = path.read_bytes()
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None
    expected = {**_versions(), "key": key, "bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()}
    if not isinstance(meta, dict) or meta != expected:
        return None
    try:
        return mujoco.MjModel.from_binary_path(path.name, {path.name: data})
    except ValueError:
        return None


def _store_cached(model: mujoco.MjModel, path: Path, key: str) -> None:
    """Write a cache entry: the MJB first, then the sidecar that vouches for it (both atomically)."""
    with atomic_path(path) as tmp:
        mujoco.mj_saveModel(model, str(tmp), None)
    data = path.read_bytes()
    meta = {**_versions(), "key": key, "bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()}
    write_text(path.with_suffix(".json"), json.dumps(meta, indent=1))


def compiled_model(scenario: Scenario) -> mujoco.MjModel:
    """The compiled model for a run.

    Large swarms are cached as MJB files, because building the spec is quadratic in bodies in
    MuJoCo 4.0 (about 2.6 s at 5,000 robots) while loading takes milliseconds. An entry is loaded only
    if its content hash and the mujoco and swarm_mj versions that wrote it match (see
    :func:`_load_cached`); otherwise the model is compiled again and the entry rewritten. A cache
    that cannot be written is skipped; ``SWARM_MJ_CACHE=off`` turns it off.
    """
    folder = cache_dir()
    if scenario.robots.count < LARGE_SWARM or folder is None:
        return build_spec(scenario, keyframe=False).compile()
    key = _cache_key(scenario)
    path = folder / f"{key}.mjb"
    cached = _load_cached(path, key)
    if cached is not None:
        return cached
    model = build_spec(scenario, keyframe=False).compile()
    try:
        _store_cached(model, path, key)
    except OSError:
        pass  # a read-only or full home is no reason to fail a run
    return model


@dataclass(frozen=True)
class ModelIndex:
    """Index arrays into MjModel/MjData, looked up once after compiling.

    Attributes:
        qpos: (N, 2) qpos addresses of robot i's x and y joints.
        dof: (N, 2) dof addresses (qvel, qfrc_applied).
        ctrl: (N, 2) actuator ids.
        robot_geom: (N,) geom ids of the robots' bodies.
        wall_geom: (W,) geom ids of the walls.
        geom_robot: (ngeom,) robot index of each geom, -1 for walls.
    """

    qpos: NDArray[np.int64]
    dof: NDArray[np.int64]
    ctrl: NDArray[np.int64]
    robot_geom: NDArray[np.int64]
    wall_geom: NDArray[np.int64]
    geom_robot: NDArray[np.int64]


def index_model(model: mujoco.MjModel, n_robots: int, n_walls: int) -> ModelIndex:
    def jid(name: str) -> int:
        return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)

    joints = np.array([[jid(f"robot{i}/x"), jid(f"robot{i}/y")] for i in range(n_robots)])
    ctrl = np.array([[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, f"robot{i}/u{a}")
                      for a in ("x", "y")] for i in range(n_robots)])
    robot_geom = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"robot{i}/body")
                           for i in range(n_robots)], dtype=np.int64)
    wall_geom = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"wall{k}/box")
                          for k in range(n_walls)], dtype=np.int64)
    geom_robot = np.full(model.ngeom, -1, dtype=np.int64)
    geom_robot[robot_geom] = np.arange(n_robots)
    return ModelIndex(
        qpos=model.jnt_qposadr[joints].astype(np.int64),
        dof=model.jnt_dofadr[joints].astype(np.int64),
        ctrl=ctrl.astype(np.int64),
        robot_geom=robot_geom,
        wall_geom=wall_geom,
        geom_robot=geom_robot,
    )


def model_xml(scenario: Scenario) -> str:
    """The MJCF text of a scenario's model, as written to ``models/``."""
    return build_spec(scenario).to_xml()


def write_model(scenario: Scenario, path: str | Path) -> Path:
    return write_text(path, model_xml(scenario))
