"""The thesis's statistics and table layout."""

from __future__ import annotations

import pytest

from apxform.experiments.scenarios import SCENARIO1, SCENARIO2, SCENARIOS
from apxform.experiments.stats import (
    efficiency_with_mode,
    format_table,
    summarize,
    summarize_row,
    table_rows,
    thesis_rows,
)


def test_summary_matches_the_thesis_numbers() -> None:
    # Table 5.7 row 1: 2.80 / 0.45 / 3 from five runs.
    s = summarize([3, 3, 3, 3, 2])
    assert (round(s.mean, 2), round(s.std, 2), s.mode) == (2.80, 0.45, 3)
    # Table 5.8 row 5: 7.40 / 1.14 / 7.
    s = summarize([7, 7, 9, 6, 8])
    assert (round(s.mean, 2), round(s.std, 2), s.mode) == (7.40, 1.14, 7)


def test_mode_ties_take_the_smallest_value() -> None:
    assert summarize([4, 3, 4, 3, 5]).mode == 3


def test_single_value_has_zero_std() -> None:
    assert summarize([6]).std == 0.0


def test_empty_values_are_an_error() -> None:
    with pytest.raises(ValueError):
        summarize([])


def test_efficiency_is_ratio_of_modes() -> None:
    assert efficiency_with_mode(summarize([3, 3, 2]), summarize([6, 6, 6])) == 0.5
    assert efficiency_with_mode(summarize([0, 0]), summarize([0, 0])) is None


def test_thesis_tables_have_the_rows_of_the_thesis() -> None:
    assert [len(s.rows) for s in SCENARIOS.values()] == [6, 5, 9]
    for scenario in SCENARIOS.values():
        for row in scenario.rows:
            t = row.thesis
            assert t is not None
            assert t.efficiency == pytest.approx(t.rescued[2] / t.buoys[2], abs=0.01)


def test_table_prints_thesis_columns() -> None:
    rows = [summarize_row(r, [3, 3, 3, 3, 2], [6] * 5) for r in SCENARIO1.rows[:1]]
    text = format_table(SCENARIO1, table_rows(SCENARIO1, rows))
    lines = text.splitlines()
    assert "Victims rescued" in lines[0] and "Buoys dropped" in lines[0]
    assert lines[1].split() == [
        "Exp",
        "Setup",
        "AP",
        "TAPB",
        "lifetime",
        "[ms]",
        "Mean",
        "Std",
        "Mode",
        "Mean",
        "Std",
        "Mode",
        "w/",
        "mode",
    ]
    assert lines[3].split() == [
        "1",
        "1",
        "NO",
        "-",
        "2.80",
        "0.45",
        "3",
        "6.00",
        "0.00",
        "6",
        "0.50",
    ]


def test_thesis_rows_reproduce_table_5_8() -> None:
    cells = thesis_rows(SCENARIO2)
    assert cells[4] == [
        "5",
        "Approach 3",
        "10000",
        "6.00",
        "0.00",
        "6",
        "7.40",
        "1.14",
        "7",
        "0.86",
    ]
