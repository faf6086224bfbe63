"""The fast driver against lark's own LALR parser (``engine="lark"``) on the same grammar.

Both engines build the AST with the same builder; they must agree on every
program (equal ASTs, spans included) and on where a malformed one goes wrong.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from hypothesis import given
from syntax_strategies import all_terms, bodies, plans, programs
from test_errors import EDITS, MALFORMED, SEED_PROGRAM, mutate

from apxform.syntax.ast import Literal
from apxform.syntax.errors import DiagnosticError
from apxform.syntax.parser import parse_body, parse_plan, parse_program, parse_term
from apxform.syntax.printer import print_item, print_program, print_term

ROOT = Path(__file__).resolve().parents[2]
SOURCES = sorted((ROOT / "tests" / "syntax" / "corpus").glob("*.asl")) + sorted(
    (ROOT / "examples").rglob("*.asl"))


def _spans(node: object) -> Iterator[object]:
    """Every span in a tree, in a fixed order (``==`` on nodes ignores them)."""
    if isinstance(node, tuple):
        for x in node:
            yield from _spans(x)
    elif dataclasses.is_dataclass(node) and not isinstance(node, type):
        for f in dataclasses.fields(node):
            if f.name == "span":
                yield node.span  # type: ignore[attr-defined]
            elif f.name not in ("source", "included"):
                yield from _spans(getattr(node, f.name))


def _outcome(parse: Callable[..., object], text: str, engine: str) -> tuple:
    """The tree and its spans, or the errors' positions and messages."""
    try:
        tree = parse(text, "agent.asl", engine=engine)
    except DiagnosticError as exc:
        return ("error", [(d.span.line, d.span.column, d.message) for d in exc.diagnostics])
    return ("tree", tree, list(_spans(tree)))


def assert_engines_agree(parse: Callable[..., object], text: str) -> None:
    assert _outcome(parse, text, "lark") == _outcome(parse, text, "fast")


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_corpus_and_examples_parse_equal_under_both_engines(path: Path) -> None:
    text = path.read_text(encoding="utf-8")
    fast = parse_program(text, str(path))
    assert fast.items  # a real program, not a vacuous comparison
    assert_engines_agree(parse_program, text)


@pytest.mark.parametrize("text", [case[0] for case in MALFORMED])
def test_malformed_inputs_fail_at_the_same_place_under_both_engines(text: str) -> None:
    lark = _outcome(parse_program, text, "lark")
    fast = _outcome(parse_program, text, "fast")
    assert fast[0] == "error"
    assert lark == fast  # every error: line, column and message


@given(programs)
def test_random_programs_parse_equal_under_both_engines(program: object) -> None:
    assert_engines_agree(parse_program, print_program(program))  # type: ignore[arg-type]


@given(all_terms)
def test_random_terms_parse_equal_under_both_engines(term: object) -> None:
    assert_engines_agree(parse_term, print_term(Literal("p", (term,))))


@given(bodies)
def test_random_bodies_parse_equal_under_both_engines(body: object) -> None:
    assert_engines_agree(parse_body, print_term(body)[1:-1])  # type: ignore[arg-type]


@given(plans())
def test_random_plans_parse_equal_under_both_engines(plan: object) -> None:
    assert_engines_agree(parse_plan, print_item(plan))  # type: ignore[arg-type]


@given(EDITS)
def test_mutated_programs_fail_at_the_same_place_under_both_engines(edits: list) -> None:
    text = mutate(SEED_PROGRAM, edits)
    lark = _outcome(parse_program, text, "lark")
    fast = _outcome(parse_program, text, "fast")
    if fast[0] == "tree":
        assert lark == fast
    else:
        assert lark[0] == "error"
        assert lark[1][0][:2] == fast[1][0][:2]


def test_an_unknown_engine_is_refused() -> None:
    with pytest.raises(ValueError, match="unknown parser engine"):
        parse_program("b.", engine="earley")
