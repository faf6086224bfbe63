"""AP-SEMANTICS.md section 5, first rule: listing 3.10 under approaches 2 and 3.

APPROACH_2 and APPROACH_3 (with AP_PLANS and UPDATE_PLANS) are the expected
outputs of issue 3, plan for plan; ``entry_plans="never"`` gives exactly them.
"""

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
# The one plan apxform adds to the thesis's shapes unless entry_plans="never": goals
# that arrive without `ap` (from .send(A, achieve, g) or !G) enter the plans through it.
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


def test_listing_3_10_approach_2_gives_exactly_listing_3_12_shape_without_entry_plans() -> None:
    result = run(LISTING, 2, entry_plans="never")
    assert result.program.items == items_of(APPROACH_2 + AP_PLANS + UPDATE_PLANS)


def test_listing_3_10_approach_3_gives_exactly_listing_3_14_shape_without_entry_plans() -> None:
    result = run(LISTING, 3, entry_plans="never")
    assert result.program.items == items_of(APPROACH_3 + AP_PLANS + UPDATE_PLANS)


def test_listing_3_10_without_entry_plans_warns_only_that_other_agents_goals_are_lost() -> None:
    # listing 3.10 posts no goal without ap itself: one general warning, at the file
    messages = [d.message for d in run(LISTING, 2, entry_plans="never").diagnostics]
    assert len(messages) == 1
    assert "goals sent by other agents" in messages[0] and "g/0" in messages[0]


def test_listing_3_10_by_default_adds_only_the_bare_entry_before_the_update_plans() -> None:
    # a single file: the other agents are unknown, so a goal sent by one must still arrive
    for approach, expected, bare in ((2, APPROACH_2, BARE_2), (3, APPROACH_3, BARE_3)):
        result = run(LISTING, approach)
        assert result.program.items == items_of(expected + AP_PLANS + bare + UPDATE_PLANS)
        assert result.diagnostics == []
        assert run(LISTING, approach, entry_plans="always").program.items == (
            result.program.items
        )


def test_listing_3_10_rp_contexts_have_no_ap_annotations() -> None:
    for approach in (2, 3):
        for item in run(LISTING, approach).program.items:
            if isinstance(item, Plan) and "rp" in str(item.trigger.literal.annots):
                assert "ap(" not in repr(item.context)


def test_listing_3_10_provenance_maps_rp_plans_to_user_plans() -> None:
    # input plan order: 0 = G1 plan, 1 = G2 plan, 2 = AP plan for b, 3 = AP plan for d
    assert run(LISTING, 2).provenance == (None, 0, 1, 2, 3, None, None, None)
    assert run(LISTING, 3).provenance == (None, None, 0, None, 1, 2, 3, None, None, None)
