"""Converters between AST terms (``apxform.syntax.ast``) and runtime terms.

``to_runtime`` runs once per term at load time; ``to_ast`` turns ground runtime
terms back into AST nodes for the environment protocol (actions), and
``percept_to_runtime`` does the reverse for percepts.
"""

from __future__ import annotations

from apxform.interpreter.terms import (
    NIL,
    AnnotVar,
    Call,
    CodeTerm,
    Cons,
    Expr,
    Struct,
    Term,
    Var,
    sort_annots,
)
from apxform.syntax import ast

Scope = dict[str, Var]
"""Variable name -> template variable, one per plan, rule or clause."""

_CODE_KINDS = {ast.Plan: "plan", ast.Trigger: "trigger", ast.Body: "body", ast.Rule: "rule"}


def functor_text(lit: ast.Literal) -> str:
    """The runtime functor: Jason keeps the quotes of a quoted atom."""
    if getattr(lit, "quoted", False):
        return "'" + lit.functor + "'"
    return lit.functor


def is_call(lit: ast.Literal) -> bool:
    """True when ``lit`` names an internal action or function (``.print``, ``math.max``)."""
    return "." in lit.functor and not getattr(lit, "quoted", False)


def _namespace(ns: str | None, block_ns: str | None, formula: bool) -> str | None:
    if ns is None:
        return block_ns if formula else None
    if ns == "":
        return block_ns
    if ns == "default":
        return None
    return ns


def to_runtime(t: ast.Term, scope: Scope, block_ns: str | None = None, formula: bool = False) -> Term:
    """Convert an AST term. ``formula`` marks a literal at formula level (namespace applies)."""
    tt = type(t)
    if tt is ast.Number:
        return float(t.value)
    if tt is ast.String:
        return t.value
    if tt is ast.Var:
        if t.name == "_":
            v: Var = Var("_")
        else:
            v = scope.get(t.name)  # type: ignore[assignment]
            if v is None:
                v = Var(t.name)
                scope[t.name] = v
        tail = getattr(t, "annots_tail", None)
        if t.annots or tail is not None:
            annots = sort_annots([to_runtime(a, scope, block_ns) for a in t.annots])
            return AnnotVar(v, annots, to_runtime(tail, scope) if tail is not None else None)
        return v
    if tt is ast.Literal:
        args = tuple(to_runtime(a, scope, block_ns) for a in t.args)
        if is_call(t):
            return Call(t.functor, args)
        annots = sort_annots([to_runtime(a, scope, block_ns) for a in t.annots])
        tail = getattr(t, "annots_tail", None)
        atail = to_runtime(tail, scope) if tail is not None else None
        ns = _namespace(t.namespace, block_ns, formula)
        return Struct(functor_text(t), args, annots, t.negated, ns, atail)
    if tt is ast.ListTerm:
        out: Term = NIL if t.tail is None else to_runtime(t.tail, scope, block_ns)
        for item in reversed(t.items):
            out = Cons(to_runtime(item, scope, block_ns), out)
        return out
    if tt is ast.BinOp:
        logical = t.op in ("&", "|")
        return Expr(
            t.op,
            to_runtime(t.left, scope, block_ns, formula and logical),
            to_runtime(t.right, scope, block_ns, formula and logical),
        )
    if tt is ast.UnOp:
        if t.op == "not":
            return Expr("not", to_runtime(t.operand, scope, block_ns, formula))
        operand = to_runtime(t.operand, scope, block_ns)
        if t.op == "-" and type(operand) is float:
            return -operand
        if t.op == "+" and type(operand) is float:
            return operand
        return Expr(t.op, operand)
    kind = _CODE_KINDS.get(tt)
    if kind is not None:
        names = code_variables(t)
        subst: dict[str, Term] = {}
        # the term's variables are the enclosing code's variables (Jason)
        for name in sorted(names):
            if name not in scope:
                scope[name] = Var(name)
            subst[name] = scope[name]
        return CodeTerm(kind, t, subst)
    raise TypeError(f"cannot convert {t!r}")


def code_variables(t: object) -> set[str]:
    """Names of the variables that occur in an AST subtree."""
    out: set[str] = set()
    stack = [t]
    while stack:
        node = stack.pop()
        if type(node) is ast.Var:
            if node.name != "_":
                out.add(node.name)
            stack.extend(node.annots)
            continue
        if isinstance(node, tuple):
            stack.extend(node)
            continue
        slots = getattr(type(node), "__slots__", None)
        if slots is None or isinstance(node, (str, int, float, bool)) or node is None:
            continue
        for name in slots:
            if name in ("span", "included"):
                continue
            stack.append(getattr(node, name, None))
    return out


# ---------------------------------------------------------------- runtime -> AST


def to_ast(t: Term) -> ast.Term:
    """A runtime term as an AST term (unbound variables become ``ast.Var``)."""
    tt = type(t)
    if tt is float:
        return ast.Number(int(t) if t.is_integer() and abs(t) < 2**63 else t)
    if tt is str:
        return ast.String(t)
    if tt is Struct:
        functor = t.functor
        quoted = len(functor) >= 2 and functor[0] == "'" and functor[-1] == "'"
        if quoted:
            functor = functor[1:-1]
        return ast.Literal(
            functor,
            tuple(to_ast(a) for a in t.args),
            tuple(to_ast(a) for a in t.annots),
            t.neg,
            t.ns,
            quoted=quoted,
        )
    if tt is Cons or t is NIL:
        items = []
        while type(t) is Cons:
            items.append(to_ast(t.head))
            t = t.tail
        return ast.ListTerm(tuple(items), None if t is NIL else to_ast(t))
    if isinstance(t, Var):
        return ast.Var(t.name)
    if tt is AnnotVar:
        return ast.Var(t.var.name, tuple(to_ast(a) for a in t.annots))
    if tt is Expr:
        if t.right is None:
            return ast.UnOp(t.op, to_ast(t.left))
        return ast.BinOp(t.op, to_ast(t.left), to_ast(t.right))
    if tt is Call:
        return ast.Literal(t.name, tuple(to_ast(a) for a in t.args))
    if tt is CodeTerm:
        return t.ast
    raise TypeError(f"cannot convert {t!r}")


def percept_to_runtime(lit: ast.Literal) -> Struct:
    """An environment's AST literal as a runtime literal (no variables expected)."""
    out = to_runtime(lit, {})
    if type(out) is not Struct:
        raise TypeError(f"a percept must be a literal, not {lit!r}")
    return out
