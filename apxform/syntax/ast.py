"""AST node types for Jason 3.x AgentSpeak.

Every node is a frozen dataclass with ``__slots__`` and a source ``span``.
Equality and hashing ignore spans, so ``parse(print(ast)) == ast`` is a real
test. Directive passes build new trees from these nodes; the printer turns
them back into text; the interpreter loads them.

Terms
    ``Literal`` (atoms, structures, internal-action and function calls such as
    ``.count(b)`` or ``math.max(L)``: a functor containing a ``.``),
    ``Var``, ``Number``, ``String``, ``ListTerm``, ``BinOp``, ``UnOp``, and the
    code terms ``Trigger``, ``Plan``, ``Body`` and ``Rule`` that may appear as
    arguments (``.add_plan({+!g <- a})``, ``.wait({+b})``).

Body formulas
    ``BodyLiteral`` (``!g``, ``!!g``, ``?q``, ``+b``, ``+<b``, ``+>b``, ``++b``,
    ``-b``, ``--b``, ``-+b``, and actions, internal actions, constraints and
    variables with the empty operator), ``If``, ``While``, ``For``,
    ``Fork`` (``|&|`` and ``|||``) and ``Body`` itself for ``( ... )`` grouping.

Agent components (``Item``)
    ``Belief``, ``Rule``, ``InitialGoal``, ``Plan``, ``Directive``,
    ``DirectiveBlock``; a ``Program`` holds them in source order.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal as TypingLiteral
from typing import TypeAlias


@dataclass(frozen=True, slots=True)
class Span:
    """Where a node came from: half-open character offsets plus 1-based line/column."""

    file: str
    start: int
    end: int
    line: int
    column: int
    end_line: int
    end_column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


def _span() -> Span | None:
    return field(default=None, compare=False, repr=False, kw_only=True)


# ---------------------------------------------------------------- terms


@dataclass(frozen=True, slots=True)
class Literal:
    """A predicate or atom: ``ns::~functor(args)[annots]``.

    ``functor`` is the name without quotes (``'A b'`` has functor ``A b``).
    A functor that contains a ``.`` and is not quoted-only text names an
    internal action or function (``.print``, ``math.max``, ``lib.act``).
    ``namespace`` is ``None`` when not written, ``""`` for ``::lit``
    (the default namespace), otherwise the namespace atom, or a variable
    name (capitalised) for ``NS::lit``.
    ``annots_tail`` is the tail of the annotation list (``p[a | T]`` has
    ``annots=(a,)`` and ``annots_tail=Var("T")``), ``None`` when not written.
    ``quoted`` is true when the functor was written in quotes (``'quoted'(1)``):
    Jason keeps the quotes in the functor, so ``'a'`` and ``a`` differ.
    """

    functor: str
    args: tuple[Term, ...] = ()
    annots: tuple[Term, ...] = ()
    negated: bool = False
    namespace: str | None = None
    annots_tail: Term | None = None
    quoted: bool = False
    span: Span | None = _span()

    @property
    def arity(self) -> int:
        return len(self.args)

    @property
    def indicator(self) -> tuple[bool, str, int]:
        """(strong negation, functor, arity): Jason's predicate indicator."""
        return (self.negated, self.functor, len(self.args))

    @property
    def is_internal_action(self) -> bool:
        return "." in self.functor


@dataclass(frozen=True, slots=True)
class Var:
    """A variable, possibly annotated (``X[ap(T)]``). ``_`` is anonymous: each is distinct."""

    name: str
    annots: tuple[Term, ...] = ()
    annots_tail: Term | None = None
    span: Span | None = _span()

    @property
    def is_anonymous(self) -> bool:
        return self.name == "_"


@dataclass(frozen=True, slots=True)
class Number:
    """A number. Jason numbers are doubles; integral source literals are kept as ``int``."""

    value: int | float
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class String:
    """A string; ``value`` is the text after unescaping (``\\"`` and ``\\n`` only, as Jason)."""

    value: str
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class ListTerm:
    """``[a, b | T]``: ``items`` then an optional ``tail`` (``None`` means ``[]``)."""

    items: tuple[Term, ...] = ()
    tail: Term | None = None
    span: Span | None = _span()


BinOperator: TypeAlias = TypingLiteral[
    "|", "&", "<", "<=", ">", ">=", "==", "\\==", "=", "=..", "+", "-", "*", "/", "div", "mod", "**"
]
UnOperator: TypeAlias = TypingLiteral["not", "-", "+"]


@dataclass(frozen=True, slots=True)
class BinOp:
    """A logical (``|``, ``&``), relational or arithmetic expression."""

    op: str
    left: Term
    right: Term
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class UnOp:
    """``not C``, unary ``-X`` or ``+X``."""

    op: str
    operand: Term
    span: Span | None = _span()


# ---------------------------------------------------------------- plans and bodies

TriggerOp: TypeAlias = TypingLiteral["+", "-", "^"]
TriggerType: TypeAlias = TypingLiteral["achieve", "test", "belief"]


@dataclass(frozen=True, slots=True)
class Trigger:
    """``+!g``, ``-?q``, ``^!g``, ``+b``; ``literal`` may be a ``Var`` (``+!G``)."""

    op: str
    type: str
    literal: Literal | Var
    span: Span | None = _span()


BodyOp: TypeAlias = TypingLiteral["!", "!!", "?", "+", "+<", "+>", "++", "-", "--", "-+", ""]


@dataclass(frozen=True, slots=True)
class BodyLiteral:
    """One simple body formula: ``op`` is the source prefix, ``""`` for actions,
    internal actions, constraints (``X > 1``, ``X = f(Y)``) and variables."""

    op: str
    term: Term
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class Body:
    """A sequence of body formulas (a plan body, a block, or a ``( ... )`` group)."""

    formulas: tuple[BodyFormula, ...] = ()
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class If:
    """``if (c1) {b1} elif (c2) {b2} else {b3}``: ``branches`` holds (condition, body) pairs."""

    branches: tuple[tuple[Term, Body], ...]
    else_body: Body | None = None
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class While:
    condition: Term
    body: Body
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class For:
    condition: Term
    body: Body
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class Fork:
    """Concurrent composition: ``op`` is ``"|&|"`` (all) or ``"|||"`` (any)."""

    op: str
    branches: tuple[Body, ...]
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class Plan:
    """``@label trigger : context <: goal_condition <- body`` (and Jason-ER sub-plans).

    ``label`` is a ``Literal`` (``@l(1)[atomic]``); ``@[a]`` has functor ``""``;
    a plan term may have a variable label (``{ @L +!g <- b }``).
    ``context`` and ``body`` are ``None``/empty when not written.
    ``subplans`` is ``None`` when the plan has no ``{ ... }`` sub-plan block.
    """

    trigger: Trigger
    context: Term | None = None
    body: Body = Body()
    label: Literal | Var | None = None
    goal_condition: Term | None = None
    subplans: tuple[Plan, ...] | None = None
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class Rule:
    """``head :- body.`` (also usable as a term: ``{ p :- q }``)."""

    head: Literal
    body: Term
    span: Span | None = _span()


# ---------------------------------------------------------------- agent components


@dataclass(frozen=True, slots=True)
class Belief:
    """An initial belief ``b(1)[a].``"""

    literal: Literal
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class InitialGoal:
    """An initial goal ``!g.`` (``op`` is ``"!"``; ``"!!"`` when written so)."""

    literal: Literal
    op: str = "!"
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class Directive:
    """``{ name(args) }``, e.g. ``{ include("f.asl") }`` or ``{ apply_ap }``.

    For ``include``, ``included`` holds the parsed file once includes are
    resolved (it does not take part in equality).
    """

    name: str
    args: tuple[Term, ...] = ()
    included: Program | None = field(default=None, compare=False, repr=False)
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class DirectiveBlock:
    """``{ begin name(args) } items { end }``."""

    name: str
    args: tuple[Term, ...]
    items: tuple[Item, ...]
    span: Span | None = _span()


@dataclass(frozen=True, slots=True)
class Program:
    """An agent source file: its components in source order.

    ``source`` is the text the program was parsed from (``None`` for built
    trees); the printer uses it to emit unchanged components verbatim.
    """

    items: tuple[Item, ...]
    file: str = "<string>"
    source: str | None = field(default=None, compare=False, repr=False)


Term: TypeAlias = (
    "Literal | Var | Number | String | ListTerm | BinOp | UnOp | Trigger | Plan | Body | Rule"
)
BodyFormula: TypeAlias = "BodyLiteral | If | While | For | Fork | Body"
Item: TypeAlias = "Belief | Rule | InitialGoal | Plan | Directive | DirectiveBlock"


def atom(name: str) -> Literal:
    """An atom with no arguments or annotations."""
    return Literal(name)
