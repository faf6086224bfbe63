"""Unification, substitution and arithmetic with Jason's rules.

A unifier is a plain ``dict`` from :class:`~apxform.interpreter.terms.Var` to
term. Functions that may bind take a ``trail`` list and append every variable
they bind, so a caller can undo to a mark with :func:`undo`.

Annotations are not symmetric (Jason): when unifying ``t1`` with ``t2`` the
annotations of ``t1`` must be a subset of those of ``t2``, each unifying with a
distinct one, with backtracking. A plan trigger is ``t1`` against the event,
a query is ``t1`` against a belief, ``A = B`` has ``A`` as ``t1``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from typing import Any

from apxform.interpreter.terms import (
    NIL,
    AnnotVar,
    Call,
    Cons,
    Expr,
    FreshVar,
    Struct,
    Term,
    Var,
    add_annot,
    make_list,
)

Bindings = dict


class EvalError(Exception):
    """An expression could not be evaluated (unbound variable, failing function)."""


class Context:
    """What function calls inside expressions may need: the running agent.

    Set by the reasoning cycle before it runs an agent; functions such as
    ``.count`` and ``system.time`` read it. One interpreter thread runs one
    agent at a time, so a single slot is enough.
    """

    agent: Any = None


CONTEXT = Context()

FUNCTIONS: dict[tuple[str, int], Callable[..., Term]] = {}
"""Arithmetic functions by (name, arity); filled by :mod:`apxform.interpreter.stdlib`."""

ARITH_OPS = frozenset({"+", "-", "*", "/", "div", "mod", "**"})


def deref(t: Term, b: Bindings) -> Term:
    """Follow variable bindings until a non-variable or an unbound variable."""
    while type(t) is Var or type(t) is FreshVar:
        v = b.get(t)
        if v is None:
            return t
        t = v
    return t


def undo(b: Bindings, trail: list[Var], mark: int) -> None:
    """Remove the bindings made since ``mark``."""
    while len(trail) > mark:
        del b[trail.pop()]


def _is_var(t: Term) -> bool:
    tt = type(t)
    return tt is Var or tt is FreshVar


def unify(t1: Term, t2: Term, b: Bindings, trail: list[Var]) -> bool:
    """Unify ``t1`` with ``t2`` under ``b`` (``t1``'s annotations ⊆ ``t2``'s). Leaves bindings on failure."""
    while True:
        tt1 = type(t1)
        if tt1 is AnnotVar:
            t1 = _resolve_annot_var(t1, b)
            tt1 = type(t1)
        while tt1 is Var or tt1 is FreshVar:
            v = b.get(t1)
            if v is None:
                break
            t1 = v
            tt1 = type(t1)
        tt2 = type(t2)
        if tt2 is AnnotVar:
            t2 = _resolve_annot_var(t2, b)
            tt2 = type(t2)
        while tt2 is Var or tt2 is FreshVar:
            v = b.get(t2)
            if v is None:
                break
            t2 = v
            tt2 = type(t2)
        if t1 is t2:
            return True
        if tt1 is Expr or tt1 is Call:
            n = _try_eval(t1, b)
            if n is not None:
                t1, tt1 = n, float
        if tt2 is Expr or tt2 is Call:
            n = _try_eval(t2, b)
            if n is not None:
                t2, tt2 = n, float
        if tt1 is AnnotVar:
            # unbound X[annots]: the other side must carry the annotations; X takes it whole
            if tt2 is Var or tt2 is FreshVar:
                b[t2] = t1.var
                trail.append(t2)
                return True
            if tt2 is AnnotVar:
                b[t1.var] = t2.var
                trail.append(t1.var)
                return True
            if tt2 is not Struct or not unify_annots(t1.annots, t1.atail, t2.annots, b, trail):
                return False
            b[t1.var] = t2
            trail.append(t1.var)
            return True
        if tt2 is AnnotVar:
            if tt1 is Var or tt1 is FreshVar:
                b[t1] = t2.var
                trail.append(t1)
                return True
            if tt1 is not Struct:
                return False
            b[t2.var] = t1
            trail.append(t2.var)
            return True
        if tt1 is Var or tt1 is FreshVar:
            if tt1 is Var and tt2 is Var and t2.name > t1.name:
                # two code variables: the one with the smaller name stays (Jason's order)
                b[t2] = t1
                trail.append(t2)
                return True
            b[t1] = t2
            trail.append(t1)
            return True
        if tt2 is Var or tt2 is FreshVar:
            b[t2] = t1
            trail.append(t2)
            return True
        if tt1 is float:
            return tt2 is float and (t1 == t2 or (t1 != t1 and t2 != t2))  # noqa: PLR0124
        if tt1 is str:
            return tt2 is str and t1 == t2
        if tt1 is Struct:
            if (
                tt2 is not Struct
                or t1.functor != t2.functor
                or t1.neg != t2.neg
                or len(t1.args) != len(t2.args)
                or t1.ns != t2.ns
            ):
                return False
            if (t1.annots or t1.atail is not None) and not unify_annots(
                t1.annots, t1.atail, t2.annots, b, trail
            ):
                return False
            args1, args2 = t1.args, t2.args
            n = len(args1)
            if n == 0:
                return True
            for i in range(n - 1):
                if not unify(args1[i], args2[i], b, trail):
                    return False
            t1, t2 = args1[n - 1], args2[n - 1]
            continue
        if tt1 is Cons:
            if tt2 is not Cons:
                return False
            if not unify(t1.head, t2.head, b, trail):
                return False
            t1, t2 = t1.tail, t2.tail
            continue
        if t1 is NIL:
            return t2 is NIL
        if tt1 is Expr:
            if tt2 is not Expr or t1.op != t2.op:
                return False
            if (t1.right is None) != (t2.right is None):
                return False
            if t1.right is None:
                t1, t2 = t1.left, t2.left
                continue
            if not unify(t1.left, t2.left, b, trail):
                return False
            t1, t2 = t1.right, t2.right
            continue
        if tt1 is Call:
            if tt2 is not Call or t1.name != t2.name or len(t1.args) != len(t2.args):
                return False
            return all(unify(x, y, b, trail) for x, y in zip(t1.args, t2.args))
        from apxform.interpreter.codeterms import unify_code_terms

        return unify_code_terms(t1, t2, b, trail)


def _resolve_annot_var(t: AnnotVar, b: Bindings) -> Term:
    """``X[annots]`` with ``X`` bound: the literal with the annotations added; else ``t``."""
    value = deref(t.var, b)
    if type(value) is Var or type(value) is FreshVar:
        return t
    if type(value) is not Struct:
        return value
    annots = value.annots
    for a in t.annots:
        annots = add_annot(annots, apply(a, b))
    return value.with_annots(annots, value.atail)


def unify_annots(
    pattern: tuple[Term, ...], ptail: Var | None, data: tuple[Term, ...], b: Bindings, trail: list[Var]
) -> bool:
    """``pattern`` ⊆ ``data`` (first solution, with backtracking); binds ``ptail`` to the rest."""
    mark = len(trail)
    for _ in iter_annots(pattern, ptail, data, b, trail):
        return True
    undo(b, trail, mark)
    return False


def iter_annots(
    pattern: tuple[Term, ...], ptail: Var | None, data: tuple[Term, ...], b: Bindings, trail: list[Var]
) -> Iterator[None]:
    """Every way ``pattern`` ⊆ ``data``: each pattern annotation takes a distinct data one.

    Yields with the bindings in place; undoes them before trying the next way.
    """
    if not pattern:
        if ptail is None:
            yield None
            return
        mark = len(trail)
        if unify(ptail, make_list(list(data)), b, trail):
            yield None
        undo(b, trail, mark)
        return
    n = len(pattern)
    if ptail is not None:
        # with a tail variable Jason matches once: each annotation takes its first match
        yield from _annots_with_tail(pattern, ptail, data, b, trail)
        return
    used = [False] * len(data)
    # explicit stack of (pattern index, next data index to try, trail mark)
    stack: list[list[int]] = [[0, 0, len(trail)]]
    while stack:
        frame = stack[-1]
        pi, di, mark = frame
        undo(b, trail, mark)
        if di > 0:
            used[di - 1] = False
        found = False
        while di < len(data):
            if not used[di]:
                m = len(trail)
                if unify(pattern[pi], data[di], b, trail):
                    found = True
                    break
                undo(b, trail, m)
            di += 1
        if not found:
            stack.pop()
            continue
        used[di] = True
        frame[1] = di + 1
        if pi + 1 < n:
            stack.append([pi + 1, 0, len(trail)])
            continue
        if ptail is None:
            yield None
        else:
            m = len(trail)
            rest = [d for d, u in zip(data, used) if not u]
            if unify(ptail, make_list(rest), b, trail):
                yield None
            undo(b, trail, m)
    return


def _annots_with_tail(
    pattern: tuple[Term, ...], ptail: Var, data: tuple[Term, ...], b: Bindings, trail: list[Var]
) -> Iterator[None]:
    mark = len(trail)
    used = [False] * len(data)
    for p in pattern:
        for i, d in enumerate(data):
            if used[i]:
                continue
            m = len(trail)
            if unify(p, d, b, trail):
                used[i] = True
                break
            undo(b, trail, m)
        else:
            undo(b, trail, mark)
            return
    if unify(ptail, make_list([d for d, u in zip(data, used) if not u]), b, trail):
        yield None
    undo(b, trail, mark)


# ---------------------------------------------------------------- substitution


def apply(t: Term, b: Bindings) -> Term:
    """``t`` with its bound variables replaced; ground arithmetic and functions evaluated."""
    tt = type(t)
    if tt is float or tt is str:
        return t
    if tt is Var or tt is FreshVar:
        v = b.get(t)
        if v is None:
            return t
        return apply(v, b)
    if tt is AnnotVar:
        r = _resolve_annot_var(t, b)
        if type(r) is AnnotVar:
            v = deref(t.var, b)
            return AnnotVar(v, tuple(apply(a, b) for a in t.annots), t.atail)
        return apply(r, b)
    if tt is Struct:
        if t.ground:
            return t
        atail = t.atail
        annots = t.annots
        if atail is not None:
            tail_value = deref(atail, b)
            if type(tail_value) is Var or type(tail_value) is FreshVar:
                atail = tail_value
            else:
                atail = None
                extra = []
                while type(tail_value) is Cons:
                    extra.append(apply(tail_value.head, b))
                    tail_value = deref(tail_value.tail, b)
                annots = annots + tuple(extra)
            new_annots: tuple[Term, ...] = ()
            for a in annots:
                new_annots = add_annot(new_annots, apply(a, b))
            annots = new_annots
        elif annots:
            applied = [apply(a, b) for a in annots]
            annots = ()
            for a in applied:
                annots = add_annot(annots, a)
        return Struct(t.functor, tuple([apply(a, b) for a in t.args]), annots, t.neg, t.ns, atail)
    if tt is Cons:
        if t.ground:
            return t
        items = []
        while type(t) is Cons:
            items.append(apply(t.head, b))
            t = deref(t.tail, b)
            if type(t) is Cons and t.ground:
                break
        tail = t if (type(t) is Cons or t is NIL) else apply(t, b)
        return make_list(items, tail)
    if tt is Expr:
        if t.op in ARITH_OPS:
            n = _try_eval(t, b)
            if n is not None:
                return n
        return Expr(t.op, apply(t.left, b), None if t.right is None else apply(t.right, b))
    if tt is Call:
        if (t.name, len(t.args)) in FUNCTIONS:
            n = _try_eval(t, b)
            if n is not None:
                return n
        return Call(t.name, tuple(apply(a, b) for a in t.args))
    if t is NIL:
        return t
    from apxform.interpreter.codeterms import apply_code_term

    return apply_code_term(t, b)


# ---------------------------------------------------------------- arithmetic


def _try_eval(t: Term, b: Bindings) -> float | None:
    try:
        return evaluate(t, b)
    except EvalError:
        return None


def evaluate(t: Term, b: Bindings) -> float:
    """The numeric value of an arithmetic term; non-numbers give NaN (Jason), unbound raises."""
    tt = type(t)
    if tt is float:
        return t
    if tt is Var or tt is FreshVar:
        v = deref(t, b)
        if type(v) is Var or type(v) is FreshVar:
            raise EvalError(f"variable {t.name} is unbound")
        return evaluate(v, b)
    if tt is Expr:
        op = t.op
        if op not in ARITH_OPS:
            raise EvalError(f"{op} is not arithmetic")
        x = t.left
        if type(x) is not float:
            if type(x) is Var or type(x) is FreshVar:
                x = deref(x, b)
            if type(x) is not float:
                x = evaluate(x, b)
        y = t.right
        if y is None:
            return -x if op == "-" else x
        if type(y) is not float:
            if type(y) is Var or type(y) is FreshVar:
                y = deref(y, b)
            if type(y) is not float:
                y = evaluate(y, b)
        if op == "+":
            return x + y
        if op == "-":
            return x - y
        return arith(op, x, y)
    if tt is Call:
        fn = FUNCTIONS.get((t.name, len(t.args)))
        if fn is None:
            raise EvalError(f"{t.name}/{len(t.args)} is not a function")
        result = fn(*[apply(a, b) for a in t.args])
        if type(result) is not float:
            raise EvalError(f"{t.name} gave no number")
        return result
    if tt is Struct or tt is str or tt is Cons or t is NIL:
        return math.nan
    raise EvalError("not a number")


def _java_int(x: float) -> int:
    """Java's ``(int)`` cast of a double: truncate, saturate, NaN is 0."""
    if x != x:  # noqa: PLR0124
        return 0
    if x >= 2147483647:
        return 2147483647
    if x <= -2147483648:
        return -2147483648
    return int(x)


def arith(op: str, x: float, y: float) -> float:
    """One arithmetic operation with Java double semantics."""
    if op == "+":
        return x + y
    if op == "-":
        return x - y
    if op == "*":
        return x * y
    if op == "/":
        if y == 0:
            if x == 0 or x != x:  # noqa: PLR0124
                return math.nan
            return math.copysign(math.inf, x) * math.copysign(1.0, y)
        return x / y
    if op == "div":
        a, c = _java_int(x), _java_int(y)
        if c == 0:
            raise EvalError("division by zero")
        q = abs(a) // abs(c)
        return float(q if (a >= 0) == (c >= 0) else -q)
    if op == "mod":
        if y == 0:
            return math.nan
        return math.fmod(x, y)
    if op == "**":
        try:
            return math.pow(x, y)
        except OverflowError:
            return math.inf
        except ValueError:
            return math.nan
    raise EvalError(f"unknown operator {op}")


def number_list(t: Term, b: Bindings) -> list[float]:
    """The numbers of a list term (for math.max([..]) and friends)."""
    out = []
    t = deref(t, b)
    while type(t) is Cons:
        out.append(evaluate(t.head, b))
        t = deref(t.tail, b)
    return out


def is_unbound(t: Term, b: Bindings) -> bool:
    """True when ``t`` dereferences to an unbound variable."""
    return _is_var(deref(t, b))

