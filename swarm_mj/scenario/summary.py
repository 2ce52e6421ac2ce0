"""Past runs as input: the ``run --summary`` JSON that ``rerun-from`` reads back, validated entry by
entry before any run.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

from swarm_mj.files.inputs import (
    LIMITS,
    Bound,
    InputError,
    clip,
    decode_text,
    dotted,
    read_input,
)
from swarm_mj.scenario.convert import Converter, Located, check_bounds
from swarm_mj.scenario.load import check_run, parse_scenario
from swarm_mj.scenario.schema import BOUNDS, Scenario, ScenarioError, SimulationConfig
from swarm_mj.types import Dynamics, RunStatus, StepName


@dataclass(frozen=True)
class RunRecord:
    """What ``rerun-from`` reads from one entry of a ``run --summary`` file (other keys are ignored).

    Attributes:
        scenario_text: The scenario's YAML, validated like a file.
        seed: Seed of the run.
        dynamics: ``contact`` or ``ideal``.
        duration: Simulated time, s.
        status: How the run ended.
        final_metrics: Final value of each metric (null where undefined).
        scenario: Scenario name.
        overrides: The run's ``--set`` overrides, dotted key to YAML text.
        controller: The run's ``--controller`` spec ("" for the paper law).
        step: The paper law's control step the run used (``--step``; summaries written before the
            flag existed were all ``compiled`` or older numpy-step runs, which reproduce only to
            rounding on the compiled step).
    """

    scenario_text: str
    seed: int
    dynamics: Dynamics
    duration: float
    status: RunStatus
    final_metrics: dict[str, float | None]
    scenario: str = ""
    overrides: dict[str, str] = field(default_factory=dict)
    controller: str = ""
    step: StepName = "compiled"


BOUNDS[RunRecord] = {
    "seed": BOUNDS[Scenario]["seed"],
    "duration": BOUNDS[SimulationConfig]["duration"],
    "final_metrics": Bound(-math.inf, math.inf, allowed="a finite number or null"),
}


def load_summary(path: str | Path) -> list[tuple[RunRecord, Scenario]]:
    """Read and validate a ``run --summary`` file: every entry and its scenario, before any run.

    Raises:
        ScenarioError: Naming the file, the entry and key (``[2].dynamics``), the value and what is
            allowed; the scenario text's own errors name ``FILE[k].scenario_text`` and its line.
    """
    import json

    file = str(path)
    try:
        text = decode_text(read_input(path, LIMITS["results_bytes"], "summary file"), path)
        doc = json.loads(text)
    except InputError as err:
        raise ScenarioError(str(err)) from None
    except json.JSONDecodeError as err:
        raise ScenarioError(f"{file}:{err.lineno}: not a JSON summary: {err.msg}") from None
    except RecursionError:
        raise ScenarioError(f"{file}: not a JSON summary: nested too deeply") from None
    except ValueError as err:  # an integer of more than 4300 digits
        raise ScenarioError(f"{file}: not a JSON summary: {clip(str(err))}") from None
    entries = doc if isinstance(doc, list) else [doc]
    if not entries:
        raise ScenarioError(f"{file}: the summary lists no runs")
    if LIMITS["runs"].exceeded(len(entries)):
        raise ScenarioError(f"{file}: {LIMITS['runs'].refusal(f'{len(entries)} runs')}")
    conv = Converter(file, Located(None))
    names = [f.name for f in dataclasses.fields(RunRecord)]
    required = [f.name for f in dataclasses.fields(RunRecord)
                if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
    out = []
    for k, entry in enumerate(entries):
        base: tuple[str | int, ...] = (k,) if isinstance(doc, list) else ()
        if not isinstance(entry, dict):
            raise conv.fail(base, f"expected a run's summary (a mapping), got a {type(entry).__name__}")
        missing = [key for key in required if key not in entry]
        if missing:
            raise ScenarioError(f"{file}: entry {k} lacks {', '.join(missing)}; write summaries with "
                                "'swarm-mj run --summary'")
        record = conv.dataclass(RunRecord, {key: entry[key] for key in names if key in entry}, base)
        check_bounds(record, conv, base)
        overrides = {"name": json.dumps(record.scenario), **record.overrides}
        scenario = parse_scenario(record.scenario_text, f"{file}[{k}].scenario_text", overrides)
        at = f"{file}: {dotted(base) + '.' if base else ''}"
        check_run(scenario, record.seed, record.duration, record.dynamics,
                  flags=(f"{at}seed", f"{at}duration", f"{at}dynamics"))
        out.append((record, scenario))
    return out
