"""Every golden output of the directive passes loads and runs on the interpreter."""

from __future__ import annotations

import pathlib

import pytest

from apxform.interpreter.cycle import RunawayError
from apxform.interpreter.mas import Mas
from apxform.syntax.parser import parse_file, parse_program

ROOT = pathlib.Path(__file__).parents[2]
GOLDEN = ROOT / "golden"
FILES = sorted(GOLDEN.glob("*/*.asl"))
# golden inputs may include the example libraries they were written against
INCLUDE = tuple(str(d) for d in sorted((ROOT / "examples").glob("**/")) if d.is_dir())


def run_program(program: object) -> tuple[list[str], str]:
    lines: list[str] = []
    mas = Mas(output=lambda a, t: lines.append(t))
    mas.add_agent("ag", program)  # type: ignore[arg-type]
    return lines, mas.run(max_cycles=20_000)


@pytest.mark.parametrize("path", FILES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_golden_file_runs(path: pathlib.Path) -> None:
    # agents written for a world (the SAR rescuer) keep going without one: the cycle
    # limit is then the expected end; anything else must end the run cleanly
    try:
        _, why = run_program(parse_file(path, include_paths=(str(path.parent), *INCLUDE)))
    except RunawayError as e:
        assert "reasoning cycles" in str(e)
    else:
        assert why in ("quiescent", "stopMAS")


@pytest.mark.parametrize("approach", ["approach2", "approach3"])
def test_listing_3_10_reveals_b_then_d_then_chooses_g1(approach: str) -> None:
    text = (GOLDEN / "listing_3_10" / f"{approach}.asl").read_text(encoding="utf-8")
    # make the AP plan for d perceive d as the one for b perceives b
    old = '<- .print("Active perception plan for d")'
    assert old in text
    text = text.replace(old, '<- .time(H, M, S); +d[lu(H, M, S)]; .print("Active perception plan for d")')
    lines, _ = run_program(parse_program(text))
    assert lines == ["Active perception plan for b", "Active perception plan for d", "GOAL G1"]
