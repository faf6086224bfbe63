"""The direct semantics, rule by rule (AP-SEMANTICS.md §1 and §2), on the direct-AP cycle.

Every test runs a small program on :class:`~apxform.interpreter.ap.DirectSelection`
and checks what it observably did; the rewrite is held against the same runs by
``test_equivalence.py``.
"""

from __future__ import annotations

from apxform.directives import Options
from apxform.interpreter.ap import DirectSelection, direct_selection, literal_key
from apxform.interpreter.terms import Struct, Var

from .harness import Event, observed, run_direct
from .strategies import Case, Change

APPROACH = {n: Options.preset(n) for n in range(1, 6)}
GROUPED_TIME = APPROACH[2]
INDIVIDUAL_TIME = APPROACH[3]
ONE_BY_ONE_TIME_NATURAL = Options("beliefs", "individual", "one-by-one", "time", "natural")
ALL_TIME_LIFETIME = Options("beliefs", "individual", "all", "time", "lifetime")

#: AP plans that perceive ``a``..``d`` with a fresh stamp, and one that perceives nothing
PERCEIVE = "".join(
    f"+?{b}[ap] <- T = system.time; +{b}[lu(T)].\n" for b in ("a", "b", "c", "d")
)


def events(program: str, options: Options, world: tuple[str, ...] = (), script=()) -> list[Event]:
    """Agent ``a``'s observed events on the direct cycle."""
    return observed(run_direct(Case(program, None, world, tuple(script)), options), "a")


def reveals(program: str, options: Options, **kw) -> list[str]:
    """The literals revealed, in order."""
    return [text for _, kind, text in events(program, options, **kw) if kind == "reveal"]


def prints(program: str, options: Options, **kw) -> list[str]:
    """The ``.print`` output."""
    return [text for _, kind, text in events(program, options, **kw) if kind == "print"]


def test_a_deliberation_without_ap_literals_is_ordinary_jason_selection() -> None:
    program = '!g.\nok.\n+!g : nope <- .print("p1").\n+!g : ok <- .print("p2").\n' + PERCEIVE
    for options in APPROACH.values():
        assert prints(program, options) == ["p2"]
        assert reveals(program, options) == []


def test_grouped_mode_reveals_for_all_relevant_plans_before_checking_contexts() -> None:
    program = '!g.\n+!g : a[ap] <- .print("p1").\n+!g : b[ap] <- .print("p2").\n' + PERCEIVE
    assert reveals(program, GROUPED_TIME) == ["a", "b"]
    assert prints(program, GROUPED_TIME) == ["p1"]


def test_individual_mode_stops_at_the_first_applicable_plan() -> None:
    program = '!g.\n+!g : a[ap] <- .print("p1").\n+!g : b[ap] <- .print("p2").\n' + PERCEIVE
    assert reveals(program, INDIVIDUAL_TIME) == ["a"]
    assert prints(program, INDIVIDUAL_TIME) == ["p1"]


def test_individual_mode_reveals_the_next_plan_when_a_context_fails() -> None:
    program = (
        '!g.\n+!g : a[ap] & nope <- .print("p1").\n+!g : b[ap] <- .print("p2").\n' + PERCEIVE
    )
    assert reveals(program, INDIVIDUAL_TIME) == ["a", "b"]
    assert prints(program, INDIVIDUAL_TIME) == ["p2"]


def test_one_by_one_skips_the_remaining_reveals_when_a_conjunct_fails() -> None:
    program = (
        "!g.\n"
        '+!g : a[ap] & b[ap] <- .print("p1").\n'
        '+!g <- .print("p2").\n'
        "+?a[ap] <- .print(\"nothing there\").\n"
        "+?b[ap] <- T = system.time; +b[lu(T)].\n"
    )
    assert reveals(program, ONE_BY_ONE_TIME_NATURAL) == ["a"]
    assert reveals(program, INDIVIDUAL_TIME) == ["a", "b"]
    assert prints(program, ONE_BY_ONE_TIME_NATURAL)[-1] == "p2"


def test_one_by_one_tests_not_b_conjuncts_too() -> None:
    program = "!g.\n" '+!g : not a[ap] & b[ap] <- .print("p1").\n' '+!g <- .print("p2").\n' + PERCEIVE
    assert reveals(program, ONE_BY_ONE_TIME_NATURAL) == ["a"]


def test_one_by_one_does_not_test_literals_inside_or_or_arguments_early() -> None:
    program = (
        "!g.\n"
        '+!g : (a[ap] | nope) & .count(c[ap], N) & N >= 0 & b[ap] <- .print("p1").\n'
        '+?a[ap] <- .print("nothing there").\n' + PERCEIVE.split("\n", 1)[1]
    )
    assert reveals(program, ONE_BY_ONE_TIME_NATURAL) == ["a", "c", "b"]


def test_relevant_plans_expiry_reveals_each_literal_once_per_deliberation() -> None:
    program = (
        "!s.\n+!s <- !g; !g.\n"
        '+!g : a[ap(1)] & b[ap] & nope <- .print("p1").\n'
        '+!g : a[ap(1)] & nope <- .print("p2").\n'
        '+!g <- .print("p3").\n' + PERCEIVE
    )
    # two deliberations: each reveals a and b once, though a and b are shared by the plans
    assert reveals(program, APPROACH[1]) == ["a", "b", "a", "b"]


def test_end_of_context_expiry_reveals_a_shared_literal_again_for_each_plan() -> None:
    program = (
        "!g.\n"
        '+!g : a[ap] & b[ap] & nope <- .print("p1").\n'
        '+!g : b[ap] & a[ap] <- .print("p2").\n' + PERCEIVE
    )
    options = Options("beliefs", "individual", "all", "end-of-context", "natural")
    assert reveals(program, options) == ["a", "b", "b", "a"]


def test_time_expiry_reveals_only_missing_literals() -> None:
    plans = (
        '+!g : a[ap] & b[ap(1000)] & c[ap] <- .print("p1").\n'
        "+?a[ap] <- +a.\n+?b[ap] <- T = system.time; +b[lu(T)].\n+?c[ap] <- +c.\n"
    )
    # a and c are unknown, b is outdated (stamped at the epoch): all three are revealed
    assert reveals("!g.\nb[lu(0)].\n" + plans, INDIVIDUAL_TIME) == ["a", "b", "c"]
    # b stamped just now is updated: not revealed
    fresh = "!s.\n+!s <- T = system.time; +b[lu(T)]; !g.\n" + plans
    assert reveals(fresh, INDIVIDUAL_TIME) == ["a", "c"]


def test_lifetime_order_reveals_greater_lifetimes_first_none_counts_as_infinite() -> None:
    program = (
        "!g.\n" '+!g : a[ap(100)] & b[ap] & c[ap(300)] & d[ap(300)] <- .print("p1").\n' + PERCEIVE
    )
    assert reveals(program, ALL_TIME_LIFETIME) == ["b", "c", "d", "a"]
    assert reveals(program, INDIVIDUAL_TIME) == ["a", "b", "c", "d"]


def test_grouped_natural_order_is_plan_by_plan_in_source_order() -> None:
    program = (
        "!g.\n"
        '+!g : b[ap] & a[ap] & nope <- .print("p1").\n'
        '+!g : d[ap] & c[ap] <- .print("p2").\n' + PERCEIVE
    )
    assert reveals(program, GROUPED_TIME) == ["b", "a", "d", "c"]
    lifetime = Options("beliefs", "grouped", "all", "time", "lifetime")
    timed = (
        "!g.\n"
        '+!g : b[ap] & a[ap(5)] & nope <- .print("p1").\n'
        '+!g : d[ap(9)] & c[ap] <- .print("p2").\n' + PERCEIVE
    )
    assert reveals(timed, lifetime) == ["b", "c", "d", "a"]


def test_an_outdated_copy_is_removed_without_an_event_before_revealing() -> None:
    program = (
        "!g.\nv[lu(0)].\n"
        '-v <- .print("removed event").\n'
        '+!g : v[ap(500)] <- .print("p1").\n'
        '+!g <- .print("p2").\n'
        '+?v[ap] <- .print("nothing there").\n'
    )
    assert prints(program, INDIVIDUAL_TIME) == ["nothing there", "p2"]


def test_a_passive_percept_with_a_fresh_stamp_satisfies_an_ap_literal() -> None:
    program = '!s.\n+!s <- .wait(100); !g.\n+!g : v(X)[ap(1000)] <- .print("at ", X).\n'
    program += "+?v(X)[ap] <- sense(v).\n"
    script = (Change(53, "push", "v", stamped=True),)
    assert reveals(program, INDIVIDUAL_TIME, world=("v(3)",), script=script) == []
    assert prints(program, INDIVIDUAL_TIME, world=("v(3)",), script=script) == ["at 3"]


def test_a_copy_without_stamp_is_outdated_for_a_timed_literal_only() -> None:
    program = (
        '!g.\nv.\n+!g : v[ap(1000)] <- .print("p1").\n+!g <- .print("p2").\n'
        '+?v[ap] <- .print("look").\n'
    )
    assert prints(program, INDIVIDUAL_TIME) == ["look", "p2"]
    assert prints(program.replace("ap(1000)", "ap"), INDIVIDUAL_TIME) == ["p1"]


def test_a_time_of_day_stamp_is_the_most_recent_past_instant() -> None:
    program = (
        "!g.\n"
        "+!g <- .time(H, M, S); +v[lu(H, M, S)]; .wait(1500); !h; .wait(100000); !h.\n"
        '+!h : v[ap(2000)] <- .print("fresh").\n'
        '+!h <- .print("stale").\n'
        '+?v[ap] <- .print("look").\n'
    )
    assert prints(program, INDIVIDUAL_TIME) == ["fresh", "look", "stale"]


def test_a_literal_of_a_predicate_without_ap_plans_is_a_regular_belief() -> None:
    program = '!g.\nv[lu(0)].\n+!g : v[ap(10)] <- .print("p1").\n'
    assert prints(program, INDIVIDUAL_TIME) == ["p1"]


def test_a_reveal_no_ap_plan_is_relevant_to_is_a_no_op() -> None:
    program = (
        '!g.\n+!g : v(2)[ap] <- .print("p1").\n+!g <- .print("p2").\n'
        '+?v(1)[ap] <- .print("look at 1").\n'
    )
    assert reveals(program, INDIVIDUAL_TIME) == []
    assert prints(program, INDIVIDUAL_TIME) == ["p2"]


def test_a_failing_ap_plan_fails_the_deliberating_goal_once() -> None:
    program = (
        '!g.\n+!g : v[ap] <- .print("p1").\n+!g <- .print("p2").\n'
        '-!g <- .print("g failed").\n'
        '+?v[ap] <- .print("looking"); .fail.\n'
    )
    for options in APPROACH.values():
        assert prints(program, options) == ["looking", "g failed"]


def test_an_ap_plan_that_is_not_applicable_fails_the_reveal() -> None:
    program = (
        '!g.\n+!g : v[ap] <- .print("p1").\n+!g <- .print("p2").\n'
        '-!g <- .print("g failed").\n'
        '+?v[ap] : nope <- .print("looking").\n'
    )
    assert prints(program, INDIVIDUAL_TIME) == ["g failed"]


def test_a_reveal_that_perceives_nothing_is_not_a_failure() -> None:
    program = '!g.\n+!g : v[ap] <- .print("p1").\n+!g <- .print("p2").\n+?v[ap] <- .wait(50).\n'
    assert prints(program, INDIVIDUAL_TIME) == ["p2"]


def test_a_reveal_runs_as_a_sub_goal_and_the_deliberation_resumes_after_it() -> None:
    program = (
        '!g.\n+!g : v[ap] <- .print("chosen").\n'
        "+?v[ap] <- .wait(250); T = system.time; +v[lu(T)].\n"
    )
    assert events(program, INDIVIDUAL_TIME)[-2:] == [(250, "plan", "#0"), (250, "print", "chosen")]


def test_the_chosen_plan_runs_with_the_first_solution_of_its_context_after_the_reveals() -> None:
    program = (
        '!g(1).\nr(7).\nr(8).\n+!g(X) : v(X)[ap] & r(Y) <- .print(X, " ", Y).\n'
        "+?v(X)[ap] <- +v(X).\n"
    )
    assert prints(program, INDIVIDUAL_TIME) == ["1 7"]


def test_a_failed_context_is_jasons_failure_handling() -> None:
    program = '!g.\n+!g : v[ap] <- .print("p1").\n-!g <- .print("no plan").\n+?v[ap] <- true.\n'
    assert prints(program, GROUPED_TIME) == ["no plan"]


def test_plans_annotation_makes_every_belief_literal_of_a_labelled_plan_an_ap_literal() -> None:
    program = (
        "!g.\n"
        '@p[ap(500)] +!g : a & not b <- .print("p1").\n'
        '+!g : c <- .print("p2").\n' + PERCEIVE
    )
    options = Options("plans", "individual", "all", "time", "natural")
    assert reveals(program, options) == ["a", "b"]
    assert prints(program, options) == []


def test_same_ap_literal_means_equal_up_to_variable_renaming() -> None:
    x, y = Var("X"), Var("Y")
    assert literal_key(Struct("v", (x, x))) == literal_key(Struct("v", (y, y)))
    assert literal_key(Struct("v", (x, y))) != literal_key(Struct("v", (x, x)))
    assert literal_key(Struct("v", (1.0,))) != literal_key(Struct("v", (x,)))


def test_direct_selection_is_the_option_selection_of_run_direct() -> None:
    selection = direct_selection(APPROACH[4])
    assert isinstance(selection, DirectSelection)
    assert selection.options == APPROACH[4]
