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

from bisect import bisect_right
from dataclasses import FrozenInstanceError, dataclass, field
from itertools import accumulate
from typing import Literal as TypingLiteral
from typing import TypeAlias


class SourceLines:
    """The file name and line table of one parsed text, shared by all spans into it.

    The table of line starts is built on the first question about a line, so a
    parse that nobody asks about lines never pays for it.
    """

    __slots__ = ("_starts", "_text", "file")

    def __init__(self, file: str, text: str) -> None:
        self.file = file
        self._text = text
        self._starts: list[int] | None = None

    def position(self, offset: int) -> tuple[int, int]:
        """1-based (line, column) of a character offset."""
        starts = self._starts
        if starts is None:
            starts = self._starts = list(
                accumulate((len(line) + 1 for line in self._text.split("\n")), initial=0))
        line = bisect_right(starts, offset)
        return line, offset - starts[line - 1] + 1


class _Given:
    """Line and column given explicitly to ``Span(...)`` (spans not made by the parser)."""

    __slots__ = ("column", "end_column", "end_line", "file", "line")

    def __init__(self, file: str, line: int, column: int, end_line: int, end_column: int) -> None:
        self.file = file
        self.line = line
        self.column = column
        self.end_line = end_line
        self.end_column = end_column


class Span:
    """Where a node came from: half-open character offsets plus 1-based line/column.

    Frozen, with ``__slots__``. A parsed span holds only a reference to its
    text's :class:`SourceLines`, its start offset and its length (a parse makes
    one per node: they were half of the AST's memory as seven-field records);
    ``file``, ``end``, ``line``, ``column``, ``end_line`` and ``end_column``
    are computed on access. ``Span(file, start, end, line, column, end_line,
    end_column)`` still builds one from explicit values. Equality is on
    ``(file, start, end)``.
    """

    __slots__ = ("_size", "_where", "start")

    _where: SourceLines | _Given
    start: int
    _size: int

    def __init__(self, file: str, start: int, end: int, line: int, column: int,
                 end_line: int, end_column: int) -> None:
        set_slot = object.__setattr__
        set_slot(self, "_where", _Given(file, line, column, end_line, end_column))
        set_slot(self, "start", start)
        set_slot(self, "_size", end - start)

    @classmethod
    def in_text(cls, lines: SourceLines, start: int, end: int) -> Span:
        """A span of ``[start, end)`` in the text ``lines`` describes."""
        span = object.__new__(cls)
        _set_where(span, lines)
        _set_start(span, start)
        _set_size(span, end - start)
        return span

    def __setattr__(self, name: str, value: object) -> None:
        raise FrozenInstanceError(f"cannot assign to field {name!r}")

    def __delattr__(self, name: str) -> None:
        raise FrozenInstanceError(f"cannot delete field {name!r}")

    def __reduce__(self) -> tuple:
        return (Span, (self.file, self.start, self.end, self.line, self.column,
                       self.end_line, self.end_column))

    @property
    def file(self) -> str:
        return self._where.file

    @property
    def end(self) -> int:
        return self.start + self._size

    def _first(self) -> tuple[int, int]:
        where = self._where
        return (where.line, where.column) if type(where) is _Given else where.position(self.start)

    def _last(self) -> tuple[int, int]:
        where = self._where
        if type(where) is _Given:
            return where.end_line, where.end_column
        return where.position(self.end)

    @property
    def line(self) -> int:
        return self._first()[0]

    @property
    def column(self) -> int:
        return self._first()[1]

    @property
    def end_line(self) -> int:
        return self._last()[0]

    @property
    def end_column(self) -> int:
        return self._last()[1]

    def _key(self) -> tuple[str, int, int]:
        return (self._where.file, self.start, self.start + self._size)

    def __eq__(self, other: object) -> bool:
        if type(other) is not Span:
            return NotImplemented
        return self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())

    def __repr__(self) -> str:
        return (f"Span(file={self.file!r}, start={self.start}, end={self.end}, "
                f"line={self.line}, column={self.column}, end_line={self.end_line}, "
                f"end_column={self.end_column})")

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


_set_where = Span._where.__set__  # type: ignore[attr-defined]
_set_start = Span.start.__set__  # type: ignore[attr-defined]
_set_size = Span._size.__set__  # type: ignore[attr-defined]


# ---------------------------------------------------------------- terms
# every node's ``span`` field is keyword-only and ignored by ``==``, ``hash`` and ``repr``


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
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)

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
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)

    @property
    def is_anonymous(self) -> bool:
        return self.name == "_"


@dataclass(frozen=True, slots=True)
class Number:
    """A number. Jason numbers are doubles; integral source literals are kept as ``int``."""

    value: int | float
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class String:
    """A string; ``value`` is the text after unescaping (``\\"`` and ``\\n`` only, as Jason)."""

    value: str
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class ListTerm:
    """``[a, b | T]``: ``items`` then an optional ``tail`` (``None`` means ``[]``)."""

    items: tuple[Term, ...] = ()
    tail: Term | None = None
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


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
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class UnOp:
    """``not C``, unary ``-X`` or ``+X``."""

    op: str
    operand: Term
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


# ---------------------------------------------------------------- plans and bodies

TriggerOp: TypeAlias = TypingLiteral["+", "-", "^"]
TriggerType: TypeAlias = TypingLiteral["achieve", "test", "belief"]


@dataclass(frozen=True, slots=True)
class Trigger:
    """``+!g``, ``-?q``, ``^!g``, ``+b``; ``literal`` may be a ``Var`` (``+!G``)."""

    op: str
    type: str
    literal: Literal | Var
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


BodyOp: TypeAlias = TypingLiteral["!", "!!", "?", "+", "+<", "+>", "++", "-", "--", "-+", ""]


@dataclass(frozen=True, slots=True)
class BodyLiteral:
    """One simple body formula: ``op`` is the source prefix, ``""`` for actions,
    internal actions, constraints (``X > 1``, ``X = f(Y)``) and variables."""

    op: str
    term: Term
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class Body:
    """A sequence of body formulas (a plan body, a block, or a ``( ... )`` group)."""

    formulas: tuple[BodyFormula, ...] = ()
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class If:
    """``if (c1) {b1} elif (c2) {b2} else {b3}``: ``branches`` holds (condition, body) pairs."""

    branches: tuple[tuple[Term, Body], ...]
    else_body: Body | None = None
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class While:
    condition: Term
    body: Body
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class For:
    condition: Term
    body: Body
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class Fork:
    """Concurrent composition: ``op`` is ``"|&|"`` (all) or ``"|||"`` (any)."""

    op: str
    branches: tuple[Body, ...]
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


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
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class Rule:
    """``head :- body.`` (also usable as a term: ``{ p :- q }``)."""

    head: Literal
    body: Term
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


# ---------------------------------------------------------------- agent components


@dataclass(frozen=True, slots=True)
class Belief:
    """An initial belief ``b(1)[a].``"""

    literal: Literal
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class InitialGoal:
    """An initial goal ``!g.`` (``op`` is ``"!"``; ``"!!"`` when written so)."""

    literal: Literal
    op: str = "!"
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class Directive:
    """``{ name(args) }``, e.g. ``{ include("f.asl") }`` or ``{ apply_ap }``.

    For ``include``, ``included`` holds the parsed file once includes are
    resolved (it does not take part in equality).
    """

    name: str
    args: tuple[Term, ...] = ()
    included: Program | None = field(default=None, compare=False, repr=False)
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True, slots=True)
class DirectiveBlock:
    """``{ begin name(args) } items { end }``."""

    name: str
    args: tuple[Term, ...]
    items: tuple[Item, ...]
    span: Span | None = field(default=None, compare=False, repr=False, kw_only=True)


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
