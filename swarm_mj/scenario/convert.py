"""The strict converter: YAML documents to frozen dataclasses, every key and value checked.

:class:`Converter` turns a parsed document into a dataclass tree by the fields' type hints, refusing
unknown keys (with the closest allowed one), wrong types and NaN; :func:`check_bounds` holds every number
to its field's :class:`~swarm_mj.files.inputs.Bound`. Every refusal is a one-line
:class:`~swarm_mj.scenario.schema.ScenarioError` naming the file, the dotted key and its line.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import re
import types
import typing
from typing import Any, Literal

import yaml

from swarm_mj.files.inputs import (
    Bound,
    dotted,
    short,
)
from swarm_mj.scenario.schema import DEFAULT_BOUND, PRESETS_OF, ScenarioError, field_bound


class Located:
    """Finds the line of a dotted key in the composed YAML, for error messages."""

    def __init__(self, root: yaml.Node | None) -> None:
        self._root = root

    def line(self, path: tuple[str | int, ...]) -> int | None:
        node = self._root
        line = None
        for part in path:
            if isinstance(node, yaml.MappingNode):
                match = [(k, v) for k, v in node.value if getattr(k, "value", None) == part]
                if not match:
                    return line
                key_node, node = match[0]
                line = key_node.start_mark.line + 1
            elif isinstance(node, yaml.SequenceNode) and isinstance(part, int):
                if part >= len(node.value):
                    return line
                node = node.value[part]
                line = node.start_mark.line + 1
            else:
                return line
        return line


class Converter:
    def __init__(self, file: str, located: Located) -> None:
        self.file = file
        self.located = located

    def fail(self, path: tuple[str | int, ...], message: str) -> ScenarioError:
        line = self.located.line(path) if path else None
        where = f"{self.file}:{line}" if line else self.file
        key = f" {dotted(path)}:" if path else ""
        return ScenarioError(f"{where}:{key} {message}")

    def convert(self, tp: Any, value: Any, path: tuple[str | int, ...]) -> Any:
        origin = typing.get_origin(tp)
        if origin is types.UnionType:
            inner = [a for a in typing.get_args(tp) if a is not type(None)]
            return None if value is None else self.convert(inner[0], value, path)
        if dataclasses.is_dataclass(tp):
            return self.dataclass(tp, value, path)
        if origin is Literal:
            allowed = typing.get_args(tp)
            if value not in allowed:
                options = ", ".join(repr(a) for a in allowed)
                return self._raise(path, f"{short(value)} is not allowed; use one of {options}")
            return value
        if tp is bool:
            if not isinstance(value, bool):
                return self._raise(path, f"{short(value)} is not a boolean; use true or false")
            return value
        if tp is int:
            if isinstance(value, bool) or not isinstance(value, int):
                return self._raise(path, f"{short(value)} is not an integer")
            return value
        if tp is float:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                return self._raise(path, f"{short(value)} is not a number{_float_hint(value)}")
            try:
                value = float(value)
            except OverflowError:  # an integer of hundreds of digits
                return self._raise(path, f"{short(value)} is too large for a number (at most about 1.8e308)")
            if math.isnan(value):
                return self._raise(path, "NaN is not allowed; give a number")
            return value
        if tp is str:
            if not isinstance(value, str):
                return self._raise(path, f"{short(value)} is not a string")
            return value
        if origin is tuple:
            args = typing.get_args(tp)
            if not isinstance(value, list):
                return self._raise(path, f"{short(value)} is not a list")
            if len(args) == 2 and args[1] is Ellipsis:
                return tuple(self.convert(args[0], v, (*path, i)) for i, v in enumerate(value))
            if len(value) != len(args):
                return self._raise(path, f"{short(value)} must be a list of {len(args)} values")
            pairs = enumerate(zip(args, value, strict=True))
            return tuple(self.convert(a, v, (*path, i)) for i, (a, v) in pairs)
        if origin is dict:
            if not isinstance(value, dict):
                return self._raise(path, f"{short(value)} is not a mapping")
            _, vt = typing.get_args(tp)
            return {str(k): self.convert(vt, v, (*path, str(k))) for k, v in value.items()}
        raise TypeError(f"unsupported field type {tp!r}")  # a bug in this module, not user input

    def _raise(self, path: tuple[str | int, ...], message: str) -> Any:
        raise self.fail(path, message)

    def dataclass(self, cls: Any, value: Any, path: tuple[str | int, ...]) -> Any:
        if value is None:
            value = {}
        if not isinstance(value, dict):
            kind = type(value).__name__
            raise self.fail(path, f"expected a mapping of keys, got a {kind} ({short(value)})")
        hints = typing.get_type_hints(cls)
        names = [f.name for f in dataclasses.fields(cls) if f.init and f.name != "source"]
        presets = PRESETS_OF.get(cls)
        base = None
        if presets is not None:  # ``preset: NAME`` starts from a named instance; other keys override it
            names = ["preset", *names]
            if "preset" in value:
                name = value["preset"]
                if not isinstance(name, str) or name not in presets:
                    options = ", ".join(repr(n) for n in presets)
                    raise self.fail((*path, "preset"), f"{short(name)} is not a preset; use one of {options}")
                base = presets[name]
        kwargs = {}
        for key, raw in value.items():
            if key not in names:
                hint = difflib.get_close_matches(str(key), names, n=1)
                suggestion = f"did you mean {hint[0]!r}? " if hint else ""
                raise self.fail((*path, str(key)), f"unknown key; {suggestion}allowed: {', '.join(names)}")
            if key != "preset":
                kwargs[key] = self.convert(hints[key], raw, (*path, key))
        return cls(**kwargs) if base is None else dataclasses.replace(base, **kwargs)


_LOOKS_LIKE_FLOAT = re.compile(r"^([-+]?[0-9][0-9_]*)(\.[0-9_]*)?[eE]([-+]?)([0-9]+)$")


def _float_hint(value: Any) -> str:
    """YAML 1.1 reads 1e-3 and 1.0e3 as text (a float needs a dot and a signed exponent): say so."""
    m = _LOOKS_LIKE_FLOAT.match(value) if isinstance(value, str) else None
    if not m:
        return ""
    return f" (YAML reads it as text; write {m[1]}{m[2] or '.0'}e{m[3] or '+'}{m[4]})"


def require(cond: bool, conv: Converter, path: tuple[str | int, ...], message: str) -> None:
    if not cond:
        raise conv.fail(path, message)


def check_bounds(obj: Any, conv: Converter, path: tuple[str | int, ...]) -> None:
    """Every number of a converted dataclass tree against its field's :class:`Bound`."""
    cls = type(obj)
    for f in dataclasses.fields(obj):
        if not f.init or f.name == "source":
            continue
        value = getattr(obj, f.name)
        at = (*path, f.name)
        bound = field_bound(cls, f) or DEFAULT_BOUND
        if dataclasses.is_dataclass(value):
            check_bounds(value, conv, at)
        elif isinstance(value, tuple):
            for k, x in enumerate(value):
                if dataclasses.is_dataclass(x):
                    check_bounds(x, conv, (*at, k))
                elif isinstance(x, tuple):  # a list of points
                    for kk, y in enumerate(x):
                        _check_number(y, bound, conv, (*at, k, kk))
                else:
                    _check_number(x, bound, conv, (*at, k))
        elif isinstance(value, dict):
            for key, x in value.items():
                _check_number(x, bound, conv, (*at, key))
        else:
            _check_number(value, bound, conv, at)


def _check_number(x: Any, bound: Bound, conv: Converter, path: tuple[str | int, ...]) -> None:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return
    problem = bound.problem(x)
    if problem:
        raise conv.fail(path, f"{short(x)} {problem}")
