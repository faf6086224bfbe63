"""Runtime terms: the interpreter's own, fast representation of AgentSpeak terms.

The AST (``apxform.syntax.ast``) is converted once, at load time, into these
objects (:mod:`apxform.interpreter.loader`); the reasoning cycle never looks at
AST nodes again, except for plan terms, which keep their AST for printing.

Representation
    * numbers are Python ``float`` (Jason numbers are doubles);
    * strings are Python ``str``;
    * atoms and structures are :class:`Struct` (an atom has no arguments);
      annotations are a tuple kept sorted in the standard order of terms,
      without duplicates, plus an optional tail variable (``p[a|T]``);
    * lists are :class:`Cons` cells ending in :data:`NIL`;
    * variables are :class:`Var`, compared by identity; bindings live in a
      plain ``dict`` (the unifier), never in the variable;
    * :class:`Expr` holds an unevaluated arithmetic, relational or logical
      expression, :class:`Call` an internal-action or function call written
      as a term (``.count(b)``, ``math.max(L)``, ``system.time``);
    * code terms (``{ +!g <- a }``) are :class:`CodeTerm`.

Variables come in two kinds. *Template* variables appear in the code of plans
and rules; each intended means binds them in its own unifier, so several
instances of the same plan never interfere. *Fresh* variables
(:class:`FreshVar`) are created when an unbound template variable escapes its
intended means (into an event, a belief, a message): they are globally unique,
so any unifier may hold their bindings.
"""

from __future__ import annotations

import math
from decimal import Decimal
from typing import Any

Term = Any
"""A runtime term: ``float | str | Struct | Cons | Nil | Var | Expr | Call | CodeTerm``."""


class Var:
    """A variable. Identity is the variable: two ``Var("X")`` are different variables."""

    __slots__ = ("name",)

    def __init__(self, name: str) -> None:
        self.name = name

    def __repr__(self) -> str:
        return f"Var({self.name})"


class FreshVar(Var):
    """A variable created at run time; its bindings may live in any unifier."""

    __slots__ = ()


class AnnotVar:
    """``X[annots|tail]``: an occurrence of variable ``var`` written with annotations.

    Bound, it stands for ``var``'s value with the annotations added; unbound,
    it unifies with a literal that has those annotations and binds ``var`` to it.
    """

    __slots__ = ("annots", "atail", "ground", "var")

    def __init__(self, var: Var, annots: tuple[Term, ...], atail: Var | None = None) -> None:
        self.var = var
        self.annots = annots
        self.atail = atail
        self.ground = False

    def __repr__(self) -> str:
        return format_term(self)


class Struct:
    """An atom or structure ``ns::~functor(args)[annots|atail]``.

    ``ns`` is ``None`` for the default namespace. ``ground`` is computed once
    at construction and lets :func:`~apxform.interpreter.unify.apply` return
    ground sub-terms without copying them.
    """

    __slots__ = ("annots", "args", "atail", "functor", "ground", "neg", "ns")

    def __init__(
        self,
        functor: str,
        args: tuple[Term, ...] = (),
        annots: tuple[Term, ...] = (),
        neg: bool = False,
        ns: str | None = None,
        atail: Var | None = None,
    ) -> None:
        self.functor = functor
        self.args = args
        self.annots = annots
        self.neg = neg
        self.ns = ns
        self.atail = atail
        ground = atail is None
        if ground:
            for a in args:
                ta = type(a)
                if ta is float or ta is str:
                    continue
                if ta is Var or ta is FreshVar or not a.ground:
                    ground = False
                    break
        if ground:
            for a in annots:
                ta = type(a)
                if ta is float or ta is str:
                    continue
                if ta is Var or ta is FreshVar or not a.ground:
                    ground = False
                    break
        self.ground = ground

    @property
    def key(self) -> tuple[bool, str | None, str, int]:
        """Index key of the belief base and plan library: (negated, namespace, functor, arity)."""
        return (self.neg, self.ns, self.functor, len(self.args))

    def with_annots(self, annots: tuple[Term, ...], atail: Var | None = None) -> Struct:
        """The same literal with other annotations."""
        return Struct(self.functor, self.args, annots, self.neg, self.ns, atail)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Struct) and term_equal(self, other)

    def __hash__(self) -> int:
        return hash((self.functor, len(self.args), self.neg))

    def __repr__(self) -> str:
        return format_term(self)


_new_object = object.__new__


def make_struct(functor: str, args: tuple[Term, ...], annots: tuple[Term, ...], neg: bool,
                ns: str | None, ground: bool) -> Struct:
    """A :class:`Struct` without a tail whose groundness the caller already knows
    (the hot paths that build literals from ground parts skip the scan)."""
    s = _new_object(Struct)
    s.functor = functor
    s.args = args
    s.annots = annots
    s.neg = neg
    s.ns = ns
    s.atail = None
    s.ground = ground
    return s


class Nil:
    """The empty list ``[]`` (one instance, :data:`NIL`)."""

    __slots__ = ()
    ground = True

    def __repr__(self) -> str:
        return "[]"


NIL = Nil()


class Cons:
    """A list cell ``[head|tail]``."""

    __slots__ = ("ground", "head", "tail")

    def __init__(self, head: Term, tail: Term) -> None:
        self.head = head
        self.tail = tail
        self.ground = is_ground(head) and is_ground(tail)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Cons) and term_equal(self, other)

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return format_term(self)


class Expr:
    """A binary (``op``, ``left``, ``right``) or unary (``right`` is ``None``) expression.

    Arithmetic operators: ``+ - * / div mod **`` (unary ``-``, ``+``);
    relational: ``< <= > >= == \\== = =..``; logical: ``& |`` and unary ``not``.
    """

    __slots__ = ("ground", "left", "op", "right")

    def __init__(self, op: str, left: Term, right: Term = None) -> None:
        self.op = op
        self.left = left
        self.right = right
        # never "ground": apply must visit it to evaluate arithmetic
        self.ground = False

    def __repr__(self) -> str:
        return format_term(self)


class Call:
    """An internal action or function call used as a term: ``.count(b)``, ``math.pi``."""

    __slots__ = ("args", "ground", "name")

    def __init__(self, name: str, args: tuple[Term, ...] = ()) -> None:
        self.name = name
        self.args = args
        self.ground = False

    def __repr__(self) -> str:
        return format_term(self)


class CodeTerm:
    """A plan, trigger, body or rule written as a term: ``{ +!g <- a }``.

    ``kind`` is ``"plan"``, ``"trigger"``, ``"body"`` or ``"rule"``. ``ast`` is the
    AST node; ``subst`` maps variable names of the enclosing code to the values
    they had when the term was built (the term's own variables stay variables).
    ``parts`` caches the runtime components used for unification
    (``[label, trigger, context, body]`` for a plan, ``[op+type, literal]`` for a trigger).
    """

    __slots__ = ("_parts", "ast", "ground", "kind", "subst")

    def __init__(self, kind: str, ast: Any, subst: dict[str, Term] | None = None) -> None:
        self.kind = kind
        self.ast = ast
        self.subst = subst or {}
        self.ground = False
        self._parts: list[Term] | None = None

    def __repr__(self) -> str:
        return format_term(self)


def is_ground(t: Term) -> bool:
    """True when ``t`` has no variable (bindings are not consulted)."""
    tt = type(t)
    if tt is float or tt is str:
        return True
    if tt is Var or tt is FreshVar:
        return False
    return t.ground


def atom(name: str) -> Struct:
    """An atom."""
    return Struct(name)


TRUE = Struct("true")
FALSE = Struct("false")
SELF = Struct("self")
PERCEPT = Struct("percept")
SOURCE_SELF = Struct("source", (SELF,))
SOURCE_PERCEPT = Struct("source", (PERCEPT,))


def source(name: str) -> Struct:
    """The annotation ``source(name)``."""
    if name == "self":
        return SOURCE_SELF
    return Struct("source", (Struct(name),))


def make_list(items: list[Term] | tuple[Term, ...], tail: Term = NIL) -> Term:
    """A runtime list from Python items."""
    out = tail
    for item in reversed(items):
        out = Cons(item, out)
    return out


def list_items(t: Term) -> list[Term] | None:
    """The items of a proper list, ``None`` when ``t`` is not one (no bindings consulted)."""
    out = []
    while type(t) is Cons:
        out.append(t.head)
        t = t.tail
    if t is NIL:
        return out
    return None


# ---------------------------------------------------------------- standard order of terms


def _rank(t: Term) -> int:
    tt = type(t)
    if tt is Var or tt is FreshVar:
        return 0
    if tt is float:
        return 1
    if tt is str:
        return 2
    if tt is Cons or t is NIL:
        return 3
    return 4


def compare(a: Term, b: Term) -> int:
    """Jason's standard order: numbers < strings < lists < atoms and structures.

    Structures compare by functor, then strong negation, then arguments, then
    arity, then annotations; lists element by element.
    """
    ra, rb = _rank(a), _rank(b)
    if ra != rb:
        return -1 if ra < rb else 1
    if ra == 1:
        if a == b or (a != a and b != b):  # noqa: PLR0124
            return 0
        return -1 if a < b else 1
    if ra == 2:
        return 0 if a == b else (-1 if a < b else 1)
    if ra == 0:
        return 0 if a is b else (-1 if id(a) < id(b) else 1)
    if ra == 3:
        while type(a) is Cons and type(b) is Cons:
            c = compare(a.head, b.head)
            if c:
                return c
            a, b = a.tail, b.tail
        if type(a) is Cons:
            return 1
        if type(b) is Cons:
            return -1
        return compare(a, b) if (a is not NIL or b is not NIL) else 0
    return _compare_struct(a, b)


def _compare_struct(a: Term, b: Term) -> int:
    if type(a) is not Struct or type(b) is not Struct:
        sa, sb = format_term(a), format_term(b)
        return 0 if sa == sb else (-1 if sa < sb else 1)
    if a.ns != b.ns:
        na, nb = a.ns or "default", b.ns or "default"
        return -1 if na < nb else 1
    if a.functor != b.functor:
        return -1 if a.functor < b.functor else 1
    if a.neg != b.neg:
        return 1 if a.neg else -1
    for x, y in zip(a.args, b.args):
        c = compare(x, y)
        if c:
            return c
    if len(a.args) != len(b.args):
        return -1 if len(a.args) < len(b.args) else 1
    for x, y in zip(a.annots, b.annots):
        c = compare(x, y)
        if c:
            return c
    if len(a.annots) != len(b.annots):
        return -1 if len(a.annots) < len(b.annots) else 1
    return 0


def term_equal(a: Term, b: Term) -> bool:
    """Structural identity (Jason's ``==``), annotations included; ``NaN == NaN``."""
    ta, tb = type(a), type(b)
    if ta is float and tb is float:
        return a == b or (a != a and b != b)  # noqa: PLR0124
    if ta is not tb:
        return (ta is Var or ta is FreshVar) and (tb is Var or tb is FreshVar) and a is b
    if ta is str:
        return a == b
    if ta is Struct:
        if (
            a.functor != b.functor
            or a.neg != b.neg
            or a.ns != b.ns
            or len(a.args) != len(b.args)
            or len(a.annots) != len(b.annots)
            or a.atail is not b.atail
        ):
            return False
        for x, y in zip(a.args, b.args):
            if not term_equal(x, y):
                return False
        for x, y in zip(a.annots, b.annots):
            if not term_equal(x, y):
                return False
        return True
    if ta is Cons:
        while type(a) is Cons and type(b) is Cons:
            if not term_equal(a.head, b.head):
                return False
            a, b = a.tail, b.tail
        return term_equal(a, b)
    if ta is Expr:
        return a.op == b.op and term_equal(a.left, b.left) and (
            (a.right is None and b.right is None)
            or (a.right is not None and b.right is not None and term_equal(a.right, b.right))
        )
    if ta is Call:
        return a.name == b.name and len(a.args) == len(b.args) and all(
            term_equal(x, y) for x, y in zip(a.args, b.args)
        )
    return a is b


def add_annot(annots: tuple[Term, ...], new: Term) -> tuple[Term, ...]:
    """Insert ``new`` into a sorted annotation tuple (no duplicates)."""
    for i, a in enumerate(annots):
        c = compare(new, a)
        if c == 0:
            return annots
        if c < 0:
            return annots[:i] + (new,) + annots[i:]
    return annots + (new,)


def merge_annots(a: tuple[Term, ...], b: tuple[Term, ...]) -> tuple[Term, ...]:
    """The sorted union of two annotation tuples."""
    if not b:
        return a
    if not a:
        return b
    out = a
    for x in b:
        out = add_annot(out, x)
    return out


def sort_annots(annots: list[Term] | tuple[Term, ...]) -> tuple[Term, ...]:
    """Annotations as Jason keeps them: a sorted set."""
    out: tuple[Term, ...] = ()
    for a in annots:
        out = add_annot(out, a)
    return out


# ---------------------------------------------------------------- printing (Jason's toString)


def format_number(x: float) -> str:
    """A number as Jason prints it: integral values as longs, others as Java's Double.toString."""
    if x != x:  # noqa: PLR0124
        return "NaN"
    if x in (math.inf, -math.inf):
        return "Infinity" if x > 0 else "-Infinity"
    # Java: if ((long) value == value) print the long; (long) saturates at 2^63-1
    lng = 9223372036854775807 if x >= 9.223372036854775807e18 else (
        -9223372036854775808 if x <= -9.223372036854775808e18 else int(x)
    )
    if float(lng) == x:
        return str(lng)
    return java_double(x)


def java_double(x: float) -> str:
    """Java's ``Double.toString`` (shortest round-trip digits)."""
    if x == 0:
        return "-0.0" if math.copysign(1.0, x) < 0 else "0.0"
    sign = "-" if x < 0 else ""
    sig, exp10 = _digits(abs(x))
    # value = 0.d1d2d3... * 10^exp10 ; scientific exponent = exp10 - 1
    if 1e-3 <= abs(x) < 1e7:
        if exp10 <= 0:
            return f"{sign}0.{'0' * (-exp10)}{sig}"
        if exp10 >= len(sig):
            return f"{sign}{sig}{'0' * (exp10 - len(sig))}.0"
        return f"{sign}{sig[:exp10]}.{sig[exp10:]}"
    frac = sig[1:] or "0"
    return f"{sign}{sig[0]}.{frac}E{exp10 - 1}"


def _digits(x: float) -> tuple[str, int]:
    d = Decimal(repr(x))
    t = d.as_tuple()
    digits = "".join(str(i) for i in t.digits).rstrip("0") or "0"
    exponent = int(t.exponent) + len(t.digits)
    return digits, exponent


_ARITH_TIGHT = {"+", "-", "*", "/", "**"}


def format_term(t: Term, top: bool = False) -> str:
    """Jason's printed form of a term. ``top`` prints an unbound variable as ``X<no-value>``."""
    tt = type(t)
    if tt is float:
        return format_number(t)
    if tt is str:
        return '"' + t + '"'
    if tt is Var or tt is FreshVar:
        return t.name + ("<no-value>" if top else "")
    if tt is AnnotVar:
        return t.var.name + _format_annots(t.annots, t.atail)
    if tt is Struct:
        out = []
        if t.ns is not None:
            out.append(t.ns + "::")
        if t.neg:
            out.append("~")
        out.append(t.functor)
        if t.args:
            out.append("(" + ",".join(format_term(a) for a in t.args) + ")")
        if t.annots or t.atail is not None:
            out.append(_format_annots(t.annots, t.atail))
        return "".join(out)
    if tt is Cons or t is NIL:
        items = []
        while type(t) is Cons:
            items.append(format_term(t.head))
            t = t.tail
        if t is NIL:
            return "[" + ",".join(items) + "]"
        return "[" + ",".join(items) + "|" + format_term(t) + "]"
    if tt is Expr:
        return _format_expr(t)
    if tt is Call:
        if not t.args:
            return t.name
        return t.name + "(" + ",".join(format_term(a) for a in t.args) + ")"
    if tt is CodeTerm:
        from apxform.interpreter.codeterms import format_code_term

        return format_code_term(t)
    return str(t)


def _format_annots(annots: tuple[Term, ...], atail: Var | None) -> str:
    inner = ",".join(format_term(a) for a in annots)
    if atail is not None:
        inner += "|" + format_term(atail)
    return "[" + inner + "]"


def _format_expr(e: Expr) -> str:
    op = e.op
    if e.right is None:
        if op == "not":
            return "not (" + format_term(e.left) + ")"
        return "(" + op + format_term(e.left) + ")"
    left, right = format_term(e.left), format_term(e.right)
    if op in _ARITH_TIGHT:
        return "(" + left + op + right + ")"
    return "(" + left + " " + op + " " + right + ")"


def format_print_arg(t: Term) -> str:
    """How ``.print`` shows one argument: strings unquoted, unbound variables as ``X<no-value>``."""
    if type(t) is str:
        return t
    return format_term(t, top=True)
