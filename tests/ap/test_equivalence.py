"""The design promise, checked: the rewritten program on the plain cycle behaves like the
original program on the direct-AP cycle (AP-SEMANTICS.md §4), for all 32 combinations.

CI runs a few examples per combination; ``APXFORM_HYPOTHESIS_EXAMPLES=2000`` runs
2,000 programs per combination (docs/equivalence.md records the long runs).
"""

from __future__ import annotations

import os

import pytest
from hypothesis import given, note, settings
from hypothesis import strategies as st

from apxform.directives import Options, all_valid_options, rewrite
from apxform.syntax.parser import parse_program
from apxform.syntax.printer import print_program

from .harness import compare, parse_case, run_direct, run_unchanged
from .strategies import Case, cases

COMBINATIONS = all_valid_options()
RUNTIMES = ("internal-action", "portable")

#: examples per combination: a few in CI, all of APXFORM_HYPOTHESIS_EXAMPLES in a long run
PER_COMBINATION = int(os.environ.get("APXFORM_HYPOTHESIS_EXAMPLES", "0")) or 8


def assert_same_behaviour(case: Case, options: Options, runtime: str) -> None:
    """Both runs stop the same way and every agent's observed events are equal."""
    difference = compare(case, options, runtime)
    assert difference is None, f"{options.describe()} runtime={runtime}: {difference}"


def _ids(options: Options) -> str:
    return options.describe().replace("annotation=", "").replace(" ", ",")


@pytest.mark.parametrize("options", COMBINATIONS, ids=_ids)
def test_rewrite_on_plain_cycle_behaves_like_direct_mode(options: Options) -> None:
    """Rewritten-on-plain and original-on-direct give the same observed trace."""

    @settings(max_examples=PER_COMBINATION)
    @given(cases(annotation=options.annotation), st.sampled_from(RUNTIMES))
    def check(case: Case, runtime: str) -> None:
        note(case.describe())
        assert_same_behaviour(case, options, runtime)

    check()


@given(st.sampled_from(COMBINATIONS).flatmap(lambda o: st.tuples(st.just(o), cases(o.annotation, ap=False))))
def test_direct_mode_without_ap_literals_is_the_plain_cycle(drawn: tuple[Options, Case]) -> None:
    """With no AP literal, direct mode changes nothing: the whole trace is equal, cycle for cycle."""
    options, case = drawn
    note(case.describe())
    direct = run_direct(case, options)
    plain = run_unchanged(case)
    assert direct.trace.lines() == plain.trace.lines()
    assert direct.stopped == plain.stopped


@settings(max_examples=max(10, PER_COMBINATION // 10))
@given(st.sampled_from(COMBINATIONS), st.sampled_from(RUNTIMES), st.data())
def test_rewrite_is_deterministic_and_reparses(options: Options, runtime: str, data) -> None:
    """Two rewrites print the same text, and that text parses back to the same program."""
    case = data.draw(cases(options.annotation))
    agent, _ = parse_case(case)
    first = print_program(rewrite(agent, options, runtime).program)
    again = rewrite(parse_program(case.agent, "a.asl"), options, runtime)
    assert print_program(again.program) == first
    assert parse_program(first, "a.asl").items == again.program.items
