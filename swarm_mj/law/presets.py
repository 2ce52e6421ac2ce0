"""Named variants of the paper's law: the paper as written, and the law swarm_mj ships.

A scenario picks one with ``controller: {preset: NAME}`` (the other keys of ``controller`` then
override the preset's values), the command line with ``--set controller.preset=NAME``; Python code
with ``PRESETS[NAME]`` or ``dataclasses.replace(PRESETS[NAME], ...)``. :func:`differences` lists
where two presets differ; ``swarm-mj presets`` prints that table for the two.

- ``shipped`` (the default, :class:`~swarm_mj.law.params.ControllerParams` as constructed): the one
  law that fills the three paper experiments' shapes. Its departures from the paper are decisions
  recorded on the fields of ``ControllerParams`` and in the README.
- ``paper_literal``: eq. (5)-(21) as written, with the paper's §4 gains (k_g 1.4, k_v 1.3,
  beta 0.8, k_q 2, gamma 1, k_F 0.5): a fixed detection range, the shape term and the APF as
  forces in u_i (eq. 7, 12, 20), the shape gradient unbounded, no boundary images, no yielding, no
  taper. What the paper leaves open keeps swarm_mj's choice (detection range, APF constant, the RBF
  centres and width, the objective scaling). It diverges on the paper's f_i: in narrow_space
  (``swarm-mj run narrow_space --set controller.preset=paper_literal --dynamics ideal --seed S``,
  S = 100, 101, 102) a robot passes the 100 m/s speed limit at t = 0.11-0.17 s (the README's
  "Decisions" says why); it is there to be compared against, not to pass.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

from swarm_mj.law.params import ControllerParams

SHIPPED = ControllerParams()

PAPER_LITERAL = ControllerParams(
    k_g=1.4, k_v=1.3, beta=0.8, k_q=2.0, gamma=1.0, k_F=0.5,  # §4's gains
    range_mode="fixed",  # d is one constant (§3.2 leaves its value open)
    apf_scales_with_range=False,
    boundary_images=False,
    apf_outside_yields=False,
    apf_yield_clearance=0.0,
    shape_mode="force",  # -k_g grad G_i in u_i, eq. (20)
    shape_accel_max=math.inf,  # eq. (7) unbounded
    apf_mode="force",  # -k_q grad Psi_i in u_i, eq. (12), (20)
    apf_accel_max=math.inf,
    apf_taper=0.0,  # eq. (9) drops to zero at d
    network=True,
    envelope=False,  # the paper has no actuator limit, and no envelope
)

PRESETS: dict[str, ControllerParams] = {"shipped": SHIPPED, "paper_literal": PAPER_LITERAL}


def differences(a: ControllerParams, b: ControllerParams) -> list[tuple[str, Any, Any]]:
    """The fields where ``a`` and ``b`` differ, as (name, a's value, b's value), in field order."""
    return [(f.name, getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(ControllerParams)
            if getattr(a, f.name) != getattr(b, f.name)]


def format_differences(a: str = "shipped", b: str = "paper_literal") -> str:
    """A text table of where presets ``a`` and ``b`` differ."""
    rows = [(name, repr(x), repr(y)) for name, x, y in differences(PRESETS[a], PRESETS[b])]
    head = ("field", a, b)
    widths = [max(len(r[k]) for r in [head, *rows]) for k in range(3)]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip()
                     for r in [head, *rows])
