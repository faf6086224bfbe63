"""The shared plans a rewrite appends: freshness check and reveal, in two runtimes.

``internal-action`` (default) uses ``active_perception.isUpdated`` exactly as the
thesis's listings 3.12 and 3.14. ``portable`` is pure AgentSpeak that stock
Jason 3.x runs without any Java class: freshness is decided by rules over the
``lu`` stamps and ``system.time`` / ``.time``, and an outdated copy is removed
with ``.abolish`` before revealing. ``docs/approaches.md`` states the one
observable difference (``.abolish`` makes a ``-b`` event when the agent has a
plan for ``-b``).
"""

from __future__ import annotations

import re
from functools import cache

from apxform.syntax.ast import Item

RUNTIMES = ("internal-action", "portable")
_ISOLATED = re.compile(r"\?([XB])\[ap\]\.")

_INTERNAL_ACTION = {
    "update": """
+!update(X[ap(T)])[ap] : not active_perception.isUpdated(X[ap(T)]) <- ?X[ap].
+!update(X[ap(T)])[ap].
""",
    "reveal": """
+!reveal(X[ap(T)])[ap] <- ?X[ap].
""",
    "threaded": """
+!reveal(X[ap(T)], K, D, D)[ap] : .member(K2, D) & K2 == K.
+!reveal(X[ap(T)], K, D, [K | D])[ap] <- ?X[ap].
""",
}

_PORTABLE = {
    "update": """
+!update(B, T)[ap] : ap_updated(B, T).
+!update(B, T)[ap] <- .abolish(B); ?B[ap].
""",
    "reveal": """
+!reveal(B)[ap] <- ?B[ap].
""",
    "threaded": """
+!reveal(B, K, D, D)[ap] : .member(K2, D) & K2 == K.
+!reveal(B, K, D, [K | D])[ap] <- ?B[ap].
""",
}

# ``ap_copy`` queries B with one more annotation (Jason has no ``B[lu(S)]`` for a
# variable B). A belief is updated when a copy is known and, with a lifetime T > 0, its lu stamp
# is at most T ms old. A time-of-day stamp is the most recent past instant with that
# time: the age is taken modulo one day, so a stamp from before midnight still works.
# Stock Jason's .time takes three arguments (jason.stdlib.time: getMaxArgs() is 3), so the
# milliseconds come from system.time: time zones are whole minutes, so its ms within the
# second are local ones too, when its second is .time's (else .time, read later, is at
# the very start of the next second: 0 ms). math.floor, not div/mod: Jason's div and mod
# cast to a 32-bit int, which epoch milliseconds overflow.
_PORTABLE_RULES = """
ap_updated(B, 0) :- B.
ap_updated(B, T) :- T > 0 & ap_copy(B, lu(S)) & system.time - S <= T.
ap_updated(B, T) :- T > 0 & ap_copy(B, lu(H, M, S)) & ap_age(H, M, S, 0, Age) & Age <= T.
ap_updated(B, T) :- T > 0 & ap_copy(B, lu(H, M, S, Ms)) & ap_age(H, M, S, Ms, Age) & Age <= T.
ap_copy(B, Stamp) :- B =.. [NS, F, Args, Annots] & C =.. [NS, F, Args, [Stamp | Annots]] & C.
ap_age(H, M, S, Ms, Age) :- E = system.time & .time(H2, M2, S2) & ap_ms(E, S2, Ms2) &
    Age = ((H2 * 3600 + M2 * 60 + S2) * 1000 + Ms2 - (H * 3600 + M * 60 + S) * 1000 - Ms
           + 86400000) mod 86400000.
ap_ms(E, S2, Ms2) :- math.floor(E / 1000) - math.floor(E / 60000) * 60 == S2 &
    Ms2 = E - math.floor(E / 1000) * 1000.
ap_ms(E, S2, 0) :- math.floor(E / 1000) - math.floor(E / 60000) * 60 \\== S2.
"""


@cache
def _parsed(text: str) -> tuple[Item, ...]:
    from apxform.syntax.parser import parse_program

    return parse_program(text, "<apxform>").items


def common_items(needs: frozenset[str], runtime: str) -> tuple[Item, ...]:
    """The update/reveal plans (and portable rules) the generated plans call."""
    table = _PORTABLE if runtime == "portable" else _INTERNAL_ACTION
    items: list[Item] = []
    for kind in ("update", "reveal", "threaded"):
        if kind in needs:
            text = table[kind]
            if "isolate" in needs:
                # A finished sub-goal hands its bindings back to the caller (Jason unifies
                # them): run the test goal in a one-pass for, whose bindings end with it,
                # so an AP plan cannot bind the free arguments of the deliberating goal.
                text = _ISOLATED.sub(r"for (\1 = \1) { ?\1[ap] }.", text)
            items.extend(_strip_spans(_parsed(text)))
    if runtime == "portable" and "update" in needs:
        items.extend(_strip_spans(_parsed(_PORTABLE_RULES)))
    return tuple(items)


def _strip_spans(items: tuple[Item, ...]) -> tuple[Item, ...]:
    # parsed from our own text: the spans point nowhere in the user's file, and a
    # span-less node makes the printer emit it canonically
    import dataclasses

    return tuple(dataclasses.replace(item, span=None) for item in items)
