"""A small driver for the bridge that plays the interpreter's part of the environment protocol.

It keeps a virtual clock and, like the interpreter when every intention
waits, jumps it to ``next_wakeup()``. Every loop is bounded by virtual time
and by a step count, so a bridge bug shows as a failed test, never a hang.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from apxform.interpreter.environment import Percept
from apxform.mavlink.bridge import MavlinkEnvironment
from apxform.syntax.ast import Literal, Number, String, Term


class VirtualClock:
    """Milliseconds, moved only by the driver."""

    def __init__(self, start_ms: float = 1_000_000.0) -> None:
        self.ms = start_ms

    def now(self) -> float:
        return self.ms


@dataclass
class Outcome:
    """The result of one action: ``None`` until ``done`` is called."""

    ok: bool | None = None
    reason: Literal | None = None

    @property
    def finished(self) -> bool:
        return self.ok is not None

    @property
    def reason_kind(self) -> str:
        assert self.reason is not None
        return self.reason.functor

    @property
    def reason_text(self) -> str:
        assert self.reason is not None and isinstance(self.reason.args[0], String)
        return self.reason.args[0].value


@dataclass
class Driver:
    env: MavlinkEnvironment
    clock: VirtualClock
    agents: list[str]
    beliefs: dict[str, dict[str, Literal]] = field(default_factory=dict)
    history: dict[str, list[Percept]] = field(default_factory=dict)
    steps: int = 0

    def __post_init__(self) -> None:
        self.env.start(self.agents, self.clock)
        for agent in self.agents:
            self.beliefs[agent] = {}
            self.history[agent] = []

    def act(self, agent: str, functor: str, *args: Term) -> Outcome:
        outcome = Outcome()

        def done(ok: bool, reason: Literal | None) -> None:
            assert not outcome.finished, "done called twice"
            outcome.ok, outcome.reason = ok, reason

        self.env.act(agent, Literal(functor, tuple(args)), done)
        return outcome

    def step_once(self) -> None:
        wakeup = self.env.next_wakeup()
        assert wakeup is not None, "the bridge stalled: no next wake-up"
        assert wakeup >= self.clock.ms, "wake-up in the past"
        self.clock.ms = wakeup
        self.env.step(self.clock.ms)
        self.steps += 1
        for agent in self.agents:
            for percept in self.env.perceive(agent):
                self.history[agent].append(percept)
                self.beliefs[agent][percept.literal.functor] = percept.literal

    def run_until(
        self, predicate: Callable[[], bool], within_s: float, max_steps: int = 200_000
    ) -> float:
        """Step until ``predicate()``; fail after ``within_s`` virtual seconds. Returns seconds taken."""
        start = self.clock.ms
        same_time_steps = 0
        while not predicate():
            before = self.clock.ms
            self.step_once()
            same_time_steps = same_time_steps + 1 if self.clock.ms == before else 0
            assert same_time_steps < 50, "the bridge busy-spins at one instant"
            assert self.clock.ms - start <= within_s * 1000.0, f"not within {within_s} s"
            assert self.steps < max_steps
        return (self.clock.ms - start) / 1000.0

    def finish(self, outcome: Outcome, within_s: float = 10.0) -> Outcome:
        self.run_until(lambda: outcome.finished, within_s)
        return outcome

    def belief(self, agent: str, functor: str) -> Literal | None:
        return self.beliefs[agent].get(functor)

    def number(self, agent: str, functor: str, index: int = 0) -> float:
        literal = self.belief(agent, functor)
        assert literal is not None, f"no {functor} percept"
        arg = literal.args[index]
        assert isinstance(arg, Number)
        return float(arg.value)

    def state(self, agent: str) -> tuple[str, bool, bool] | None:
        literal = self.belief(agent, "state")
        if literal is None:
            return None
        mode, connected, armed = literal.args
        assert isinstance(mode, String) and isinstance(connected, Literal)
        assert isinstance(armed, Literal)
        return mode.value, connected.functor == "true", armed.functor == "true"


def atom(name: str) -> Literal:
    return Literal(name)


def num(value: float) -> Number:
    return Number(value)


def string(value: str) -> String:
    return String(value)
