"""Reveal counts differ between the approaches the way the thesis says (§3.2.7, Table 3.1).

On a generated goal with several relevant plans that share AP literals, where
no plan but a last, context-free one is applicable (so every plan is checked):

* approach 1 (grouped, relevant-plans) reveals each AP literal exactly once;
* approach 4 (end-of-context) reveals a literal again for every plan that has it;
* approach 5 (time) reveals it again for a later plan only if its lifetime lapsed
  meanwhile: always when every reveal outlasts the lifetimes, once when none does.

Both the direct semantics and the rewritten program on the plain cycle are counted.
"""

from __future__ import annotations

from collections import Counter

from hypothesis import given, note
from hypothesis import strategies as st

from apxform.directives import Options

from .harness import observed, run_direct, run_plain
from .strategies import Case

LITERALS = ("a", "b", "c")


@st.composite
def shared_literal_goals(draw) -> tuple[Case, list[list[str]], bool]:
    """(case, the literals of each plan, whether lifetimes lapse during a reveal)."""
    plans = draw(
        st.lists(
            st.lists(st.sampled_from(LITERALS), min_size=1, max_size=3, unique=True),
            min_size=2,
            max_size=4,
        )
    )
    lapse = draw(st.booleans())
    # every AP plan stamps first and then takes 50 ms: lifetimes of 10-40 ms have lapsed
    # by the time anything is checked again, lifetimes of 10^6 ms never do
    lifetimes = {
        name: draw(st.sampled_from((10, 20, 40) if lapse else (1_000_000, 2_000_000)))
        for name in LITERALS
    }
    lines = ["!g."]
    for number, names in enumerate(plans, start=1):
        context = " & ".join(f"{n}[ap({lifetimes[n]})]" for n in names)
        lines.append(f'+!g : {context} & never <- .print("p{number}").')
    lines.append('+!g <- .print("done").')
    lines += [f"+?{n}[ap] <- T = system.time; +{n}[lu(T)]; .wait(50)." for n in LITERALS]
    return Case("\n".join(lines) + "\n", None, (), ()), plans, lapse


def reveal_counts(run) -> Counter[str]:
    """How often each literal was revealed."""
    return Counter(text for _, kind, text in observed(run, "a") if kind == "reveal")


def counts_both_ways(case: Case, approach: int) -> Counter[str]:
    """The direct count, checked equal to the rewritten program's."""
    options = Options.preset(approach)
    direct = reveal_counts(run_direct(case, options))
    assert reveal_counts(run_plain(case, options)) == direct
    return direct


@given(shared_literal_goals())
def test_reveal_counts_of_approaches_1_4_and_5(drawn: tuple[Case, list[list[str]], bool]) -> None:
    """Approach 1: once; approach 4: once per plan; approach 5: per plan only when lapsed."""
    case, plans, lapse = drawn
    note(case.agent)
    used = {name for names in plans for name in names}
    per_plan = Counter(name for names in plans for name in names)
    assert counts_both_ways(case, 1) == Counter({name: 1 for name in used})
    assert counts_both_ways(case, 4) == per_plan
    assert counts_both_ways(case, 5) == (per_plan if lapse else Counter({name: 1 for name in used}))
