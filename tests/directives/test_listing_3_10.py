"""AP-SEMANTICS.md section 5, first rule: listing 3.10 under approaches 2 and 3."""

from __future__ import annotations

from pathlib import Path

from apxform.syntax.ast import Plan

from .helpers import items_of, run

LISTING = (Path(__file__).parents[2] / "examples" / "thesis" / "listing_3_10.asl").read_text()

AP_PLANS = """
+?b[ap] <- .time(HH,MM,SS); +b[ap(_),lu(HH,MM,SS)]; .print("Active perception plan for b").
+?d[ap] <- .print("Active perception plan for d").
"""
UPDATE_PLANS = """
+!update(X[ap(T)])[ap] : not active_perception.isUpdated(X[ap(T)]) <- ?X[ap].
+!update(X[ap(T)])[ap].
"""
# The one plan apxform adds to the thesis's shapes: goals that arrive without `ap`
# (from .send(A, achieve, g) or !G) enter the rewritten plans through it.
BARE_2 = """
+!g[source(Source)|Others] : not .member(ap, Others) & not .member(rp, Others)
   <- !g[ap, source(Source)|Others].
"""
BARE_3 = BARE_2.replace("[ap, source", "[ap, l_1, source")

APPROACH_2 = """
!g[ap].
+!g[ap] <- !update(b[ap(1000)])[ap]; !update(d[ap(3000)])[ap]; !g[rp].
+!g[rp] : b & d <- .print("GOAL G1").
+!g[rp] <- .print("GOAL G2!").
"""
APPROACH_3 = """
!g[ap,l_1].
+!g[ap,l_1] <- !update(b[ap(1000)])[ap]; !update(d[ap(3000)])[ap]; !g[rp,l_1].
+!g[ap,l_2] <- !g[rp,l_2].
+!g[rp,l_1] : b & d <- .print("GOAL G1").
+!g[rp,l_1] <- !g[ap,l_2].
+!g[rp,l_2] <- .print("GOAL G2!").
"""


def test_listing_3_10_approach_2_gives_listing_3_12_shape() -> None:
    result = run(LISTING, 2)
    assert result.program.items == items_of(APPROACH_2 + AP_PLANS + BARE_2 + UPDATE_PLANS)
    assert result.diagnostics == []


def test_listing_3_10_approach_3_gives_listing_3_14_shape() -> None:
    result = run(LISTING, 3)
    assert result.program.items == items_of(APPROACH_3 + AP_PLANS + BARE_3 + UPDATE_PLANS)


def test_listing_3_10_the_issue_plans_come_in_order_with_only_the_bare_entry_added() -> None:
    for approach, expected, bare in ((2, APPROACH_2, BARE_2), (3, APPROACH_3, BARE_3)):
        output = list(run(LISTING, approach).program.items)
        bare_plan = items_of(bare)[0]
        assert output.count(bare_plan) == 1
        output.remove(bare_plan)
        assert tuple(output) == items_of(expected + AP_PLANS + UPDATE_PLANS)


def test_listing_3_10_rp_contexts_have_no_ap_annotations() -> None:
    for approach in (2, 3):
        for item in run(LISTING, approach).program.items:
            if isinstance(item, Plan) and "rp" in str(item.trigger.literal.annots):
                assert "ap(" not in repr(item.context)


def test_listing_3_10_provenance_maps_rp_plans_to_user_plans() -> None:
    # input plan order: 0 = G1 plan, 1 = G2 plan, 2 = AP plan for b, 3 = AP plan for d
    assert run(LISTING, 2).provenance == (None, 0, 1, 2, 3, None, None, None)
    assert run(LISTING, 3).provenance == (None, None, 0, None, 1, 2, 3, None, None, None)
