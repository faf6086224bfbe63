"""The option space of AP-SEMANTICS.md sections 2 and 3."""

from __future__ import annotations

import pytest

from apxform.directives.options import InvalidOptions, Options, all_valid_options


@pytest.mark.parametrize(
    ("approach", "expected"),
    [
        (1, ("beliefs", "grouped", "all", "relevant-plans", "natural")),
        (2, ("beliefs", "grouped", "all", "time", "natural")),
        (3, ("beliefs", "individual", "all", "time", "natural")),
        (4, ("beliefs", "individual", "one-by-one", "end-of-context", "lifetime")),
        (5, ("beliefs", "individual", "one-by-one", "time", "lifetime")),
    ],
)
def test_approaches_are_presets_of_table_3_1(approach: int, expected: tuple) -> None:
    options = Options.preset(approach)
    assert (options.annotation, options.mode, options.context, options.expiry, options.order) == (
        expected
    )
    assert options.approach() == approach


def test_valid_combinations_are_32() -> None:
    combos = all_valid_options()
    assert len(combos) == 32
    assert len(set(combos)) == 32
    for number in range(1, 6):
        assert Options.preset(number) in combos


def test_grouped_mode_allows_only_context_all() -> None:
    with pytest.raises(InvalidOptions, match="grouped mode allows only context = all"):
        Options(mode="grouped", context="one-by-one").validate()


def test_grouped_mode_refuses_end_of_context_expiry() -> None:
    with pytest.raises(InvalidOptions, match="expiry time or relevant-plans"):
        Options(mode="grouped", expiry="end-of-context").validate()


def test_unknown_value_is_named() -> None:
    with pytest.raises(InvalidOptions, match="order must be one of natural, lifetime"):
        Options(order="random").validate()  # type: ignore[arg-type]


def test_unknown_approach_is_refused() -> None:
    with pytest.raises(InvalidOptions, match="approach must be 1, 2, 3, 4 or 5"):
        Options.preset(6)


def test_every_valid_combination_validates_and_others_do_not() -> None:
    valid = set(all_valid_options())
    import itertools

    from apxform.directives.options import CHOICES

    for values in itertools.product(*CHOICES.values()):
        options = Options(*values)  # type: ignore[arg-type]
        if options in valid:
            assert options.validate() is options
        else:
            with pytest.raises(InvalidOptions):
                options.validate()
