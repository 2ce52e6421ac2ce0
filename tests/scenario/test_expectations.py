"""Expectations: every operator at its boundary, every time mode, and the worst value reported.

The reference is the grammar's plain meaning on hand-made series: the metric sampled every 0.1 s
from 0 to 1 s, with values chosen so that each operator and each time mode gives a different
answer, and the expected outcome and worst sample written out by hand.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from swarm_mj.scenario.expectations import METRICS, evaluate, parse_expectation

TIMES = np.round(np.arange(11) * 0.1, 10)  # 0.0, 0.1, ..., 1.0 s
#                   t = 0.0  0.1  0.2  0.3  0.4  0.5  0.6  0.7  0.8  0.9  1.0
SERIES = {"min_distance": np.array([0.2, 0.3, 0.5, 0.7, 0.6, 0.5, 0.9, 0.8, 0.5, 0.6, 0.7]),
          "live_robots": np.array([9.0, 9.0, 9.0, 9.0, 6.0, 6.0, 6.0, 6.0, 6.0, 6.0, 6.0]),
          "inside_fraction": np.full(11, 1.0)}


def check(text: str, series=SERIES, times=TIMES):
    return evaluate(parse_expectation(text), times, series)


@pytest.mark.parametrize("text, op, value, mode, time", [
    ("min_distance > 0.4", ">", 0.4, "always", None),
    ("min_distance > 0.4 always", ">", 0.4, "always", None),
    ("min_distance>0.4 at t=0.5", ">", 0.4, "at", 0.5),
    ("  min_distance >= 4e-1   after  t = 2.5 ", ">=", 0.4, "after", 2.5),
    ("min_distance < 0.4 at end", "<", 0.4, "end", None),
    ("min_distance <= +0.4 at  end", "<=", 0.4, "end", None),
    ("min_distance == -1 at t=0", "==", -1.0, "at", 0.0),
])
def test_the_grammar_gives_metric_operator_value_mode_and_time(text, op, value, mode, time):
    exp = parse_expectation(text)
    assert (exp.metric, exp.op, exp.value, exp.mode, exp.time) == ("min_distance", op, value, mode, time)
    assert exp.text == text.strip()


@pytest.mark.parametrize("text, message", [
    ("min_distance != 0.4", "is not a check"),  # there is no != operator
    ("min_distance => 0.4", "is not a check"),
    ("min_distance > 0.4 at 3", "is not a check"),
    ("min_distance > 0.4 before t=3", "is not a check"),
    ("min_distance > 0.4 at t=3 always", "is not a check"),
    ("min_distance >", "is not a check"),
    ("Min_distance > 0.4", "is not a check"),
    ("inside > 0.4", "'inside' is not a metric; use one of inside_fraction, max_violation"),
    ("min_distance > 0.4.1", "the number cannot be read"),
    ("min_distance > 0.4 at t=1..2", "the number cannot be read"),
    ("min_distance > 0.4 after t=-1", "t must be >= 0"),
])
def test_bad_checks_are_refused_with_what_is_allowed(text, message):
    with pytest.raises(ValueError, match=message) as err:
        parse_expectation(text)
    assert "\n" not in str(err.value)


def test_a_non_string_is_refused():
    with pytest.raises(ValueError, match="is not a check; write 'METRIC OP NUMBER"):
        parse_expectation(0.4)  # type: ignore[arg-type]


def test_every_documented_metric_can_be_checked():
    for metric in METRICS:
        assert parse_expectation(f"{metric} >= 0 at end").metric == metric


# Each operator at the boundary: the value 0.5 occurs at t = 0.2, 0.5 and 0.8.
@pytest.mark.parametrize("text, passed", [
    ("min_distance >= 0.5 after t=0.2", True),   # the minimum after 0.2 s is 0.5 exactly
    ("min_distance > 0.5 after t=0.2", False),   # ... which is not > 0.5
    ("min_distance > 0.49 after t=0.2", True),
    ("min_distance <= 0.5 at t=0.5", True),
    ("min_distance < 0.5 at t=0.5", False),
    ("min_distance < 0.51 at t=0.5", True),
    ("min_distance == 0.5 at t=0.5", True),
    ("min_distance == 0.5 at t=0.6", False),
    ("min_distance == 0.5 always", False),
    ("live_robots == 6 after t=0.4", True),
    ("live_robots == 6 after t=0.3", False),
    ("min_distance <= 0.9 always", True),
    ("min_distance < 0.9 always", False),        # 0.9 at t = 0.6
    ("min_distance >= 0.2 always", True),
    ("min_distance > 0.2 always", False),        # 0.2 at t = 0
])
def test_each_operator_at_its_boundary(text, passed):
    assert check(text).passed is passed


@pytest.mark.parametrize("text, passed, worst, at", [
    # always: every sample; the worst is the smallest for >, >= and the largest for <, <=
    ("min_distance > 0.25 always", False, 0.2, 0.0),
    ("min_distance >= 0.2 always", True, 0.2, 0.0),
    ("min_distance < 0.95 always", True, 0.9, 0.6),
    ("min_distance <= 0.85 always", False, 0.9, 0.6),
    # after: the samples with t >= T (T itself included)
    ("min_distance > 0.4 after t=0.2", True, 0.5, 0.2),
    ("min_distance > 0.55 after t=0.5", False, 0.5, 0.5),
    ("min_distance > 0.55 after t=0.55", False, 0.5, 0.8),
    ("min_distance < 0.85 after t=0.7", True, 0.8, 0.7),
    ("min_distance >= 0.6 after t=0.9", True, 0.6, 0.9),
    # at: the one sample nearest T
    ("min_distance > 0.65 at t=0.3", True, 0.7, 0.3),
    ("min_distance > 0.65 at t=0.32", True, 0.7, 0.3),
    ("min_distance > 0.65 at t=0.37", False, 0.6, 0.4),
    ("min_distance < 0.25 at t=0", True, 0.2, 0.0),
    ("min_distance < 0.75 at t=1", True, 0.7, 1.0),
    # end: the last sample only
    ("min_distance >= 0.7 at end", True, 0.7, 1.0),
    ("min_distance > 0.7 at end", False, 0.7, 1.0),
    ("min_distance < 0.7 at end", False, 0.7, 1.0),
    ("min_distance <= 0.7 at end", True, 0.7, 1.0),
    # the worst sample is not the first failing one (nor the first checked)
    ("min_distance >= 0.75 after t=0.3", False, 0.5, 0.5),
    ("min_distance > 0.75 after t=0.3", False, 0.5, 0.5),
    ("min_distance >= 0.5 after t=0.3", True, 0.5, 0.5),
    ("min_distance > 0.45 after t=0.3", True, 0.5, 0.5),
    ("min_distance <= 0.65 after t=0.2", False, 0.9, 0.6),
    ("min_distance < 0.65 after t=0.2", False, 0.9, 0.6),
    ("min_distance <= 0.9 after t=0.2", True, 0.9, 0.6),
    ("min_distance < 0.95 after t=0.2", True, 0.9, 0.6),
    # ==: the first sample that differs, or the first sample checked when none does
    ("live_robots == 9 always", False, 6.0, 0.4),
    ("live_robots == 6 after t=0.2", False, 9.0, 0.2),
    ("live_robots == 6 after t=0.6", True, 6.0, 0.6),
    ("live_robots == 9 at t=0.3", True, 9.0, 0.3),
    ("live_robots == 9 at end", False, 6.0, 1.0),
])
def test_each_time_mode_checks_its_samples_and_reports_the_worst(text, passed, worst, at):
    result = check(text)
    assert result.passed is passed
    assert result.observed == pytest.approx(worst, abs=1e-12)
    assert result.observed_time == pytest.approx(at, abs=1e-12)
    assert result.expectation == parse_expectation(text)


def test_a_check_after_the_run_ended_fails_with_nothing_observed():
    # 1.07 s is more than half a sample (0.05 s) past the last sample at 1.0 s
    for text in ("min_distance > 0 at t=1.2", "min_distance > 0 at t=1.07", "min_distance > 0 after t=1.01"):
        result = check(text)
        assert result.passed is False and result.observed is None and result.observed_time is None
        assert result.expectation == parse_expectation(text)
    # the same on a run whose samples start later (t = 2.0 .. 3.0 s): the sample step is 0.1 s
    late = TIMES + 2.0
    assert check("min_distance >= 0.7 at t=3.04", times=late).passed
    assert check("min_distance >= 0.7 at t=3.07", times=late).observed is None
    # two samples 0.1 s apart: 0.3 s is two steps past the last
    two = {"min_distance": np.array([0.3, 0.4])}
    assert check("min_distance > 0.2 at t=0.14", two, np.array([0.0, 0.1])).passed
    assert check("min_distance > 0.2 at t=0.3", two, np.array([0.0, 0.1])).observed is None
    # half a sample past the end still reads the last sample; the nearest sample is used
    assert check("min_distance >= 0.7 at t=1.05").observed_time == pytest.approx(1.0)
    assert check("min_distance >= 0.7 at t=1.04").passed
    # one sample: 'at' accepts times within half a second of it
    one = {"min_distance": np.array([0.3])}
    assert check("min_distance > 0.2 at t=0.4", one, np.array([0.0])).passed
    assert check("min_distance > 0.2 at t=0.6", one, np.array([0.0])).observed is None


def test_no_samples_fails_every_mode():
    empty = {"min_distance": np.array([])}
    for text in ("min_distance > 0", "min_distance > 0 at end", "min_distance > 0 at t=0",
                 "min_distance > 0 after t=0"):
        result = check(text, empty, np.array([]))
        assert result.passed is False and result.observed is None and result.observed_time is None
        assert result.expectation == parse_expectation(text)


def test_a_nan_metric_fails_its_check():
    series = {"min_distance": np.array([0.5, math.nan, 0.6])}
    times = np.array([0.0, 0.1, 0.2])
    for op in (">", ">=", "<", "<=", "=="):
        assert not check(f"min_distance {op} 0.5 always", series, times).passed
    result = check("min_distance > 0.1 always", series, times)
    assert math.isnan(result.observed) and result.observed_time == pytest.approx(0.1)
