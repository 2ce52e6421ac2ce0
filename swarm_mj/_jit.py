"""The typed decorator of swarm_mj's numba kernels.

``@njit(**options)`` with options from a plain dict matches neither of numba's typed overloads, so
mypy sees an untyped decorator and every kernel loses its signature. :func:`kernel` takes the same
options as keywords with declared types and hands them to :func:`numba.njit` unchanged: the kernel
compiles, caches and runs exactly as under ``@njit(**options)``, and mypy sees a
``Dispatcher`` of the kernel's own signature.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TypedDict, TypeVar, Unpack

import numba

from swarm_mj import _jit_cache  # noqa: F401  (installed before any kernel can compile)

if TYPE_CHECKING:  # numba's stubs make it generic; at runtime it is not
    from numba.core.dispatcher import Dispatcher

F = TypeVar("F", bound=Callable[..., Any])


class JitOptions(TypedDict, total=False):
    """The :func:`numba.njit` options swarm_mj's kernels use."""

    cache: bool
    nogil: bool
    fastmath: bool | set[str]


KERNEL: JitOptions = {"cache": True, "nogil": True}
"""Every kernel's options: cached on disk (with :mod:`swarm_mj._jit_cache`'s stamp) and free of the GIL
(the deferred weight update runs on a second thread beside the physics steps)."""


def kernel(**options: Unpack[JitOptions]) -> Callable[[F], Dispatcher[F]]:
    """``numba.njit(**options)``, typed: the decorated kernel keeps its signature for mypy."""

    def decorate(fn: F) -> Dispatcher[F]:
        return numba.njit(**options)(fn)

    return decorate
