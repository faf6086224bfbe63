"""The interface between the reasoning cycle and the world it acts in.

An environment sees agents' actions as ground AST literals
(``apxform.syntax.ast.Literal`` with ``Number``/``String``/``ListTerm``/
``Literal`` arguments) and answers with percepts in the same form, so the
MAVLink shim and the search-and-rescue world never depend on the
interpreter's internal term representation.

Time is in milliseconds. With the virtual clock the interpreter asks
``next_wakeup`` when every intention waits, and jumps the clock there.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

from apxform.syntax.ast import Literal


@dataclass(frozen=True, slots=True)
class Percept:
    """A change to an agent's perceived beliefs.

    ``mode``:
      * ``"update"``: replace every percept belief with the same functor and
        arity by this one (jason_ros ``buf = update``);
      * ``"add"``: add this belief, keep the others (``buf = add``);
      * ``"remove"``: remove the percept beliefs that unify with it.
    The interpreter adds the ``source(percept)`` annotation.
    """

    literal: Literal
    mode: str = "update"


ActionDone = Callable[[bool, Literal | None], None]
"""Completion callback of an action: ``done(succeeded, reason)``; ``reason`` is
an annotation term added to the failure (e.g. ``reason("arming denied")``)."""


class Clock(Protocol):
    def now(self) -> float:
        """Milliseconds since the epoch (virtual or wall)."""
        ...


class Environment(Protocol):
    """What the interpreter needs from a world."""

    def start(self, agents: Sequence[str], clock: Clock) -> None:
        """Called once, before the first cycle, with the agent names."""
        ...

    def act(self, agent: str, action: Literal, done: ActionDone) -> None:
        """Start ``action`` for ``agent``. Must not block; call ``done`` now or later."""
        ...

    def perceive(self, agent: str) -> Sequence[Percept]:
        """Percept changes for ``agent`` since the last call (empty when none)."""
        ...

    def step(self, now: float) -> None:
        """Advance the world to ``now`` (ms): complete due actions, move vehicles."""
        ...

    def next_wakeup(self) -> float | None:
        """The time of the next thing the world will do by itself, or ``None``."""
        ...

    def stop(self) -> None:
        """Release sockets, threads and files."""
        ...
