"""The corpus of bad scenario files: each gets its exact one-line message and exit code 2."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from swarm_mj import ScenarioError, load_scenario
from swarm_mj.cli.commands import main
from swarm_mj.files.inputs import LIMITS
from swarm_mj.scenario.budget import kernels_load

CORPUS = Path(__file__).resolve().parent / "bad_scenarios"
EXPECTED: dict[str, str] = yaml.safe_load((CORPUS / "expected.yaml").read_text())
FILES = sorted(p for p in CORPUS.glob("*.yaml") if p.name != "expected.yaml")


@pytest.fixture(autouse=True)
def _default_limits(monkeypatch):
    """The pinned messages quote the default limits; a variable set in the shell must not change them."""
    for limit in LIMITS.values():
        monkeypatch.delenv(limit.env, raising=False)


def _expected(path: Path) -> str:
    """The file's message: its path, and the kernels' share of a memory estimate, which depends
    on numba's version (``config.kernels_load``): ``{kernels}`` is it in MB and
    ``{with_kernels:T}`` a total of T MB without it."""
    kernels = round(kernels_load() / 1e6)
    text = EXPECTED[path.name].replace("{path}", str(path)).replace("{kernels}", str(kernels))
    return re.sub(r"\{with_kernels:([0-9]+)\}", lambda m: str(int(m.group(1)) + kernels), text)


def test_every_file_has_an_expected_message():
    assert len(FILES) >= 90
    assert {p.name for p in FILES} == set(EXPECTED)


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_exact_message(path):
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert str(info.value) == _expected(path)


@pytest.mark.parametrize("path", FILES[:8], ids=[p.stem for p in FILES[:8]])
def test_cli_prints_the_message_on_one_line_and_exits_2(path, capsys):
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert err == f"swarm-mj: error: {_expected(path)}\n"


def test_missing_file_and_directory(tmp_path, capsys):
    assert main(["run", str(tmp_path / "nope.yaml")]) == 2
    assert capsys.readouterr().err == f"swarm-mj: error: {tmp_path / 'nope.yaml'}: no such file\n"
    assert main(["run", str(tmp_path)]) == 2
    assert "is a directory" in capsys.readouterr().err
