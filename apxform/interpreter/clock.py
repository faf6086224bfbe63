"""Clocks: a deterministic virtual clock (default) and the wall clock for real vehicles.

The virtual clock starts at :data:`EPOCH_MS`, 2021-06-01T12:00:00Z, so
``system.time``, ``.time`` and ``.date`` give the same answers on every run.
It moves only when the interpreter jumps it (every intention of every agent
waits) or when a caller advances it.
"""

from __future__ import annotations

import time

EPOCH_MS = 1622548800000.0
"""2021-06-01T12:00:00Z in milliseconds since 1970."""


class VirtualClock:
    """Time that moves only when told to."""

    virtual = True

    def __init__(self, start: float = EPOCH_MS) -> None:
        self._now = float(start)

    def now(self) -> float:
        """Milliseconds since the epoch."""
        return self._now

    def advance_to(self, t: float) -> None:
        """Jump forward to ``t`` (never backwards)."""
        if t > self._now:
            self._now = float(t)

    def sleep_until(self, t: float) -> None:
        """Waiting costs nothing: jump."""
        self.advance_to(t)


class WallClock:
    """Real time, for runs against real or SITL vehicles."""

    virtual = False

    def now(self) -> float:
        """Milliseconds since the epoch."""
        return time.time() * 1000.0

    def advance_to(self, t: float) -> None:
        """The wall clock cannot be moved; nothing to do."""

    def sleep_until(self, t: float) -> None:
        """Sleep (at most 50 ms at a time, so the caller can poll the world)."""
        delay = (t - self.now()) / 1000.0
        if delay > 0:
            time.sleep(min(delay, 0.05))
