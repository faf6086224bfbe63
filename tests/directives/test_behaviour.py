"""Rewritten programs run on the plain interpreter behave as the contract's section 2 says.

The equivalence tests run the original program on the direct-AP cycle and the
rewritten one on the plain cycle, and compare what section 4 observes (the
comparison is ``tests/ap/harness.py``), for every combination and runtime, on
the golden inputs and the AP examples.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

from apxform.directives import Options, all_valid_options, rewrite
from apxform.interpreter.mas import Mas
from apxform.syntax.parser import parse_program

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))

from ap.harness import first_difference, observed, run_direct, run_plain
from ap.strategies import Case

LISTING = (ROOT / "examples" / "thesis" / "listing_3_10.asl").read_text()


def prints(
    source: str,
    options: Options | None = None,
    runtime: str = "internal-action",
    others: dict[str, str] | None = None,
) -> list[tuple[str, str]]:
    """(agent, text) of every .print of a run: agent ``ag`` runs ``source`` (rewritten)."""
    out: list[tuple[str, str]] = []
    mas = Mas(output=lambda agent, text: out.append((agent, text)))
    program = parse_program(source, "ag.asl")
    if options is not None:
        program = rewrite(program, options, runtime).program
    mas.add_agent("ag", program)
    for name, text in (others or {}).items():
        mas.add_agent(name, parse_program(text, f"{name}.asl"))
    mas.run(max_cycles=5000)
    return out


def test_listing_3_10_reveals_then_chooses_g1_when_the_ap_plans_perceive() -> None:
    # the AP plans add the beliefs they perceive, so the first plan becomes applicable
    source = LISTING.replace(
        '.print("Active perception plan for d")',
        '+d[lu(0)]; .print("Active perception plan for d")',
    )
    expected = ["Active perception plan for b", "Active perception plan for d", "GOAL G1"]
    for approach in (2, 3):
        for runtime in ("internal-action", "portable"):
            texts = [t for _, t in prints(source, Options.preset(approach), runtime)]
            assert texts == expected, (approach, runtime)


def test_listing_3_10_falls_back_to_g2_when_d_is_not_perceived() -> None:
    expected = ["Active perception plan for b", "Active perception plan for d", "GOAL G2!"]
    assert [t for _, t in prints(LISTING, Options.preset(3))] == expected
    # one-by-one with lifetime order reveals d first, finds it false, skips b
    expected = ["Active perception plan for d", "GOAL G2!"]
    assert [t for _, t in prints(LISTING, Options.preset(5))] == expected


def test_goal_sent_by_another_agent_reaches_the_rewritten_plans_with_its_sender() -> None:
    worker = (ROOT / "golden" / "send_achieve" / "input.asl").read_text()
    worker = worker.replace("fly_over(A); take_picture(A)", "+damage(A, high)")
    boss = (
        "!start.\n+!start <- .send(ag, achieve, inspect(pier)).\n"
        '+damage(A, L)[source(W)] <- .print(A, " ", L, " from ", W).\n'
    )
    for approach in (1, 2, 3, 4, 5):
        out = prints(worker, Options.preset(approach), others={"boss": boss})
        assert out == [("boss", "pier high from ag")], approach


def test_user_failure_plan_handles_a_failure_once_whatever_plan_failed() -> None:
    source = (
        "!start.\n+!start <- !g; .print(after).\n"
        "+!g : b[ap] <- .print(first); .fail.\n+!g <- .print(second).\n"
        "-!g[error(E)] <- .print(handled(E)).\n+?b[ap] <- +b.\n"
    )
    for options in all_valid_options():
        if options.annotation == "plans":
            continue
        texts = [t for _, t in prints(source, options)]
        assert texts == ["first", "handled(ia_failed)", "after"], options.describe()


def test_a_variable_trigger_plan_after_the_goal_still_catches_only_what_it_did() -> None:
    source = (ROOT / "examples" / "ap" / "catch_all_goal.asl").read_text()
    assert [t for _, t in prints(source)] == ["z", "catch"]
    for approach in (1, 2, 3, 4, 5):
        texts = [t for _, t in prints(source, Options.preset(approach))]
        assert texts == ["look", "z", "catch"], approach


def test_goal_with_no_applicable_plan_fails_like_in_jason() -> None:
    source = (
        "!start.\n+!start <- !g; .print(after).\n"
        "+!g : b[ap] <- .print(never).\n+!g : c <- .print(never).\n"
        "-!g[error(E)] <- .print(failed(E)).\n+?b[ap] <- X = 1.\n"
    )
    assert [t for _, t in prints(source)] == ["failed(no_applicable)", "after"]
    for approach in (1, 2, 3, 4, 5):
        texts = [t for _, t in prints(source, Options.preset(approach))]
        assert texts == ["failed(no_applicable)", "after"], approach


# ---------------------------------------------------------------- equivalence

PROGRAMS = sorted((ROOT / "golden").glob("*/input.asl")) + sorted(
    (ROOT / "examples" / "ap").glob("*.asl")
)
# Not compared: ap_block carries its own options (the direct run would use others);
# multi_goal patrols forever by design; the SAR agents need their world and includes
# (the experiments run them).
LEFT_OUT = {"ap_block", "multi_goal", "sar_scout", "sar_rescuer"}
# docs/approaches.md, known limits: with individual relevant-plans a constant trigger
# binds a free argument of the goal for the later plans
LIMIT = ("unbound_arguments.asl", "individual", "relevant-plans")
_BELIEF_GOAL = re.compile(r"\+!ap_on_(added|removed)_\w+\(([^\[]*)(\[.*\])?\)$")


def _as_events(events: list) -> list:
    """A belief event's rewritten plans are chosen for the internal goal standing for it."""
    out = []
    for time, kind, text in events:
        if kind == "plan":
            number, _, event = text.partition(" ")
            match = _BELIEF_GOAL.match(event)
            if match:
                sign = "+" if match.group(1) == "added" else "-"
                text = f"{number} {sign}{match.group(2)}"
        out.append((time, kind, text))
    return out


def _cases() -> list:
    params = []
    for path in PROGRAMS:
        if path.parent.name in LEFT_OUT or path.name in LEFT_OUT:
            continue
        for options in all_valid_options():
            if (path.name, options.mode, options.expiry) == LIMIT:
                continue
            name = path.name if path.parent.name == "ap" else path.parent.name
            params.append(pytest.param(path, options, id=f"{name}-{options.describe()}"))
    return params


@pytest.mark.parametrize(("path", "options"), _cases())
def test_rewritten_program_behaves_like_the_direct_semantics(path: Path, options: Options) -> None:
    source = path.read_text()
    if "{ apply_ap }" in source:
        # the direct run sees only the rewritten scope as AP: cut the rest
        source = source[: source.index("{ apply_ap }")]
    case = Case(agent=source, sender=None, world=(), script=())
    direct = run_direct(case, options)
    for runtime in ("internal-action", "portable"):
        plain = run_plain(case, options, runtime)
        assert plain.stopped == direct.stopped
        expected, actual = observed(direct, "a"), _as_events(observed(plain, "a"))
        assert actual == expected, f"{runtime}: {first_difference(expected, actual)}"


def test_portable_runtime_time_of_day_stamps_count_milliseconds() -> None:
    # the clock starts at 12:00:00.000 UTC and the check runs at 12:00:00.250: the now's
    # milliseconds come from system.time (stock .time has no fourth argument)
    source = (
        "!start.\n+!start <- .wait(250); !g.\n"
        "+!g : v[ap(500)] <- .print(fresh).\n+!g <- .print(stale).\n+?v[ap].\n"
    )
    for stamp, expected in (("lu(11, 59, 59, 800)", "fresh"), ("lu(11, 59, 59, 700)", "stale")):
        program = f"v[{stamp}].\n" + source
        assert [t for _, t in prints(program, Options.preset(2), runtime="portable")] == [
            expected
        ], stamp
