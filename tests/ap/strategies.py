"""Random agent programs, second agents and environment scripts for the equivalence properties.

A generated case is a small search-and-rescue-like world:

* AP beliefs: ``v/1`` (a victim, perceived by the action ``sense(v)``, which
  may move or vanish), ``w/0`` and ``u/1`` (stamped by their own AP plans, with
  ``system.time`` or ``.time`` stamps, or left unperceived), ``z/0`` (AP plans
  that fail, or add an unstamped belief) and ``y/0`` (a passive percept that has
  no AP plan, so it acts as a regular belief);
* regular beliefs ``r/1``, the rule ``near/1``, the passive percept ``alarm``;
* goals ``g0..g3`` with 1–4 relevant plans whose contexts mix AP literals
  (timed and untimed, shared between plans, under ``not``, inside ``|`` and
  inside ``.count``, with trigger variables and constants) and regular ones;
  bodies with actions, ``.wait``, nested goals (also inside ``if``/``for``),
  ``!!`` goals, belief updates and failures; ``-!g`` plans;
* activities: an initial goal, goals posted at later times by ``step`` plans
  (``!`` or ``!!``) and goals sent by agent ``b`` with ``.send(a, achieve, g)``.

Concurrency is separated in virtual time (docs/equivalence.md, "Comparing
traces"): every independent activity has its own time slot of
:data:`SLOT` ms, and every ``!!g`` inside a plan is followed by a wait longer
than anything ``g`` can do. So at each virtual instant at most one intention
of an agent has observable work, and the two runs must agree event by event.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from hypothesis import strategies as st

SLOT = 1_000_000
"""Virtual milliseconds between two independent activities."""

LIFETIMES = ("ap", "ap(0)", "ap(100)", "ap(500)", "ap(2000)")
PLAN_LIFETIMES = ("ap", "ap(300)", "ap(1500)")

#: AP plans each AP predicate may have: (text, virtual ms it may take)
AP_PLANS: dict[str, tuple[tuple[str, int], ...]] = {
    "v": (
        ("+?v(X)[ap] <- sense(v).", 0),
        ("+?v(X)[ap] <- sense(v); .wait(40).", 40),
        ("+?v(1)[ap] <- .print(\"look at 1\"); sense(v).", 0),
        ("+?v(X)[ap] : alarm <- sense(v); .print(\"looked with alarm\").", 0),
    ),
    "w": (
        ("+?w[ap] <- T = system.time; +w[lu(T)]; .print(\"w seen\").", 0),
        ("+?w[ap] <- .wait(30); .time(H, M, S, MS); +w[lu(H, M, S, MS)].", 30),
        ("+?w[ap] <- .wait(20); .print(\"w not seen\").", 20),
        ("+?w[ap] : not alarm <- .time(H, M, S); +w[lu(H, M, S)].", 0),
    ),
    "u": (
        ("+?u(X)[ap] : r(X) <- T = system.time; +u(X)[lu(T)].", 0),
        ("+?u(X)[ap] <- .print(\"u unknown\").", 0),
        ("+?u(2)[ap] <- .wait(10); T = system.time; +u(2)[lu(T)].", 10),
    ),
    "z": (
        ("+?z[ap] <- .print(\"z fails\"); .fail.", 0),
        ("+?z[ap] <- fail_act.", 0),
        ("+?z[ap] <- .wait(15); .print(\"z seen\"); +z.", 15),
    ),
}

ALARM_PLANS = (
    '+alarm <- .print("alarm on").',
    '-alarm <- .print("alarm off").',
    # belief-triggered plans with AP contexts: an alarm makes the agent look for a victim
    '+alarm : v(X)[ap(1000)] <- .print("alarm, victim at ", X).',
    '+alarm : not w[ap] <- .print("alarm, no w").',
)


@dataclass(frozen=True, slots=True)
class Change:
    """One environment change: at ``time`` ms after the start, ``op`` on ``literal``.

    ``op``: ``world+``/``world-`` change what ``sense(P)`` finds; ``push`` makes
    the agent perceive the world's ``P`` facts now (``stamped``: with ``lu(now)``);
    ``percept+``/``percept-`` add or remove a passive percept.
    """

    time: int
    op: str
    literal: str
    stamped: bool = False


@dataclass(frozen=True, slots=True)
class Case:
    """A generated world: agent ``a``'s source, agent ``b``'s (or None), the script."""

    agent: str
    sender: str | None
    world: tuple[str, ...]
    script: tuple[Change, ...]
    annotation: str = "beliefs"

    def describe(self) -> str:
        """Everything needed to replay the case by hand."""
        parts = ["--- agent a", self.agent]
        if self.sender is not None:
            parts += ["--- agent b", self.sender]
        parts.append(f"--- world {list(self.world)}")
        parts += [f"--- {c.time} {c.op} {c.literal}{' stamped' if c.stamped else ''}" for c in self.script]
        return "\n".join(parts)


# ---------------------------------------------------------------- building blocks


@dataclass(slots=True)
class _Goal:
    name: str
    arity: int
    duration: int = 0
    plans: list[str] = field(default_factory=list)


class _Names:
    """Fresh variable names per plan."""

    def __init__(self) -> None:
        self.count = 0

    def new(self, stem: str = "V") -> str:
        self.count += 1
        return f"{stem}{self.count}"


@st.composite
def _ap_literal(draw, trigger_var: str | None, names: _Names, annotation: str) -> tuple[str, list[str]]:
    """An AP literal's text and the variables it binds when positive."""
    predicate = draw(st.sampled_from(("v", "v", "w", "u", "z", "y")))
    mark = "" if annotation == "plans" else f"[{draw(st.sampled_from(LIFETIMES))}]"
    if predicate in ("v", "u"):
        choices = ["1", "2", "fresh"] + ([trigger_var] * 2 if trigger_var else [])
        arg = draw(st.sampled_from(choices))
        bound: list[str] = []
        if arg == "fresh":
            arg = names.new()
            bound = [arg]
        return f"{predicate}({arg}){mark}", bound
    return f"{predicate}{mark}", []


@st.composite
def _conjunct(draw, trigger_var: str | None, names: _Names, annotation: str, shared: list[str]) -> tuple[str, list[str], int]:
    """A context conjunct: (text, variables it binds, AP literals in it)."""
    kind = draw(
        st.sampled_from(
            ("ap", "ap", "ap", "shared", "not", "or", "count", "regular", "regular", "alarm")
        )
    )
    if kind == "shared" and shared:
        return draw(st.sampled_from(shared)), [], 1
    if kind in ("ap", "shared"):
        text, bound = draw(_ap_literal(trigger_var, names, annotation))
        if annotation == "beliefs" and not bound:
            shared.append(text)
        return text, bound, 1
    if kind == "not":
        text, _ = draw(_ap_literal(trigger_var, names, annotation))
        if "(V" in text:  # a fresh variable under not stays unbound: name it apart
            text = text.split("(")[0] + "(_)" + text[text.index(")") + 1 :]
        return f"not {text}", [], 1
    if kind == "or":
        text, _ = draw(_ap_literal(trigger_var, names, annotation))
        if "(V" in text:
            text = text.split("(")[0] + "(_)" + text[text.index(")") + 1 :]
        return f"({text} | r(2))", [], 1
    if kind == "count":
        n = names.new("N")
        mark = "" if annotation == "plans" else f"[{draw(st.sampled_from(LIFETIMES))}]"
        return f".count(v(_){mark}, {n}) & {n} > 0", [], 1
    if kind == "alarm":
        return draw(st.sampled_from(("alarm", "not alarm"))), [], 0
    arg = draw(st.sampled_from(["1", "2", "3", "fresh"] + ([trigger_var] if trigger_var else [])))
    bound = []
    if arg == "fresh":
        arg = names.new("R")
        bound = [arg]
    return f"{draw(st.sampled_from(('r', 'near')))}({arg})", bound, 0


@st.composite
def _body(draw, goal_index: int, plan_index: int, goals: list[_Goal], bound: list[str], names: _Names) -> tuple[str, int]:
    """A plan body and the virtual ms it may take (an upper bound)."""
    name = goals[goal_index].name
    shown = ", ".join(f'" {v}=", {v}' for v in bound[:2])
    formulas = [f'.print("{name}.{plan_index}"{", " + shown if shown else ""})']
    duration = 0
    later = goals[goal_index + 1 :]
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(
            st.sampled_from(
                ("act", "act", "wait", "sub", "sub", "spawn", "belief", "fail", "if", "for")
            )
        )
        if kind in ("sub", "spawn", "if", "for") and not later:
            kind = "act"
        if kind == "act":
            arg = draw(st.sampled_from(["1", "2"] + bound[:1]))
            formulas.append(f"act({arg})")
        elif kind == "wait":
            ms = draw(st.sampled_from((10, 50, 100)))
            formulas.append(f".wait({ms})")
            duration += ms
        elif kind == "belief":
            formulas.append(draw(st.sampled_from(("+r(3)", "-r(1)", "-+r(2)"))))
        elif kind == "fail":
            formulas.append(draw(st.sampled_from(("fail_act", ".fail"))))
        else:
            target = draw(st.sampled_from(later))
            call = _call(draw, target, bound)
            if kind == "sub":
                formulas.append(f"!{call}")
                duration += target.duration
            elif kind == "spawn":
                gap = target.duration + 1000
                formulas.append(f"!!{call}; .wait({gap})")
                duration += gap
            elif kind == "if":
                formulas.append(f'if (alarm) {{ .print("{name} alarm") }} else {{ !{call} }}')
                duration += target.duration
            else:
                k = names.new("K")
                body = f"!{target.name}({k})" if target.arity else f"!{target.name}"
                formulas.append(f"for (.member({k}, [1, 2])) {{ {body} }}")
                duration += 2 * target.duration
    return "; ".join(formulas), duration


def _call(draw, target: _Goal, bound: list[str]) -> str:
    if not target.arity:
        return target.name
    return f"{target.name}({draw(st.sampled_from(['1', '2'] + bound[:1]))})"


@st.composite
def _plan(draw, goal_index: int, plan_index: int, goals: list[_Goal], annotation: str, shared: list[str], ap_allowed: bool) -> tuple[str, int, int]:
    """(plan text, duration bound, AP literals in its context)."""
    goal = goals[goal_index]
    names = _Names()
    trigger_var: str | None = None
    if goal.arity:
        arg = draw(st.sampled_from(("X", "X", "Y", "1", "2", "_")))
        if arg in ("X", "Y"):
            trigger_var = arg
        trigger = f"+!{goal.name}({arg})"
    else:
        trigger = f"+!{goal.name}"
    if draw(st.integers(0, 9)) == 0:
        trigger += draw(st.sampled_from(("[source(b)]", "[source(self)]")))
    conjuncts: list[str] = []
    bound = [trigger_var] if trigger_var else []
    ap_count = 0
    for _ in range(draw(st.integers(0, 3))):
        text, binds, aps = draw(_conjunct(trigger_var, names, annotation, shared))
        if aps and not ap_allowed:
            continue
        conjuncts.append(text)
        bound += [b for b in binds if b not in bound]
        ap_count += aps
    label = ""
    if annotation == "plans" and ap_allowed and conjuncts and draw(st.booleans()):
        label = f"@{goal.name}_{plan_index}[{draw(st.sampled_from(PLAN_LIFETIMES))}] "
        ap_count = len(conjuncts) + sum(c.count(" & ") for c in conjuncts)
    elif annotation == "plans":
        ap_count = 0
    elif draw(st.integers(0, 4)) == 0:
        label = f"@{goal.name}_{plan_index} "
    body, duration = draw(_body(goal_index, plan_index, goals, bound, names))
    context = f" : {' & '.join(conjuncts)}" if conjuncts else ""
    return f"{label}{trigger}{context} <- {body}.", duration, ap_count


@st.composite
def cases(draw, annotation: str = "beliefs", ap: bool = True) -> Case:
    """A random world for agent ``a`` (with AP literals unless ``ap`` is false)."""
    goals = [_Goal(f"g{i}", draw(st.integers(0, 1))) for i in range(draw(st.integers(1, 4)))]
    ap_plans: list[str] = []
    ap_duration = 0
    for pool in AP_PLANS.values():
        chosen = draw(st.lists(st.sampled_from(pool), max_size=2, unique=True))
        for text, ms in chosen:
            ap_plans.append(text)
            ap_duration = max(ap_duration, ms)
    shared: list[str] = []
    # later goals first: a goal's duration bound needs the bounds of the goals it posts
    for index in reversed(range(len(goals))):
        goal = goals[index]
        literals = 0
        longest = 0
        for plan_index in range(1, draw(st.integers(1, 4)) + 1):
            text, duration, aps = draw(_plan(index, plan_index, goals, annotation, shared, ap))
            goal.plans.append(text)
            literals += aps
            longest = max(longest, duration)
        failure = ""
        if draw(st.integers(0, 2)) == 0:
            head = f"-!{goal.name}(X)" if goal.arity else f"-!{goal.name}"
            shown = ', " ", X' if goal.arity else ""
            failure = f'{head} <- .print("{goal.name} failed"{shown}).'
            goal.plans.append(failure)
        # a deliberation reveals each literal at most once per plan; a failure adds one more
        goal.duration = 2 * (literals * ap_duration + longest) + 10
    lines = ["r(1).", "r(2).", "near(X) :- r(X) & X < 3.", ""]
    steps = draw(st.lists(st.sampled_from(("!", "!!", "send")), min_size=1, max_size=4))
    sender_steps: list[str] = []
    sender_starts: list[str] = []
    initial = ""
    if draw(st.integers(0, 3)) > 0:
        initial = f"!{_call(draw, goals[0], [])}."
    for slot, kind in enumerate(steps, start=1):
        target = draw(st.sampled_from([goals[0], *goals]))
        call = _call(draw, target, [])
        if kind == "send":
            sender_steps.append(f"+!s{slot} <- .wait({slot * SLOT}); .send(a, achieve, {call}).")
            sender_starts.append(f"!s{slot}.")
            continue
        lines.insert(0, f"!step{slot}.")
        goals_line = f"+!step{slot} <- .wait({slot * SLOT}); {kind}{call}."
        lines.append(goals_line)
    if initial:
        lines.insert(len([x for x in lines if x.startswith("!step")]), initial)
    alarm_plans = draw(st.lists(st.sampled_from(ALARM_PLANS), max_size=3, unique=True))
    if annotation == "plans" or not ap:
        alarm_plans = [p for p in alarm_plans if "[ap" not in p]
    lines += alarm_plans
    for goal in goals:
        lines += goal.plans
    lines += ap_plans
    sender = None
    if sender_steps:
        sender = "\n".join(sender_starts + sender_steps) + "\n"
    world = tuple(draw(st.lists(st.sampled_from(("v(1)", "v(2)")), max_size=2, unique=True)))
    script = draw(_script(len(steps)))
    return Case("\n".join(lines) + "\n", sender, world, script, annotation)


@st.composite
def _script(draw, slots: int) -> tuple[Change, ...]:
    """Victims that appear, move and vanish during activities; alarms between them."""
    changes: list[Change] = []
    for slot in range(slots + 1):
        base = slot * SLOT
        for _ in range(draw(st.integers(0, 3))):
            # never a multiple of 5: every wait is one, so no change coincides with an activity step
            offset = draw(st.sampled_from((3, 8, 53, 123, 403, 1503, 3003)))
            kind = draw(st.sampled_from(("appear", "vanish", "move", "push", "y+", "y-")))
            t = base + offset
            if kind == "appear":
                changes.append(Change(t, "world+", draw(st.sampled_from(("v(1)", "v(2)")))))
            elif kind == "vanish":
                changes.append(Change(t, "world-", draw(st.sampled_from(("v(1)", "v(2)")))))
            elif kind == "move":
                changes += [Change(t, "world-", "v(1)"), Change(t, "world+", "v(2)")]
            elif kind == "push":
                changes.append(Change(t, "push", "v", draw(st.booleans())))
            else:
                changes.append(Change(t, "percept" + kind[1], "y"))
        if draw(st.booleans()):
            op = draw(st.sampled_from(("percept+", "percept-")))
            changes.append(Change(base + SLOT // 2 + 3, op, "alarm"))
    changes.sort(key=lambda c: c.time)
    return tuple(changes)
