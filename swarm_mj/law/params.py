"""The paper law's parameters: gains of Lan et al. (2018) and the decisions the paper leaves open.

Pure python and numpy. :class:`ControllerParams` holds every gain and design choice of
:mod:`swarm_mj.law.paper` (and its compiled twin :mod:`swarm_mj.law.paper_compiled`); the named
variants of the law built from it live in :mod:`swarm_mj.law.presets`.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Literal

import numpy as np

from swarm_mj.geometry import regions
from swarm_mj.types import FloatArray

ShapeMode = Literal["velocity", "force"]
ApfMode = Literal["force", "velocity"]
RangeMode = Literal["fixed", "adaptive"]


@dataclass(frozen=True)
class ControllerParams:
    """Gains and design choices of the control law.

    Attributes:
        k_g: Region gain of eq. (7). Paper: 1.4.
        k_v: Velocity-consensus gain of eq. (15), 1/s. Paper: 1.3; the default 10 gives the
            immediate velocity feedback (k_v beta = 8 1/s) that the paper's f_i needs at the
            approach speeds, which the network (time constant 1 / (gamma k_F) = 2 s) cannot supply
            in the first tenths of a second.
        beta: Weight of the region-tracking error in eq. (15). Paper: 0.8.
        k_q: APF gain of eq. (12). Paper: 2.
        gamma: Adaptation rate of eq. (21). Paper: 1.
        k_F: Leakage of eq. (21), 1/s. Paper: 0.5.
        apf_c: APF constant c of eq. (9), m^4/s^2 (so that k_q grad Psi is an acceleration).
            Not given by the paper.
        detection_range: Detection range d of §3.2, m, in ``"fixed"`` range mode (and the start value
            of every d_i in ``"adaptive"`` mode). Not given by the paper.
        range_mode: ``"fixed"`` (d = detection_range for all) or ``"adaptive"`` (each robot's own
            d_i from the density it senses; see the module docstring). Default ``"adaptive"``: the
            one law of every paper scenario, which fills its region (README "One law").
        range_factor: kappa of the adaptive rule: d_i = kappa times the spacing that fills the region
            at the sensed density. Dimensionless.
        sensing_horizon: How far a robot senses others to estimate the density, m; also the largest
            adaptive d_i.
        range_min: Smallest adaptive d_i, m.
        range_time_constant: Time constant of the first-order filter on d_i, s (smooths the integer
            neighbour counts).
        apf_scales_with_range: In ``"adaptive"`` mode, scale robot i's APF constant as
            c_i = apf_c (d_i / detection_range)^3, so that the repulsion at the edge of its range,
            2 k_q c_i / d_i^3, is what it is at the fixed range: the formation then rearranges at
            the same pace at every spacing (with a fixed c the push at 3.5 m spacing is 13 times
            weaker than at 1.5 m and, against the velocity feedback k_v beta, too slow to refill).
        boundary_images: In ``"adaptive"`` mode, robot i also repels the mirror image of itself in
            the region's boundary (a virtual neighbour at twice its distance to the boundary, sensed
            within d_i like a robot). Robots then keep about half a spacing inside the boundary, as
            the centre of an equal-area cell does, instead of lining the rim.
        boundary_image_factor: Distance from a robot to its boundary image over its distance to the
            boundary; 2 is the mirror image, which left the outer row about 0.42 spacings inside
            the boundary (for 100 robots in 10 m at rho = 0.92, rim share 0.29-0.32); 1.5 leaves
            it about 0.56 spacings in (README "One law").
        apf_outside_yields: Robots outside the region drop the part of their APF offset that
            opposes their shape offset (see :func:`apf_velocity_offset`); False kept narrow_space
            87-94% inside at t = 10 s (README "One law").
        apf_yield_clearance: c_y, m: a robot outside yields only while its nearest sensed
            neighbour is far: all of the opposing part beyond 2 c_y, none within c_y, linearly in
            between. A robot outside that yields comes in at up to ``shape_speed_max`` while the
            one it meets inside flees at most at ``apf_speed_max`` (less), so without this the gap
            closed at their difference, 0.5 m/s, until the bodies touched (narrow_space scaled to
            1,000 robots, the circle's return; README "One law"). 0 yields at every distance.
        apf_accel_max: Bound on |k_q grad Psi_i|, m/s^2: in ``"adaptive"`` mode on the robots',
            images' and obstacles' push together (with c_i growing like d_i^3 the near field would
            otherwise saturate the actuators and hand the robot to the paper's runaway f_i); in
            ``"fixed"`` mode on the obstacles' push alone.
        obstacle_range: Robots that fail inert stay bodies; survivors' APF repels them within this
            distance, m (they are not neighbours: they neither send velocities nor count for density).
            Pillars are repelled within this distance of their surface.
        shape_mode: ``"velocity"`` or ``"force"`` (eq. 20 as written); see the module docstring.
        shape_speed_max: Bound on |v_is| in ``"velocity"`` mode, m/s (and on |v_is + v_ic| with
            ``apf_mode="velocity"``).
        apf_mode: ``"force"`` (eq. 12: u_i^c = -k_q grad Psi_i is added to u_i, as written) or
            ``"velocity"`` (the push becomes a velocity offset v_ic of each robot's own formation
            velocity; see the module docstring and :func:`apf_velocity_offset`). Default
            ``"velocity"``, the one law.
        apf_taper: Fraction of the detection range over which the APF fades smoothly to zero
            (see :func:`range_taper`); 0 is eq. (9) as written, which drops to zero at d. With
            ``c_i`` growing like d_i^3, the jump at d_i is large, and robots crossing it kept the
            adaptive-range swarm moving (README: "Loss of robots").
        apf_speed_gain: T_c of ``apf_mode="velocity"``: v_ic = T_c (-k_q grad Psi_i), s.
        apf_speed_max: Bound on |v_ic|, m/s. 1.5 (earlier 1): the swarm spreads back
            into the circle faster after the ellipse, and robots coming in meet no closer than
            0.74 m instead of 0.30 m (narrow_space, seeds 20-29; README "One law").
        shape_accel_max: Bound on |k_g grad G_i| in ``"force"`` mode, m/s^2; ``inf`` applies
            eq. (7) unbounded.
        objective_scale: Scaling of the shape objective functions (see :mod:`swarm_mj.geometry.regions`).
        min_distance: Distances below this are treated as this in the APF, m; keeps eq. (9)
            finite if two robots ever coincide.
        rbf_neighbor_levels: Centre coordinates on each axis of e_iv, m/s; the centres are the grid
            of these levels on (e_iv_x, e_iv_y) times ``rbf_tracking_levels`` on (e_ivr_x, e_ivr_y).
        rbf_tracking_levels: Centre coordinates on each axis of e_ivr = v_i - v_r, m/s.
        rbf_width: Width eta of eq. (19), m/s.
        network: Whether the RBF term is used at all (False removes it and freezes the weights).
        envelope: Keep every robot inside the velocities its actuators can hold
            (:mod:`swarm_mj.law.envelope`): a reference governor on the velocity offsets and
            feedback that dominates the plant's declared growth. It needs the observation's
            envelope (the force limit over the mass, and the declared growth); without one, or with
            False, the law is as before it existed.
        envelope_share: eta: the largest share of the actuators' limit that the plant's declared
            bound may take at the velocity a robot is asked for; the rest is left to feedback.
            Dimensionless, in (0, 1].
    """

    k_g: float = 1.4
    k_v: float = 10.0
    beta: float = 0.8
    k_q: float = 2.0
    gamma: float = 1.0
    k_F: float = 0.5
    apf_c: float = 4.0
    detection_range: float = 1.5
    range_mode: RangeMode = "adaptive"
    range_factor: float = 1.1
    sensing_horizon: float = 6.0
    range_min: float = 0.6
    range_time_constant: float = 1.0
    apf_scales_with_range: bool = True
    boundary_images: bool = True
    boundary_image_factor: float = 1.5
    apf_outside_yields: bool = True
    apf_yield_clearance: float = 0.4
    apf_accel_max: float = 10.0
    obstacle_range: float = 1.0
    shape_mode: ShapeMode = "velocity"
    shape_speed_max: float = 2.0
    apf_mode: ApfMode = "velocity"
    apf_taper: float = 0.0
    apf_speed_gain: float = 0.3
    apf_speed_max: float = 1.5
    shape_accel_max: float = 4.0
    objective_scale: regions.ObjectiveScale = "paper"
    min_distance: float = 0.05
    rbf_neighbor_levels: tuple[float, ...] = (-6.0, 0.0, 6.0)
    # 3 x 3 x 3 x 3 = 81 centres (the study in README "Fewer RBF centres"): the outcomes of
    # the earlier (-9, -6, ..., 9) (441 centres, still one --set away) on seeds 0-49, the control
    # step 1.7-2.2x faster, the settled feedback gain a quarter
    rbf_tracking_levels: tuple[float, ...] = (-6.0, 0.0, 6.0)
    rbf_width: float = 6.0
    network: bool = True
    envelope: bool = True
    envelope_share: float = 0.75


def rbf_centres(params: ControllerParams) -> FloatArray:
    """The RBF centres varsigma_k of eq. (19) as a grid over mu = (e_iv, e_ivr), (n, 4)."""
    nb, tr = params.rbf_neighbor_levels, params.rbf_tracking_levels
    return np.array(list(itertools.product(nb, nb, tr, tr)), dtype=np.float64)
