"""Untrusted input: the limits on what a file may ask for, safe reading, strict YAML.

Pure python; imports neither numpy, mujoco nor rerun. A scenario file, a ``--set`` value and a
``rerun-from`` summary are all input a user (or a script) may get wrong or make hostile, so:

- A file is read only if it is a regular file (a FIFO or a device would block or never end) and
  no larger than a limit, read in one bounded call.
- YAML is composed by a loader that refuses nesting deeper than a limit, aliases that expand past a
  limit (a few hundred bytes of nested aliases reach billions of values), recursive aliases,
  duplicate keys (naming both lines) and integers of more digits than Python converts.
- Every limit is a :class:`Limit` with an environment variable that raises it; refusals say the
  estimate and the variable.

Errors are :class:`InputError` (a ``ValueError``) with a one-line message; ``config.ScenarioError``
subclasses it, so the CLI reports both as bad input (exit 2).
"""

from __future__ import annotations

import math
import os
import reprlib
import stat
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml


class InputError(ValueError):
    """An input is invalid or asks for more than a limit; the message is one line for the user."""


@dataclass(frozen=True)
class Limit:
    """A limit on what an input may ask for.

    Attributes:
        env: Environment variable that sets it (a positive integer); it is read at each check, so it
            also reaches sweep workers, which inherit the environment.
        default: The limit without the variable.
        unit: What is counted, for messages (``robots``, ``physics steps``).
        why: Why the limit exists (the README's reliability section lists these).
    """

    env: str
    default: int
    unit: str
    why: str

    def value(self) -> int:
        """The limit in force: the environment variable if set, else the default."""
        raw = os.environ.get(self.env, "").strip()
        if not raw:
            return self.default
        try:
            value = int(raw.replace("_", ""))
        except ValueError:
            value = 0
        if value < 1:
            raise InputError(f"{self.env}={short(raw)}: must be a positive integer (default {self.default})")
        return value

    def exceeded(self, amount: float) -> bool:
        return amount > self.value()

    def refusal(self, estimate: str) -> str:
        """``estimate``, followed by the limit and how to raise it."""
        return f"{estimate}, more than the limit of {self.value()} {self.unit} (set {self.env} to raise it)"


LIMITS: dict[str, Limit] = {
    "file_bytes": Limit("SWARM_MJ_MAX_FILE_BYTES", 1_000_000, "bytes",
                        "the parser takes about 0.6 s per 100,000 values; shipped scenarios are "
                        "under 3 kB"),
    "results_bytes": Limit("SWARM_MJ_MAX_RESULTS_BYTES", 64_000_000, "bytes",
                           "run summaries and sweep CSVs are read whole; a run's entry is about 6 kB"),
    "depth": Limit("SWARM_MJ_MAX_DEPTH", 32, "levels of nesting",
                   "a scenario nests at most 6 levels; deep nesting exhausts the parser's stack"),
    "yaml_values": Limit("SWARM_MJ_MAX_YAML_VALUES", 100_000, "YAML values",
                         "aliases make a small file expand exponentially (346 bytes reached 2.1 GB)"),
    "robots": Limit("SWARM_MJ_MAX_ROBOTS", 10_000, "robots",
                    "building the MuJoCo model is quadratic in bodies (about 15 s at 10,000)"),
    "walls": Limit("SWARM_MJ_MAX_WALLS", 1_000, "walls", "each wall is a body of the model, as a robot is"),
    "obstacles": Limit("SWARM_MJ_MAX_OBSTACLES", 1_000, "pillars",
                       "each pillar is a body of the model and a source of every nearby robot's APF"),
    "steps": Limit("SWARM_MJ_MAX_STEPS", 10_000_000, "physics steps",
                   "about half an hour at 100 robots on one core; the run keeps every control sample"),
    "rbf_centres": Limit("SWARM_MJ_MAX_RBF_CENTRES", 10_000, "RBF centres",
                         "weights and features are (robots x centres) arrays; the default is 81"),
    "memory_mb": Limit("SWARM_MJ_MAX_MEMORY_MB", 4_096, "MB",
                       "the estimated peak memory of a run (samples, network, model, neighbours)"),
    "runs": Limit("SWARM_MJ_MAX_RUNS", 100_000, "runs",
                  "seed lists, sweep grids and summaries are enumerated up front"),
}

@dataclass(frozen=True)
class Bound:
    """The values a numeric field allows: lo <= x <= hi (or <, where open), finite unless inf_ok.

    Every number in a scenario has one (``config.BOUNDS``, or a field's own
    ``dataclasses.field(metadata={"bound": Bound(...)})``; this module imports nothing of swarm_mj,
    so the controller's parameters can state theirs), so that no value, however large, can
    overflow what is computed from it (areas, step counts) or run without end. The bounds are
    wide: they keep the arithmetic finite and say what is physically meant; they tune nothing.

    Attributes:
        lo: Smallest allowed value.
        hi: Largest allowed value.
        lo_open: lo itself is not allowed.
        hi_open: hi itself is not allowed.
        inf_ok: +inf is allowed too (it means "no bound").
        unit: Unit for messages, with a leading space (" m").
        allowed: Replaces the generated "must be ..." text when given.
        limit: Name of a :data:`swarm_mj.files.inputs.LIMITS` entry that also caps the value (robots).
    """

    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False
    inf_ok: bool = False
    unit: str = ""
    allowed: str = ""
    limit: str = ""

    def problem(self, x: float) -> str | None:
        """What is wrong with x ("must be ..."), or None when it is allowed."""
        finite = not isinstance(x, float) or math.isfinite(x)
        if self.inf_ok and x == math.inf:
            return None
        above = x >= self.lo if not self.lo_open else x > self.lo
        below = x <= self.hi if not self.hi_open else x < self.hi
        if finite and above and below:
            if self.limit and LIMITS[self.limit].exceeded(x):
                lim = LIMITS[self.limit]
                return f"is more than the limit of {lim.value()} {lim.unit} (set {lim.env} to raise it)"
            return None
        if self.allowed:
            return f"must be {self.allowed}"
        no_bound = " (.inf for no bound)" if self.inf_ok else ""
        positive = self.lo > 0 or (self.lo == 0 and self.lo_open)
        if self.lo >= 0 and (not finite or x < 0 or (positive and x <= 0)):
            if self.inf_ok:
                return "must be > 0 (.inf for no bound)"
            return "must be a positive finite number" if positive else "must be a finite number >= 0"
        if not finite:
            return "must be finite"
        if not above:
            return f"must be {'more than' if self.lo_open else 'at least'} {self.lo:g}{self.unit}"
        if self.hi_open:
            return f"must be in [{self.lo:g}, {self.hi:g}){self.unit}"
        return f"must be at most {self.hi:g}{self.unit}{no_bound}"


_SHORT = reprlib.Repr()
_SHORT.maxlevel = 2
_SHORT.maxlist = _SHORT.maxtuple = _SHORT.maxset = _SHORT.maxfrozenset = 6
_SHORT.maxdict = 4
_SHORT.maxstring = 60
_SHORT.maxlong = 24
_SHORT.maxother = 60
SHORT_MAX = 80  # characters of a value in a message
INT_DIGITS = 4300  # Python's own limit on int(str) (sys.get_int_max_str_digits)


def short(value: Any) -> str:
    """repr(value) abbreviated to at most about 80 characters, without formatting all of it.

    A value built from aliases can expand to billions of elements: repr() of it would run out of
    memory, so the abbreviation must never build the whole text (reprlib stops at a few elements
    and levels).
    """
    if isinstance(value, float):
        return repr(value)
    text = _SHORT.repr(value)
    return text if len(text) <= SHORT_MAX else text[: SHORT_MAX - 3] + "..."


def clip(text: str, most: int = SHORT_MAX) -> str:
    """Text cut to at most ``most`` characters (no quotes added), for keys and flags in messages."""
    return text if len(text) <= most else text[: most - 3] + "..."


# --- files --------------------------------------------------------------------------------------


def read_input(path: str | Path, limit: Limit, what: str) -> bytes:
    """The bytes of a regular file no larger than ``limit``.

    Opened without blocking, so that a FIFO named as the file cannot hang the process; the type is
    checked on the open descriptor, and at most limit + 1 bytes are ever read (a file that grows
    while it is read, or one whose size the system reports as 0, is still bounded).

    Args:
        path: The file.
        limit: Its size limit, bytes.
        what: What the file should be, for messages ("scenario file").

    Raises:
        InputError: Missing, not a regular file, unreadable or too large.
    """
    path = Path(path)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise InputError(f"{path}: is a directory, not a {what}") from None
    except OSError as err:
        raise InputError(f"{path}: cannot be read: {err.strerror}") from None
    try:
        info = os.fstat(fd)
        if stat.S_ISDIR(info.st_mode):
            raise InputError(f"{path}: is a directory, not a {what}")
        if not stat.S_ISREG(info.st_mode):
            raise InputError(f"{path}: is {_file_kind(info.st_mode)}, not a {what} (give a regular file)")
        cap = limit.value()
        if info.st_size > cap:
            raise InputError(f"{path}: {limit.refusal(f'{info.st_size} bytes')}")
        chunks, size = [], 0
        while size <= cap:
            chunk = os.read(fd, min(cap + 1 - size, 1 << 20))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > cap:
            raise InputError(f"{path}: {limit.refusal(f'more than {cap} bytes')}")
        return b"".join(chunks)
    except OSError as err:
        raise InputError(f"{path}: cannot be read: {err.strerror}") from None
    finally:
        os.close(fd)


def check_regular(path: str | Path, what: str) -> None:
    """Refuse a missing path, a directory, a FIFO or a device before a library opens it and blocks."""
    path = Path(path)
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except OSError as err:
        raise InputError(f"{path}: cannot be read: {err.strerror}") from None
    if stat.S_ISDIR(mode):
        raise InputError(f"{path}: is a directory, not a {what}")
    if not stat.S_ISREG(mode):
        raise InputError(f"{path}: is {_file_kind(mode)}, not a {what} (give a regular file)")


def _file_kind(mode: int) -> str:
    kinds = ((stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"),
             (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))
    return next((name for test, name in kinds if test(mode)), "not a regular file")


def decode_text(raw: bytes, path: str | Path) -> str:
    """UTF-8 text without NUL bytes (a binary file named by mistake)."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text file (it is not valid UTF-8)") from None
    if "\x00" in text:
        raise InputError(f"{path}: not a text file (it holds NUL bytes)")
    return text


# --- strict YAML --------------------------------------------------------------------------------

Path_ = tuple[str | int, ...]


class YamlRefusal(Exception):
    """Raised inside the loader; :func:`load_yaml` turns it into a one-line message."""

    def __init__(self, line: int | None, path: Path_, message: str) -> None:
        super().__init__(message)
        self.line, self.path, self.message = line, path, message


def dotted(path: Path_) -> str:
    """("groups", 0, "count") -> "groups[0].count"; odd keys quoted and abbreviated."""
    parts = [f"[{p}]" if isinstance(p, int) else (p if p.isidentifier() else short(p)) for p in path]
    text = ".".join(parts).replace(".[", "[")
    return text if len(text) <= SHORT_MAX else f"{text[:40]}...{text[-30:]}"


class _Strict:
    """A composer that bounds depth and expanded size and refuses duplicate keys.

    pyyaml's composer passes each value's key node (or its index in a sequence) as ``index``; the
    loader keeps that path so that refusals name the dotted key. Sizes are counted with aliases
    expanded (an alias adds the size of the value it names), so a bomb is refused while it is
    composed, after a few hundred bytes, never after it is built.
    """

    anchors: dict[str, yaml.Node]
    # pyyaml's parser's, mixed in by both loaders below
    peek_event: Callable[[], Any]
    check_event: Callable[..., bool]

    def _setup(self) -> None:
        self.max_depth = LIMITS["depth"].value()
        self.max_values = LIMITS["yaml_values"].value()
        self._path: list[str | int | None] = []
        self._sizes: dict[int, int] = {}  # id(finished node) -> values it expands to, itself included
        self._count = 0  # values composed so far, aliases expanded

    def where(self) -> Path_:
        return tuple(p for p in self._path if p is not None)

    def compose_node(self, parent: yaml.Node | None, index: Any) -> yaml.Node:
        if isinstance(index, yaml.ScalarNode):
            self._path.append(str(index.value))
        elif isinstance(index, int) and not isinstance(index, bool):
            self._path.append(index)
        else:
            self._path.append(None)  # a key, or the root
        try:
            line = self.peek_event().start_mark.line + 1
            if self.check_event(yaml.AliasEvent):
                target = self.anchors.get(self.peek_event().anchor)
                if target is not None and id(target) not in self._sizes:
                    raise YamlRefusal(line, self.where(), "an alias inside the value it names "
                                      "(a recursive alias) is not allowed")
                node = super().compose_node(parent, index)  # type: ignore[misc]  # the loaders' Composer
                self._grow(self._sizes[id(node)], line)
                return node
            if len(self.where()) >= self.max_depth:
                raise YamlRefusal(line, self.where(), LIMITS["depth"].refusal(
                    f"nesting deeper than {len(self.where())} levels"))
            self._grow(1, line)
            node = super().compose_node(parent, index)  # type: ignore[misc]  # the loaders' Composer
            self._sizes[id(node)] = 1 + sum(self._sizes[id(child)] for child in _children(node))
            if isinstance(node, yaml.MappingNode):
                self._refuse_duplicates(node)
            elif (isinstance(node, yaml.ScalarNode) and node.tag == "tag:yaml.org,2002:int"
                  and len(node.value) > INT_DIGITS):
                raise YamlRefusal(line, self.where(), f"{short(node.value)}: an integer of "
                                  f"{len(node.value)} digits is not a number swarm_mj can use")
            return node
        finally:
            self._path.pop()

    def _grow(self, amount: int, line: int) -> None:
        self._count += amount
        if self._count > self.max_values:
            what = f"the document (aliases expanded) holds at least {self._count} values"
            raise YamlRefusal(line, self.where(), LIMITS["yaml_values"].refusal(what))

    def _refuse_duplicates(self, node: yaml.MappingNode) -> None:
        first: dict[tuple[str, str], int] = {}
        for key, _ in node.value:
            if not isinstance(key, yaml.ScalarNode) or key.tag == "tag:yaml.org,2002:merge":
                continue
            line = key.start_mark.line + 1
            if (key.tag, key.value) in first:
                before = first[key.tag, key.value]
                where = f"twice on line {line}" if before == line else f"lines {before} and {line}"
                raise YamlRefusal(line, (*self.where(), str(key.value)),
                                  f"the key is given twice ({where}); keep one")
            first[key.tag, key.value] = line


class _PyLoader(_Strict, yaml.SafeLoader):  # type: ignore[misc]  # pyyaml has no stubs: Any
    """The strict loader on pyyaml's pure-Python parser (its error messages are the ones shown)."""

    def __init__(self, text: str) -> None:
        yaml.SafeLoader.__init__(self, text)
        self._setup()


try:
    from yaml._yaml import CParser
except ImportError:  # pyyaml built without libyaml
    CParser = None

if CParser is not None:

    class _CLoader(_Strict, yaml.composer.Composer, CParser,  # type: ignore[misc]  # pyyaml: no stubs
                   yaml.constructor.SafeConstructor, yaml.resolver.Resolver):  # type: ignore[misc]
        """The strict loader on libyaml's parser: the same composer, about 4 times faster."""

        def __init__(self, text: str) -> None:
            CParser.__init__(self, text)
            yaml.composer.Composer.__init__(self)
            yaml.constructor.SafeConstructor.__init__(self)
            yaml.resolver.Resolver.__init__(self)
            self._setup()


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [part for pair in node.value for part in pair]
    return []


def _load(loader_class: Any, text: str) -> tuple[Any, yaml.Node | None]:
    loader = loader_class(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None, None
        return loader.construct_document(node), node
    finally:
        loader.dispose()


def load_yaml(text: str, file: str) -> tuple[Any, yaml.Node | None]:
    """Parse one YAML document strictly; returns (the document, its root node for line lookups).

    Raises:
        InputError: Not valid YAML, or it breaks a limit (depth, expanded size), a duplicate key, a
            recursive alias or an integer too long to convert. The message names the file, the line
            and the dotted key where known.
    """
    try:
        try:
            return _load(_CLoader if CParser is not None else _PyLoader, text)
        except yaml.YAMLError:
            if CParser is None:
                raise
            # libyaml words its errors differently; pyyaml's wording is the documented one.
            _load(_PyLoader, text)
            raise
    except YamlRefusal as err:
        where = f"{file}:{err.line}" if err.line else file
        key = f" {dotted(err.path)}:" if err.path else ""
        raise InputError(f"{where}:{key} {err.message}") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f"{file}:{mark.line + 1}" if mark else file
        raise InputError(f"{where}: not valid YAML: {_yaml_problem(err)}") from None
    except RecursionError:  # a depth limit raised beyond Python's stack
        raise InputError(f"{file}: nesting too deep for the parser; lower {LIMITS['depth'].env}") from None


def _yaml_problem(err: yaml.YAMLError) -> str:
    """pyyaml's problem text, with its context where the problem alone does not say what is wrong."""
    problem = getattr(err, "problem", None) or str(err).splitlines()[0]
    context = getattr(err, "context", None)
    context_mark = getattr(err, "context_mark", None)
    if context and "first occurrence" in context:  # a duplicate anchor
        line = f" (line {context_mark.line + 1})" if context_mark else ""
        return f"{context}{line}, {problem}"
    if context and problem.startswith("but "):
        return f"{context}, {problem}"
    return problem
