"""active_perception.isUpdated follows AP-SEMANTICS.md section 1 ("updated", stamps, removal)."""

from __future__ import annotations

from apxform.interpreter.clock import EPOCH_MS
from apxform.interpreter.stdlib import stamp_ms
from apxform.interpreter.terms import Struct

from .helpers import printed

run = printed


def test_no_lifetime_means_known_is_updated() -> None:
    assert run("""
        b(1).
        !m.
        +!m <- if (active_perception.isUpdated(b(1)[ap])) { .print(yes) };
               if (active_perception.isUpdated(b(1)[ap(0)])) { .print(yes0) };
               if (not active_perception.isUpdated(c[ap])) { .print(missing) }.
    """) == ["yes", "yes0", "missing"]


def test_fresh_epoch_stamp_within_lifetime() -> None:
    assert run("""
        !m.
        +!m <- T = system.time; +b[lu(T)]; .wait(400);
               if (active_perception.isUpdated(b[ap(500)])) { .print(fresh) }.
    """) == ["fresh"]


def test_outdated_copy_is_removed_without_event() -> None:
    assert run("""
        !m.
        +!m <- T = system.time; +b[lu(T)]; .wait(600);
               if (not active_perception.isUpdated(b[ap(500)])) { .print(outdated) };
               if (not b) { .print(removed) }.
        -b <- .print(never).
    """) == ["outdated", "removed"]


def test_belief_without_stamp_counts_as_outdated() -> None:
    assert run("""
        b.
        !m.
        +!m <- if (not active_perception.isUpdated(b[ap(100)])) { .print(outdated) }.
    """) == ["outdated"]


def test_query_keeps_other_annotations_and_drops_ap() -> None:
    assert run("""
        b[source(percept)].
        !m.
        +!m <- if (active_perception.isUpdated(b[ap, source(percept)])) { .print(yes) };
               if (not active_perception.isUpdated(b[ap, source(bob)])) { .print(no) }.
    """) == ["yes", "no"]


def test_time_of_day_stamp_is_the_latest_past_instant() -> None:
    now = EPOCH_MS + 5 * 60_000  # 12:05:00 UTC
    assert stamp_ms(Struct("lu", (12.0, 4.0, 0.0)), now) == now - 60_000
    # 12:06 is in the future today, so it was yesterday: no midnight bug
    assert stamp_ms(Struct("lu", (12.0, 6.0, 0.0)), now) == now + 60_000 - 86_400_000
    assert stamp_ms(Struct("lu", (12.0, 4.0, 59.0, 500.0)), now) == now - 500
