"""Types and codes shared across the layers, each defined once.

Imports nothing of swarm_mj, mujoco or rerun, so every layer may use it.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
BoolArray = NDArray[np.bool_]

StepName = Literal["compiled", "numpy", "deferred"]
"""The paper law's control step: the numba kernels (default), the readable numpy reference, or the
kernels with the weight update on a second thread beside the physics steps."""
STEPS: tuple[StepName, ...] = ("compiled", "numpy", "deferred")

RunStatus = Literal["completed", "diverged", "interrupted"]
"""How a run ended."""
RUN_STATUSES: tuple[RunStatus, ...] = ("completed", "diverged", "interrupted")

Dynamics = Literal["contact", "ideal"]
"""contact: robots and walls touch; ideal: MuJoCo's contacts disabled on the same model."""

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
"""The command line's exit codes: success; an expectation failed or the run diverged or was
interrupted; bad input (a malformed file, a value out of range)."""
