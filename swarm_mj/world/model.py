"""The MuJoCo model of a scenario, built only through ``mujoco.MjSpec``.

Robots are planar point masses: a body with two world-aligned slide joints (so qpos is (x, y) and
qvel is (v_x, v_y), in world coordinates), a sphere geom and one motor per axis whose ctrlrange is
the actuator force limit. Walls are boxes on static bodies of their own (geoms of the world body
would be paired with every robot each step). No gravity; motion is planar by construction.

qpos0 is the seed's start state, so the model opens in MuJoCo's viewer as the run starts (no
robots piled at one point): robot i's body sits at its start position p_i and its joints' ``ref``
is p_i too, so that qpos = ref puts it there and qpos stays the world position (MuJoCo places a
slide joint's body at pos + axis (qpos - qpos0)). The start velocities, which qpos0 cannot hold,
are the keyframe ``start``. That is the model that ``swarm-mj model`` writes and the viewer opens.

The simulation's own model (:func:`compiled_model`) keeps every robot at the origin with ref 0 and
sets the start state in ``data.qpos``: a geom's world position is then qpos exactly, where
pos + (qpos - ref) rounds (contact-rich runs drifted from earlier ones by 1e-14 m after 11 s on
tight_gap), and one compiled (and, for large swarms, cached) model serves every seed.

For the viewer and offscreen renders: a floor (a visual plane under the robots that collides with
nothing, so it costs no contact pairs), a directional light from above, and a top-down camera
``top`` in ``trackcom`` mode on the body ``swarm`` that holds the robots, so it follows the
formation's centre of mass; the viewer opens on it, and the offscreen buffer is 1280 x 720.

Pillars (``obstacles``) are static bodies too, each with a vertical cylinder as tall as a wall: in
the planar world a disc, so a robot's sphere touches it at centre distance R + r exactly. A
cylinder rather than a sphere of radius R (which would collide identically at z = 0): measured
with 100 robots pressed against 25 pillars (100 contacts), sphere and cylinder pillars cost the same
59 us per mj_step (mujoco 4.0.1, this machine), and the viewer shows a pillar, not a ball.

Names are systematic: ``swarm`` (the robots' static parent body), ``robot{i}`` (body),
``robot{i}/x`` and ``robot{i}/y`` (joints), ``robot{i}/body`` (geom), ``robot{i}/ux`` and
``robot{i}/uy`` (actuators), ``wall{k}`` and ``wall{k}/box``, ``pillar{k}`` and
``pillar{k}/cylinder``, ``floor``, ``sun``, ``top``.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import signal
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar, cast

import mujoco
import numpy as np
from numpy.typing import NDArray

from swarm_mj.files.atomic import atomic_path, write_text
from swarm_mj.scenario.schema import Scenario
from swarm_mj.world.initial import sample_initial_state

LARGE_SWARM = 1000  # robots from which the compiled model is cached and the arena sized explicitly
CACHE_FORMAT = 2  # bump when build_spec changes what it builds
WALL_HALF_HEIGHT = 0.5  # m; walls are boxes tall enough to meet the robots' spheres at z = 0
WALL_RGBA = (0.45, 0.45, 0.5, 1.0)
PILLAR_RGBA = (0.55, 0.5, 0.4, 1.0)
OFFSCREEN_SIZE = (1280, 720)  # px, offscreen framebuffer for mujoco.Renderer (default 640 x 480)
CAMERA_FOVY = 45.0  # deg, vertical field of view of the top camera
FRAME_MARGIN = 1.15  # the top camera sees the start area and this much more
FLOOR_SQUARE = 2.0  # m, side of one floor checker square (a scale in every render)
_SOLVERS = {"CG": mujoco.mjtSolver.mjSOL_CG, "Newton": mujoco.mjtSolver.mjSOL_NEWTON,
            "PGS": mujoco.mjtSolver.mjSOL_PGS}


_F = TypeVar("_F", bound=Callable[..., Any])


def _signals_held(func: _F) -> _F:
    """Hold SIGINT and SIGTERM while ``func`` builds with MuJoCo's bindings; deliver them after.

    The interrupt handlers raise KeyboardInterrupt wherever Python checks for signals, and numpy
    does while the bindings convert an argument (``spec.option.gravity = [0, 0, 0]``): the
    bindings then report the interrupt as a TypeError ("incompatible function arguments"), a
    traceback instead of a stopped run. While ``func`` runs, a signal is only noted; when it
    returns, the handler that was in place gets it (a KeyboardInterrupt there, or the default
    action). Masking the signal would not do: another thread of the process (numba's, BLAS's)
    takes it, and Python still runs the handler in the main thread. Only the main thread can
    change handlers (and only it runs them).
    """

    @functools.wraps(func)
    def held(*args: Any, **kwargs: Any) -> Any:
        if threading.current_thread() is not threading.main_thread():
            return func(*args, **kwargs)
        pending: list[int] = []
        kinds = (signal.SIGINT, signal.SIGTERM)
        # keyed by the Signals, looked up by the plain int a handler is given (an IntEnum: equal)
        previous: dict[int, Any] = {k: signal.signal(k, lambda signum, frame: pending.append(signum))
                                    for k in kinds}
        try:
            return func(*args, **kwargs)
        finally:
            for k, handler in previous.items():
                signal.signal(k, handler)
            if pending:
                _deliver(pending[0], previous[pending[0]])

    return held  # type: ignore[return-value]


def _deliver(signum: int, handler: Any) -> None:
    """Hand a held signal to the handler that was in place."""
    if callable(handler):
        handler(signum, None)  # Python's SIGINT handler and the CLI's SIGTERM one raise here
    elif handler == signal.SIG_DFL:
        os.kill(os.getpid(), signum)  # the default action (SIGTERM: the process ends)


def _start_area(scenario: Scenario) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Lower and upper corners of the box holding every group's start area, m."""
    areas = [g.initial for g in scenario.group_list()]
    lo = np.min([np.subtract(a.center, np.multiply(a.size, 0.5)) for a in areas], axis=0)
    hi = np.max([np.add(a.center, np.multiply(a.size, 0.5)) for a in areas], axis=0)
    return lo, hi


def camera_height(scenario: Scenario) -> float:
    """Height of the top camera above the robots, m: the start area fills a 16:9 frame with a margin."""
    lo, hi = _start_area(scenario)
    half_w, half_h = 0.5 * (hi - lo) * FRAME_MARGIN
    aspect = OFFSCREEN_SIZE[0] / OFFSCREEN_SIZE[1]
    return float(max(half_h, half_w / aspect) / np.tan(np.radians(CAMERA_FOVY) / 2))


@_signals_held
def build_spec(scenario: Scenario, keyframe: bool = True, place: bool = True) -> mujoco.MjSpec:
    """Build the model of a scenario. Pure: the same scenario gives the same spec.

    Args:
        scenario: The scenario.
        keyframe: Add the seed's start state (positions and velocities) as keyframe ``start``; the
            simulation sets its state itself and leaves it out.
        place: Put each robot at its start position (qpos0 = start); without it every robot sits at
            the origin, as in the simulation's own model.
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
        bodies = r.count + len(scenario.walls) + len(scenario.pillars()) + 1
        spec.memory = max(256 * 2**20, 8 * bodies**2 + 50_000 * bodies)  # bytes

    spec.visual.global_.offwidth, spec.visual.global_.offheight = OFFSCREEN_SIZE
    spec.visual.global_.fovy = CAMERA_FOVY
    spec.visual.global_.cameraid = 0  # the viewer opens on the top camera (the model's only one)
    start = sample_initial_state(scenario) if (keyframe or place) else None
    home = start.positions if (place and start is not None) else np.zeros((r.count, 2))  # (N, 2), m

    # A visual floor just under the robots' spheres: contype = conaffinity = 0, so it is never paired.
    grid = spec.add_texture(name="grid", type=mujoco.mjtTexture.mjTEXTURE_2D,
                            builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, width=64, height=64,
                            rgb1=[0.30, 0.32, 0.36], rgb2=[0.24, 0.26, 0.30])
    floor_mat = spec.add_material(name="floor", texrepeat=[1.0 / FLOOR_SQUARE, 1.0 / FLOOR_SQUARE],
                                  texuniform=True)
    floor_mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = grid.name
    spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0.0, 0.0, 1.0],
                            pos=[0.0, 0.0, -r.radius], material="floor", contype=0, conaffinity=0)
    spec.worldbody.add_light(name="sun", type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
                             pos=[0.0, 0.0, 100.0], dir=[0.0, 0.0, -1.0], castshadow=False,
                             diffuse=[0.5, 0.5, 0.5], ambient=[0.15, 0.15, 0.15], specular=[0.1, 0.1, 0.1])
    # The viewer's headlight adds to the sun; dimmed so that grey walls seen from above stay grey.
    spec.visual.headlight.diffuse = [0.25, 0.25, 0.25]
    spec.visual.headlight.ambient = [0.1, 0.1, 0.1]

    # The robots' parent: a static body whose subtree centre of mass is the swarm's (walls excluded).
    swarm = spec.worldbody.add_body(name="swarm")
    # trackcom keeps the camera's offset from that centre at qpos0, so it sits straight above it;
    # the default camera frame looks down -z with +x to the right: a top-down view.
    swarm.add_camera(name="top", mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
                     pos=[*np.mean(home, axis=0).tolist(), camera_height(scenario)], fovy=CAMERA_FOVY)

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
        x, y = home[i].tolist()
        body = swarm.add_body(name=f"robot{i}", pos=[x, y, 0.0])
        body.add_joint(name=f"robot{i}/x", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0], ref=x)
        body.add_joint(name=f"robot{i}/y", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 1, 0], ref=y)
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

    for k, (x, y, radius) in enumerate(scenario.pillars()):
        body = spec.worldbody.add_body(name=f"pillar{k}", pos=[x, y, 0.0])
        body.add_geom(
            name=f"pillar{k}/cylinder",
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,  # axis along z: a disc of this radius in the plane
            size=[radius, WALL_HALF_HEIGHT, 0.0],
            **contact,
            rgba=list(PILLAR_RGBA),
        )

    if keyframe and start is not None:  # with the start velocities, which qpos0 cannot hold
        spec.add_key(name="start", qpos=start.positions.ravel().tolist(),
                     qvel=start.velocities.ravel().tolist())
    return spec


def _cache_key(scenario: Scenario) -> str:
    """Everything the compiled model depends on (not the seed: the cached model holds every robot at
    the origin, and the run sets the seed's start state in qpos)."""
    sim = scenario.simulation
    colours = [g.color for g in scenario.group_list()] + [g.count for g in scenario.group_list()]
    parts = (CACHE_FORMAT, mujoco.__version__, scenario.name, scenario.robots, scenario.walls,
             scenario.pillars(), scenario.contact, sim.timestep, sim.solver, scenario.initial.size, colours)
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
    from swarm_mj._version import __version__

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
    """The compiled model for a run: robots at the origin (the run sets its start state in qpos; see
    the module docstring).

    Large swarms are cached as MJB files, because building the spec is quadratic in bodies in
    MuJoCo 4.0 (about 2.6 s at 5,000 robots) while loading takes milliseconds. An entry is loaded only
    if its content hash and the mujoco and swarm_mj versions that wrote it match (see
    :func:`_load_cached`); otherwise the model is compiled again and the entry rewritten. A cache
    that cannot be written is skipped; ``SWARM_MJ_CACHE=off`` turns it off.
    """
    folder = cache_dir()
    if scenario.robots.count < LARGE_SWARM or folder is None:
        return build_spec(scenario, keyframe=False, place=False).compile()
    key = _cache_key(scenario)
    path = folder / f"{key}.mjb"
    cached = _load_cached(path, key)
    if cached is not None:
        return cached
    model = build_spec(scenario, keyframe=False, place=False).compile()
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
        return cast(int, mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name))  # mujoco: untyped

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
    return cast(str, build_spec(scenario).to_xml())  # mujoco: untyped


def write_model(scenario: Scenario, path: str | Path) -> Path:
    return write_text(path, model_xml(scenario))
