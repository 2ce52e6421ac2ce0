"""The paper's law behind the controller interface: :class:`PaperController` wraps
:func:`swarm_mj.law.paper.step` (or its compiled twin) as a ``reset``/``step`` controller of
:mod:`swarm_mj.law.api`, and :func:`control_step` picks the step function by name.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from swarm_mj.law import paper as ctl
from swarm_mj.law.api import DEFAULT_SENSING_RANGE, RobotInfo, Sensed
from swarm_mj.law.envelope import Envelope
from swarm_mj.law.params import ControllerParams
from swarm_mj.types import STEPS, FloatArray, StepName

StepFn = Callable[..., tuple[ctl.ControlOutput, ctl.ControllerState]]


def control_step(name: StepName) -> StepFn:
    """The paper law's control step called ``name``; numba is imported only for ``"compiled"``."""
    if name == "numpy":
        return ctl.step
    if name in ("compiled", "deferred"):
        from swarm_mj.law import paper_compiled as compiled

        return compiled.step if name == "compiled" else compiled.step_deferred
    raise ValueError(f"step {name!r}: use one of {', '.join(STEPS)}")


class PaperController:
    """Lan et al. (2018), eq. (5)-(21): :func:`swarm_mj.law.paper.step` behind the interface.

    Args:
        params: Gains and design choices; None takes the scenario's ``controller`` section (the step
            loop passes it through :meth:`configure`).
        step_fn: The step function, with the signature of :func:`swarm_mj.law.paper.step`
            (``step(params, state, obs, dt, *, in_place)``): :func:`swarm_mj.law.paper_compiled.step` or
            :func:`swarm_mj.law.paper.step`. None takes the step loop's choice (``step=`` of
            :class:`swarm_mj.run.loop.Simulation`, compiled by default).
    """

    name = "paper"
    sensing_range = DEFAULT_SENSING_RANGE

    def __init__(self, params: ControllerParams | None = None, step_fn: StepFn | None = None) -> None:
        self.params = params
        self.step_fn = step_fn
        self.state: ctl.ControllerState | None = None
        self.mass = 1.0
        self.envelope: Envelope | None = None
        self._out: ctl.ControlOutput | None = None

    def configure(self, params: ControllerParams) -> None:
        """Take the scenario's parameters unless the constructor was given its own."""
        if self.params is None:
            self.params = params

    def reset(self, n_robots: int, robot: RobotInfo, dt: float) -> None:
        self.params = self.params or ControllerParams()
        self.sensing_range = self.params.sensing_horizon
        self.state = ctl.initial_state(self.params, n_robots)
        if self.step_fn is None:
            self.step_fn = control_step("compiled")
        # the compiled steps load their kernels now, outside the step loop and its timings
        getattr(self.step_fn, "warm_up", lambda params: None)(self.params)
        self.mass = robot.mass
        terms = np.array(robot.plant_bound, dtype=np.float64).reshape(-1, 4)
        self.envelope = Envelope(terms, robot.force_limit / robot.mass)
        self._out = None

    def step(self, sensed: Sensed, dt: float) -> FloatArray:
        assert self.params is not None and self.state is not None and self.step_fn is not None, \
            "reset() first"
        inert = sensed.inert if sensed.inert is not None and sensed.inert.any() else None
        if len(sensed.shapes) == 1:
            obs = ctl.Observation(sensed.positions, sensed.velocities, sensed.ref_positions[0],
                                  sensed.ref_velocities[0], sensed.shapes[0], sensed.active,
                                  obstacle=inert, pillars=sensed.pillars, envelope=self.envelope)
        else:
            obs = ctl.Observation(sensed.positions, sensed.velocities, sensed.ref_positions,
                                  sensed.ref_velocities, sensed.shapes, sensed.active,
                                  group=sensed.group, obstacle=inert, pillars=sensed.pillars,
                                  envelope=self.envelope)
        out, self.state = self.step_fn(self.params, self.state, obs, dt, in_place=True)
        self._out = out
        return self.mass * out.u

    def internals(self) -> ctl.ControlOutput | None:
        """The last step's e_is, f_hat, pairs, ranges and weight norms (for the metrics)."""
        return self._out

    def finish(self) -> None:
        """Wait for a deferred weight update still in flight (``step="deferred"``)."""
        getattr(self.step_fn, "wait", lambda: None)()
