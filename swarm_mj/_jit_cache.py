"""numba's on-disk cache for swarm_mj's kernels, stamped with every kernel file's content.

numba keys a cached kernel by the content of the one file that defines it. swarm_mj's kernels call
helpers of other files (the law's and the metrics' kernels inline :mod:`swarm_mj.geometry.kernels`'
region tests and :mod:`swarm_mj.plant.kernels`' f_i), and numba compiles those into the caller's
machine code: after
an edit (or an upgrade) of the helper's file alone, the caller's cache would still load, with the
old helper inside. Here the cache locators that numba tries (a ``NUMBA_CACHE_DIR``, the package's
``__pycache__``, the user-wide cache) get a stamp that adds a digest of every file in
:data:`KERNEL_FILES`, so that any change to any of them recompiles every kernel (once, about 10 s
on these machines; then the cache holds again).

Imported by each kernel module before its first ``@njit``: numba picks a kernel's locator when
the decorator runs. Uses numba's locator classes (``numba.core.caching``), stable from 0.60 to
0.68 (the range pyproject allows); if they are missing the stamp is numba's own, and this module
says so once on stderr.
"""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
# Every file with cached kernels, and every file whose njit helpers they call.
KERNEL_FILES = ("geometry/kernels.py", "law/paper_kernels.py", "plant/kernels.py",
                "metrics/kernels.py")  # relative to HERE


def kernels_digest(folder: Path = HERE) -> str:
    """SHA-256 of the kernel files' bytes, in :data:`KERNEL_FILES` order (a missing file counts as
    empty)."""
    h = hashlib.sha256()
    for name in KERNEL_FILES:
        path = folder / name
        h.update(name.encode())
        h.update(path.read_bytes() if path.exists() else b"")
    return h.hexdigest()


DIGEST = kernels_digest()


def _stamped(base: type) -> type:
    """``base`` (one of numba's file-backed locators) for swarm_mj's kernel files only, with the
    digest in its stamp."""

    class Stamped(base):  # type: ignore[misc]
        def get_source_stamp(self) -> Any:
            return (super().get_source_stamp(), "swarm_mj-kernels", DIGEST)

        @classmethod
        def from_function(cls, py_func: Any, py_file: str) -> Any:
            if HERE not in Path(py_file).resolve().parents:
                return None  # another package's kernel: numba's own locators
            return super().from_function(py_func, py_file)

    Stamped.__name__ = Stamped.__qualname__ = f"SwarmMj{base.__name__}"
    return Stamped


def _install() -> bool:
    try:
        from numba.core import caching

        def named(name: str) -> Any:  # public from numba 0.61, with a leading underscore before
            return getattr(caching, name, None) or getattr(caching, "_" + name)

        impl = named("CacheImpl")
        bases = tuple(named(n) for n in ("UserProvidedCacheLocator", "InTreeCacheLocator",
                                          "UserWideCacheLocator"))
        classes = list(impl._locator_classes)
    except (ImportError, AttributeError):
        return False
    if any(getattr(c, "__name__", "").startswith("SwarmMj") for c in classes):
        return True  # already installed (a reload)
    impl._locator_classes = [*(_stamped(b) for b in bases), *classes]
    return True


INSTALLED = _install()
if not INSTALLED:  # pragma: no cover - another numba
    sys.stderr.write("swarm_mj: this numba has no cache locators to stamp; after editing a kernel "
                     "file, delete swarm_mj/__pycache__/*.nb* so that no kernel keeps a stale helper\n")
