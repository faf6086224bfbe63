"""Every conformance case (programs with the output real Jason 3.3.2 printed) must match exactly.

Cases are copied from the shared suite into ``cases/`` so CI needs only this
repository. Deliberate differences are listed in docs/interpreter.md and in
``KNOWN_DIFFERENCES`` below (none at the moment).
"""

from __future__ import annotations

import pathlib

import pytest

from apxform.interpreter.project import AgentSpec, build_mas, specs_from_mas2j
from apxform.syntax.parser import parse_file

CASES = pathlib.Path(__file__).parent / "cases"
KNOWN_DIFFERENCES: dict[str, str] = {}


def _cases() -> list[pathlib.Path]:
    out = []
    for p in sorted(CASES.iterdir()):
        if p.name[0].isdigit() and p.suffix in (".asl", ".mas2j"):
            out.append(p)
    return out


def run_case(path: pathlib.Path) -> list[str]:
    """Run a case as the suite's README says and return the printed lines."""
    lines: list[str] = []

    def output(agent: str, text: str) -> None:
        lines.extend(f"[{agent}] {text}".split("\n"))

    if path.suffix == ".asl":
        specs = [AgentSpec("ag", parse_file(path, include_paths=(str(CASES),)))]
    else:
        _, specs = specs_from_mas2j(str(path))
    mas = build_mas(specs, output=output)
    mas.run(max_cycles=3_000_000)
    return lines


@pytest.mark.parametrize("case", _cases(), ids=lambda p: p.stem)
def test_case_matches_jason(case: pathlib.Path) -> None:
    if case.stem in KNOWN_DIFFERENCES:
        pytest.xfail(KNOWN_DIFFERENCES[case.stem])
    expected = (case.with_suffix(".out")).read_text(encoding="utf-8").splitlines()
    assert run_case(case) == expected
