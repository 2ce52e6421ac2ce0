"""The package's layers, held from its own source: imports point down, the pure core imports neither
mujoco nor rerun, no import circle, no module reaches into another's private names.

Imports are read statically from every module's syntax tree, those inside functions (lazy imports)
included, so a layer cannot be crossed by deferring the import. The pure-core check also imports
each core module in a fresh interpreter and looks at what got loaded.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "swarm_mj"

# Lower layers first; a module may import its own layer and the layers below it, never above.
LAYERS = [
    ("swarm_mj.types", "swarm_mj._version", "swarm_mj._jit_cache", "swarm_mj._jit"),
    ("swarm_mj.files",),
    ("swarm_mj.geometry", "swarm_mj.plant"),
    ("swarm_mj.law",),
    ("swarm_mj.scenario",),
    ("swarm_mj.world",),
    ("swarm_mj.metrics",),
    ("swarm_mj.run",),
    ("swarm_mj.outputs",),
    ("swarm_mj.studies",),
    ("swarm_mj.cli",),
    ("swarm_mj",),  # the package face
    ("swarm_mj.__main__",),
]
PURE = ("swarm_mj.types", "swarm_mj.files", "swarm_mj.geometry", "swarm_mj.plant", "swarm_mj.law",
        "swarm_mj.scenario", "swarm_mj.metrics")
RERUN_USERS = ("swarm_mj.outputs.record",)
MAX_LINES = 800


def _module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py")) if "scenarios" not in p.parts}


def _imports(path: Path) -> list[tuple[str, str | None, int]]:
    """(module, imported name or None, line) for every import in the file, at any depth."""
    out: list[tuple[str, str | None, int]] = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out += [(a.name, None, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out += [(node.module, a.name, node.lineno) for a in node.names]
    return out


def _target(module: str, name: str | None) -> str:
    """The swarm_mj module an import loads: ``from swarm_mj.law import paper`` loads swarm_mj.law.paper,
    ``from swarm_mj import load_scenario`` the package face."""
    if name is not None and f"{module}.{name}" in MODULES:
        return f"{module}.{name}"
    return module


def _edges() -> dict[str, set[str]]:
    graph: dict[str, set[str]] = {m: set() for m in MODULES}
    for mod, path in MODULES.items():
        for module, name, _ in _imports(path):
            if module == "swarm_mj" or module.startswith("swarm_mj."):
                target = _target(module, name)
                if target != mod:
                    graph[mod].add(target)
    return graph


def _layer(module: str) -> int:
    best = -1, 0
    for rank, prefixes in enumerate(LAYERS):
        for prefix in prefixes:
            if module == prefix or module.startswith(prefix + "."):
                best = max(best, (len(prefix), rank))
    assert best[0] >= 0, f"{module} is in no layer: add it to LAYERS"
    return best[1]


def test_every_module_has_a_layer():
    for mod in MODULES:
        _layer(mod)


def _upward(graph: dict[str, set[str]]) -> list[str]:
    return sorted(f"{a} -> {b}" for a, targets in graph.items() for b in targets if _layer(b) > _layer(a))


def test_imports_point_down_the_layers():
    upward = _upward(_edges())
    assert not upward, "imports that climb a layer:\n" + "\n".join(upward)


def test_the_layer_check_catches_an_upward_import():
    # what the old model.py did (the face's __version__), and a law that would reach the step loop
    old = {"swarm_mj.world.model": {_target("swarm_mj", "__version__")},
           "swarm_mj.law.paper": {"swarm_mj.run.loop", "swarm_mj.geometry.regions"}}
    assert _upward(old) == ["swarm_mj.law.paper -> swarm_mj.run.loop", "swarm_mj.world.model -> swarm_mj"]


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Every import circle a depth-first walk of ``graph`` meets, each as its modules in order."""
    colour: dict[str, int] = {}  # 1: on the walk's stack, 2: done
    stack: list[str] = []
    cycles: list[list[str]] = []

    def visit(m: str) -> None:
        colour[m] = 1
        stack.append(m)
        for n in sorted(graph.get(m, ())):
            if colour.get(n, 0) == 1:
                cycles.append([*stack[stack.index(n):], n])
            elif colour.get(n, 0) == 0:
                visit(n)
        stack.pop()
        colour[m] = 2

    for m in sorted(graph):
        if colour.get(m, 0) == 0:
            visit(m)
    return cycles


def test_no_import_circle():
    cycles = _cycles(_edges())
    assert not cycles, "import circles: " + "; ".join(" -> ".join(c) for c in cycles)


def test_the_circle_check_catches_the_old_api_cheah2009_circle():
    graph = {"swarm_mj.law.api": {"swarm_mj.law.cheah2009", "swarm_mj.law.paper"},
             "swarm_mj.law.cheah2009": {"swarm_mj.law.api"}, "swarm_mj.law.paper": set()}
    assert _cycles(graph) == [["swarm_mj.law.api", "swarm_mj.law.cheah2009", "swarm_mj.law.api"]]


def test_the_pure_core_names_neither_mujoco_nor_rerun():
    offending = []
    for mod, path in MODULES.items():
        if not any(mod == p or mod.startswith(p + ".") for p in PURE):
            continue
        for module, _, line in _imports(path):
            if module.split(".")[0] in ("mujoco", "rerun"):
                offending.append(f"{mod}:{line} imports {module}")
    assert not offending, "\n".join(offending)


def test_only_the_recording_imports_rerun():
    users = sorted({mod for mod, path in MODULES.items()
                    for module, _, _ in _imports(path) if module.split(".")[0] == "rerun"})
    assert users == list(RERUN_USERS)


def test_importing_the_pure_core_loads_neither_mujoco_nor_rerun():
    core = sorted(m for m in MODULES if any(m == p or m.startswith(p + ".") for p in PURE))
    code = ("import importlib, json, sys\n"
            f"for m in {core!r}: importlib.import_module(m)\n"
            "print(json.dumps(sorted(k for k in sys.modules if k.split('.')[0] in ('mujoco', 'rerun'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == []


def _private_uses(path: Path, mod: str) -> list[str]:
    """Names with a leading underscore that ``path`` takes from another swarm_mj module."""
    tree = ast.parse(path.read_text())
    found = []
    aliases: dict[str, str] = {}  # local name -> the swarm_mj module it is bound to
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("swarm_mj"):
            for a in node.names:
                target = _target(node.module, a.name)
                if target in MODULES and target != node.module:
                    aliases[a.asname or a.name] = target
                elif a.name.startswith("_") and not a.name.startswith("__") and node.module != mod:
                    found.append(f"{mod}:{node.lineno} imports {node.module}.{a.name}")
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("swarm_mj") and a.asname:
                    aliases[a.asname] = a.name
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in aliases
                and node.attr.startswith("_") and not node.attr.startswith("__")):
            found.append(f"{mod}:{node.lineno} reads {aliases[node.value.id]}.{node.attr}")
    return found


def test_no_module_takes_another_modules_private_names():
    found = [line for mod, path in MODULES.items() for line in _private_uses(path, mod)]
    assert not found, "\n".join(found)


def test_the_private_name_check_catches_one(tmp_path: Path):
    bad = tmp_path / "bad.py"
    bad.write_text("from swarm_mj.law.paper_compiled import _Workspace\n"
                   "from swarm_mj.geometry import regions\n"
                   "x = regions._secret\n")
    assert len(_private_uses(bad, "swarm_mj.bad")) == 2


@pytest.mark.parametrize("mod", sorted(MODULES))
def test_no_module_is_over_800_lines(mod: str):
    lines = len(MODULES[mod].read_text().splitlines())
    assert lines <= MAX_LINES, f"{mod}: {lines} lines"


def test_the_face_exports_exactly_its_lazy_names_and_each_resolves():
    import swarm_mj

    assert set(swarm_mj.__all__) == {"__version__", *swarm_mj._HOMES}
    for name in swarm_mj.__all__:
        assert getattr(swarm_mj, name) is not None
    with pytest.raises(AttributeError, match="no attribute 'load_scenarios'"):
        swarm_mj.load_scenarios  # noqa: B018
