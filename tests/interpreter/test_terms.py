"""Runtime terms: printing like Java, the standard order, unification (properties and examples)."""

from __future__ import annotations

import functools

from hypothesis import given
from hypothesis import strategies as st

from apxform.interpreter.terms import (
    NIL,
    Cons,
    Struct,
    Var,
    compare,
    format_number,
    java_double,
    make_list,
    term_equal,
)
from apxform.interpreter.unify import apply, unify

atoms = st.sampled_from([Struct(n) for n in ("a", "b", "zz")])
scalars = st.one_of(st.floats(allow_nan=False, allow_infinity=False, width=64), st.text(max_size=3), atoms)
terms = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.builds(lambda f, args: Struct(f, tuple(args)), st.sampled_from(["f", "g"]), st.lists(inner, max_size=3)),
        st.builds(make_list, st.lists(inner, max_size=3)),
    ),
    max_leaves=8,
)


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_java_double_round_trips(x: float) -> None:
    assert float(java_double(x)) == x


@given(st.integers(min_value=-(2**53), max_value=2**53))
def test_integral_values_print_without_decimals(n: int) -> None:
    assert format_number(float(n)) == str(n)


def test_number_printing_examples_from_jason() -> None:
    assert [format_number(x) for x in (0.0001, 12345678.5, 1e19, 2.0**63, 0.1 + 0.2, -0.5)] == [
        "1.0E-4", "1.23456785E7", "1.0E19", "9223372036854775807", "0.30000000000000004", "-0.5"]


@given(terms, terms, terms)
def test_standard_order_is_a_total_order(a: object, b: object, c: object) -> None:
    assert compare(a, b) == -compare(b, a)
    if compare(a, b) <= 0 and compare(b, c) <= 0:
        assert compare(a, c) <= 0
    assert (compare(a, b) == 0) == term_equal(a, b)


@given(st.lists(terms, max_size=6))
def test_sorting_puts_numbers_before_strings_before_lists_before_structures(items: list[object]) -> None:
    ranks = [_rank(t) for t in sorted(items, key=functools.cmp_to_key(compare))]
    assert ranks == sorted(ranks)


def _rank(t: object) -> int:
    if type(t) is float:
        return 0
    if type(t) is str:
        return 1
    if type(t) is Cons or t is NIL:
        return 2
    return 3


@given(terms)
def test_a_ground_term_unifies_with_itself_and_a_variable_takes_it(t: object) -> None:
    b: dict = {}
    assert unify(t, t, b, [])
    x = Var("X")
    assert unify(x, t, b, [])
    assert term_equal(apply(x, b), t)


def test_annotations_of_the_first_term_must_be_a_subset() -> None:
    pa = Struct("p", (1.0,), (Struct("a"),))
    p = Struct("p", (1.0,))
    assert not unify(pa, p, {}, [])
    assert unify(p, pa, {}, [])


def test_annotation_tail_takes_the_rest_sorted() -> None:
    x, rest = Var("X"), Var("R")
    pattern = Struct("b", (), (x,), atail=rest)
    data = Struct("b", (), (Struct("k"), Struct("m"), Struct("z")))
    b: dict = {}
    assert unify(pattern, data, b, [])
    assert repr(apply(rest, b)) == "[m,z]"
