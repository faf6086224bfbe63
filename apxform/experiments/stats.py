"""The thesis's statistics and its table layout.

The thesis reports, per experiment and over five runs, the mean, the
sample standard deviation (n − 1, as 2.80 ± 0.45 for 3, 3, 3, 3, 2 shows)
and the mode of victims rescued and of buoys dropped, and the "efficiency
with mode": mode of rescues over mode of buoys.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

from apxform.experiments.scenarios import Row, Scenario


@dataclass(frozen=True, slots=True)
class Summary:
    """Mean, sample standard deviation and mode of a few counts."""

    mean: float
    std: float
    mode: int


def summarize(values: Sequence[int]) -> Summary:
    """Mean, sample std (0 for one value) and mode (ties: the smallest value) of ``values``."""
    if not values:
        raise ValueError("no values to summarize")
    mean = sum(values) / len(values)
    if len(values) > 1:
        std = math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))
    else:
        std = 0.0
    counts = Counter(values)
    top = max(counts.values())
    mode = min(v for v, c in counts.items() if c == top)
    return Summary(mean, std, mode)


def efficiency_with_mode(rescued: Summary, buoys: Summary) -> float | None:
    """Mode of rescues over mode of buoys; ``None`` when the buoy mode is 0."""
    if buoys.mode == 0:
        return None
    return rescued.mode / buoys.mode


@dataclass(frozen=True, slots=True)
class RowSummary:
    """One table row: its configuration and the statistics of its runs."""

    row: Row
    rescued: Summary
    buoys: Summary
    efficiency: float | None
    runs: int


def summarize_row(row: Row, rescued: Sequence[int], buoys: Sequence[int]) -> RowSummary:
    """The thesis's statistics for one experiment."""
    r, b = summarize(rescued), summarize(buoys)
    return RowSummary(row, r, b, efficiency_with_mode(r, b), len(rescued))


_CONFIG_HEADERS = {
    "setup": "Setup",
    "ap": "AP",
    "victim_lifetime": "TAPB lifetime [ms]",
    "rescuer_range_lifetime": "Rescuer range lifetime [ms]",
}


def config_cells(scenario: Scenario, row: Row) -> list[str]:
    """The configuration columns of ``row`` as the thesis writes them."""
    cells = []
    for column in scenario.columns:
        if column == "setup":
            cells.append(str(row.setup))
        elif column == "ap":
            cells.append(f"Approach {row.approach}" if row.approach else "NO")
        else:
            value = getattr(row, column)
            cells.append(str(value) if value is not None else "-")
    return cells


def _num(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def table_rows(scenario: Scenario, summaries: Sequence[RowSummary]) -> list[list[str]]:
    """Our results as table cells, one list per experiment."""
    return [
        [
            str(s.row.experiment),
            *config_cells(scenario, s.row),
            _num(s.rescued.mean),
            _num(s.rescued.std),
            str(s.rescued.mode),
            _num(s.buoys.mean),
            _num(s.buoys.std),
            str(s.buoys.mode),
            _num(s.efficiency),
        ]
        for s in summaries
    ]


def thesis_rows(scenario: Scenario) -> list[list[str]]:
    """The thesis's results for ``scenario`` as table cells."""
    rows = []
    for row in scenario.rows:
        t = row.thesis
        if t is None:
            continue
        rows.append(
            [
                str(row.experiment),
                *config_cells(scenario, row),
                _num(t.rescued[0]),
                _num(t.rescued[1]),
                str(t.rescued[2]),
                _num(t.buoys[0]),
                _num(t.buoys[1]),
                str(t.buoys[2]),
                _num(t.efficiency),
            ]
        )
    return rows


def headers(scenario: Scenario) -> tuple[list[str], list[str]]:
    """The two header lines of the thesis's table (group names, then column names)."""
    config = [_CONFIG_HEADERS[c] for c in scenario.columns]
    top = [
        "",
        *[""] * len(config),
        "Victims rescued",
        "",
        "",
        "Buoys dropped",
        "",
        "",
        "Efficiency",
    ]
    bottom = ["Exp", *config, "Mean", "Std", "Mode", "Mean", "Std", "Mode", "w/ mode"]
    return top, bottom


def format_table(scenario: Scenario, cells: Sequence[Sequence[str]]) -> str:
    """A plain-text table in the thesis's columns, right-aligned numbers."""
    top, bottom = headers(scenario)
    all_rows = [bottom, *cells]
    widths = [max(len(r[i]) for r in all_rows) for i in range(len(bottom))]
    # A group title spans its three columns.
    n_config = len(scenario.columns) + 1
    group_width = [sum(widths[n_config + 3 * g : n_config + 3 * g + 3]) + 4 for g in range(2)]
    head = "  ".join(" " * w for w in widths[:n_config])
    head += "  " + "  ".join(
        title.center(group_width[g]) for g, title in enumerate(("Victims rescued", "Buoys dropped"))
    )
    head += "  " + top[-1].rjust(widths[-1])
    lines = [head.rstrip()]
    lines.append(
        "  ".join(
            c.rjust(w) if i else c.ljust(w)
            for i, (c, w) in enumerate(zip(bottom, widths, strict=True))
        ).rstrip()
    )
    lines.append("  ".join("-" * w for w in widths))
    for row in cells:
        lines.append(
            "  ".join(
                c.rjust(w) if i else c.ljust(w)
                for i, (c, w) in enumerate(zip(row, widths, strict=True))
            ).rstrip()
        )
    return "\n".join(lines)
