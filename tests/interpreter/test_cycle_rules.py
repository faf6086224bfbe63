"""One test per rule of the reasoning cycle (failure handling, relevance, ?g, round-robin, TRO...)."""

from __future__ import annotations

from collections.abc import Generator

from apxform.interpreter.clock import EPOCH_MS, VirtualClock
from apxform.interpreter.cycle import (
    Agent,
    Event,
    NoOption,
    Option,
    OptionSelection,
    SubGoal,
    SubGoalResult,
)
from apxform.interpreter.environment import Percept
from apxform.interpreter.logging_env import LoggingEnvironment
from apxform.interpreter.mas import Mas, Message
from apxform.interpreter.terms import Struct
from apxform.interpreter.trace import Trace
from apxform.syntax.ast import Literal, Number
from apxform.syntax.parser import parse_program


def run(src: str, **kwargs: object) -> tuple[list[str], Mas]:
    lines: list[str] = []
    mas = Mas(output=lambda a, t: lines.append(t), **kwargs)  # type: ignore[arg-type]
    mas.add_agent("ag", parse_program(src))
    mas.run(max_cycles=100_000)
    return lines, mas


def test_failure_goes_to_nearest_handler_and_caller_continues() -> None:
    lines, _ = run("""
        !m.
        +!m <- !a; .print(after).
        +!a <- !b.
        +!b <- .fail.
        -!a[error(E)] <- .print(handled(E)).
    """)
    assert lines == ["handled(ia_failed)", "after"]


def test_failure_without_handler_drops_only_that_intention() -> None:
    lines, _ = run("""
        !x. !y.
        +!x <- .fail; .print(never).
        +!y <- .print(y1); .print(y2).
    """)
    assert lines == ["y1", "y2"]


def test_trigger_annotations_must_be_a_subset_of_the_event() -> None:
    lines, _ = run("""
        !m.
        +!m <- !g[a]; !g[a, b].
        +!g[a, b] <- .print(ab).
        +!g[a] <- .print(a).
    """)
    assert lines == ["a", "ab"]


def test_test_goal_queries_beliefs_before_plans() -> None:
    lines, _ = run("""
        v(1).
        !m.
        +!m <- ?v(X); .print(X); ?v(2); .print(done).
        +?v(2) <- .print(plan).
    """)
    assert lines == ["1", "plan", "done"]


def test_round_robin_one_formula_per_intention() -> None:
    lines, _ = run("""
        !a. !b.
        +!a <- .print(a1); .print(a2); .print(a3).
        +!b <- .print(b1); .print(b2).
    """)
    assert lines == ["a1", "a2", "b1", "a3", "b2"]


def test_same_focus_belief_plan_runs_before_next_formula() -> None:
    lines, _ = run("""
        !m. !other.
        +!m <- +b; .print(m2).
        +b <- .print(b1); .print(b2).
        +!other <- .print(o1); .print(o2); .print(o3); .print(o4).
    """)
    assert lines.index("b2") < lines.index("m2")


def test_tail_recursion_keeps_the_intention_shallow() -> None:
    lines, _ = run("""
        !c(0).
        +!c(N) : N < 20000 <- !c(N + 1).
        +!c(N) <- .print(N).
    """)
    assert lines == ["20000"]


def test_results_flow_back_through_tail_calls() -> None:
    lines, _ = run("""
        !m.
        +!m <- !rev([a, b, c], [], R); .print(R).
        +!rev([], A, A).
        +!rev([H|T], A, R) <- !rev(T, [H|A], R).
    """)
    assert lines == ["[c,b,a]"]


def test_deep_rule_recursion_uses_no_python_stack() -> None:
    lines, _ = run("""
        d(0).
        d(N) :- N > 0 & d(N - 1).
        !m.
        +!m : d(5000) <- .print(ok).
    """)
    assert lines == ["ok"]


def test_wait_advances_the_virtual_clock_only() -> None:
    lines, mas = run("""
        !m.
        +!m <- T0 = system.time; .wait(250); T1 = system.time; .print(T1 - T0).
    """)
    assert lines == ["250"]
    assert mas.clock.now() == EPOCH_MS + 250


def test_environment_actions_are_sent_as_ast_and_succeed() -> None:
    env = LoggingEnvironment()
    lines, _ = run("""
        !m.
        +!m <- move(1, "x", [a]); .print(moved).
    """, env=env)
    assert [a[1:] for a in env.actions] == [("ag", 'move(1, "x", [a])')]
    assert lines == ["moved"]


def test_percepts_carry_source_percept_and_create_events() -> None:
    env = LoggingEnvironment()
    env.add_percept("ag", Percept(Literal("pos", (Number(3),))), at=EPOCH_MS + 100)
    lines, _ = run("""
        !m.
        +!m <- .wait(500).
        +pos(X)[source(S)] <- .print(X, " ", S).
    """, env=env)
    assert lines == ["3 percept"]


def test_transport_can_lose_messages() -> None:
    lines: list[str] = []

    def only_to_b(message: Message, mas: Mas) -> bool:
        return message.receiver == "b"

    mas = Mas(output=lambda a, t: lines.append(f"{a}:{t}"), transport=only_to_b)
    mas.add_agent("s", parse_program("!m. +!m <- .send(b, tell, hi); .send(c, tell, hi)."))
    mas.add_agent("b", parse_program("+hi[source(S)] <- .print(S)."))
    mas.add_agent("c", parse_program("+hi[source(S)] <- .print(S)."))
    mas.run(max_cycles=1000)
    assert lines == ["b:s"]


def test_trace_records_plans_prints_failures_and_actions() -> None:
    trace = Trace()
    env = LoggingEnvironment()
    run("""
        !m.
        @lab +!m <- act(1); .print(p); !g.
        -!g <- .print(recovered).
    """, trace=trace, env=env)
    kinds = [r.kind for r in trace.records]
    assert kinds == ["plan", "action", "print", "failure", "plan", "print"]
    assert trace.records[0].label == "lab" and trace.records[0].plan_index == 0
    assert trace.records[4].plan_index == 1


class RevealFirst(OptionSelection):
    """A test strategy: before choosing, reveal ``b`` as a sub-goal, then select normally."""

    def __init__(self) -> None:
        self.results: list[SubGoalResult] = []

    def select(self, agent: Agent, event: Event) -> object:
        if event.type == "achieve" and type(event.literal) is Struct and event.literal.functor == "g":
            return self._deliberate(agent, event)
        return super().select(agent, event)

    def _deliberate(self, agent: Agent, event: Event) -> Generator[SubGoal, SubGoalResult, Option | NoOption]:
        result = yield SubGoal(Struct("b", annots=(Struct("ap"),)))
        self.results.append(result)
        return super().select(agent, event)


def test_deliberation_can_post_a_sub_goal_and_resume() -> None:
    strategy = RevealFirst()
    lines: list[str] = []
    trace = Trace()
    mas = Mas(output=lambda a, t: lines.append(t), selection_factory=lambda: strategy, trace=trace)
    mas.add_agent("ag", parse_program("""
        !g.
        +?b[ap] <- .print(revealing); +b.
        +!g : b <- .print(with_b).
        +!g <- .print(without_b).
    """))
    mas.run(max_cycles=1000)
    assert lines == ["revealing", "with_b"]
    assert [r.ok for r in strategy.results] == [True]
    assert [r.text for r in trace.of_kind("reveal")] == ["b"]


def test_failing_sub_goal_resumes_the_deliberation_with_failure() -> None:
    strategy = RevealFirst()
    lines: list[str] = []
    mas = Mas(output=lambda a, t: lines.append(t), selection_factory=lambda: strategy)
    mas.add_agent("ag", parse_program("""
        !g.
        +?b[ap] <- .fail.
        +!g <- .print(chosen).
    """))
    mas.run(max_cycles=1000)
    assert [r.ok for r in strategy.results] == [False]
    assert lines == ["chosen"]


def test_virtual_clock_starts_at_the_documented_epoch() -> None:
    assert VirtualClock().now() == 1622548800000.0


def test_wait_with_timeout_fails_and_with_elapsed_does_not() -> None:
    lines, _ = run("""
        !m.
        +!m <- !w1; .wait({+never}, 300, E); .print(elapsed(E)); .wait(b); .print(b_seen).
        +!w1 <- .wait({+never}, 100).
        -!w1[error(E)] <- .print(E); !!later.
        +!later <- .wait(1000); +b.
    """)
    assert lines == ["wait_timeout", "elapsed(300)", "b_seen"]


def test_update_percepts_replace_other_arguments_and_refresh_stamps() -> None:
    env = LoggingEnvironment()
    env.add_percept("ag", Percept(Literal("pos", (Number(1),), (Literal("lu", (Number(1),)),))), at=EPOCH_MS + 10)
    env.add_percept("ag", Percept(Literal("pos", (Number(1),), (Literal("lu", (Number(2),)),))), at=EPOCH_MS + 20)
    env.add_percept("ag", Percept(Literal("pos", (Number(2),))), at=EPOCH_MS + 30)
    lines, _ = run("""
        !m.
        +!m <- .wait(15); ?pos(1)[lu(A)]; .print(A);
               .wait(10); .findall(S, pos(1)[lu(S)], L); .print(L);
               .wait(10); .findall(X, pos(X), P); .print(P).
        +pos(X) <- .print(added(X)).
        -pos(X) <- .print(removed(X)).
    """, env=env)
    assert lines == ["added(1)", "1", "[2]", "removed(1)", "added(2)", "[2]"]


def test_run_until_pauses_and_resumes() -> None:
    lines: list[str] = []
    mas = Mas(output=lambda a, t: lines.append(t))
    mas.add_agent("ag", parse_program("!m. +!m <- .wait(100); .print(a); .wait(100); .print(b)."))
    assert mas.run(until=EPOCH_MS + 150) == "time"
    assert lines == ["a"]
    assert mas.run() == "quiescent"
    assert lines == ["a", "b"]


def test_errors_in_contexts_and_bodies_fail_instead_of_crashing() -> None:
    lines, _ = run("""
        !m.
        +!m <- !g; !h.
        +!g : .nth(5, [a], _) <- .print(never).
        +!g <- .print(second_plan).
        +!h <- .length(5, N); .print(never).
        -!h[error(E)] <- .print(E).
    """)
    assert lines == ["second_plan", "internal_action"]


class RevealThenNothing(OptionSelection):
    """Deliberates about every belief event with a reveal, then finds no plan."""

    def select(self, agent: Agent, event: Event) -> object:
        if event.type == "belief":
            return self._deliberate()
        return super().select(agent, event)

    def _deliberate(self) -> Generator[SubGoal, SubGoalResult, NoOption]:
        yield SubGoal(Struct("b", annots=(Struct("ap"),)))
        return NoOption("no_applicable")


def test_external_event_deliberation_without_option_leaves_nothing_behind() -> None:
    lines: list[str] = []
    mas = Mas(output=lambda a, t: lines.append(t), selection_factory=RevealThenNothing)
    ag = mas.add_agent("ag", parse_program("""
        c.
        +?b[ap] <- .print(revealing).
        +c <- .print(never).
    """))
    assert mas.run(max_cycles=1000) == "quiescent"
    assert lines == ["revealing"]
    assert not ag.intentions and not ag.events


class LateEnvironment(LoggingEnvironment):
    """Answers an action two steps later, when the agents have nothing else to do."""

    def __init__(self) -> None:
        super().__init__()
        self.pending: list[list[object]] = []

    def act(self, agent: str, action: Literal, done: object) -> None:
        self.actions.append((self._now(), agent, repr(action)))
        self.pending.append([2, done])

    def step(self, now: float) -> None:
        for entry in list(self.pending):
            entry[0] -= 1  # type: ignore[operator]
            if entry[0] == 0:
                self.pending.remove(entry)
                entry[1](True, None)  # type: ignore[operator]


def test_an_action_answered_in_env_step_is_not_lost() -> None:
    lines, _ = run("""
        !m.
        +!m <- go; .print(after).
    """, env=LateEnvironment())
    assert lines == ["after"]


class _Alarm:
    """A world that raises ``alarm`` in its own ``step`` once the clock reaches ``at``."""

    def __init__(self, at: float) -> None:
        self.at = at
        self.pending: list[Percept] = []
        self.raised = False

    def start(self, agents: object, clock: object) -> None: ...

    def act(self, agent: str, action: object, done: object) -> None: ...

    def perceive(self, agent: str) -> list[Percept]:
        out, self.pending = self.pending, []
        return out

    def step(self, now: float) -> None:
        if not self.raised and now >= self.at:
            self.raised = True
            self.pending.append(Percept(Literal("alarm")))

    def next_wakeup(self) -> float | None:
        return None if self.raised else self.at

    def stop(self) -> None: ...


def test_what_the_world_does_at_a_clock_jump_is_sensed_at_that_instant() -> None:
    lines, _ = run("""
        !m.
        +!m <- .wait(5000); .print(timer).
        +alarm <- .print(system.time - 1622548800000).
    """, env=_Alarm(EPOCH_MS + 1000))
    assert lines == ["1000", "timer"]
