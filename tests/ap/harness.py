"""Run a generated case both ways and compare the observed traces (AP-SEMANTICS.md §4).

* **direct**: the original program on the cycle with :class:`DirectSelection`;
* **plain**: the rewritten program on the stock cycle, its ``plan`` records
  mapped through the rewrite's provenance to the original plans.

:func:`observed` turns a trace into what §4 says is observed, one tuple per
event: ``(time since start, kind, what)``. docs/equivalence.md explains each
normalisation.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from apxform.directives import Options, rewrite
from apxform.interpreter.ap import AP_FAILED, DirectSelection
from apxform.interpreter.environment import ActionDone, Clock, Percept
from apxform.interpreter.mas import Mas
from apxform.interpreter.trace import Trace, TraceRecord
from apxform.syntax.ast import Literal, Number, Program
from apxform.syntax.parser import parse_program

from .strategies import Case, Change

MAX_CYCLES = 20_000

Event = tuple[int, str, str]
"""An observed event: (virtual ms since the start, kind, normalised text)."""


# ---------------------------------------------------------------- the environment


def _literal(text: str, stamp: float | None = None) -> Literal:
    """``v(1)`` / ``y`` as an AST literal, with ``lu(stamp)`` when given."""
    name, _, rest = text.partition("(")
    args = (Number(int(rest.rstrip(")"))),) if rest else ()
    annots = (Literal("lu", (Number(int(stamp)),)),) if stamp is not None else ()
    return Literal(name, args, annots)


class ScriptWorld:
    """The environment of a generated case: a world of victims, a script of changes.

    ``sense(v)`` makes agent ``a`` perceive the world's ``v`` facts now, stamped
    ``lu(now)`` (facts that are gone are removed); ``fail_act`` fails; every
    other action succeeds at once.
    """

    def __init__(self, world: Sequence[str], script: Sequence[Change]) -> None:
        self.world = set(world)
        self.script = list(script)
        self.start_ms = 0.0
        self.clock: Clock | None = None
        self.pending: list[Percept] = []
        self.perceived: set[str] = set()

    def start(self, agents: Sequence[str], clock: Clock) -> None:
        """Remember the clock; the script's times count from now."""
        self.clock = clock
        self.start_ms = clock.now()

    def _now(self) -> float:
        return self.clock.now() if self.clock is not None else self.start_ms

    def act(self, agent: str, action: Literal, done: ActionDone) -> None:
        """Run ``action`` at once."""
        if action.functor == "sense" and agent == "a":
            self._show(stamped=True)
        done(action.functor != "fail_act", None)

    def _show(self, stamped: bool) -> None:
        stamp = self._now() if stamped else None
        for fact in sorted(self.perceived - self.world):
            self.pending.append(Percept(_literal(fact), "remove"))
        for fact in sorted(self.world):
            self.pending.append(Percept(_literal(fact, stamp), "add"))
        self.perceived = set(self.world)

    def perceive(self, agent: str) -> Sequence[Percept]:
        """What agent ``a`` perceives since the last call."""
        if agent != "a" or not self.pending:
            return ()
        out, self.pending = self.pending, []
        return out

    def step(self, now: float) -> None:
        """Apply the script's changes that are due."""
        while self.script and self.start_ms + self.script[0].time <= now:
            change = self.script.pop(0)
            if change.op == "world+":
                self.world.add(change.literal)
            elif change.op == "world-":
                self.world.discard(change.literal)
            elif change.op == "push":
                self._show(change.stamped)
            else:
                mode = "add" if change.op == "percept+" else "remove"
                self.pending.append(Percept(_literal(change.literal), mode))

    def next_wakeup(self) -> float | None:
        """Now while percepts wait to be perceived, else the next scripted change.

        ``Mas.run`` steps the world after the agents' cycles; without the first
        answer, percepts due at a jump would be perceived only at the next jump.
        """
        if self.pending:
            return self._now()
        return self.start_ms + self.script[0].time if self.script else None

    def stop(self) -> None:
        """Nothing to release."""


# ---------------------------------------------------------------- running


@dataclass(frozen=True, slots=True)
class Run:
    """One run: the trace, why it stopped, the plan provenance of agent ``a``."""

    trace: Trace
    stopped: str
    start: float
    provenance: tuple[int | None, ...] | None = None


def run_programs(
    agent: Program,
    sender: Program | None,
    case: Case,
    selection: Callable[[], DirectSelection] | None = None,
    provenance: tuple[int | None, ...] | None = None,
) -> Run:
    """Run agent ``a`` (and ``b``) in the case's world on the virtual clock."""
    trace = Trace()
    mas = Mas(
        env=ScriptWorld(case.world, case.script),
        trace=trace,
        output=lambda name, text: None,
        selection_factory=selection,
    )
    mas.add_agent("a", agent)
    if sender is not None:
        mas.add_agent("b", sender)
    start = mas.clock.now()
    stopped = mas.run(MAX_CYCLES)
    return Run(trace, stopped, start, provenance)


Parsed = tuple[Program, Program | None]
"""Agent ``a``'s and agent ``b``'s parsed programs."""


def parse_case(case: Case) -> Parsed:
    """The case's programs, parsed."""
    sender = parse_program(case.sender, "b.asl") if case.sender is not None else None
    return parse_program(case.agent, "a.asl"), sender


def run_direct(case: Case, options: Options, parsed: Parsed | None = None) -> Run:
    """The original program on the direct-AP cycle."""
    agent, sender = parsed or parse_case(case)
    return run_programs(agent, sender, case, lambda: DirectSelection(options))


def run_plain(
    case: Case, options: Options, runtime: str = "internal-action", parsed: Parsed | None = None
) -> Run:
    """The rewritten program on the plain cycle."""
    agent, sender = parsed or parse_case(case)
    result = rewrite(agent, options, runtime)
    return run_programs(result.program, sender, case, None, result.provenance)


def run_unchanged(case: Case, parsed: Parsed | None = None) -> Run:
    """The original program on the plain cycle (no rewrite)."""
    agent, sender = parsed or parse_case(case)
    return run_programs(agent, sender, case)


def compare(case: Case, options: Options, runtime: str, parsed: Parsed | None = None) -> str | None:
    """None when both runs behave the same, else where they part."""
    parsed = parsed or parse_case(case)
    direct = run_direct(case, options, parsed)
    plain = run_plain(case, options, runtime, parsed)
    if direct.stopped != plain.stopped:
        return f"stopped: direct {direct.stopped}, plain {plain.stopped}"
    for agent in ("a", "b"):
        expected, actual = observed(direct, agent), observed(plain, agent)
        if actual != expected:
            return f"agent {agent}: {first_difference(expected, actual)}"
    return None


# ---------------------------------------------------------------- what is observed

_VARIABLE = re.compile(r"(?<![\w\"'])[A-Z_][A-Za-z0-9_]*")


def _no_vars(text: str) -> str:
    """Unbound variables print with run-dependent names: all become ``_``."""
    return _VARIABLE.sub("_", text)


def strip_annotations(text: str) -> str:
    """``+!g(1)[rp,l_1,source(self)]`` -> ``+!g(1)``: the annotations a rewrite adds are not observed."""
    if not text.endswith("]"):
        return text
    depth = 0
    for i in range(len(text) - 1, -1, -1):
        if text[i] == "]":
            depth += 1
        elif text[i] == "[":
            depth -= 1
            if depth == 0:
                return text[:i]
    return text


def observed(run: Run, agent: str) -> list[Event]:
    """The §4 events of ``agent``: actions, prints, reveals, original plans chosen, failures."""
    out: list[Event] = []
    provenance = run.provenance if agent == "a" else None
    generated = False  # the last record was a generated plan: its reveal is no AP plan's
    for record in run.trace.records:
        if record.agent != agent:
            continue
        if record.kind == "reveal" and generated:
            generated = False
            continue
        event = _observe(record, provenance)
        generated = record.kind == "plan" and event is None
        if event is not None:
            out.append((int(record.time - run.start), record.kind, event))
    return out


def _observe(record: TraceRecord, provenance: tuple[int | None, ...] | None) -> str | None:
    kind = record.kind
    if kind in ("action", "print"):
        return record.text
    if kind == "reveal":
        return _no_vars(record.text)
    if kind == "plan":
        index = record.plan_index
        if provenance is not None:
            index = provenance[index] if index is not None and index < len(provenance) else None
            if index is None:
                return None  # a generated plan: not observed
        # the original plan is what is observed; its event may be a generated one (a
        # belief-triggered plan becomes an internal goal), the bindings show in prints
        return f"#{index}"
    if kind == "failure":
        goal, _, error = record.text.rpartition(" error(")
        if error.startswith(AP_FAILED):
            return None  # the direct mode's echo of a failed reveal (see docs)
        return _no_vars(strip_annotations(goal))
    return None


def traces_of(run: Run) -> dict[str, list[Event]]:
    """Observed events per agent."""
    agents = sorted({r.agent for r in run.trace.records})
    return {name: observed(run, name) for name in agents}


def first_difference(a: list[Event], b: list[Event]) -> str:
    """A readable account of where two event lists part."""
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return f"event {i}: {x} != {y}"
    return f"lengths {len(a)} != {len(b)}; extra: {(a or b)[min(len(a), len(b)) :][:5]}"
