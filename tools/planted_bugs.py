"""Plant known bugs one at a time in a scratch copy of the tree and check that the named tests fail.

Usage::

    python tools/planted_bugs.py                 # every plant
    python tools/planted_bugs.py leakage_removed # some of them

Each plant is (name, file, text, replacement, tests): the text must occur exactly once in the file.
The script prints, per plant, whether each of its tests FAILS (what we want) or PASSES, and exits 1
if any test passed with its bug planted. These are the bugs of issue 17 and their neighbours; the
README's "Testing" section lists them.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

PLANTS = [
 ("w_wrong_frequency", "swarm_mj/plant/forces.py", "np.sin(9 * t)", "np.sin(8 * t)", ["tests/plant/test_forces.py"]),
 ("w_wrong_frequency_cos8", "swarm_mj/plant/forces.py", "np.cos(8 * t) ** 2", "np.cos(7 * t) ** 2", ["tests/plant/test_forces.py"]),
 ("f_wrong_power", "swarm_mj/plant/forces.py", 'coeffs["c_yyy"] * vy**3', 'coeffs["c_yyy"] * vy**2', ["tests/plant/test_forces.py"]),
 ("f_wrong_power_xxyy", "swarm_mj/plant/forces.py", "vx**2 * vy**2", "vx**2 * vy", ["tests/plant/test_forces.py"]),
 ("gt_as_ge", "swarm_mj/scenario/expectations.py", '">": operator.gt', '">": operator.ge', ["tests/scenario/test_expectations.py::test_each_operator_at_its_boundary"]),
 ("ge_as_gt", "swarm_mj/scenario/expectations.py", '">=": operator.ge', '">=": operator.gt', ["tests/scenario/test_expectations.py::test_each_operator_at_its_boundary"]),
 ("lt_as_le", "swarm_mj/scenario/expectations.py", '"<": operator.lt', '"<": operator.le', ["tests/scenario/test_expectations.py::test_each_operator_at_its_boundary"]),
 ("le_as_lt", "swarm_mj/scenario/expectations.py", '"<=": operator.le', '"<=": operator.lt', ["tests/scenario/test_expectations.py::test_each_operator_at_its_boundary"]),
 ("eq_as_ne", "swarm_mj/scenario/expectations.py", '"==": operator.eq', '"==": operator.ne', ["tests/scenario/test_expectations.py::test_each_operator_at_its_boundary"]),
 ("operator_ignored", "swarm_mj/scenario/expectations.py", "ok = _OPS[exp.op](values[idx], exp.value)", 'ok = _OPS[">="](values[idx], exp.value)', ["tests/scenario/test_expectations.py::test_each_operator_at_its_boundary"]),
 ("after_excludes_T", "swarm_mj/scenario/expectations.py", "idx = np.flatnonzero(times >= exp.time - 1e-9)", "idx = np.flatnonzero(times > exp.time + 1e-9)", ["tests/scenario/test_expectations.py::test_each_time_mode_checks_its_samples_and_reports_the_worst"]),
 ("at_takes_next_sample", "swarm_mj/scenario/expectations.py", "k = int(np.argmin(np.abs(times - exp.time)))", "k = min(int(np.searchsorted(times, exp.time, side='right')), len(times) - 1)", ["tests/scenario/test_expectations.py::test_each_time_mode_checks_its_samples_and_reports_the_worst"]),
 ("end_is_first_sample", "swarm_mj/scenario/expectations.py", "idx = np.array([len(times) - 1])", "idx = np.array([0])", ["tests/scenario/test_expectations.py::test_each_time_mode_checks_its_samples_and_reports_the_worst"]),
 ("always_checks_half", "swarm_mj/scenario/expectations.py", "idx = np.arange(len(times))", "idx = np.arange(len(times) // 2)", ["tests/scenario/test_expectations.py::test_each_time_mode_checks_its_samples_and_reports_the_worst"]),
 ("worst_is_max_for_ge", "swarm_mj/scenario/expectations.py", "worst = idx[int(np.argmin(values[idx]))]", "worst = idx[int(np.argmax(values[idx]))]", ["tests/scenario/test_expectations.py::test_each_time_mode_checks_its_samples_and_reports_the_worst"]),
 ("adaptive_area_ignored", "swarm_mj/law/paper.py", "area[mine] = np.pi * h * h * inside.reshape(len(mine), -1).mean(axis=1)", "area[mine] = np.pi * h * h", ["tests/world/test_events.py::test_adaptive_range_at_the_rim_uses_the_part_of_the_sensing_disc_inside_the_region"]),
 ("network_output_dropped", "swarm_mj/law/paper.py", "        u -= f_hat\n", "        pass\n", ["tests/law/test_paper.py::test_u_is_eq_20_with_and_without_the_network_on_one_robot"]),
 ("leakage_removed", "swarm_mj/law/paper.py", "decay = 1.0 - dt * params.gamma * params.k_F", "decay = 1.0", ["tests/law/test_paper.py::test_the_leakage_of_eq_21_settles_at_its_closed_form", "tests/law/test_paper.py::test_weights_stay_below_a_bound_set_by_the_inputs_alone", "tests/law/test_paper.py::test_one_step_of_eq_21_by_hand_with_neighbours"]),
 ("leakage_sign_flipped", "swarm_mj/law/paper.py", "decay = 1.0 - dt * params.gamma * params.k_F", "decay = 1.0 + dt * params.gamma * params.k_F", ["tests/law/test_paper.py::test_the_leakage_of_eq_21_settles_at_its_closed_form", "tests/law/test_paper.py::test_weights_stay_below_a_bound_set_by_the_inputs_alone", "tests/law/test_paper.py::test_one_step_of_eq_21_by_hand_with_neighbours"]),
 ("smoothstep_linear", "swarm_mj/geometry/regions.py", "    x = min(max(x, 0.0), 1.0)\n    return x * x * (3.0 - 2.0 * x)", "    x = min(max(x, 0.0), 1.0)\n    return x", ["tests/geometry/test_regions.py::test_smoothstep_is_c1_with_zero_slope_at_both_ends", "tests/geometry/test_regions.py::test_a_blend_leaves_and_reaches_its_shapes_with_zero_rate"]),
 ("ideal_keeps_contacts", "swarm_mj/run/loop.py", "            self.model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT", "            pass", ["tests/run/test_loop.py::test_contact_and_ideal_agree_when_no_contact_can_occur", "tests/run/test_loop.py::test_ideal_mode_lets_overlapping_bodies_pass_through", "tests/studies/test_compare.py::test_no_possible_contact_gives_identical_runs"]),
 ("smoke_wrong_check_fails", "swarm_mj/scenario/expectations.py", '"==": operator.eq', '"==": operator.ne', ["tests/test_scenarios.py::test_smoke_fails_when_its_expectation_cannot_hold"]),
 ("divergence_reported_completed", "swarm_mj/run/loop.py", '                        status = "diverged"', '                        status = "completed"', ["tests/studies/test_sweep.py::test_failed_run_is_a_row_not_an_exception"]),
 ("figure_first_frame_every_panel", "swarm_mj/outputs/figure.py", "for x, y in positions[k]]", "for x, y in positions[0]]", ["tests/outputs/test_figure.py::test_robots_are_drawn_where_they_are_in_metres"]),
 ("figure_x_y_swapped", "swarm_mj/outputs/figure.py", "circles = [Circle((float(x), float(y)), radius)", "circles = [Circle((float(y), float(x)), radius)", ["tests/outputs/test_figure.py::test_robots_are_drawn_where_they_are_in_metres"]),
]


def main(argv: list[str]) -> int:
    names = {p[0] for p in PLANTS}
    unknown = [a for a in argv if a not in names]
    if unknown:
        print(f"{unknown[0]!r} is not a plant; use one of {', '.join(sorted(names))}", file=sys.stderr)
        return 2
    missed = False
    with tempfile.TemporaryDirectory(prefix="swarm_mj-plants-") as scratch:
        for name, rel, old, new, tests in PLANTS:
            if argv and name not in argv:
                continue
            root = Path(scratch) / name
            for d in ("swarm_mj", "tests", "scenarios"):
                shutil.copytree(ROOT / d, root / d, ignore=shutil.ignore_patterns("__pycache__"))
            shutil.copy(ROOT / "pyproject.toml", root)
            f = root / rel
            text = f.read_text()
            if text.count(old) != 1:
                print(f"{name}: the text to replace occurs {text.count(old)} times in {rel}; update the plant")
                missed = True
                continue
            f.write_text(text.replace(old, new))
            env = dict(os.environ, PYTHONPATH=str(root), MPLBACKEND="Agg")
            outcome = []
            for test in tests:
                rc = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", test],
                                    cwd=root, env=env, capture_output=True, text=True).returncode
                missed |= rc != 1
                outcome.append(f"{test.split('::')[-1]}: {'FAILS' if rc == 1 else 'PASSES' if rc == 0 else f'rc={rc}'}")
            print(f"{name}: " + "; ".join(outcome), flush=True)
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
