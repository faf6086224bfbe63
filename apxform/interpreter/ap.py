"""The direct active-perception semantics: option selection that reveals (AP-SEMANTICS.md §2).

This module changes exactly one step of the reasoning cycle, *relevant plans →
applicable plan* (:class:`~apxform.interpreter.cycle.OptionSelection`), as the
thesis's modified cycle puts ``optionsAP``/``filterAP``/``execute(API)``
between ``options`` and ``filter``. Everything else is the plain cycle.

A deliberation about event ``e`` with relevant plans ``R = p1..pn`` (source
order, ``θi`` the unifier of ``pi``'s trigger with ``e``):

- if no ``pi`` has an AP literal, Jason's ordinary selection runs unchanged;
- otherwise the selection is a generator: each *reveal* yields a
  :class:`~apxform.interpreter.cycle.SubGoal` ``+?b[ap]`` that the cycle runs on
  top of the deliberating intention; the deliberation resumes when it ends.

Choices where the contract is silent (docs/equivalence.md lists them):

- an AP literal no ``+?b[ap]`` plan is relevant to (its predicate has none, or
  none matches this instance) acts as a regular belief: no freshness check, no
  removal, no reveal;
- an AP plan that is relevant but not applicable fails the reveal (Jason's
  ``?b`` fails the same way), and so the deliberating goal;
- with ``context = one-by-one`` the early test runs after every AP literal's
  turn, also when it needed no reveal (an updated literal tells as much as a
  revealed one);
- a deliberation aborted by a failed reveal ends with the reason
  :data:`AP_FAILED`, so a trace can tell the abort from the failure that caused it.
"""

from __future__ import annotations

import math
from collections.abc import Generator
from dataclasses import dataclass

from apxform.directives.options import Options
from apxform.interpreter.cycle import (
    Agent,
    Event,
    NoOption,
    Option,
    OptionSelection,
    Selection,
    SubGoal,
    SubGoalResult,
)
from apxform.interpreter.plans import Plan
from apxform.interpreter.solve import first_solution
from apxform.interpreter.stdlib import stamp_ms
from apxform.interpreter.terms import (
    AnnotVar,
    Call,
    Cons,
    Expr,
    FreshVar,
    Struct,
    Term,
    Var,
    add_annot,
    format_term,
)
from apxform.interpreter.unify import apply, unify

AP_FAILED = "ap_failed"
"""The ``NoOption`` reason of a deliberation whose reveal failed."""

_AP = Struct("ap")
_NOT_BELIEFS = frozenset({"true", "false"})


@dataclass(frozen=True, slots=True)
class APLiteral:
    """An AP literal of a plan context, in runtime terms of the plan's template variables.

    ``literal`` is queried without its ``ap`` annotation; ``test`` is the
    one-by-one early test (``b`` or ``not b``) when the literal is a top-level
    conjunct, else ``None``; ``position`` is its order of appearance.
    """

    literal: Struct
    lifetime: float
    test: Term | None
    position: int

    @property
    def rank(self) -> float:
        """Sort key of lifetime order: greater first, no lifetime (0) counts as infinite."""
        return -math.inf if self.lifetime == 0 else -self.lifetime


@dataclass(frozen=True, slots=True)
class PlanAP:
    """What the direct mode needs of one plan: its AP literals and its context without ``ap``."""

    literals: tuple[APLiteral, ...]
    context: Term | None


class DirectSelection(OptionSelection):
    """Option selection performing active perception under one option combination."""

    def __init__(self, options: Options) -> None:
        self.options = options.validate()
        self._plans: dict[int, tuple[Plan, PlanAP | None]] = {}

    # ------------------------------------------------------------ the step

    def select(self, agent: Agent, event: Event) -> Selection:
        """Deliberate about ``event``: plain Jason unless a relevant plan has AP literals."""
        plans = agent.pl.candidates(event.op, event.type, event.literal)
        relevant: list[tuple[Plan, dict, PlanAP | None]] = []
        marked = False
        for plan in plans:
            theta: dict = {}
            if not unify(plan.pattern, event.literal, theta, []):
                continue
            info = self.plan_ap(agent, plan)
            marked = marked or info is not None
            relevant.append((plan, theta, info))
        if not marked:
            return self.first_applicable(agent, event, plans)
        return self._deliberate(agent, event, relevant)

    def plan_ap(self, agent: Agent, plan: Plan) -> PlanAP | None:
        """The AP literals and stripped context of ``plan``; None when it has no AP mark."""
        cached = self._plans.get(id(plan))
        if cached is not None and cached[0] is plan:
            return cached[1]
        info = find_plan_ap(agent, plan, self.options.annotation)
        self._plans[id(plan)] = (plan, info)
        return info

    # ------------------------------------------------------------ the five options

    def _deliberate(
        self, agent: Agent, event: Event, relevant: list[tuple[Plan, dict, PlanAP | None]]
    ) -> Generator[SubGoal, SubGoalResult, Option | NoOption]:
        options = self.options
        revealed: set[str] = set()  # relevant-plans: keys revealed in this deliberation
        if options.mode == "grouped":
            turns = [
                (theta, literal)
                for _, theta, info in relevant
                if info is not None
                for literal in self._revealable(agent, info)
            ]
            if options.order == "lifetime":
                turns.sort(key=lambda turn: turn[1].rank)
            for theta, literal in turns:
                failed = yield from self._turn(agent, event, literal, theta, revealed)
                if failed is not None:
                    return failed
            for plan, theta, info in relevant:
                option = self._applicable(agent, event, plan, theta, info)
                if option is not None:
                    return option
            return NoOption("no_applicable")
        for plan, theta, info in relevant:
            if info is not None:
                seen = revealed if options.expiry == "relevant-plans" else set()
                literals = self._revealable(agent, info)
                if options.order == "lifetime":
                    literals.sort(key=lambda literal: literal.rank)
                possible = True
                for literal in literals:
                    failed = yield from self._turn(agent, event, literal, theta, seen)
                    if failed is not None:
                        return failed
                    if options.context == "one-by-one" and not self._early_test(
                        agent, event, literal, theta
                    ):
                        possible = False
                        break
                if not possible:
                    continue
            option = self._applicable(agent, event, plan, theta, info)
            if option is not None:
                return option
        return NoOption("no_applicable")

    def _revealable(self, agent: Agent, info: PlanAP) -> list[APLiteral]:
        """The AP literals whose predicate has an AP plan (the others are regular beliefs)."""
        return [
            literal
            for literal in info.literals
            if agent.pl.has_candidates("+", "test", literal.literal)
        ]

    def _turn(
        self, agent: Agent, event: Event, literal: APLiteral, theta: dict, seen: set[str]
    ) -> Generator[SubGoal, SubGoalResult, NoOption | None]:
        """One AP literal's turn: reveal it if missing. A NoOption when the reveal failed."""
        target = apply(literal.literal, theta)
        request = agent.export(target, dict(theta))
        request = request.with_annots(add_annot(request.annots, _AP), request.atail)
        ap_plans = relevant_ap_plans(agent, request)
        if not ap_plans:
            return None  # no AP plan is relevant: a regular belief, revealing is a no-op
        if self.options.expiry == "time":
            if check_freshness(agent, target, literal.lifetime):
                return None
        else:
            key = literal_key(target)
            if key in seen:
                return None
            seen.add(key)
        if not any(OptionSelection.applicable(agent, p, dict(t), event.intention) for p, t in ap_plans):
            agent.record("failure", f"{format_term(request)} error(no_applicable)")
            return NoOption(AP_FAILED)
        result = yield SubGoal(request)
        if result.ok:
            return None
        return NoOption(AP_FAILED, result.annots)

    def _early_test(self, agent: Agent, event: Event, literal: APLiteral, theta: dict) -> bool:
        """One-by-one: the conjunct holding ``literal`` still has a solution under ``θi``."""
        if literal.test is None:
            return True
        return first_solution(agent, literal.test, dict(theta), [], event.intention)

    def _applicable(
        self, agent: Agent, event: Event, plan: Plan, theta: dict, info: PlanAP | None
    ) -> Option | None:
        """The plan with the first solution of its context (without ``ap``), or None."""
        context = plan.context if info is None else info.context
        if context is None:
            return Option(plan, theta)
        if info is None and plan.context_fn is not None:
            return Option(plan, theta) if plan.context_fn(theta) else None
        if first_solution(agent, context, theta, [], event.intention):
            return Option(plan, theta)
        return None


def direct_selection(options: Options) -> DirectSelection:
    """The option-selection strategy of ``apxform run --direct``."""
    return DirectSelection(options)


# ---------------------------------------------------------------- finding AP literals


def find_plan_ap(agent: Agent, plan: Plan, annotation: str) -> PlanAP | None:
    """The AP literals of ``plan``'s context (§1), or None when it has no AP mark at all."""
    context = plan.context
    if context is None:
        return None
    tests = _testable(context)
    found: list[tuple[Struct, float]] = []
    if annotation == "plans":
        lifetime = _label_lifetime(plan)
        if lifetime is None:
            return None
        rules = {entry.key for entry in agent.bb if type(entry) is not Struct}
        found = [(lit, lifetime) for lit in _formula_literals(context) if lit.key not in rules]
    else:
        for lit in _walk_structs(context):
            mark = _ap_mark(lit)
            if mark is not None:
                found.append((lit, mark))
        if not found:
            return None
    literals = tuple(
        APLiteral(strip_ap(lit), lifetime, tests.get(id(lit)), position)
        for position, (lit, lifetime) in enumerate(found)
    )
    return PlanAP(literals, strip_ap(context))


def _lifetime(annot: Struct) -> float:
    if not annot.args:
        return 0.0
    value = annot.args[0]
    return float(value) if type(value) is float else 0.0


def _ap_mark(lit: Struct) -> float | None:
    for annot in lit.annots:
        if type(annot) is Struct and annot.functor == "ap" and len(annot.args) <= 1:
            return _lifetime(annot)
    return None


def _label_lifetime(plan: Plan) -> float | None:
    if plan.label is None:
        return None
    return _ap_mark(plan.label)


def _conjuncts(term: Term) -> list[Term]:
    if type(term) is Expr and term.op == "&":
        return _conjuncts(term.left) + _conjuncts(term.right)
    return [term]


def _testable(context: Term) -> dict[int, Term]:
    """id(literal) -> its one-by-one test, for the top-level conjuncts ``b`` and ``not b``."""
    tests: dict[int, Term] = {}
    for conjunct in _conjuncts(context):
        if type(conjunct) is Struct:
            tests[id(conjunct)] = strip_ap(conjunct)
        elif type(conjunct) is Expr and conjunct.op == "not" and type(conjunct.left) is Struct:
            tests[id(conjunct.left)] = Expr("not", strip_ap(conjunct.left))
    return tests


def _formula_literals(term: Term) -> list[Struct]:
    """Belief literals at formula positions (through ``&``, ``|``, ``not``)."""
    if type(term) is Expr and term.op in ("&", "|"):
        return _formula_literals(term.left) + _formula_literals(term.right)
    if type(term) is Expr and term.op == "not":
        return _formula_literals(term.left)
    if type(term) is Struct and term.functor not in _NOT_BELIEFS:
        return [term]
    return []


def _walk_structs(term: Term) -> list[Struct]:
    """Every literal inside ``term``, arguments of calls and expressions included, in order."""
    out: list[Struct] = []
    stack = [term]
    while stack:
        t = stack.pop()
        tt = type(t)
        if tt is Struct:
            out.append(t)
            stack.extend(reversed(t.args))
        elif tt is Call:
            stack.extend(reversed(t.args))
        elif tt is Expr:
            stack.extend(x for x in (t.right, t.left) if x is not None)
        elif tt is Cons:
            stack.extend((t.tail, t.head))
    return out


def strip_ap(term: Term) -> Term:
    """``term`` with every ``ap``/``ap(T)`` annotation removed (§1: queried without it)."""
    tt = type(term)
    if tt is Struct:
        annots = tuple(
            a for a in term.annots if not (type(a) is Struct and a.functor == "ap" and len(a.args) <= 1)
        )
        args = tuple(strip_ap(a) for a in term.args)
        return Struct(term.functor, args, annots, term.neg, term.ns, term.atail)
    if tt is Call:
        return Call(term.name, tuple(strip_ap(a) for a in term.args))
    if tt is Expr:
        return Expr(term.op, strip_ap(term.left), None if term.right is None else strip_ap(term.right))
    if tt is Cons:
        return Cons(strip_ap(term.head), strip_ap(term.tail))
    return term


# ---------------------------------------------------------------- freshness (§1)


def literal_key(term: Term) -> str:
    """Equal keys = the same AP literal: equal up to variable renaming (§2)."""
    names: dict[int, str] = {}

    def number(t: Term) -> Term:
        tt = type(t)
        if tt is Var or tt is FreshVar:
            return Struct(names.setdefault(id(t), f"_V{len(names)}"))
        if tt is AnnotVar:
            return number(t.var)
        if tt is Struct:
            return Struct(
                t.functor, tuple(number(a) for a in t.args), tuple(number(a) for a in t.annots),
                t.neg, t.ns,
            )
        if tt is Cons:
            return Cons(number(t.head), number(t.tail))
        return t

    return format_term(number(term))


def _copies(agent: Agent, target: Struct) -> list[Struct]:
    """The facts of the belief base that ``target`` (a query) unifies with."""
    out = []
    for entry in agent.bb.candidates(target.key):
        if type(entry) is Struct and unify(target, entry, {}, []):
            out.append(entry)
    return out


def _fresh(fact: Struct, lifetime: float, now: float) -> bool:
    if lifetime <= 0:
        return True
    for annot in fact.annots:
        if type(annot) is Struct and annot.functor == "lu":
            stamp = stamp_ms(annot, now)
            if stamp is not None and now - stamp <= lifetime:
                return True
    return False


def check_freshness(agent: Agent, target: Struct, lifetime: float) -> bool:
    """§1 *updated*: a copy unifying with ``target`` is present and, if timed, recently stamped.

    When no copy is fresh the literal is missing and its outdated copies are
    removed, without events, before it is revealed (§1), so a reveal that
    perceives nothing leaves it missing. When a copy is fresh nothing is removed.
    """
    now = agent.now()
    copies = _copies(agent, target)
    if any(_fresh(fact, lifetime, now) for fact in copies):
        return True
    for fact in copies:
        agent.bb.remove_fact(fact)
    return False


def relevant_ap_plans(agent: Agent, request: Struct) -> list[tuple[Plan, dict]]:
    """The AP plans relevant to the event ``+?request``, with their unifiers."""
    out = []
    for plan in agent.pl.candidates("+", "test", request):
        theta: dict = {}
        if unify(plan.pattern, request, theta, []):
            out.append((plan, theta))
    return out
