"""Study output: CSV, JSON and the optional chart."""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

import pytest

from apxform.experiments import report
from apxform.experiments.runner import MissionResult
from apxform.experiments.scenarios import SCENARIO1
from apxform.experiments.world import WorldEvent


def result(experiment: int, run: int, rescued: int, buoys: int) -> MissionResult:
    return MissionResult(
        scenario="scenario1", experiment=experiment, run=run, seed=0, backend="inprocess",
        rescued=rescued, buoys=buoys, drowned=6 - rescued, wasted_buoys=buoys - rescued,
        mission_ms=100_000.0, wall_s=1.0, ended="everyone home",
        events=(WorldEvent(1.0, "detected", "scout", "v1"),),
    )  # fmt: skip


RESULTS = [result(1, 1, 3, 6), result(1, 2, 2, 6), result(3, 1, 4, 4)]


def test_summaries_follow_table_order_and_skip_rows_without_runs() -> None:
    summaries = report.summarize_results(SCENARIO1, RESULTS)
    assert [s.row.experiment for s in summaries] == [1, 3]
    assert summaries[0].rescued.mean == 2.5 and summaries[0].runs == 2


def test_csv_has_one_line_per_mission(tmp_path: Path) -> None:
    path = tmp_path / "s.csv"
    report.write_csv(path, RESULTS)
    rows = list(csv.DictReader(path.open()))
    assert [(r["experiment"], r["run"], r["rescued"]) for r in rows] == [
        ("1", "1", "3"), ("1", "2", "2"), ("3", "1", "4"),
    ]  # fmt: skip


def test_json_holds_ours_and_the_thesis_and_every_mission(tmp_path: Path) -> None:
    path = tmp_path / "s.json"
    summaries = report.summarize_results(SCENARIO1, RESULTS)
    report.write_json(path, SCENARIO1, RESULTS, summaries, {"runs": 2})
    document = json.loads(path.read_text())
    assert document["thesis_table"] == "Table 5.7"
    first = document["rows"][0]
    assert first["buoys"] == {"mean": 6.0, "std": 0.0, "mode": 6}
    assert first["thesis"]["rescued"] == {"mean": 2.8, "std": 0.45, "mode": 3}
    assert document["missions"][0]["events"][0]["kind"] == "detected"
    assert "log" not in document["missions"][0]


def test_chart_is_skipped_without_matplotlib(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    summaries = report.summarize_results(SCENARIO1, RESULTS)
    assert report.write_chart(tmp_path / "s.png", SCENARIO1, summaries) is False
    assert not (tmp_path / "s.png").exists()


def test_chart_is_a_png_with_matplotlib(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib", reason="the chart is optional (pip install 'apxform[plot]')")
    summaries = report.summarize_results(SCENARIO1, RESULTS)
    assert report.write_chart(tmp_path / "s.png", SCENARIO1, summaries) is True
    assert (tmp_path / "s.png").read_bytes().startswith(b"\x89PNG")
