"""The control step of :mod:`swarm_mj.law.paper`, compiled with numba: the same law, the same numbers.

This module is the Python side of the compiled step: it packs :class:`~swarm_mj.law.paper.ControllerParams`
and the groups' regions into the flat arrays the kernels of :mod:`swarm_mj.law.paper_kernels` read,
keeps the per-size workspace, and offers :func:`step` with the reference's signature and return
types (and :func:`step_deferred`, which runs the weight update on a second thread beside the
physics steps). ``tests/law/test_paper_compiled.py`` holds it equal to :func:`swarm_mj.law.paper.step`
on inputs captured from real runs and on every mode of ``ControllerParams``.

:func:`step` falls back to :func:`swarm_mj.law.paper.step` only for weights that are not float64
(nothing in the package makes such weights).
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from typing import cast

import numpy as np

from swarm_mj.geometry import regions
from swarm_mj.geometry.kernels import shape_table
from swarm_mj.law import paper as ctl
from swarm_mj.law import paper_kernels as kern
from swarm_mj.law.params import ControllerParams
from swarm_mj.types import FloatArray, IntArray


class _Last:
    """The last params and shapes a step was given and what was packed from them.

    A step loop passes the same params object (and mostly the same shape objects) every control
    step: an identity test costs about 0.05 us, hashing a frozen dataclass of 30 fields for the
    lru_cache about 1 us.
    """

    params: object = None
    packed: tuple[FloatArray, IntArray, FloatArray, FloatArray, FloatArray] | None = None
    shape: object = None
    scale: object = None
    table: FloatArray | None = None


class _Workspace:
    """Per-robot scratch arrays of one swarm size, reused from step to step."""

    def __init__(self, n: int, n_groups: int, n_factors: int, n_centres: int) -> None:
        self.wf = np.zeros((7, n, 2))  # p, v, shape term, APF, v_ic, shared velocity, (d_i, c_i)
        self.wi = np.zeros((2, max(n, 1)), dtype=np.int64)  # cell orders: robots, bodies
        self.geoms = np.zeros((3, 5))
        cap = 4 * n + 64  # cells; more would only be empty
        self.cs = np.zeros(cap + 1, dtype=np.int64)
        self.cursor = np.zeros(cap, dtype=np.int64)
        self.cs_o = np.zeros(cap + 1, dtype=np.int64)
        self.cursor_o = np.zeros(cap, dtype=np.int64)
        self.sensed_start = np.zeros(n + 1, dtype=np.int64)  # pass 1's neighbour lists, for pass 2
        self.factors = np.zeros((4, n_factors))
        self.phi = np.zeros(n_centres)
        self.sorted_xy = np.zeros((2, n))  # positions in the order of the horizon's cells
        self.in_region = np.zeros((n_groups, n), dtype=np.int64)  # 1: in the group's region, same order
        # (the kernels only read these two; writeable, so that numba compiles one type for them)
        self.one_group = np.zeros(n, dtype=np.int64)  # every robot's group with one region
        self.no_bodies = np.zeros((0, 2))
        self.no_terms = np.zeros((0, 4))  # no envelope: the declared growth of no plant
        # the deferred update's own buffers (it runs beside the next physics steps)
        self.saved = np.zeros((n, 6))  # e_iv, e_ivr, drive of each active robot
        self.norm_prev = np.zeros(n)  # ||Phi_i||^2 of the weights the deferred update will leave
        self.norm_of: FloatArray | None = None  # the weights norm_prev is of
        self.factors_bg = np.zeros((4, n_factors))
        self.phi_bg = np.zeros(n_centres)
        self.grow_lists(16 * n + 64)

    def grow_lists(self, capacity: int) -> None:
        """Room for ``capacity`` sensed neighbours and as many pairs."""
        self.sensed = np.zeros(capacity, dtype=np.int64)
        self.pairs = np.zeros((2, capacity), dtype=np.int64)
        # kern.step_kernel's last arguments, in its order (one tuple: 16 attribute reads less a step)
        self.scratch = (self.wf, self.wi, self.geoms, self.cs, self.cursor, self.cs_o, self.cursor_o,
                        self.factors, self.phi, self.sorted_xy, self.in_region, self.sensed_start,
                        self.sensed, self.pairs, self.saved, self.norm_prev)


@functools.lru_cache(maxsize=4)
def _workspace(n: int, n_groups: int, n_factors: int, n_centres: int) -> _Workspace:
    return _Workspace(n, n_groups, n_factors, n_centres)


def _check_shapes(state: ctl.ControllerState, obs: ctl.Observation, pos: FloatArray, vel: FloatArray,
                  centres: int, grp: IntArray | None, refs: FloatArray, vrefs: FloatArray,
                  ranges: FloatArray, n_groups: int) -> None:
    """What numpy's indexing would refuse, refused before the kernels (which do not bounds-check).

    ``grp`` is the active robots' groups, None for one region."""
    n = len(pos)
    if (pos.shape != (n, 2) or vel.shape != (n, 2) or np.shape(obs.active) != (n,)
            or state.weights.shape != (n, centres, 2) or ranges.shape != (n,)
            or (obs.obstacle is not None and np.shape(obs.obstacle) != (n,))):
        raise ValueError(f"compiled.step: inconsistent shapes for {n} robots and {centres} RBF centres")
    if refs.shape != (n_groups, 2) or vrefs.shape != (n_groups, 2):
        raise ValueError(f"compiled.step: {n_groups} region(s) but references of shape {refs.shape}")
    if grp is not None and len(grp) and (grp.min() < 0 or grp.max() >= n_groups):
        raise IndexError(f"compiled.step: group index out of range for {n_groups} region(s)")


def step(
    params: ControllerParams,
    state: ctl.ControllerState,
    obs: ctl.Observation,
    dt: float,
    *,
    in_place: bool = False,
) -> tuple[ctl.ControlOutput, ctl.ControllerState]:
    """:func:`swarm_mj.law.paper.step`, compiled: the law (20), one Euler step of eq. (21) and the
    adaptive range filter, with the same arguments, results and purity.

    Args:
        params: Gains and design choices (every mode is compiled).
        state: Current RBF weights (N, n, 2) and detection ranges (N,).
        obs: What the robots sense.
        dt: Control period, s.
        in_place: Write the new weights into ``state.weights``; by default nothing is mutated.

    Returns:
        The control output and the next state. What :func:`compilable` refuses (other weight
        types, pillars, compound regions) goes to the reference.

    Not thread-safe: steps of swarms of one size share a workspace (runs in parallel use processes).
    """
    if not compilable(state, obs):
        return ctl.step(params, state, obs, dt, in_place=in_place)
    return _step(params, state, obs, dt, in_place, False)


def compilable(state: ctl.ControllerState, obs: ctl.Observation) -> bool:
    """Whether the kernels cover this step. Not compiled, and handed to the reference with the
    same results: weights that are not float64, pillars (the obstacle field's push at a pillar's
    surface, :func:`swarm_mj.law.paper.pillar_push`) and compound regions (polygons and smooth
    set operations, :mod:`swarm_mj.geometry.regions`), whose signed distances are numpy code."""
    # one region without groups, else a tuple of G (Observation.shape's union does not say which)
    shapes: tuple[regions.Region, ...] = ((cast("regions.Region", obs.shape),) if obs.group is None
                                          else tuple(cast("tuple[regions.Region, ...]", obs.shape)))
    return (state.weights.dtype == np.float64 and (obs.pillars is None or not len(obs.pillars))
            and all(regions.is_basic(s) for s in shapes))


def _step(params: ControllerParams, state: ctl.ControllerState, obs: ctl.Observation, dt: float,
          in_place: bool, defer: bool) -> tuple[ctl.ControlOutput, ctl.ControllerState]:
    if params is not _Last.params:
        _Last.packed, _Last.params = kern.pack_params(params), params
    assert _Last.packed is not None
    fp, ip, lev_nb, lev_tr, hdisc = _Last.packed
    pos = np.ascontiguousarray(obs.positions, dtype=np.float64)
    vel = np.ascontiguousarray(obs.velocities, dtype=np.float64)
    n = len(pos)
    idx = np.asarray(obs.active).nonzero()[0].astype(np.int64, copy=False)  # flatnonzero: 1.6 us, this 0.3
    if obs.group is None:
        assert isinstance(obs.shape, regions.Shape)
        shape_list: tuple[regions.Shape, ...] = (obs.shape,)
        grp = None
    else:
        assert not isinstance(obs.shape, regions.Shape)
        shape_list = tuple(cast("tuple[regions.Shape, ...]", obs.shape))  # compilable: all basic
        grp = np.asarray(obs.group, dtype=np.int64)[idx]
    if obs.shape is not _Last.shape or params.objective_scale is not _Last.scale or _Last.table is None:
        _Last.table = shape_table(shape_list, params.objective_scale)
        _Last.shape, _Last.scale = obs.shape, params.objective_scale
    shapes = _Last.table
    refs = np.asarray(obs.ref_position, dtype=np.float64).reshape(-1, 2)
    vrefs = np.asarray(obs.ref_velocity, dtype=np.float64).reshape(-1, 2)
    ranges_all = (np.asarray(state.ranges, dtype=np.float64) if state.ranges is not None
                  else np.full(n, params.detection_range))
    n_factors, centres = max(len(lev_nb), len(lev_tr)), len(lev_nb) ** 2 * len(lev_tr) ** 2
    _check_shapes(state, obs, pos, vel, centres, grp, refs, vrefs, ranges_all, len(shape_list))
    ws = _workspace(n, len(shape_list), n_factors, centres)
    if grp is None:
        grp = ws.one_group[: len(idx)]
    if obs.obstacle is not None and obs.obstacle.any():
        obst = np.ascontiguousarray(pos[obs.obstacle])
    else:
        obst = ws.no_bodies
    weights = state.weights.transpose(0, 2, 1)  # (N, 2, n): contiguous rows for initial_state's layout
    if defer and ws.norm_of is not state.weights:  # first deferred step on these weights
        ws.norm_prev[:] = np.einsum("ijk,ijk->i", weights, weights)
        ws.norm_of = state.weights
    # The kernels update the weights in place (see _update): the pure step updates a copy, in
    # the same memory layout, so that the same compiled loops (and sums) serve both.
    new_weights = weights if (not params.network or in_place) else weights.copy(order="K")
    u, e_s, f_hat = np.zeros((3, n, 2))  # the (N, 2) outputs in one allocation, the (N,) in another
    degree, norm, out_ranges = np.zeros((3, n))
    new_ranges = ranges_all.copy()
    # the envelope's one switch: terms passed or none (the kernels pack no copy of it)
    envelope = obs.envelope
    if envelope is not None and params.envelope:
        env_terms = np.ascontiguousarray(envelope.terms, dtype=np.float64).reshape(-1, 4)
        env_limit = params.envelope_share * float(envelope.accel_max)
    else:
        env_terms, env_limit = ws.no_terms, 0.0
    while True:
        n_pairs = kern.step_kernel(fp, ip, pos, vel, idx, grp, shapes, refs, vrefs, ranges_all, obst, hdisc,
                               ctl.DENSITY_TOLERANCE, lev_nb, lev_tr, new_weights, float(dt), defer, u, e_s,
                               f_hat, degree, norm, out_ranges, new_ranges, *ws.scratch, env_terms,
                               env_limit)
        if n_pairs >= 0:
            break
        ws.grow_lists(2 * len(ws.sensed))  # nothing was written but pass 1's scratch: called again
    pairs = ws.pairs[:, :n_pairs].copy()  # the step's own, one allocation
    if defer:
        ws.norm_prev[idx] = norm[idx]
        decay = 1.0 - float(dt) * params.gamma * params.k_F
        _DEFERRED.start(kern.deferred_update, weights, idx, len(idx), ws.saved, lev_nb, lev_tr,
                        params.rbf_width**2, decay, ws.factors_bg, ws.phi_bg)
    if not params.network:
        all_weights = state.weights if (in_place or len(idx) == n) else state.weights.copy()
    elif in_place:
        all_weights = state.weights  # written through the transposed view
    else:
        all_weights = new_weights.transpose(0, 2, 1)
    # positional, in the fields' order (keywords cost 0.3 us a step more)
    output = ctl.ControlOutput(u, e_s, f_hat, degree, (pairs[0], pairs[1]), out_ranges, norm)
    return output, ctl.ControllerState(all_weights, new_ranges)


class _Pending:
    """At most one deferred weight update in flight, on a worker thread (the kernel holds no GIL)."""

    def __init__(self) -> None:
        self.pool: ThreadPoolExecutor | None = None
        self.future: Future[None] | None = None

    def start(self, kernel: Callable[..., None], *args: object) -> None:
        if self.pool is None:
            self.pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="swarm_mj-weights")
        self.future = self.pool.submit(kernel, *args)

    def wait(self) -> None:
        if self.future is not None:
            future, self.future = self.future, None
            future.result()


_DEFERRED = _Pending()


def step_deferred(
    params: ControllerParams,
    state: ctl.ControllerState,
    obs: ctl.Observation,
    dt: float,
    *,
    in_place: bool = True,
) -> tuple[ctl.ControlOutput, ctl.ControllerState]:
    """:func:`step` with eq. (21)'s weight update taken off the critical path.

    The output needs only the weights before the step (f_hat = Phi^T phi, eq. 20); their Euler step
    is needed at the next control step. So the update runs on a worker thread (a nogil kernel) while
    the caller goes on with its physics steps, and the next call waits for it first. The update is
    the same arithmetic on the same inputs as :func:`step`'s, so runs are bit-identical; only
    ``weight_norm_sq`` is computed another way (from the old norm, see :func:`_pass2`), equal to
    rounding.

    Only for the step loop: the returned state's weights are ``state.weights`` being written, valid
    after :func:`wait` (or the next call). ``in_place=False``, no network or non-float64 weights
    take :func:`step` (after waiting).
    """
    _DEFERRED.wait()
    if not in_place or not params.network or not compilable(state, obs):
        return step(params, state, obs, dt, in_place=in_place)
    return _step(params, state, obs, dt, True, True)


def wait() -> None:
    """Wait for the deferred weight update (if any): the weights are then those of the last step."""
    _DEFERRED.wait()


def warm_up(params: ControllerParams, deferred: bool = False) -> None:
    """Load (in a process's first call; the first time ever, compile) the step's kernels for the
    argument types the step loop passes, so that neither a run's first control step nor its CPU
    time includes it (about 30 ms from numba's cache).

    One step of three robots on throwaway weights, its positions, velocities and reference
    read-only as the loop's :class:`~swarm_mj.law.api.Sensed` views are (numba compiles a
    read-only array as a type of its own). ``deferred``: :func:`step_deferred`'s kernels too.
    """
    p = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    v, ref = np.zeros((3, 2)), np.zeros((1, 2))
    active = np.ones(3, dtype=bool)
    for a in (p, v, ref, active):
        a.flags.writeable = False
    obs = ctl.Observation(p, v, ref[0], ref[0], regions.circle(5.0), active)
    state = ctl.initial_state(params, 3)
    if not compilable(state, obs):
        return
    _step(params, state, obs, 0.01, True, False)
    if deferred and params.network:
        _step(params, state, obs, 0.01, True, True)
        _DEFERRED.wait()


step_deferred.wait = wait  # type: ignore[attr-defined]  # what the step loop calls after its last step
step.warm_up = warm_up  # type: ignore[attr-defined]  # what PaperController.reset calls
step_deferred.warm_up = functools.partial(warm_up, deferred=True)  # type: ignore[attr-defined]
