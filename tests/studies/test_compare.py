from __future__ import annotations

import json

import mujoco
import numpy as np
from rerun.chunk import RrdReader

from swarm_mj import parse_scenario
from swarm_mj.run import loop as sim_module
from swarm_mj.studies.compare import compare, divergence, write_outputs

FAR_APART = """
robots: {count: 5, radius: 0.2}
initial: {size: [30.0, 30.0], speed_max: 0.5, min_separation: 6.0}
reference: {velocity: [1.0, 0.0]}
regions: [{start: 0.0, shape: circle, radius: 25.0}]
simulation: {duration: 1.0}
expect: ["inside_fraction >= 0.95 at t=1"]
"""


def test_no_possible_contact_gives_identical_runs(tmp_path, monkeypatch):
    # identical runs prove something only if the ideal ones really have contacts off: record the
    # contact flag of every model the comparison builds
    flags: list[tuple[str, bool]] = []

    class Recorded(sim_module.Simulation):
        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            off = bool(self.model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT)
            flags.append((self.scenario.simulation.dynamics, off))

    monkeypatch.setattr(sim_module, "Simulation", Recorded)
    cmp = compare(parse_scenario(FAR_APART, "far.yaml"), [0, 1])
    assert sorted(flags) == [("contact", False)] * 2 + [("ideal", True)] * 2
    assert cmp.divergence_max == [0.0, 0.0]
    t, mean_gap, max_gap = divergence(cmp.first["contact"], cmp.first["ideal"])
    assert len(t) == 101 and np.all(max_gap <= 1e-9)
    table = {row["figure"]: row for row in cmp.table()}
    assert table["robot-robot contact samples"]["contact_mean"] == 0
    assert all(row["difference_mean"] in (0, None) for row in table.values())


def test_outputs_hold_both_runs(tmp_path, head_on_text):
    cmp = compare(
        parse_scenario(head_on_text + 'expect: ["min_distance > 0.5 at end"]\n', "headon.yaml"), [0]
    )
    paths = {p.name: p for p in write_outputs(cmp, tmp_path)}
    assert {"table.csv", "table.json", "compare.rrd"} <= set(paths)
    doc = json.loads(paths["table.json"].read_text())
    per_seed = doc["per_seed"]
    assert per_seed["contact"]["robot-robot contact samples"][0] > 0  # the bodies meet
    assert per_seed["ideal"]["robot-robot contact samples"][0] == 0  # points pass through
    assert doc["divergence_max_m"][0] > 0.1
    reader = RrdReader(paths["compare.rrd"])
    entities = {c.entity_path for store in reader.recordings() for c in reader.stream(store=store)}
    assert {
        "/world/contact/robots",
        "/world/ideal/robots",
        "/metrics/contact/min_distance",
        "/metrics/ideal/min_distance",
    } <= entities


def test_comparison_blueprint_plots_both_runs_in_each_plot(tmp_path, head_on_text):
    from test_record import _blueprint_views

    cmp = compare(parse_scenario(head_on_text, "headon.yaml"), [0])
    paths = {p.name: p for p in write_outputs(cmp, tmp_path)}
    views = _blueprint_views(paths["compare.rrd"]).values()
    assert sum(v.get("class") == "2D" for v in views) == 2  # one world per run, side by side
    plots = [v for v in views if v.get("class") == "TimeSeries"]
    assert len(plots) > 1
    for plot in plots:
        runs = {m.split("/")[1] for m in plot["contents"]}
        assert runs == {"contact", "ideal"}, plot["name"]
        assert plot["legend"]  # two runs: the legend tells them apart
