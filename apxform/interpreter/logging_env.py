"""A small environment for tests: every action succeeds at once and is recorded.

Percepts can be queued per agent with :meth:`LoggingEnvironment.add_percept`
(optionally at a future virtual time); ``echo`` prints each action as
``[agent] action: move(north)`` through a callback.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from apxform.interpreter.environment import ActionDone, Clock, Percept
from apxform.syntax.ast import Literal
from apxform.syntax.printer import print_term


class LoggingEnvironment:
    """Succeeds every action and keeps ``(time, agent, action text)`` in ``actions``."""

    def __init__(self, echo: Callable[[str, str], None] | None = None) -> None:
        self.actions: list[tuple[float, str, str]] = []
        self.echo = echo
        self._clock: Clock | None = None
        self._percepts: dict[str, list[tuple[float, Percept]]] = {}

    def start(self, agents: Sequence[str], clock: Clock) -> None:
        """Remember the clock."""
        self._clock = clock

    def act(self, agent: str, action: Literal, done: ActionDone) -> None:
        """Record and succeed."""
        text = print_term(action)
        self.actions.append((self._now(), agent, text))
        if self.echo is not None:
            self.echo(agent, f"action: {text}")
        done(True, None)

    def add_percept(self, agent: str, percept: Percept, at: float | None = None) -> None:
        """Queue a percept for ``agent`` (delivered at ``at`` ms, or at the next perceive)."""
        self._percepts.setdefault(agent, []).append((at if at is not None else 0.0, percept))

    def perceive(self, agent: str) -> list[Percept]:
        """The queued percepts that are due."""
        queue = self._percepts.get(agent)
        if not queue:
            return []
        now = self._now()
        due = [p for t, p in queue if t <= now]
        self._percepts[agent] = [(t, p) for t, p in queue if t > now]
        return due

    def step(self, now: float) -> None:
        """Nothing moves by itself."""

    def next_wakeup(self) -> float | None:
        """The time of the earliest queued future percept."""
        times = [t for q in self._percepts.values() for t, _ in q]
        return min(times) if times else None

    def stop(self) -> None:
        """Nothing to release."""

    def _now(self) -> float:
        return self._clock.now() if self._clock is not None else 0.0


__all__: list[Any] = ["LoggingEnvironment"]
