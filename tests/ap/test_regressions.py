"""Counterexamples the equivalence properties found, kept as named tests.

Each test is the (hand-shrunk) program, the options it failed under, and what
the direct semantics says it must do; ``assert_same_behaviour`` then checks the
rewrite on the plain cycle against it for both runtimes.
"""

from __future__ import annotations

import pytest

from apxform.directives import Options

from .harness import observed, run_direct
from .strategies import Case, Change
from .test_equivalence import RUNTIMES, assert_same_behaviour


def reveals(case: Case, options: Options) -> list[str]:
    """The literals the direct mode reveals, in order."""
    return [text for _, kind, text in observed(run_direct(case, options), "a") if kind == "reveal"]


GROUPED_RELEVANT_PLANS = Options("beliefs", "grouped", "all", "relevant-plans", "natural")
END_OF_CONTEXT = Options("beliefs", "individual", "all", "end-of-context", "natural")


@pytest.mark.parametrize("runtime", RUNTIMES)
def test_literal_equal_only_after_relevance_is_revealed_once_grouped(runtime: str) -> None:
    """``v(X)`` of ``+!g(X)`` and ``v(1)`` are the same literal for ``!g(1)``: one reveal.

    Found on combination 19 (the rewrite compared the two only by their text).
    """
    case = Case(
        "!g(1).\n"
        '+!g(X) : v(X)[ap] & r(5) <- .print("p1").\n'
        '+!g(Y) : v(1)[ap] <- .print("p2").\n'
        "+?v(X)[ap] <- sense(v).\n",
        None,
        ("v(1)",),
        (),
    )
    assert reveals(case, GROUPED_RELEVANT_PLANS) == ["v(1)"]
    assert_same_behaviour(case, GROUPED_RELEVANT_PLANS, runtime)


@pytest.mark.parametrize("runtime", RUNTIMES)
def test_literal_of_a_plan_that_may_not_be_relevant_is_revealed_once_grouped(runtime: str) -> None:
    """Two non-general plans relevant to the same event share ``v(_)``: one reveal (combination 2)."""
    case = Case(
        "!g(2).\n"
        '+!g(2) : v(V)[ap(100)] & r(5) <- .print("p1").\n'
        '+!g(2) : v(V)[ap(100)] & r(V) <- .print("p2").\n'
        '+!g(X) : v(X)[ap(500)] <- .print("p3").\n'
        "+?v(X)[ap] <- sense(v).\n",
        None,
        ("v(1)",),
        (),
    )
    assert reveals(case, GROUPED_RELEVANT_PLANS) == ["v(_)", "v(2)"]
    assert_same_behaviour(case, GROUPED_RELEVANT_PLANS, runtime)


@pytest.mark.parametrize("runtime", RUNTIMES)
def test_literal_equal_only_after_relevance_is_revealed_once_per_plan(runtime: str) -> None:
    """End-of-context: ``v(X) & v(1)`` in one plan is one literal for ``!g(1)``, revealed once."""
    case = Case(
        "!g(1).\n"
        '+!g(X) : v(X)[ap] & (v(1)[ap] | r(5)) & r(5) <- .print("p1").\n'
        '+!g(X) : v(1)[ap] <- .print("p2").\n'
        "+?v(X)[ap] <- sense(v).\n",
        None,
        ("v(1)",),
        (),
    )
    assert reveals(case, END_OF_CONTEXT) == ["v(1)", "v(1)"]
    assert_same_behaviour(case, END_OF_CONTEXT, runtime)


@pytest.mark.parametrize("runtime", RUNTIMES)
def test_reveal_no_ap_plan_is_relevant_to_is_a_no_op(runtime: str) -> None:
    """Only ``+?v(1)[ap]`` exists: revealing ``v(2)`` does nothing and the goal goes on.

    Found on every combination (the rewrite's ``?v(2)[ap]`` failed the goal).
    """
    case = Case(
        "!g.\n"
        '+!g : v(2)[ap] <- .print("p1").\n'
        '+!g <- .print("p2").\n'
        '+?v(1)[ap] <- .print("look at 1"); sense(v).\n',
        None,
        ("v(1)",),
        (),
    )
    for options in (Options.preset(2), Options.preset(3)):
        assert reveals(case, options) == []
        assert_same_behaviour(case, options, runtime)


@pytest.mark.parametrize("runtime", RUNTIMES)
def test_free_variable_named_like_another_plans_trigger_variable(runtime: str) -> None:
    """``v(X)`` with ``X`` free in ``+!g(Y)`` is not the ``X`` of ``+!g(X)`` (combination 4)."""
    case = Case(
        "!g(1).\nr(2).\n"
        '+!g(X) : (v(X)[ap(500)] | r(2)) & r(5) <- .print("p1").\n'
        '+!g(Y) : v(X)[ap] & r(X) <- .print("p2", X).\n'
        "+?v(X)[ap] <- sense(v).\n",
        None,
        ("v(2)",),
        (),
    )
    options = Options.preset(3)
    assert reveals(case, options) == ["v(1)"]  # v(2) was perceived with v(1): p2 needs no reveal
    assert (0, "print", "p22") in observed(run_direct(case, options), "a")
    assert_same_behaviour(case, options, runtime)


def test_percepts_due_at_a_clock_jump_are_perceived_at_that_instant() -> None:
    """The scripted world answers ``next_wakeup`` with now while percepts wait.

    Without it the alarm of 500 ms was perceived at the next jump (1,000,000 ms),
    where it raced with the activity of that slot (found on many combinations).
    """
    case = Case(
        "!s.\n+!s <- .wait(1000000).\n" '+alarm <- .print("alarm on").\n',
        None,
        (),
        (Change(500, "percept+", "alarm"),),
    )
    events = observed(run_direct(case, Options.preset(1)), "a")
    assert (500, "print", "alarm on") in events


@pytest.mark.parametrize("runtime", RUNTIMES)
def test_one_by_one_tests_every_occurrence_of_a_literal_revealed_once(runtime: str) -> None:
    """``not v(2) & v(2) & z``: ``v(2)`` is revealed once, but its second conjunct is still
    tested before ``z`` is revealed (found on combinations 12 and 14)."""
    case = Case(
        "!g.\n"
        '+!g : not v(2)[ap(500)] & v(2)[ap(500)] & z[ap] <- .print("p1").\n'
        '-!g <- .print("g failed").\n'
        "+?v(X)[ap] <- sense(v); .wait(40).\n"
        '+?z[ap] <- .print("z seen"); +z.\n',
        None,
        (),
        (),
    )
    for expiry in ("relevant-plans", "end-of-context"):
        options = Options("beliefs", "individual", "one-by-one", expiry, "natural")
        assert reveals(case, options) == ["v(2)"]
        assert_same_behaviour(case, options, runtime)


def test_an_outdated_copy_before_a_fresh_one_is_kept() -> None:
    """``u(1)`` is outdated and first, ``u(2)`` fresh: ``u`` is updated.

    A fresh copy exists, so nothing is removed and nothing revealed (§1: outdated
    copies go before a *reveal*); the context's first solution is the stale
    ``u(1)``, in the direct semantics and under both runtimes. (Found by the long
    run on combination 17: ``isUpdated`` used to remove the outdated copies it
    scanned before the first fresh one.)
    """
    case = Case(
        "!s.\nr(1).\n"
        "+!s <- T = system.time; +u(2)[lu(T)]; +u(1)[lu(0)]; !g.\n"
        '+!g : u(V)[ap(500)] & r(V) <- .print("stale copy used ", V).\n'
        '+!g <- .print("no fresh u with r").\n'
        '+?u(X)[ap] <- .print("look").\n',
        None,
        (),
        (),
    )
    for approach in (2, 3, 5):
        options = Options.preset(approach)
        direct = [e for e in observed(run_direct(case, options), "a") if e[1] == "print"]
        assert direct == [(0, "print", "stale copy used 1")]
        assert_same_behaviour(case, options, "portable")
        assert_same_behaviour(case, options, "internal-action")
