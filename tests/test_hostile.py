"""Hostile input: broken scenario files made by mutating the shipped ones, bad command lines, limits.

Every case must give exit code 2 and one line on stderr that names the file (or the flag), with no
traceback, before any simulation starts. Most cases run in-process through ``main(argv)``; a sample
of the heaviest runs as real processes, timed and with their peak memory (ru_maxrss) measured.
"""

from __future__ import annotations

import copy
import dataclasses
import json
import math
import os
import subprocess
import sys
import time
import typing
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from shipped import SHIPPED

from swarm_mj.cli.commands import main
from swarm_mj.files.inputs import LIMITS
from swarm_mj.law.params import ControllerParams
from swarm_mj.scenario import schema as config
from swarm_mj.scenario.budget import estimate_memory
from swarm_mj.scenario.load import load_scenario, parse_scenario
from swarm_mj.scenario.schema import ScenarioError, field_bound

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "scenario" / "bad_scenarios"
SECONDS = 10.0  # each case must be refused within this
MEMORY_MB = 500.0  # and within this peak memory (measured on the subprocess sample)


@pytest.fixture(autouse=True)
def _default_limits(monkeypatch):
    for limit in LIMITS.values():
        monkeypatch.delenv(limit.env, raising=False)


def _dotted(path: tuple[str | int, ...]) -> str:
    return ".".join(f"[{p}]" if isinstance(p, int) else p for p in path).replace(".[", "[")


def _leaves(x: Any, path: tuple[str | int, ...] = ()):
    if isinstance(x, dict):
        for k, v in x.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(x, list):
        for i, v in enumerate(x):
            yield from _leaves(v, (*path, i))
    else:
        yield path, x


def _set(doc: Any, path: tuple[str | int, ...], value: Any) -> Any:
    doc = copy.deepcopy(doc)
    node = doc
    for part in path[:-1]:
        node = node[part]
    node[path[-1]] = value
    return doc


# --- the mutation corpus ------------------------------------------------------------------------

# Values no numeric field can take: each is refused by type, by finiteness or by every field's range.
NUMERIC_MUTATIONS: list[tuple[str, Any]] = [
    ("int400", 10**400), ("inf", math.inf), ("-inf", -math.inf), ("nan", math.nan), ("1e300", 1e300),
    ("-1e300", -1e300), ("text", "many"), ("list", [1.0]), ("mapping", {"x": 1.0}), ("null", None),
]
# Keys whose values are physically non-negative (counts, sizes, times, gains, rates, colours).
NON_NEGATIVE = {
    "count", "radius", "mass", "force_limit", "timestep", "control_period", "duration", "speed_limit",
    "size", "speed_max", "min_separation", "radii", "inner", "outer", "blend", "start", "time",
    "fraction", "damping", "detection_range", "rbf_width", "k_v", "k_g", "beta", "k_q", "gamma", "k_F",
    "apf_c", "sensing_horizon", "range_min", "obstacle_range", "apf_speed_max", "shape_speed_max",
    "apf_yield_clearance",
    "figure_times", "color", "friction", "seed",
}


def _mutants() -> list[tuple[str, str, str]]:
    """(id, YAML text, text the message must contain) for every mutation of every shipped file."""
    out: list[tuple[str, str, str]] = []
    for path in SHIPPED:
        text = path.read_text()
        doc = yaml.safe_load(text)
        stem = path.stem
        leaves = list(_leaves(doc))
        numeric = [(p, v) for p, v in leaves if isinstance(v, (int, float)) and not isinstance(v, bool)]
        for k, (p, original) in enumerate(numeric):
            # Two mutations per leaf, rotating through the list so that every kind meets every field
            # (no numeric field is optional, so null too must be refused everywhere).
            for name, value in (NUMERIC_MUTATIONS[k % 10], NUMERIC_MUTATIONS[(k + 5) % 10]):
                out.append((f"{stem}:{_dotted(p)}={name}", yaml.safe_dump(_set(doc, p, value)), _dotted(p)))
            last = next((x for x in reversed(p) if isinstance(x, str)), "")
            if last in NON_NEGATIVE:
                value = -1 if isinstance(original, int) else -1.0
                out.append((f"{stem}:{_dotted(p)}=negative", yaml.safe_dump(_set(doc, p, value)), _dotted(p)))
        for p, _ in ((p, v) for p, v in leaves if isinstance(v, str)):
            # A string field (name, choice, check) given a number or a list.
            value = 7 if len(out) % 2 else ["a", "b"]
            out.append((f"{stem}:{_dotted(p)}=swapped", yaml.safe_dump(_set(doc, p, value)), _dotted(p)))
        for p, region in ((p, v) for p, v in _dicts(doc) if "shape" in v):
            # Deleting what a shape needs (radius, radii, inner/outer), or the shape of an ellipse.
            needs = {"circle": "radius", "ellipse": "radii", "ring": "inner", "box": "size",
                     "polygon": "points", "union": "of", "intersection": "of",
                     "difference": "of"}[region["shape"]]
            cut = {k: v for k, v in region.items() if k != needs}
            out.append((f"{stem}:{_dotted(p)}-{needs}", yaml.safe_dump(_set(doc, p, cut)), _dotted(p)))
            if region["shape"] == "ellipse":
                cut = {k: v for k, v in region.items() if k != "shape"}
                out.append((f"{stem}:{_dotted(p)}-shape", yaml.safe_dump(_set(doc, p, cut)), _dotted(p)))
        for k, group in enumerate(doc.get("groups", [])):
            for key in ("name", "count"):  # a group's regions have a default; these do not
                cut = {x: v for x, v in group.items() if x != key}
                out.append((f"{stem}:groups[{k}]-{key}", yaml.safe_dump(_set(doc, ("groups", k), cut)),
                            f"groups[{k}]"))
        for key, value in doc.items():
            # A section given twice: the file as shipped, plus the section again at its end.
            twice = f"{text.rstrip()}\n{key}: {json.dumps(value)}\n"
            out.append((f"{stem}:{key}-twice", twice, f"{key}: the key is given twice"))
        deep: Any = 1.0
        for _ in range(40):
            deep = [deep]
        out.append((f"{stem}:deep-list", yaml.safe_dump(_set(doc, ("robots", "radius"), deep)), "nesting"))
        out.append((f"{stem}:deep-mapping", text + "controller:\n" + "".join(
            "  " * (i + 1) + f"k{i}:\n" for i in range(40)), "nesting"))
        bomb = "".join(f"b{k}: &b{k} [{', '.join([f'*b{k - 1}' if k else 'x'] * 9)}]\n" for k in range(9))
        out.append((f"{stem}:alias-bomb", text + bomb, "YAML values"))
        out.append((f"{stem}:recursive-alias", text + "loop: &loop [1, *loop]\n", "recursive alias"))
        out.append((f"{stem}:int-5000-digits", text.replace("seed: 0", "seed: " + "9" * 5000, 1)
                    if "seed: 0" in text else text + "seed: " + "9" * 5000 + "\n", "seed"))
    return out


def _dicts(x: Any, path: tuple[str | int, ...] = ()):
    if isinstance(x, dict):
        yield path, x
        for k, v in x.items():
            yield from _dicts(v, (*path, k))
    elif isinstance(x, list):
        for i, v in enumerate(x):
            yield from _dicts(v, (*path, i))


MUTANTS = _mutants()


def _cli(argv: list[str], capsys) -> tuple[int, str, float]:
    started = time.perf_counter()
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own errors
        code = int(exc.code or 0)
    err = capsys.readouterr().err
    return code, err, time.perf_counter() - started


def _assert_refused(code: int, err: str, needle: str, seconds: float) -> None:
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err  # the bar is at most 3 lines; the project's style is one
    assert lines[0].startswith("swarm-mj: error: ")
    assert "Traceback" not in err
    assert needle in lines[0], f"{needle!r} not in {lines[0]!r}"
    assert seconds < SECONDS
    assert len(lines[0]) < 400  # never a huge expanded value


def test_the_mutation_corpus_is_large_and_covers_every_kind():
    kinds = {case_id.rsplit("=", 1)[-1] for case_id, _, _ in MUTANTS if "=" in case_id}
    assert {name for name, _ in NUMERIC_MUTATIONS} | {"negative", "swapped"} <= kinds
    assert len(MUTANTS) >= 300
    assert len({case_id for case_id, _, _ in MUTANTS}) == len(MUTANTS)


@pytest.mark.parametrize("case_id, text, needle", MUTANTS, ids=[m[0] for m in MUTANTS])
def test_mutated_scenario_is_refused(case_id, text, needle, tmp_path, capsys):
    path = tmp_path / f"{case_id.split(':')[0]}.yaml"
    path.write_text(text)
    code, err, seconds = _cli(["validate", str(path)], capsys)
    _assert_refused(code, err, str(path), seconds)
    assert needle in err, f"{needle!r} not in {err!r}"


def test_the_hand_written_corpus_counts_toward_the_bar():
    files = [p for p in CORPUS.glob("*.yaml") if p.name != "expected.yaml"]
    assert len(files) >= 90
    assert len(files) + len(MUTANTS) >= 150


# --- bad command lines --------------------------------------------------------------------------


@pytest.fixture(scope="module")
def inputs(tmp_path_factory) -> dict[str, Path]:
    """Foreign and damaged files for the command lines below."""
    d = tmp_path_factory.mktemp("inputs")
    smoke = (ROOT / "scenarios" / "smoke.yaml").read_text()
    files: dict[str, Path] = {}

    def put(name: str, data: bytes | str) -> None:
        files[name] = d / name
        (d / name).write_bytes(data.encode() if isinstance(data, str) else data)

    np.savez(d / "foreign.npz", a=np.zeros(3))
    files["foreign.npz"] = d / "foreign.npz"
    put("garbage.npz", b"PK\x03\x04 not a zip at all")
    put("foreign.csv", "a,b\n1,2\n")
    put("latin1.csv", "seed,dynamics,passed\n0,contact,Tr\xe9s\n".encode("latin-1"))
    put("empty.csv", "")
    entry = {"scenario": "smoke", "scenario_text": smoke, "seed": 0, "dynamics": "contact",
             "duration": 1.0, "status": "completed", "final_metrics": {"inside_fraction": 1.0},
             "overrides": {}}

    def summary(name: str, **changes: Any) -> None:
        doc = {**entry, **changes}
        put(name, json.dumps({k: v for k, v in doc.items() if v is not _DROP}))

    summary("magic.json", dynamics="magic")
    summary("seed.json", seed=-1)
    summary("edited.json", scenario_text=smoke.replace("count: 12", "count: 1200000"))
    summary("duration.json", duration=1e300)
    summary("missing.json", final_metrics=_DROP)
    summary("metrics_list.json", final_metrics=[1])
    summary("override_int.json", overrides={"robots.count": 5})
    summary("status.json", status="exploded")
    summary("twice.json", scenario_text=smoke + "\nseed: 3\n")
    put("infinity.json", json.dumps(entry).replace('"inside_fraction": 1.0', '"inside_fraction": Infinity'))
    put("two.json", json.dumps([entry, {**entry, "dynamics": "magic"}]))
    put("truncated.json", json.dumps(entry)[:200])
    put("latin1.json", b'{"scenario": "caf\xe9"}')
    put("list_empty.json", "[]")
    put("deep.json", "[" * 100_000 + "]" * 100_000)
    put("bigint.json", json.dumps(entry).replace('"seed": 0', '"seed": ' + "9" * 5000))
    put("big.yaml", "description: x\n" + "#" * 2_000_000 + "\n")
    os.mkfifo(d / "fifo")
    files["fifo"] = d / "fifo"
    files["dir"] = d
    return files


_DROP = object()

# (argv, what the message must name); {name} is the path of inputs[name].
BAD_COMMAND_LINES: list[tuple[str, str]] = [
    ("run smoke --seeds 0-999999999", "--seeds"),
    ("run smoke --seeds 5-3", "--seeds"),
    ("run smoke --seeds -1", "--seeds"),
    ("run smoke --seeds 0-x", "--seeds"),
    ("run smoke --seeds 0,,1", "--seeds"),
    ("run smoke --seeds 99999999999999999999", "--seeds"),
    ("run smoke --seeds " + "9" * 5000, "--seeds"),
    ("run smoke --seed -1", "--seed"),
    ("run smoke --seed 1.5", "--seed"),
    ("run smoke --seed 9999999999999999999999", "--seed"),
    ("run smoke --duration inf", "--duration"),
    ("run smoke --duration nan", "--duration"),
    ("run smoke --duration -1", "--duration"),
    ("run smoke --duration 0", "--duration"),
    ("run smoke --duration 1e12", "--duration"),
    ("run smoke --duration 1e400", "--duration"),
    ("run smoke --duration abc", "--duration"),
    ("run smoke --seeds 0-3 --duration 1e9", "--duration"),
    ("run smoke --seeds 0-1 --rrd {dir}/a.rrd", "--rrd"),  # one run's output: refused, not dropped
    ("run smoke --seeds 0-1 --save {dir}/a.npz", "--save"),
    ("run smoke --record-every 0", "--record-every"),
    ("run smoke --record-every -3", "--record-every"),
    ("run smoke --record-every x", "--record-every"),
    ("run smoke --panel-times 1,inf", "--panel-times"),
    ("run smoke --panel-times -1", "--panel-times"),
    ("run smoke --panel-times a,b", "--panel-times"),
    ("run smoke --panel-times " + ",".join(["1"] * 17), "--panel-times"),
    ("run smoke --dynamics magic", "--dynamics"),
    ("run smoke --set expect.0.x=1", "--set expect.0.x"),
    ("run smoke --set controller.k_v", "--set"),
    ("run smoke --set =1", "--set"),
    ("run smoke --set controller..k_v=1", "--set"),
    ("run smoke --set controller.k_v=-1", "controller.k_v"),
    ("run smoke --set controller.k_v=.inf", "controller.k_v"),
    ("run smoke --set controller.apf_accel_max=-1", "controller.apf_accel_max"),
    ("run smoke --set robots.count=300000", "SWARM_MJ_MAX_ROBOTS"),
    ("run smoke --set simulation.duration=1.0e+308", "simulation.duration"),
    ("run smoke --set controller.k_v=[unclosed", "--set"),
    ("run smoke --set regions.9.radius=1", "--set"),
    ("run smoke --set seed.x=1", "--set"),
    ("run smoke --set controller.k_v=" + "[" * 40 + "]" * 40, "--set"),
    ("run smoke --set description=&a [*a]", "recursive alias"),
    ("run smoke --set seed=" + "9" * 5000, "--set"),
    ("run no_such_scenario", "no_such_scenario"),
    ("run /nonexistent/x.yaml", "/nonexistent/x.yaml"),
    ("run {dir}", "{dir}"),
    ("run {fifo}", "{fifo}"),
    ("run {big.yaml}", "SWARM_MJ_MAX_FILE_BYTES"),
    ("run /dev/zero", "/dev/zero"),
    ("validate smoke {fifo}", "{fifo}"),
    ("model {fifo} -o {dir}/m.xml", "{fifo}"),
    ("figure {foreign.npz} -o {dir}/f.png", "{foreign.npz}"),
    ("figure {garbage.npz} -o {dir}/f.png", "{garbage.npz}"),
    ("figure {dir}/missing.npz -o {dir}/f.png", "missing.npz"),
    ("figure {fifo} -o {dir}/f.png", "{fifo}"),
    ("figure {dir} -o {dir}/f.png", "{dir}"),
    ("figure {foreign.npz} -o {dir}/f.png --panel-times nan", "--panel-times"),
    ("sweep --summarize {latin1.csv}", "{latin1.csv}"),
    ("sweep --summarize {foreign.csv}", "{foreign.csv}"),
    ("sweep --summarize {empty.csv}", "{empty.csv}"),
    ("sweep --summarize {dir}/missing.csv", "missing.csv"),
    ("sweep --summarize {fifo}", "{fifo}"),
    ("sweep smoke --workers 0", "--workers"),
    ("sweep smoke --workers 100000", "--workers"),
    ("sweep smoke --seeds 0-99999 --dynamics contact,ideal --out {dir}/s.csv", "SWARM_MJ_MAX_RUNS"),
    ("sweep smoke --dynamics magic --out {dir}/s.csv", "--dynamics"),
    ("sweep smoke --set controller.k_v= --out {dir}/s.csv", "--set"),
    ("sweep smoke --set controller.k_v=-1,2 --out {dir}/s.csv", "controller.k_v"),
    ("sweep", "SCENARIO"),
    ("bench --robots 0", "--robots"),
    ("bench --robots 300000", "--robots"),
    ("bench --robots 1-5", "--robots"),
    ("bench --seconds inf", "--seconds"),
    ("bench --seconds 0", "--seconds"),
    ("bench --repeats 0", "--repeats"),
    ("bench --repeats 1000", "--repeats"),
    ("compare smoke --seeds 0-999999999", "--seeds"),
    ("compare smoke --record-every 0", "--record-every"),
    ("rerun-from {magic.json}", "{magic.json}: dynamics: 'magic' is not allowed"),
    ("rerun-from {seed.json}", "{seed.json}: seed"),
    ("rerun-from {edited.json}", "{edited.json}[0].scenario_text"),
    ("rerun-from {duration.json}", "{duration.json}: duration"),
    ("rerun-from {missing.json}", "{missing.json}"),
    ("rerun-from {metrics_list.json}", "{metrics_list.json}: final_metrics"),
    ("rerun-from {override_int.json}", "{override_int.json}: overrides"),
    ("rerun-from {status.json}", "{status.json}: status"),
    ("rerun-from {twice.json}", "the key is given twice"),
    ("rerun-from {infinity.json}", "final_metrics.inside_fraction"),
    ("rerun-from {two.json}", "[1].dynamics"),
    ("rerun-from {truncated.json}", "{truncated.json}"),
    ("rerun-from {latin1.json}", "{latin1.json}"),
    ("rerun-from {list_empty.json}", "{list_empty.json}"),
    ("rerun-from {deep.json}", "{deep.json}"),
    ("rerun-from {bigint.json}", "{bigint.json}"),
    ("rerun-from {fifo}", "{fifo}"),
    ("rerun-from {dir}/missing.json", "missing.json"),
    ("", "COMMAND"),
    ("explode", "explode"),
    ("run", "SCENARIO"),
]


def _fill(text: str, files: dict[str, Path]) -> str:
    for name, path in files.items():
        text = text.replace("{" + name + "}", str(path))
    return text


def _argv(template: str, files: dict[str, Path]) -> list[str]:
    if template.startswith("run smoke --set description="):  # a value with a space
        return ["run", "smoke", "--set", template.split("--set ", 1)[1]]
    return [_fill(w, files) for w in template.split()]


def test_there_are_at_least_60_bad_command_lines():
    assert len(BAD_COMMAND_LINES) >= 60


@pytest.mark.parametrize("template, needle", BAD_COMMAND_LINES,
                         ids=[t[:60] or "(none)" for t, _ in BAD_COMMAND_LINES])
def test_bad_command_line_is_refused_before_any_run(template, needle, inputs, capsys, monkeypatch):
    import swarm_mj.run.loop

    def no_run(*args, **kwargs):
        raise AssertionError("a simulation started")

    monkeypatch.setattr(swarm_mj.run.loop.Simulation, "run", no_run)
    code, err, seconds = _cli(_argv(template, inputs), capsys)
    _assert_refused(code, err, _fill(needle, inputs), seconds)


def test_a_bad_limit_variable_is_named(capsys, monkeypatch):
    monkeypatch.setenv("SWARM_MJ_MAX_ROBOTS", "many")
    code, err, seconds = _cli(["validate", "smoke"], capsys)
    _assert_refused(code, err, "SWARM_MJ_MAX_ROBOTS='many': must be a positive integer", seconds)
    monkeypatch.setenv("SWARM_MJ_MAX_RUNS", "0")
    code, err, seconds = _cli(["run", "smoke", "--seeds", "0-3"], capsys)
    _assert_refused(code, err, "SWARM_MJ_MAX_RUNS='0'", seconds)


# --- limits: stated, and raised by their variable ----------------------------------------------

_LONG = """robots: {count: 6}
initial: {size: [12.0, 12.0]}
regions: [{shape: circle, radius: 3.0}]
simulation: {duration: 200.0, timestep: 1.0e-5}
"""
# (scenario text or corpus file, the variable that raises its limit, a value that lets it through)
RAISED = [
    ("file:too_many_walls.yaml", {"SWARM_MJ_MAX_WALLS": "2000"}),
    ("file:memory_too_large.yaml", {"SWARM_MJ_MAX_MEMORY_MB": "100000"}),
    ("file:rbf_grid_too_large.yaml", {"SWARM_MJ_MAX_RBF_CENTRES": str(2 * 10**7),
                                      "SWARM_MJ_MAX_MEMORY_MB": "100000"}),
    (_LONG, {"SWARM_MJ_MAX_STEPS": str(10**8)}),
    (_LONG.replace("count: 6", "count: 12000").replace("12.0, 12.0", "400.0, 400.0")
     .replace("radius: 3.0", "radius: 100.0").replace("duration: 200.0, timestep: 1.0e-5", "duration: 1.0"),
     {"SWARM_MJ_MAX_ROBOTS": "20000"}),
]


@pytest.mark.parametrize("source, env", RAISED, ids=[next(iter(e)) for _, e in RAISED])
def test_a_limit_is_raised_by_its_variable(source, env, monkeypatch):
    text = (CORPUS / source[5:]).read_text() if source.startswith("file:") else source
    with pytest.raises(ScenarioError, match=f"set {next(iter(env))} to raise it"):
        parse_scenario(text, "s.yaml")
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    parse_scenario(text, "s.yaml")


@pytest.mark.parametrize("name, env, value", [("alias_bomb.yaml", "SWARM_MJ_MAX_YAML_VALUES", "1000000000"),
                                              ("deep_nesting.yaml", "SWARM_MJ_MAX_DEPTH", "50")])
def test_past_a_yaml_limit_the_file_is_judged_by_its_content(name, env, value, monkeypatch):
    with pytest.raises(ScenarioError, match=f"set {env} to raise it"):
        load_scenario(CORPUS / name)
    monkeypatch.setenv(env, value)
    with pytest.raises(ScenarioError, match=r"description: .* is not a string"):  # a list, not text
        load_scenario(CORPUS / name)


def test_every_limit_is_documented_in_the_readme():
    readme = (ROOT / "README.md").read_text()
    for limit in LIMITS.values():
        assert limit.env in readme and f"{limit.default:,}" in readme.replace("_", ",")


def test_the_file_size_limit_reads_no_more_than_it_allows(tmp_path, monkeypatch):
    path = tmp_path / "fifty.yaml"
    path.write_text("seed: 0\n" + "# padding\n" * 5_000_000)  # 50 MB
    started = time.perf_counter()
    with pytest.raises(ScenarioError, match=r"50000008 bytes, more than the limit of 1000000 bytes"):
        load_scenario(path)
    assert time.perf_counter() - started < 1.0
    monkeypatch.setenv("SWARM_MJ_MAX_FILE_BYTES", "100")
    with pytest.raises(ScenarioError, match="more than the limit of 100 bytes"):
        load_scenario(ROOT / "scenarios" / "smoke.yaml")
    with pytest.raises(ScenarioError, match="characters, more than the limit of 100 bytes"):
        parse_scenario((ROOT / "scenarios" / "smoke.yaml").read_text(), "text")


# --- every number has a stated range -------------------------------------------------------------


def _parts(tp: Any) -> set[Any]:
    """The types a hint is built from (float | None -> {float}; tuple[float, ...] -> {float})."""
    args = [a for a in typing.get_args(tp) if a is not type(None) and a is not Ellipsis]
    if not args or typing.get_origin(tp) is typing.Literal:
        return {tp}
    return set().union(*(_parts(a) for a in args))


def _numeric_fields(cls: type, seen: set[type] | None = None):
    """(class, field) for every field under cls that holds numbers (alone, in tuples or mappings)."""
    seen = set() if seen is None else seen
    if cls in seen:
        return
    seen.add(cls)
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        if not f.init or f.name == "source":
            continue
        parts = _parts(hints[f.name])
        for part in parts:
            if dataclasses.is_dataclass(part):
                yield from _numeric_fields(part, seen)
        if parts & {int, float}:
            yield cls, f


def test_every_numeric_field_states_its_allowed_range():
    missing = [f"{cls.__name__}.{f.name}" for cls, f in _numeric_fields(config.Scenario)
               if field_bound(cls, f) is None]
    assert not missing, f"state a Bound for {missing} (config.BOUNDS or field metadata)"
    names = {f.name for _, f in _numeric_fields(config.Scenario) if _ is ControllerParams}
    stale = set(config.BOUNDS[ControllerParams]) - names
    assert not stale, f"config.BOUNDS lists fields ControllerParams no longer has: {sorted(stale)}"


def test_every_controller_field_refuses_what_no_gain_can_be():
    """A stated range is a real check: each numeric controller field refuses -inf and 1e300."""
    for _, f in (x for x in _numeric_fields(config.Scenario) if x[0] is ControllerParams):
        for bad in ("-.inf", "1.0e+300"):
            value = f"[{bad}]" if "levels" in f.name else bad
            with pytest.raises(ScenarioError, match=f"controller.{f.name}"):
                parse_scenario(f"controller: {{{f.name}: {value}}}", "c.yaml")


def test_the_shipped_scenarios_are_within_every_limit():
    for path in SHIPPED:
        load_scenario(path)


# --- the estimate behind the memory limit --------------------------------------------------------

_MEASURE = """
import sys
from swarm_mj.scenario.load import parse_scenario
from swarm_mj.scenario.budget import estimate_memory
from swarm_mj.run.loop import run_scenario
sc = parse_scenario(sys.stdin.read(), "m.yaml")
# numba itself is imported before the baseline (swarm_mj.run.loop imports it), as mujoco is; loading
# the kernels' cached machine code is part of the run, and of the estimate ("compiled kernels")
def status(key):  # kB; VmHWM is this program's peak (ru_maxrss would include the forking parent's)
    with open("/proc/self/status") as fh:
        return int(fh.read().split(key + ":")[1].split()[0]) * 1024
before = status("VmRSS")
result = run_scenario(sc)
print(status("VmHWM") - before, sum(estimate_memory(sc).values()), result.status)
"""


def _levels(k: int) -> str:
    return "[" + ", ".join(f"{-9 + 18 * i / (k - 1):.3f}" for i in range(k)) + "]"


def _measured(text: str) -> tuple[float, float]:
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, "-c", _MEASURE], input=text, capture_output=True,
                          text=True, env=env, timeout=120, check=True)
    grown, estimate, status = proc.stdout.split()
    assert status == "completed"
    return float(grown), float(estimate)


def test_the_memory_estimate_bounds_a_network_heavy_run():
    """100 robots with 9,801 RBF centres: the estimate is above the measured growth, within 2x."""
    grown, estimate = _measured(f"""robots: {{count: 100, radius: 0.2}}
initial: {{size: [25.0, 25.0], speed_max: 1.0}}
regions: [{{shape: circle, radius: 10.0}}]
simulation: {{duration: 0.5, dynamics: ideal}}
controller: {{rbf_neighbor_levels: {_levels(9)}, rbf_tracking_levels: {_levels(11)}}}
""")
    assert grown < estimate < 2.0 * grown


@pytest.mark.slow
def test_the_memory_estimate_bounds_a_long_run():
    """100 robots for 20 s (2,001 samples): recorded samples dominate."""
    grown, estimate = _measured("""robots: {count: 100, radius: 0.2}
initial: {size: [25.0, 25.0], speed_max: 1.0}
regions: [{shape: circle, radius: 10.0}]
simulation: {duration: 20.0, dynamics: ideal}
""")
    assert grown < estimate < 2.0 * grown


def test_memory_estimate_parts_scale_as_stated():
    base = parse_scenario("robots: {count: 10}\ninitial: {size: [20.0, 20.0]}\n", "s.yaml")
    twice = dataclasses.replace(base, simulation=dataclasses.replace(base.simulation, duration=62.0))
    a, b = estimate_memory(base), estimate_memory(twice)
    samples = lambda s: math.floor(s.simulation.duration / s.simulation.control_period) + 1  # noqa: E731
    assert b["recorded samples"] / a["recorded samples"] == pytest.approx(samples(twice) / samples(base))
    assert a["RBF network"] == b["RBF network"]


# --- a sample as real processes: time and peak memory ----------------------------------------------


_PEAK = """
import sys
from swarm_mj.cli.commands import main
try:
    code = main(sys.argv[1:])
except SystemExit as exc:
    code = exc.code
with open("/proc/self/status") as fh:  # VmHWM: this program's peak resident memory, kB
    print(int(fh.read().split("VmHWM:")[1].split()[0]))
sys.exit(code)
"""


def _process(argv: list[str], tmp_path: Path) -> tuple[int, str, float, float]:
    """Exit code, stderr, wall seconds and peak resident memory (MB) of one CLI process.

    The peak is the process's own VmHWM: getrusage's ru_maxrss of a child also counts the memory of
    the parent that forked it.
    """
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    for limit in LIMITS.values():
        env.pop(limit.env, None)
    started = time.perf_counter()
    try:
        proc = subprocess.run([sys.executable, "-c", _PEAK, *argv], capture_output=True, text=True,
                              env=env, cwd=tmp_path, timeout=SECONDS)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{argv} still running after {SECONDS} s")
    peak_kb = int(proc.stdout.split()[-1])
    return proc.returncode, proc.stderr, time.perf_counter() - started, peak_kb / 1024


SAMPLE = ["alias_bomb.yaml", "deep_nesting.yaml", "int_400_digits_radius.yaml", "too_many_robots.yaml",
          "rbf_grid_too_large.yaml", "memory_too_large.yaml"]


def test_a_sample_as_processes_within_time_and_memory(tmp_path):
    fifty = tmp_path / "fifty.yaml"
    fifty.write_text("seed: 0\n" + "# padding\n" * 5_000_000)
    deep = tmp_path / "deeper.yaml"
    deep.write_text("[" * 200_000)
    os.mkfifo(tmp_path / "fifo.yaml")
    summary = tmp_path / "magic.json"
    summary.write_text(json.dumps({"scenario_text": (ROOT / "scenarios" / "smoke.yaml").read_text(),
                                   "seed": 0, "dynamics": "magic", "duration": 1.0,
                                   "status": "completed", "final_metrics": {}}))
    cases = [(["validate", str(CORPUS / name)], str(CORPUS / name)) for name in SAMPLE]
    cases += [(["validate", str(fifty)], str(fifty)), (["validate", str(deep)], str(deep)),
              (["run", str(tmp_path / "fifo.yaml")], "FIFO"),
              (["run", "smoke", "--seeds", "0-999999999"], "--seeds"),
              (["rerun-from", str(summary)], "'magic' is not allowed")]
    for argv, needle in cases:
        code, err, seconds, peak_mb = _process(argv, tmp_path)
        _assert_refused(code, err, needle, seconds)
        assert peak_mb < MEMORY_MB, f"{argv}: {peak_mb:.0f} MB"


def test_anchors_aliases_and_merge_keys_within_the_limits_still_load():
    """The strict loader refuses bombs and cycles, not YAML's ordinary reuse of a mapping."""
    anchored = parse_scenario("""robots: {count: 12}
groups:
  - {name: a, count: 6, initial: &start {size: [12.0, 12.0], speed_max: 1.0, center: [-20.0, 0.0]},
     regions: &r [{shape: circle, radius: 3.0}]}
  - {name: b, count: 6, initial: {<<: *start, center: [20.0, 0.0]}, regions: *r}
simulation: {duration: 5.0}
""", "anchored.yaml")
    expanded = parse_scenario("""robots: {count: 12}
groups:
  - {name: a, count: 6, initial: {size: [12.0, 12.0], speed_max: 1.0, center: [-20.0, 0.0]},
     regions: [{shape: circle, radius: 3.0}]}
  - {name: b, count: 6, initial: {size: [12.0, 12.0], speed_max: 1.0, center: [20.0, 0.0]},
     regions: [{shape: circle, radius: 3.0}]}
simulation: {duration: 5.0}
""", "expanded.yaml")
    assert anchored.groups == expanded.groups
    assert anchored.groups[1].initial.center == (20.0, 0.0)  # the merge key's own value wins
