"""Writing a study's results: per-run CSV, a JSON document, and a PNG chart when possible."""

from __future__ import annotations

import csv
import json
from collections.abc import Sequence
from pathlib import Path

from apxform.experiments.runner import MissionResult
from apxform.experiments.scenarios import Scenario
from apxform.experiments.stats import RowSummary, summarize_row

RUN_COLUMNS = (
    "scenario", "experiment", "run", "seed", "backend", "rescued", "buoys", "drowned",
    "wasted_buoys", "mission_ms", "wall_s", "ended",
)  # fmt: skip


def summarize_results(scenario: Scenario, results: Sequence[MissionResult]) -> list[RowSummary]:
    """One summary per row that has results, in table order."""
    summaries = []
    for row in scenario.rows:
        mine = [r for r in results if r.experiment == row.experiment]
        if mine:
            summaries.append(summarize_row(row, [r.rescued for r in mine], [r.buoys for r in mine]))
    return summaries


def write_csv(path: Path, results: Sequence[MissionResult]) -> None:
    """One line per mission."""
    with path.open("w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(RUN_COLUMNS)
        for r in results:
            writer.writerow([getattr(r, c) for c in RUN_COLUMNS])


def _summary_dict(s: RowSummary) -> dict[str, object]:
    row = s.row
    thesis = row.thesis
    return {
        "experiment": row.experiment,
        "approach": row.approach,
        "setup": row.setup,
        "victim_lifetime": row.victim_lifetime,
        "scout_range_lifetime": row.scout_range_lifetime,
        "rescuer_range_lifetime": row.rescuer_range_lifetime,
        "runs": s.runs,
        "rescued": {"mean": s.rescued.mean, "std": s.rescued.std, "mode": s.rescued.mode},
        "buoys": {"mean": s.buoys.mean, "std": s.buoys.std, "mode": s.buoys.mode},
        "efficiency_with_mode": s.efficiency,
        "thesis": None
        if thesis is None
        else {
            "rescued": dict(zip(("mean", "std", "mode"), thesis.rescued, strict=True)),
            "buoys": dict(zip(("mean", "std", "mode"), thesis.buoys, strict=True)),
            "efficiency_with_mode": thesis.efficiency,
        },
    }


def write_json(
    path: Path,
    scenario: Scenario,
    results: Sequence[MissionResult],
    summaries: Sequence[RowSummary],
    settings: dict[str, object],
) -> None:
    """The whole study: settings, the table (ours and the thesis's), every mission."""
    document = {
        "scenario": scenario.name,
        "title": scenario.title,
        "thesis_table": scenario.table,
        "settings": settings,
        "rows": [_summary_dict(s) for s in summaries],
        "missions": [r.as_dict(with_log=bool(r.log)) for r in results],
    }
    path.write_text(json.dumps(document, indent=2) + "\n", encoding="utf-8")


def write_chart(path: Path, scenario: Scenario, summaries: Sequence[RowSummary]) -> bool:
    """Bars of mean rescues and buoys per experiment, ours beside the thesis's; False
    when matplotlib is not installed."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    labels = [str(s.row.experiment) for s in summaries]
    positions = range(len(summaries))
    width = 0.2
    figure, axis = plt.subplots(figsize=(max(6.0, 1.1 * len(summaries)), 4.0))
    series = [
        ("rescued (ours)", [s.rescued.mean for s in summaries], [s.rescued.std for s in summaries]),
        ("rescued (thesis)", [s.row.thesis.rescued[0] if s.row.thesis else 0 for s in summaries],
         [s.row.thesis.rescued[1] if s.row.thesis else 0 for s in summaries]),
        ("buoys (ours)", [s.buoys.mean for s in summaries], [s.buoys.std for s in summaries]),
        ("buoys (thesis)", [s.row.thesis.buoys[0] if s.row.thesis else 0 for s in summaries],
         [s.row.thesis.buoys[1] if s.row.thesis else 0 for s in summaries]),
    ]  # fmt: skip
    for index, (label, means, stds) in enumerate(series):
        offsets = [p + (index - 1.5) * width for p in positions]
        axis.bar(offsets, means, width, yerr=stds, label=label, capsize=2)
    axis.set_xticks(list(positions), labels)
    axis.set_xlabel("experiment")
    axis.set_ylabel("mean over runs")
    axis.set_title(f"{scenario.title} ({scenario.table})", fontsize=9)
    axis.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)
    return True
