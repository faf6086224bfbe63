"""The generated plans of one AP goal, for every option combination.

Vocabulary (AP-SEMANTICS.md section 5, thesis listings 3.12 and 3.14):

- ``!g[ap]`` (grouped) / ``!g[ap,l_1]`` (individual) is how a goal is posted;
- ``+!g[ap] <- reveals; !g[rp].`` reveals the AP literals of every plan, then
  lets Jason pick among the user plans, now triggered ``+!g[rp]``;
- ``+!g[ap,l_i] <- reveals of plan i; !g[rp,l_i].`` and the chaining plan
  ``+!g[rp,l_i] <- !g[ap,l_i+1].`` try the user plans one at a time;
- a reveal is ``!update(b[ap(T)])[ap]`` (time expiry: reveal if not updated),
  ``!reveal(b[ap(T)])[ap]`` (unconditional: relevant-plans in grouped mode and
  end-of-context) or ``!reveal(b[ap(T)], Key, D0, D1)[ap]`` (unconditional once
  per deliberation, the set of revealed keys threaded through the chain in an
  ``rv(D)`` annotation: relevant-plans in individual mode);
- one-by-one wraps the remaining reveals of a plan in
  ``if (not not b) { ... }`` after each reveal of a testable literal;
- a plan whose trigger is not ``+!g(X1,...,Xn)`` with distinct variables reveals
  inside ``for (g(V1,...) = g(t1,...)) { ... }``, so its reveals happen only when
  it is relevant, with the bindings of its trigger, without binding the event;
- a goal may also get a bare entry plan (``entry_plans``) so that a goal posted without ``ap``
  (``.send(A, achieve, g)``, ``!G``) still reaches the rewritten plans.

``docs/approaches.md`` shows each shape before and after.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import NamedTuple

from apxform.directives.options import Options
from apxform.directives.select import APLiteral
from apxform.directives.terms import (
    FreshNames,
    count_vars,
    map_vars,
    strip_ap,
    var_names,
    walk_term,
    with_annots,
)
from apxform.syntax.ast import (
    BinOp,
    Body,
    BodyFormula,
    BodyLiteral,
    For,
    If,
    ListTerm,
    Literal,
    Number,
    Plan,
    Term,
    Trigger,
    UnOp,
    Var,
)

AP = Literal("ap")
RP = Literal("rp")


def label_atom(index: int) -> Literal:
    """``l_1``, ``l_2``, ...: the position of a user plan among its goal's plans."""
    return Literal(f"l_{index}")


class GoalPlan(NamedTuple):
    """A user plan of an AP goal: its position in the input's plan order and its AP literals."""

    index: int
    plan: Plan
    ap: tuple[APLiteral, ...]


class GoalShape:
    """What one goal becomes: plans at the goal's first plan, plans for the common tail."""

    __slots__ = ("needs", "plans", "tail")

    def __init__(self) -> None:
        self.plans: list[tuple[Plan, int | None]] = []
        self.tail: list[Plan] = []
        self.needs: set[str] = set()


class _Reveal(NamedTuple):
    """One reveal step, already instantiated for the entry variables."""

    literal: Literal  # without ap annotation
    lifetime: int | float
    key: Term  # the literal with its free variables numbered: equal keys = same literal
    test: Term | None  # the one-by-one test (``not not b`` / ``not b``), or None
    guard: Term | None  # the relevance formula of a non-general plan, or None
    plan: int  # position of the plan among the goal's plans
    # earlier reveals that may be the same literal at run time: (key, their guard or None)
    repeats: tuple[tuple[Term, Term | None], ...] = ()
    # another occurrence of a literal the plan reveals earlier: no call, only its one-by-one test
    duplicate: bool = False


class _Instance(NamedTuple):
    """A user plan seen from the generated plans.

    ``mapping`` renames its variables (to the entry variables for a general
    trigger, apart from them otherwise), ``bound`` is what relevance binds,
    ``guard`` the relevance formula of a non-general trigger and ``trigger``
    that trigger literal renamed (both ``None`` for a general trigger).
    """

    mapping: dict[str, Term]
    bound: set[str]
    guard: Term | None
    trigger: Literal | None


def entry_annotations(options: Options) -> tuple[Literal, ...]:
    """The annotations a goal is posted with: ``[ap]`` or ``[ap, l_1]``."""
    return (AP,) if options.mode == "grouped" else (AP, label_atom(1))


def reveal_kind(options: Options) -> str:
    """``update`` (time), ``reveal`` (unconditional) or ``threaded`` (once per deliberation)."""
    if options.expiry == "time":
        return "update"
    if options.expiry == "relevant-plans" and options.mode == "individual":
        return "threaded"
    return "reveal"


class GoalBuilder:
    """Builds the :class:`GoalShape` of one goal under one option combination."""

    def __init__(
        self,
        literal: Literal,
        plans: list[GoalPlan],
        options: Options,
        forward: bool,
        runtime: str,
        internal: bool = False,
    ) -> None:
        self.functor = literal.functor
        self.negated = literal.negated
        self.namespace = literal.namespace
        self.quoted = literal.quoted
        self.arity = literal.arity
        self.plans = plans
        self.options = options
        self.forward = forward
        self.runtime = runtime
        taken: set[str] = set()
        heads: dict[int, list[str]] = {}
        self._heads = heads
        for goal_plan in plans:
            heads[goal_plan.index] = _head_vars(goal_plan.plan)
            taken.update(heads[goal_plan.index])
        self.fresh = FreshNames(taken)
        self.entry = self._entry_vars()
        self.tail = Var(self.fresh.new("Annots")) if forward else None
        self.kind = reveal_kind(options)
        # a goal apxform made for a belief event: nobody else posts it, and like the
        # belief event it stands for it must not fail when no plan is applicable
        self.internal = internal
        self._instances: dict[int, _Instance] = {}

    # ---------------------------------------------------------------- naming

    def _entry_vars(self) -> tuple[Var, ...]:
        for goal_plan in self.plans:
            args = goal_plan.plan.trigger.literal
            if isinstance(args, Literal) and _general_args(args):
                names = [a.name for a in args.args]  # type: ignore[union-attr]
                if "_" not in names:
                    return tuple(Var(n) for n in names)
        return tuple(Var(self.fresh.new(f"V{i + 1}")) for i in range(self.arity))

    def goal(self, annots: tuple[Term, ...], tail: Term | None = None, args=None) -> Literal:
        """``g(entry vars)[annots | tail]``."""
        return Literal(
            self.functor,
            self.entry if args is None else args,
            annots,
            negated=self.negated,
            namespace=self.namespace,
            annots_tail=tail,
            quoted=self.quoted,
        )

    def _trigger(self, literal: Literal) -> Trigger:
        return Trigger("+", "achieve", literal)

    def _post(self, literal: Literal) -> BodyLiteral:
        return BodyLiteral("!", literal)

    # ---------------------------------------------------------------- per plan

    def _instantiation(self, goal_plan: GoalPlan) -> _Instance:
        """How the plan's variables appear in generated plans (computed once per plan)."""
        if goal_plan.index not in self._instances:
            self._instances[goal_plan.index] = self._instantiate(goal_plan)
        return self._instances[goal_plan.index]

    def _instantiate(self, goal_plan: GoalPlan) -> _Instance:
        trigger = goal_plan.plan.trigger.literal
        assert isinstance(trigger, Literal)
        mapping: dict[str, Term] = {}
        general = _general_args(trigger)
        if general:
            # relevance binds the trigger's variables to the event's arguments
            for position, arg in enumerate(trigger.args):
                if isinstance(arg, Var) and not arg.is_anonymous:
                    mapping[arg.name] = self.entry[position]
        reserved = {v.name for v in self.entry} | ({self.tail.name} if self.tail else set())
        for name in self._heads[goal_plan.index]:
            if name not in mapping and name in reserved:
                mapping[name] = Var(self.fresh.new(name))
        # a variable mapped to a plain variable of its own name (the usual case: the
        # entry variables are taken from a general trigger) needs no renaming pass
        mapping = {
            name: term
            for name, term in mapping.items()
            if not (
                type(term) is Var
                and term.name == name
                and not term.annots
                and term.annots_tail is None
            )
        }
        renamed = strip_ap(trigger)
        if mapping:
            renamed = map_vars(renamed, lambda v: mapping.get(v.name, v))
        assert isinstance(renamed, Literal)
        guards: list[Term] = []
        if not general:
            # plan side first: its annotations must be a subset of the event's, as in relevance
            guards.append(BinOp("=", self.goal((), args=renamed.args), self.goal(())))
        for annotation in renamed.annots:
            if self.tail is None:
                raise UnsupportedAnnotation(trigger)
            guards.append(Literal(".member", (annotation, self.tail)))
        bound = set(var_names(renamed)) | {v.name for v in self.entry}
        if not guards:
            return _Instance(mapping, bound, None, None)
        return _Instance(mapping, bound, _conj(guards), renamed)

    def _reveals(self, number: int, goal_plan: GoalPlan) -> list[_Reveal]:
        instance = self._instantiation(goal_plan)
        mapping, bound, guard = instance.mapping, instance.bound, instance.guard
        literals = list(goal_plan.ap)
        if self.options.order == "lifetime":
            literals.sort(key=_lifetime_rank)
        result = []
        for found in literals:
            literal, conjunct = found.literal, found.conjunct
            # the conjunct ``b`` / ``not b`` holds the AP literal itself (select.py)
            inside = conjunct is not None and (
                conjunct is literal or (type(conjunct) is UnOp and conjunct.operand is literal)
            )
            if mapping:
                literal = map_vars(literal, lambda v: mapping.get(v.name, v))
                if conjunct is not None:
                    conjunct = map_vars(conjunct, lambda v: mapping.get(v.name, v))
            assert isinstance(literal, Literal)
            test = None
            apart = None
            if conjunct is not None:
                named = len(self.fresh.taken)
                conjunct = self._free_vars_apart(conjunct, bound)
                if inside and len(self.fresh.taken) == named:
                    # no fresh name drawn: the literal's own pass would give the same term
                    apart = conjunct.operand if type(conjunct) is UnOp else conjunct
                test = (
                    conjunct if isinstance(conjunct, UnOp) else UnOp("not", UnOp("not", conjunct))
                )
            if apart is None:
                apart = self._free_vars_apart(literal, bound)
            result.append(
                _Reveal(
                    literal=apart,  # type: ignore[arg-type]
                    lifetime=found.lifetime,
                    key=_key(literal, bound),
                    test=test,
                    guard=guard,
                    plan=number,
                )
            )
        return result

    def _free_vars_apart(self, term: Term, bound: set[str]) -> Term:
        """Free variables (not bound by the trigger): ``_`` if single, fresh names if repeated."""
        counts: dict[str, int] = {}
        count_vars(term, counts)
        renames: dict[str, Var] = {}
        for name, count in counts.items():
            if name in bound:
                continue
            renames[name] = Var("_") if count == 1 else Var(self.fresh.new(name))
        if not renames:
            return term
        return map_vars(term, lambda v: renames.get(v.name, v))

    # ---------------------------------------------------------------- reveal calls

    def _call(self, reveal: _Reveal, threaded: tuple[Term, Var] | None = None) -> BodyFormula:
        call = self._reveal_call(reveal, threaded)
        if var_names(reveal.literal):
            # the AP plan's bindings must not flow back into the deliberating goal
            self.needs.add("isolate")
        if not reveal.repeats:
            return call
        # the same literal after relevance bound the trigger: revealed once (relevant-plans,
        # end-of-context), decided at run time because keys differ only by entry variables
        entry = {v.name for v in self.entry}
        same = []
        for key, guard in reveal.repeats:
            equal = BinOp("==", reveal.key, key)
            if guard is None:
                same.append(equal)
            elif set(var_names(key)) <= entry:
                # compare first: the relevance test binds a free event variable, which
                # would make this plan's literal look like the earlier plan's
                same.append(BinOp("&", equal, guard))
            else:
                same.append(BinOp("&", guard, equal))
        condition = same[0]
        for test in same[1:]:
            condition = BinOp("|", condition, test)
        return If(((UnOp("not", condition), Body((call,))),))

    def _reveal_call(self, reveal: _Reveal, threaded: tuple[Term, Var] | None) -> BodyLiteral:
        lifetime = _number(reveal.lifetime)
        if self.runtime == "portable":
            subject: tuple[Term, ...] = (reveal.literal,)
            if self.kind == "update":
                subject = (reveal.literal, lifetime)
        else:
            subject = (with_annots(reveal.literal, Literal("ap", (lifetime,))),)
        if self.kind == "update":
            self.needs.add("update")
            return self._post(Literal("update", subject, (AP,)))
        if threaded is None:
            self.needs.add("reveal")
            return self._post(Literal("reveal", subject, (AP,)))
        self.needs.add("threaded")
        return self._post(Literal("reveal", (*subject, reveal.key, *threaded), (AP,)))

    def _sequence(
        self, reveals: list[_Reveal], post: Callable[[Term | None], BodyFormula], done: Term | None
    ) -> list[BodyFormula]:
        """The reveals of one plan, one-by-one tests nested, ending with ``post``."""
        one_by_one = self.options.context == "one-by-one"
        formulas: list[BodyFormula] = []
        for position, reveal in enumerate(reveals):
            # a duplicate was revealed earlier in this plan: it keeps only its test
            if not reveal.duplicate and done is not None:
                after = Var(self.fresh.new("Revealed"))
                formulas.append(self._call(reveal, (done, after)))
                done = after
            elif not reveal.duplicate:
                formulas.append(self._call(reveal))
            rest = reveals[position + 1 :]
            if one_by_one and reveal.test is not None and any(not r.duplicate for r in rest):
                inner = self._sequence(rest, post, done)
                if done is None:
                    # the post is shared: only the reveals are skipped when the test fails
                    formulas.append(If(((reveal.test, Body(tuple(inner[:-1]))),)))
                    formulas.append(inner[-1])
                else:
                    formulas.append(If(((reveal.test, Body(tuple(inner))),), Body((post(done),))))
                return formulas
        formulas.append(post(done))
        return formulas

    def _guarded(self, reveals: list[_Reveal], body: list[BodyFormula]) -> list[BodyFormula]:
        """Wrap a plan's reveal formulas (all but the final post) in its relevance ``for``."""
        guard = reveals[0].guard if reveals else None
        if guard is None or len(body) <= 1:
            return body
        return [For(guard, Body(tuple(body[:-1]))), body[-1]]

    # ---------------------------------------------------------------- modes

    def build(self) -> GoalShape:
        """All generated plans of the goal."""
        self.needs: set[str] = set()
        shape = GoalShape()
        if self.options.mode == "grouped":
            self._grouped(shape)
        else:
            self._individual(shape)
        if self.internal:
            annots = (RP,) if self.options.mode == "grouped" else (RP, label_atom(len(self.plans)))
            shape.plans.append((Plan(self._trigger(self.goal(annots, self.tail))), None))
        else:
            shape.tail.append(self._bare_entry())
        shape.needs = self.needs
        return shape

    def _user_plan(self, goal_plan: GoalPlan, annots: tuple[Term, ...]) -> Plan:
        plan = goal_plan.plan
        trigger = plan.trigger.literal
        assert isinstance(trigger, Literal)
        label = plan.label
        if label is not None:
            label = dataclasses.replace(
                label, annots=tuple(a for a in label.annots if not _is_ap(a)), span=None
            )
            if not label.functor and not label.annots:
                label = None
        return Plan(
            self._trigger(with_annots(trigger, *annots)),
            None if plan.context is None else strip_ap(plan.context),
            plan.body,
            label,
            plan.goal_condition,
            plan.subplans,
            span=plan.span,
        )

    def _grouped(self, shape: GoalShape) -> None:
        reveals: list[_Reveal] = []
        for number, goal_plan in enumerate(self.plans, start=1):
            reveals.extend(self._reveals(number, goal_plan))
        if self.options.order == "lifetime":
            reveals.sort(key=_lifetime_rank)
        if self.kind == "reveal":
            reveals = _dedup_grouped(reveals)
        formulas: list[BodyFormula] = []
        run: list[_Reveal] = []
        for reveal in reveals:
            if run and reveal.guard != run[0].guard:
                formulas.extend(self._run(run))
                run = []
            run.append(reveal)
        formulas.extend(self._run(run))
        formulas.append(self._post(self.goal((RP,), self.tail)))
        entry = Plan(self._trigger(self.goal((AP,), self.tail)), body=Body(tuple(formulas)))
        shape.plans.append((entry, None))
        for goal_plan in self.plans:
            shape.plans.append((self._user_plan(goal_plan, (RP,)), goal_plan.index))

    def _run(self, reveals: list[_Reveal]) -> list[BodyFormula]:
        if not reveals:
            return []
        calls: list[BodyFormula] = [self._call(r) for r in reveals]
        if reveals[0].guard is None:
            return calls
        return [For(reveals[0].guard, Body(tuple(calls)))]

    def _individual(self, shape: GoalShape) -> None:
        count = len(self.plans)
        threaded = self.kind == "threaded"
        steps: list[Plan] = []
        users: list[tuple[Plan, int | None]] = []
        for number, goal_plan in enumerate(self.plans, start=1):
            label = label_atom(number)
            reveals = self._reveals(number, goal_plan)
            if self.options.expiry != "time":
                # threaded reveals compare keys at run time already
                reveals = _dedup_within(reveals, dynamic=not threaded)
            trigger_annots: tuple[Term, ...] = (AP, label)
            done: Term | None = None
            if threaded:
                # the first plan starts the deliberation: nothing revealed yet
                done = ListTerm()
                if number > 1:
                    done = Var(self.fresh.new("Revealed"))
                    trigger_annots = (AP, label, Literal("rv", (done,)))

            instance = self._instantiation(goal_plan)

            def post(final: Term | None, label: Literal = label) -> BodyFormula:
                annots: tuple[Term, ...] = (RP, label)
                if final is not None:
                    annots += (Literal("rv", (final,)),)
                return self._post(self.goal(annots, self.tail))

            if threaded and reveals and instance.guard is not None:
                body = self._if_guard(instance.guard, reveals, post, done)
            else:
                body = self._guarded(reveals, self._sequence(reveals, post, done))
            trigger = self.goal(trigger_annots, self.tail)
            steps.append(Plan(self._trigger(trigger), body=Body(tuple(body))))
            users.append((self._user_plan(goal_plan, (RP, label)), goal_plan.index))
            if number < count:
                chain_annots: tuple[Term, ...] = (RP, label)
                next_annots: tuple[Term, ...] = (AP, label_atom(number + 1))
                if threaded and self.tail is None:
                    rv = Literal("rv", (Var(self.fresh.new("Revealed")),))
                    chain_annots += (rv,)
                    next_annots += (rv,)
                chain = Plan(
                    self._trigger(self.goal(chain_annots, self.tail)),
                    body=Body((self._post(self.goal(next_annots, self.tail)),)),
                )
                users.append((chain, None))
        shape.plans.extend((step, None) for step in steps)
        shape.plans.extend(users)

    def _if_guard(
        self,
        guard: Term,
        reveals: list[_Reveal],
        post: Callable[[Term | None], BodyFormula],
        done: Term | None,
    ) -> list[BodyFormula]:
        """Threaded reveals of a non-general plan, behind an ``if`` on its relevance.

        The revealed set must survive the relevance test, which a ``for`` would
        undo. The price (docs/approaches.md, known limits): a free variable of the
        event that the plan's trigger binds stays bound for the later plans.
        """
        inner = self._sequence(reveals, post, done)
        return [If(((guard, Body(tuple(inner))),), Body((post(done),)))]

    def _bare_entry(self) -> Plan:
        """``+!g(V)[source(S)|T] : not .member(ap,T) & not .member(rp,T) <- !g(V)[ap,...,source(S)|T].``"""
        source = Var(self.fresh.new("Source"))
        rest = Var(self.fresh.new("Others"))
        annots = (Literal("source", (source,)),)
        context = BinOp(
            "&",
            UnOp("not", Literal(".member", (AP, rest))),
            UnOp("not", Literal(".member", (RP, rest))),
        )
        target = self.goal((*entry_annotations(self.options), *annots), rest)
        return Plan(
            self._trigger(self.goal(annots, rest)),
            context=context,
            body=Body((self._post(target),)),
        )


class UnsupportedAnnotation(Exception):
    """A trigger annotation that cannot be forwarded (the goal is not in forwarding mode)."""

    def __init__(self, literal: Literal) -> None:
        super().__init__(literal)
        self.literal = literal


# ---------------------------------------------------------------- helpers


def _head_vars(plan: Plan) -> list[str]:
    """Variables of a plan's trigger and context: the only parts generated plans copy."""
    names = var_names(plan.trigger)
    if plan.context is not None:
        names += [n for n in var_names(plan.context) if n not in names]
    return names


def _general_args(literal: Literal) -> bool:
    """Arguments are distinct variables (``_`` allowed): the plan is relevant for every event."""
    names = []
    for arg in literal.args:
        if not isinstance(arg, Var) or arg.annots or arg.annots_tail is not None:
            return False
        if not arg.is_anonymous:
            names.append(arg.name)
    return len(names) == len(set(names))


def _is_ap(term: Term) -> bool:
    return isinstance(term, Literal) and term.functor == "ap" and term.arity <= 1


def _lifetime_rank(reveal: _Reveal | APLiteral) -> float:
    """Sort key for lifetime order: greater first, no lifetime (0) counts as infinite."""
    return float("-inf") if reveal.lifetime == 0 else -float(reveal.lifetime)


def _number(value: float) -> Number:
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    return Number(value)


def _key(literal: Literal, bound: set[str]) -> Term:
    """The literal with its free variables numbered atoms: equal keys mean the same literal."""
    numbers: dict[str, Literal] = {}
    anonymous = [0]

    def number(var: Var) -> Term:
        if var.name in bound:
            return var
        if var.is_anonymous:
            anonymous[0] += 1
            return Literal(f"ap_v{len(numbers) + anonymous[0]}")
        if var.name not in numbers:
            numbers[var.name] = Literal(f"ap_v{len(numbers) + anonymous[0] + 1}")
        return numbers[var.name]

    return map_vars(literal, number)


def _dedup_grouped(reveals: list[_Reveal]) -> list[_Reveal]:
    """Drop a reveal already made earlier in the same deliberation (relevant-plans).

    A reveal that may equal an earlier one only at run time (keys with variables
    bound by relevance, or an earlier plan that may not be relevant) keeps the
    earlier keys in ``repeats`` for a run-time test.
    """
    kept: list[_Reveal] = []
    for reveal in reveals:
        if any(k.key == reveal.key and (k.guard is None or k.guard == reveal.guard) for k in kept):
            continue
        repeats = tuple(
            (k.key, None if k.guard == reveal.guard else k.guard)
            for k in kept
            if _may_equal(k.key, reveal.key)
        )
        kept.append(reveal._replace(repeats=repeats))
    return kept


def _dedup_within(reveals: list[_Reveal], dynamic: bool = True) -> list[_Reveal]:
    """Drop a reveal of a literal the same plan already revealed (end-of-context, relevant-plans).

    With ``dynamic``, keys that may be equal at run time are tested then (``repeats``).
    A dropped occurrence stays as a ``duplicate``: one-by-one still tests its conjunct.
    """
    kept: list[_Reveal] = []
    for reveal in reveals:
        if any(k.key == reveal.key for k in kept if not k.duplicate):
            kept.append(reveal._replace(duplicate=True))
            continue
        repeats = tuple(
            (k.key, None)
            for k in kept
            if dynamic and not k.duplicate and _may_equal(k.key, reveal.key)
        )
        kept.append(reveal._replace(repeats=repeats))
    return kept


def _may_equal(a: Term, b: Term) -> bool:
    """Two reveal keys that could stand for the same literal once relevance bound variables."""
    if not (isinstance(a, Literal) and isinstance(b, Literal)):
        return False
    if (a.functor, a.arity, a.negated, a.namespace) != (b.functor, b.arity, b.negated, b.namespace):
        return False
    return a == b or any(isinstance(t, Var) for t in (*walk_term(a), *walk_term(b)))


def _conj(terms: list[Term]) -> Term:
    result = terms[0]
    for term in terms[1:]:
        result = BinOp("&", result, term)
    return result
