"""Where the rewrite cannot match the direct semantics: pinned, for every approach.

A rewrite only sees the plans written in the source. Plans added at run time
(``.add_plan``, or ``tellHow`` messages, which use it) are seen by the direct
semantics, which decides in the cycle, but not by the rewritten program.
docs/approaches.md, "Where the rewrite cannot match", explains each case.
"""

from __future__ import annotations

import pytest

from apxform.directives import Options

from .harness import Event, observed, run_direct, run_plain
from .strategies import Case

APPROACHES = (1, 2, 3, 4, 5)


def outcome(run) -> list[Event]:
    """Prints and goal failures: what the user sees of these programs."""
    return [e for e in observed(run, "a") if e[1] in ("print", "failure")]


def both(program: str, approach: int) -> tuple[list[Event], list[Event]]:
    """(direct, rewritten-on-plain) outcomes."""
    case = Case(program, None, (), ())
    options = Options.preset(approach)
    return outcome(run_direct(case, options)), outcome(run_plain(case, options))


@pytest.mark.parametrize("approach", APPROACHES)
def test_a_plan_with_ap_literals_added_at_run_time_is_not_rewritten(approach: int) -> None:
    """The added plan's ``v[ap]`` is queried literally by the plain cycle: no belief has
    an ``ap`` annotation, the goal fails. The direct semantics reveals ``v`` and runs it."""
    program = (
        "!start.\n"
        '+!start <- .add_plan({+!g : v[ap] <- .print("added")}); !g.\n'
        '-!g <- .print("g failed").\n'
        '+?v[ap] <- T = system.time; +v[lu(T)]; .print("revealed").\n'
    )
    direct, plain = both(program, approach)
    assert direct == [(0, "print", "revealed"), (0, "print", "added")]
    assert plain == [(0, "failure", "g"), (0, "print", "g failed")]


@pytest.mark.parametrize("approach", APPROACHES)
def test_a_plan_added_to_a_rewritten_goal_is_not_part_of_its_chain(approach: int) -> None:
    """The goal is rewritten for its static plan only; the added plan is relevant to the
    generated events but its context keeps ``v[ap]``: the rewritten goal fails."""
    program = (
        "!start.\n"
        '+!start <- .add_plan({+!g : v[ap] <- .print("added")}); !g.\n'
        '+!g : w[ap] <- .print("static").\n'
        '-!g <- .print("g failed").\n'
        '+?v[ap] <- T = system.time; +v[lu(T)]; .print("revealed v").\n'
        '+?w[ap] <- .print("revealed w").\n'
    )
    direct, plain = both(program, approach)
    assert direct == [
        (0, "print", "revealed w"),
        (0, "print", "revealed v"),
        (0, "print", "added"),
    ]
    assert plain == [(0, "print", "revealed w"), (0, "failure", "g"), (0, "print", "g failed")]


@pytest.mark.parametrize("approach", APPROACHES)
def test_an_ap_plan_added_at_run_time_is_not_used_by_the_rewrite(approach: int) -> None:
    """At transform time ``w`` has no AP plan, so the rewrite uses it as a regular belief
    (with a warning); the direct semantics finds the added ``+?w[ap]`` plan and reveals."""
    program = (
        "!start.\n"
        "+!start <- .add_plan({+?w[ap] <- T = system.time; +w[lu(T)]; "
        '.print("added AP plan")}); !g.\n'
        '+!g : w[ap] <- .print("static").\n'
        '-!g <- .print("g failed").\n'
    )
    direct, plain = both(program, approach)
    assert direct == [(0, "print", "added AP plan"), (0, "print", "static")]
    assert plain == [(0, "failure", "g"), (0, "print", "g failed")]
