"""Printing and re-parsing: random ASTs, the corpus, and every example program."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import assume, given
from syntax_strategies import all_terms, bodies, formulas, plans, programs

from apxform.syntax.ast import Body, Literal
from apxform.syntax.parser import parse_body, parse_program, parse_term
from apxform.syntax.printer import print_item, print_program, print_term

ROOT = Path(__file__).resolve().parents[2]
CORPUS = sorted((ROOT / "tests" / "syntax" / "corpus").glob("*.asl"))
EXAMPLES = sorted((ROOT / "examples").rglob("*.asl"))


def canonical(program_items: tuple) -> str:
    return "\n".join(print_item(item) for item in program_items) + "\n"


@given(all_terms)
def test_random_terms_print_and_reparse_to_the_same_term(term: object) -> None:
    # as an argument, so that code terms (plans, triggers, bodies, rules) print in braces
    wrapped = Literal("p", (term,))
    assert parse_term(print_term(wrapped)) == wrapped


@given(bodies)
def test_random_bodies_print_and_reparse_to_the_same_body(body: object) -> None:
    assert parse_body(print_term(body)) == body


@given(formulas)
def test_random_formulas_reparse_as_one_formula_bodies(formula: object) -> None:
    assume(type(formula) is not Body)  # print_term prints a Body as a sequence, not a group
    assert parse_body(print_term(formula)).formulas == (formula,)


@given(plans())
def test_random_plans_print_and_reparse_to_the_same_plan(plan: object) -> None:
    assert parse_program(print_item(plan)).items == (plan,)


@given(programs)
def test_random_programs_print_and_reparse_to_the_same_program(program: object) -> None:
    text = print_program(program)
    assert parse_program(text).items == program.items


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.name)
def test_corpus_program_reparses_equal_and_printing_is_a_fixpoint(path: Path) -> None:
    program = parse_program(path.read_text(encoding="utf-8"), str(path))
    once = canonical(program.items)
    reparsed = parse_program(once)
    assert reparsed.items == program.items
    assert canonical(reparsed.items) == once


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.name)
def test_corpus_program_unchanged_prints_as_its_source(path: Path) -> None:
    text = path.read_text(encoding="utf-8")
    assert print_program(parse_program(text, str(path))) == text


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_example_round_trips(path: Path) -> None:
    text = path.read_text(encoding="utf-8")
    program = parse_program(text, str(path))
    assert print_program(program) == (text if text.endswith("\n") else text + "\n")
    assert parse_program(canonical(program.items)).items == program.items
