"""Annotate every post of an AP goal so it reaches the rewritten plans.

``!g`` and ``!!g`` become ``!g[ap]`` (grouped) or ``!g[ap,l_1]`` (individual)
wherever they are: plan bodies, ``if``/``elif``/``else``/``while``/``for``
bodies, ``|&|``/``|||`` branches, plan terms given as arguments
(``.add_plan({+!h <- !g})``) and initial goals. Goals that arrive without the
annotation (``.send(A, achieve, g)``, ``!G``) are caught by the bare entry plan
of :mod:`apxform.directives.shapes` instead.

>>> from apxform.syntax.parser import parse_body
>>> from apxform.syntax.printer import print_term
>>> from apxform.syntax.ast import Literal
>>> entry = {(False, "g", 0): (Literal("ap"),)}
>>> print_term(rewrite_goal_posts(parse_body("if (c) { !!g } else { !g }"), entry))
'if (c) { !!g[ap] } else { !g[ap] }'
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

from apxform.directives.terms import relit, with_annots
from apxform.syntax.ast import (
    Body,
    BodyLiteral,
    For,
    Fork,
    If,
    InitialGoal,
    ListTerm,
    Literal,
    Plan,
    Rule,
    Trigger,
    While,
)

#: goal indicator -> the annotations its posts get
EntryAnnots = dict[tuple[bool, str, int], tuple[Literal, ...]]


def goal_key(literal: Literal) -> tuple[bool, str, int]:
    """How goals are grouped: Jason's predicate indicator (the namespace kept in the functor)."""
    functor = (
        literal.functor if literal.namespace is None else f"{literal.namespace}::{literal.functor}"
    )
    return (literal.negated, functor, literal.arity)


def rewrite_goal_posts(node, entry: EntryAnnots):
    """``node`` with every ``!g``/``!!g`` of a goal in ``entry`` annotated; same object if none."""
    if isinstance(node, Body):
        formulas = tuple(rewrite_goal_posts(f, entry) for f in node.formulas)
        return node if _same(formulas, node.formulas) else Body(formulas)
    if isinstance(node, BodyLiteral):
        term = node.term
        if node.op in ("!", "!!") and isinstance(term, Literal) and goal_key(term) in entry:
            return BodyLiteral(node.op, with_annots(term, *entry[goal_key(term)]))
        new = rewrite_goal_posts(term, entry)
        return node if new is term else BodyLiteral(node.op, new)
    if isinstance(node, If):
        branches = tuple((c, rewrite_goal_posts(b, entry)) for c, b in node.branches)
        else_body = None if node.else_body is None else rewrite_goal_posts(node.else_body, entry)
        if (
            all(a[1] is b[1] for a, b in zip(branches, node.branches))
            and else_body is node.else_body
        ):
            return node
        return If(branches, else_body)
    if isinstance(node, (While, For)):
        body = rewrite_goal_posts(node.body, entry)
        return node if body is node.body else type(node)(node.condition, body)
    if isinstance(node, Fork):
        branches = tuple(rewrite_goal_posts(b, entry) for b in node.branches)
        return node if _same(branches, node.branches) else Fork(node.op, branches)
    if isinstance(node, Plan):
        if not any(goal_key(post) in entry for post in goal_posts(node)):
            return node  # the common case, found without rebuilding anything
        body = rewrite_goal_posts(node.body, entry)
        subplans = node.subplans
        if subplans is not None:
            subplans = tuple(rewrite_goal_posts(p, entry) for p in subplans)
        if body is node.body and subplans is node.subplans:
            return node
        # the span stays so the printer keeps the comments written before the plan
        return dataclasses.replace(node, body=body, subplans=subplans)
    if isinstance(node, Literal):
        args = tuple(rewrite_goal_posts(a, entry) for a in node.args)
        return node if _same(args, node.args) else relit(node, args, node.annots, node.annots_tail)
    if isinstance(node, ListTerm):
        items = tuple(rewrite_goal_posts(i, entry) for i in node.items)
        return node if _same(items, node.items) else ListTerm(items, node.tail)
    if isinstance(node, (Rule, Trigger)):
        return node
    return node


def goal_posts(node: object) -> Iterator[Literal]:
    """The literals of every ``!g``/``!!g`` in a body, plan terms included."""
    kind = type(node)
    if kind is Body:
        for formula in node.formulas:
            yield from goal_posts(formula)
    elif kind is BodyLiteral:
        term = node.term
        if node.op in ("!", "!!") and type(term) is Literal:
            yield term
        elif type(term) is Literal and term.args:
            for arg in term.args:
                yield from goal_posts(arg)
    elif kind is If:
        for _, body in node.branches:
            yield from goal_posts(body)
        if node.else_body is not None:
            yield from goal_posts(node.else_body)
    elif kind is While or kind is For:
        yield from goal_posts(node.body)
    elif kind is Fork:
        for body in node.branches:
            yield from goal_posts(body)
    elif kind is Plan:
        yield from goal_posts(node.body)
        for plan in node.subplans or ():
            yield from goal_posts(plan)
    elif kind is Literal:
        for arg in node.args:
            yield from goal_posts(arg)
    elif kind is ListTerm:
        for item in node.items:
            yield from goal_posts(item)


def rewrite_initial_goal(goal: InitialGoal, entry: EntryAnnots) -> InitialGoal:
    """``!g.`` becomes ``!g[ap].`` (or ``!g[ap,l_1].``) when ``g`` is an AP goal."""
    key = goal_key(goal.literal)
    if key not in entry:
        return goal
    return InitialGoal(with_annots(goal.literal, *entry[key]), goal.op, span=goal.span)


def _same(new: tuple, old: tuple) -> bool:
    return all(a is b for a, b in zip(new, old))
