"""Hypothesis strategies generating AgentSpeak ASTs across all node types.

Only trees that have a source form are generated: a body formula that is a
bare expression never begins with ``(``, ``{``, ``+`` or ``-`` (those start
a group, a code term or a belief update there), and strings hold no
backslashes (Jason keeps ``\\t`` as two characters, so not every string has a
source form). See docs/syntax.md.
"""

from __future__ import annotations

from hypothesis import strategies as st

from apxform.syntax.ast import (
    Belief,
    BinOp,
    Body,
    BodyLiteral,
    Directive,
    DirectiveBlock,
    For,
    Fork,
    If,
    InitialGoal,
    ListTerm,
    Literal,
    Number,
    Plan,
    Program,
    Rule,
    String,
    Trigger,
    UnOp,
    Var,
    While,
)
from apxform.syntax.printer import print_term

PLAIN_ATOMS = ["a", "b", "p", "q1", "x_y", "true", "false", "div", "mod", "begin", ".print",
               "lib.act", "math.max", "a.b"]
QUOTED_ATOMS = ["A b", "quoted", "", "x-y", "not"]
VARS = ["X", "Y", "_", "_x", "Abc", "T2"]
BINARY = ["|", "&", "<", "<=", ">", ">=", "==", "\\==", "=", "=..", "+", "-", "*", "/", "div",
          "mod", "**"]
BODY_OPS = ["!", "!!", "?", "+", "+<", "+>", "++", "-", "--", "-+"]

numbers = st.one_of(
    st.integers(min_value=-10**6, max_value=10**12),
    st.floats(allow_nan=False, allow_infinity=False, width=64),
).map(Number)
strings = st.text(alphabet=st.sampled_from(list("ab Z09'\"\n.,!{}()[]|&é")), max_size=8).map(String)


@st.composite
def functors(draw: st.DrawFn) -> tuple[str, bool]:
    if draw(st.booleans()):
        return draw(st.sampled_from(PLAIN_ATOMS)), False
    return draw(st.sampled_from(QUOTED_ATOMS)), True


def variables(annots: st.SearchStrategy | None = None) -> st.SearchStrategy[Var]:
    plain = st.sampled_from(VARS).map(Var)
    if annots is None:
        return plain
    return st.one_of(plain, st.builds(Var, st.sampled_from(VARS), annots,
                                      st.one_of(st.none(), plain)))


@st.composite
def literals(draw: st.DrawFn, terms: st.SearchStrategy, small: bool = False) -> Literal:
    functor, quoted = draw(functors())
    if functor == "" and not quoted:
        functor = "a"
    n = 0 if small else 3
    args = tuple(draw(st.lists(terms, max_size=n)))
    annots = tuple(draw(st.lists(terms, max_size=0 if small else 2)))
    tail = draw(st.one_of(st.none(), variables())) if annots and not small else None
    namespace = draw(st.sampled_from([None, None, None, "", "ns", "NS"]))
    return Literal(functor, args, annots, draw(st.booleans()), namespace, tail, quoted)


def _extend(inner: st.SearchStrategy) -> st.SearchStrategy:
    return st.one_of(
        literals(inner),
        st.builds(ListTerm, st.lists(inner, max_size=3).map(tuple)),
        st.builds(ListTerm, st.lists(inner, min_size=1, max_size=3).map(tuple),
                  st.one_of(variables(), st.builds(ListTerm))),
        st.builds(BinOp, st.sampled_from(BINARY), inner, inner),
        st.builds(UnOp, st.sampled_from(["not", "-", "+"]), inner),
        variables(st.lists(inner, min_size=1, max_size=2).map(tuple)),
    )


base_terms = st.one_of(numbers, strings, variables(), literals(st.nothing(), small=True))
terms = st.recursive(base_terms, _extend, max_leaves=8)


def _formula_start_ok(term: object) -> bool:
    return print_term(term)[:1] not in "(-+{"


def _body_literals(t: st.SearchStrategy) -> st.SearchStrategy[BodyLiteral]:
    return st.one_of(
        st.builds(BodyLiteral, st.sampled_from(BODY_OPS),
                  st.one_of(literals(t), variables(st.lists(t, min_size=1, max_size=1).map(tuple)))),
        st.builds(BodyLiteral, st.just(""), t.filter(_formula_start_ok)),
    )


def _bodies(formula: st.SearchStrategy) -> st.SearchStrategy[Body]:
    return st.lists(formula, max_size=3).map(lambda fs: Body(tuple(fs)))


def _extend_formulas(inner: st.SearchStrategy) -> st.SearchStrategy:
    body = _bodies(inner)
    return st.one_of(
        st.builds(If, st.lists(st.tuples(terms, body), min_size=1, max_size=3).map(tuple),
                  st.one_of(st.none(), body)),
        st.builds(While, terms, body),
        st.builds(For, terms, body),
        st.builds(Fork, st.sampled_from(["|&|", "|||"]),
                  st.lists(body, min_size=2, max_size=3).map(tuple)),
        body,
    )


formulas = st.recursive(_body_literals(terms), _extend_formulas, max_leaves=6)
bodies = _bodies(formulas)


@st.composite
def triggers(draw: st.DrawFn) -> Trigger:
    op = draw(st.sampled_from(["+", "-", "^"]))
    kind = draw(st.sampled_from(["achieve", "test", "belief"]))
    if op == "^" and kind == "belief":
        kind = "achieve"
    target = draw(st.one_of(literals(terms), variables()))
    return Trigger(op, kind, target)


labels = st.one_of(
    st.none(),
    literals(terms).filter(lambda lit: lit.functor != "" and lit.namespace is None
                           and not lit.negated),
    st.builds(Literal, st.just(""), st.just(()), st.lists(terms, min_size=1, max_size=2).map(tuple)),
)


@st.composite
def plans(draw: st.DrawFn, with_subplans: bool = True) -> Plan:
    subplans = None
    if with_subplans and draw(st.integers(0, 4)) == 0:
        subplans = tuple(draw(st.lists(plans(with_subplans=False), max_size=2)))
    return Plan(draw(triggers()), draw(st.one_of(st.none(), terms)), draw(bodies), draw(labels),
                draw(st.one_of(st.none(), terms)), subplans)


def _not_bare_trigger(plan: Plan) -> bool:
    # `{ +b }` reads as a trigger term: a plan term needs a label, context or body
    return bool(plan.label or plan.context or plan.goal_condition or plan.body.formulas)


code_terms = st.one_of(
    triggers(),
    plans(with_subplans=False).filter(_not_bare_trigger),
    bodies,
    st.builds(Rule, literals(terms), terms),
)
all_terms = st.one_of(terms, code_terms, st.builds(
    lambda f, t: Literal(f, (t,)), st.sampled_from([".add_plan", "p"]), code_terms))

items = st.one_of(
    literals(terms).map(Belief),
    st.builds(Rule, literals(terms), terms),
    st.builds(InitialGoal, literals(terms), st.sampled_from(["!", "!!"])),
    plans(),
    st.builds(Directive, st.sampled_from(["include", "apply_ap", "x"]),
              st.lists(terms, max_size=2).map(tuple)),
)
programs = st.lists(
    st.one_of(items, st.builds(DirectiveBlock, st.sampled_from(["namespace", "ap"]),
                                st.lists(terms, max_size=1).map(tuple),
                                st.lists(items, max_size=3).map(tuple))),
    max_size=5,
).map(lambda xs: Program(tuple(xs)))
