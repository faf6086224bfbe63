"""Plans, triggers, bodies and rules used as terms (``{ ... }``).

A :class:`~apxform.interpreter.terms.CodeTerm` keeps its AST and the values
of the enclosing code's variables; it prints in Jason's form (control
statements as ``.if_then_else``, ``.loop``, ``.foreach``, ``.fork``), unifies
component-wise (label, trigger, context, body) and compiles into a plan for
``.add_plan`` and ``+{ ... }``.
"""

from __future__ import annotations

from typing import Any

from apxform.interpreter.convert import to_runtime
from apxform.interpreter.terms import CodeTerm, Struct, Term, Var, format_term
from apxform.syntax import ast

_SIGN = {"achieve": "!", "test": "?", "belief": ""}


def _scope(ct: CodeTerm) -> dict[str, Any]:
    return dict(ct.subst)


def _rt(node: Any, scope: dict[str, Any]) -> Term:
    return to_runtime(node, scope)


def format_code_term(ct: CodeTerm) -> str:
    """Jason's printed form of a code term, in braces."""
    scope = _scope(ct)
    return "{ " + _format_code(ct.kind, ct.ast, scope) + " }"


def _format_code(kind: str, node: Any, scope: dict[str, Any]) -> str:
    if kind == "plan":
        return _format_plan(node, scope)
    if kind == "trigger":
        return _format_trigger(node, scope)
    if kind == "body":
        return _format_body(node, scope)
    return format_term(_rt(node.head, scope)) + " :- " + format_term(_rt(node.body, scope))


def _format_trigger(t: ast.Trigger, scope: dict[str, Any]) -> str:
    return t.op + _SIGN[t.type] + format_term(_rt(t.literal, scope))


def _format_plan(p: ast.Plan, scope: dict[str, Any]) -> str:
    out = ""
    if p.label is not None:
        out += "@" + format_term(_rt(p.label, scope)) + " "
    out += _format_trigger(p.trigger, scope)
    if p.context is not None:
        out += " : " + format_term(_rt(p.context, scope))
    if p.body.formulas:
        out += " <- " + _format_body(p.body, scope)
    return out


def _format_body(b: ast.Body, scope: dict[str, Any]) -> str:
    return "; ".join(_format_formula(f, scope) for f in _flatten(b))


def _flatten(b: ast.Body) -> list[Any]:
    out: list[Any] = []
    for f in b.formulas:
        if type(f) is ast.Body and len(f.formulas) == 1:
            out.extend(_flatten(f))
        else:
            out.append(f)
    return out


def _format_formula(f: Any, scope: dict[str, Any]) -> str:
    tf = type(f)
    if tf is ast.BodyLiteral:
        op = "+" if f.op == "+<" else f.op
        return op + format_term(_rt(f.term, scope))
    if tf is ast.If:
        return _format_if(list(f.branches), f.else_body, scope)
    if tf is ast.While:
        return f".loop({format_term(_rt(f.condition, scope))},{_format_body(f.body, scope)})"
    if tf is ast.For:
        return f".foreach({format_term(_rt(f.condition, scope))},{_format_body(f.body, scope)})"
    if tf is ast.Fork:
        kind = "and" if f.op == "|&|" else "or"
        return f".fork({kind}," + ",".join(_format_body(b, scope) for b in f.branches) + ")"
    if tf is ast.Body:
        return _format_body(f, scope)
    return str(f)


def _format_if(branches: list[tuple[Any, ast.Body]], else_body: ast.Body | None, scope: dict[str, Any]) -> str:
    cond, body = branches[0]
    text = f".if_then_else({format_term(_rt(cond, scope))},{_format_body(body, scope)}"
    if len(branches) > 1:
        text += "," + _format_if(branches[1:], else_body, scope)
    elif else_body is not None:
        text += "," + _format_body(else_body, scope)
    return text + ")"


# ---------------------------------------------------------------- apply and unify


def apply_code_term(ct: Any, b: dict) -> Any:
    """The code term with the enclosing variables' current values."""
    if type(ct) is not CodeTerm:
        return ct
    from apxform.interpreter.unify import apply

    return CodeTerm(ct.kind, ct.ast, {k: apply(v, b) for k, v in ct.subst.items()})


def parts(ct: CodeTerm) -> list[Term]:
    """Runtime components for unification."""
    if ct._parts is not None:
        return ct._parts
    scope = _scope(ct)
    node = ct.ast
    if ct.kind == "plan":
        label = _rt(node.label, scope) if node.label is not None else Struct("")
        trig = _trigger_term(node.trigger, scope)
        context = _rt(node.context, scope) if node.context is not None else Struct("true")
        body = _body_part(node.body, scope, ct.subst)
        out = [label, trig, context, body]
    elif ct.kind == "trigger":
        out = [_trigger_term(node, scope)]
    elif ct.kind == "rule":
        out = [_rt(node.head, scope), _rt(node.body, scope)]
    else:
        out = [_body_part(node, scope, ct.subst)]
    ct._parts = out
    return out


def _trigger_term(t: ast.Trigger, scope: dict[str, Any]) -> Term:
    lit = _rt(t.literal, scope)
    return Struct("trigger", (Struct(t.op + t.type), lit))


def _body_part(body: ast.Body, scope: dict[str, Any], subst: dict[str, Term]) -> Term:
    forms = body.formulas
    if len(forms) == 1 and type(forms[0]) is ast.BodyLiteral and forms[0].op == "" \
            and type(forms[0].term) is ast.Var:
        return _rt(forms[0].term, scope)
    return CodeTerm("body", body, dict(subst))


def unify_code_terms(t1: Any, t2: Any, b: dict, trail: list) -> bool:
    """Unify two code terms component by component."""
    if type(t1) is not CodeTerm or type(t2) is not CodeTerm or t1.kind != t2.kind:
        return False
    from apxform.interpreter.unify import unify

    if t1.kind == "body" and t1.ast == t2.ast:
        return True
    p1, p2 = parts(t1), parts(t2)
    if t1.kind == "body":
        return format_code_term(t1) == format_code_term(t2)
    return all(unify(x, y, b, trail) for x, y in zip(p1, p2))


# ---------------------------------------------------------------- plans from terms


def plan_from_term(term: Any) -> ast.Plan | None:
    """The AST plan of a plan term or a string holding a plan."""
    if type(term) is CodeTerm and term.kind == "plan":
        return term.ast
    if type(term) is str:
        from apxform.syntax.parser import parse_plan

        return parse_plan(term)
    return None


def compile_plan_term(agent: Any, term: Any) -> Any:
    """Compile a plan term (values of the enclosing variables substituted)."""
    from apxform.interpreter.loader import Compiler

    node = plan_from_term(term)
    if node is None:
        return None
    compiler = Compiler("<plan term>")
    subst = term.subst if type(term) is CodeTerm else {}
    preset = {k: v for k, v in subst.items() if not isinstance(v, Var)}
    return compiler.plan_with_scope(node, preset)


def add_plan_term(agent: Any, term: Any, source: Any, at_end: bool = True) -> bool:
    """``.add_plan``: add one plan (or each plan of a list)."""
    from apxform.interpreter.terms import list_items

    items = list_items(term)
    if items is not None:
        return all(add_plan_term(agent, t, source, at_end) for t in items)
    plan = compile_plan_term(agent, term)
    if plan is None:
        return False
    agent.pl.add(plan, at_end)
    return True


def body_steps(agent: Any, term: CodeTerm) -> Any:
    """Compile a body term into steps (a variable bound to ``{ a; b }`` run as a formula)."""
    from apxform.interpreter.loader import Compiler

    compiler = Compiler("<body term>")
    preset = {k: v for k, v in term.subst.items() if not isinstance(v, Var)}
    return compiler.body(term.ast, preset, None)
