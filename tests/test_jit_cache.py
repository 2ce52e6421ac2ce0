"""The kernels' numba cache is stamped with every kernel file, so an edit of a helper's file alone
cannot leave a caller's stale machine code in use."""

from __future__ import annotations

import shutil

from numba.core.caching import _CacheLocator

from swarm_mj import _jit_cache
from swarm_mj.geometry import kernels as geometry_kernels
from swarm_mj.law import paper_kernels
from swarm_mj.metrics import kernels as metric_kernels
from swarm_mj.plant import kernels as plant_kernels


def _locator(dispatcher) -> _CacheLocator:
    return dispatcher._cache._impl.locator


def test_every_kernel_module_uses_the_stamped_locator():
    assert _jit_cache.INSTALLED
    for kernel in (geometry_kernels.inside_region, paper_kernels.step_kernel, plant_kernels.speeds_within,
                   metric_kernels.per_sample):
        locator = _locator(kernel)
        assert type(locator).__name__.startswith("SwarmMj"), type(locator)
        stamp = locator.get_source_stamp()
        assert stamp[-1] == _jit_cache.DIGEST == _jit_cache.kernels_digest()


def test_the_digest_changes_when_any_kernel_file_changes(tmp_path):
    for name in _jit_cache.KERNEL_FILES:
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(_jit_cache.HERE / name, tmp_path / name)
    base = _jit_cache.kernels_digest(tmp_path)
    assert base == _jit_cache.DIGEST
    for name in _jit_cache.KERNEL_FILES:
        path = tmp_path / name
        original = path.read_bytes()
        path.write_bytes(original + b"\n# an edit\n")
        assert _jit_cache.kernels_digest(tmp_path) != base, name
        path.write_bytes(original)
    assert _jit_cache.kernels_digest(tmp_path) == base


def test_another_packages_kernel_keeps_numbas_own_locator():
    from numba import njit

    @njit(cache=True)
    def outside(x):  # defined in tests/, not in swarm_mj/
        return x + 1

    assert outside(1) == 2
    assert not type(_locator(outside)).__name__.startswith("SwarmMj")
