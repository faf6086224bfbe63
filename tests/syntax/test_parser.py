"""Expected ASTs for the tricky constructs, includes, and .mas2j projects."""

from __future__ import annotations

from pathlib import Path

import pytest

from apxform.syntax.ast import (
    BinOp,
    Body,
    BodyLiteral,
    Directive,
    Fork,
    If,
    ListTerm,
    Literal,
    Number,
    Plan,
    Rule,
    String,
    Trigger,
    UnOp,
    Var,
    atom,
)
from apxform.syntax.errors import DiagnosticError
from apxform.syntax.mas2j import parse_mas2j
from apxform.syntax.parser import parse_body, parse_file, parse_plan, parse_program, parse_term

X, Y, Z, T = Var("X"), Var("Y"), Var("Z"), Var("T")


@pytest.mark.parametrize(("text", "tree"), [
    ("-2**2", BinOp("**", Number(-2), Number(2))),
    ("-(2**2)", UnOp("-", BinOp("**", Number(2), Number(2)))),
    ("2**3**2", BinOp("**", Number(2), BinOp("**", Number(3), Number(2)))),
    ("-X ** 2", BinOp("**", UnOp("-", X), Number(2))),
    ("10 - 3 - 2", BinOp("-", BinOp("-", Number(10), Number(3)), Number(2))),
    ("2 + 3 * 4", BinOp("+", Number(2), BinOp("*", Number(3), Number(4)))),
    ("7 div 2 mod 3", BinOp("mod", BinOp("div", Number(7), Number(2)), Number(3))),
    ("a & b | c", BinOp("|", BinOp("&", atom("a"), atom("b")), atom("c"))),
    ("a | b | c", BinOp("|", atom("a"), BinOp("|", atom("b"), atom("c")))),
    ("not a & b", BinOp("&", UnOp("not", atom("a")), atom("b"))),
    ("not X > 1", UnOp("not", BinOp(">", X, Number(1)))),
    ("X + 1 > Y * 2", BinOp(">", BinOp("+", X, Number(1)), BinOp("*", Y, Number(2)))),
    ("X =.. L", BinOp("=..", X, Var("L"))),
    ("3 - -2", BinOp("-", Number(3), Number(-2))),
    ("[A,B|T]", ListTerm((Var("A"), Var("B")), T)),
    ("[H|T]", ListTerm((Var("H"),), T)),
    ("[a | b]", ListTerm((atom("a"),), atom("b"))),
    ("[]", ListTerm()),
    ("X[ap(T)]", Var("X", (Literal("ap", (T,)),))),
    ("X[a|R]", Var("X", (atom("a"),), Var("R"))),
    ("_", Var("_")),
    ("_x", Var("_x")),
    ("1.5e3", Number(1500.0)),
    (".5", Number(0.5)),
    ("'A b'", Literal("A b", quoted=True)),
    ('"a\\"b\\nc\\td"', String('a"b\nc\\td')),
    ("math.max(L)", Literal("math.max", (Var("L"),))),
    (".count(b(_))", Literal(".count", (Literal("b", (Var("_"),)),))),
    ("a.b", atom("a.b")),
    ("ns::~p(1)[a]", Literal("p", (Number(1),), (atom("a"),), True, "ns")),
    ("NS::p", Literal("p", namespace="NS")),
    ("::p", Literal("p", namespace="")),
    ("{ +b }", Trigger("+", "belief", atom("b"))),
    ("{ +!g(X) }", Trigger("+", "achieve", Literal("g", (X,)))),
    ("{ p :- q }", Rule(atom("p"), atom("q"))),
    ("{ a; !b }", Body((BodyLiteral("", atom("a")), BodyLiteral("!", atom("b"))))),
    ("{ +b; }", Body((BodyLiteral("+", atom("b")),))),
    ("{ }", Body()),
    ("{ @l +!g : c <- a }", Plan(Trigger("+", "achieve", atom("g")), atom("c"),
                                 Body((BodyLiteral("", atom("a")),)), atom("l"))),
])
def test_term_parses_to_the_expected_tree(text: str, tree: object) -> None:
    assert parse_term(text) == tree


def test_relational_operators_do_not_associate() -> None:
    with pytest.raises(DiagnosticError):
        parse_term("X < Y < Z")


def test_dot_after_atoms_follows_jason_lexing() -> None:
    # `a.b.` is the belief `a.b`; `b(1).b(2).` is an error in Jason as here
    assert parse_program("a.b.").items[0].literal == atom("a.b")
    assert [i.literal for i in parse_program("b(1). b(2).").items] == [
        Literal("b", (Number(1),)), Literal("b", (Number(2),))]
    with pytest.raises(DiagnosticError):
        parse_program("b(1).b(2).")


def test_elif_chain_builds_one_if_with_ordered_branches() -> None:
    body = parse_body("if (X > 2) { a } elif (X > 1) { b } elif (X > 0) { c } else { d }")
    (stmt,) = body.formulas
    assert isinstance(stmt, If)
    assert [cond for cond, _ in stmt.branches] == [
        BinOp(">", X, Number(2)), BinOp(">", X, Number(1)), BinOp(">", X, Number(0))]
    assert [b.formulas[0].term for _, b in stmt.branches] == [atom("a"), atom("b"), atom("c")]
    assert stmt.else_body == Body((BodyLiteral("", atom("d")),))


def test_forks_flatten_same_operator_and_nest_mixed_ones() -> None:
    (fork,) = parse_body("!a |&| !b |&| (c; d)").formulas
    assert fork == Fork("|&|", (Body((BodyLiteral("!", atom("a")),)),
                                Body((BodyLiteral("!", atom("b")),)),
                                Body((BodyLiteral("", atom("c")), BodyLiteral("", atom("d"))))))
    (mixed,) = parse_body("!a |&| !b ||| !c").formulas
    assert mixed.op == "|||" and isinstance(mixed.branches[0].formulas[0], Fork)


def test_body_operators_and_formula_kinds() -> None:
    body = parse_body("!g; !!g; ?g; +b; +<b; +>b; ++b; -b; --b; -+b; X > 1; .print(1); V; (a; b)")
    ops = [f.op for f in body.formulas[:-1]]
    assert ops == ["!", "!!", "?", "+", "+<", "+>", "++", "-", "--", "-+", "", "", ""]
    assert body.formulas[-1] == Body((BodyLiteral("", atom("a")), BodyLiteral("", atom("b"))))


def test_plan_parts_and_subplans() -> None:
    plan = parse_plan("@l[atomic] +!g(X) : c(X) <: done <- a { +e <- f. }")
    assert plan.label == Literal("l", annots=(atom("atomic"),))
    assert plan.goal_condition == atom("done")
    assert plan.subplans == (Plan(Trigger("+", "belief", atom("e")), None,
                                  Body((BodyLiteral("", atom("f")),))),)
    assert parse_plan("@[atomic] -!_ <- true.").label == Literal("", annots=(atom("atomic"),))
    assert parse_plan("+!G.").trigger == Trigger("+", "achieve", Var("G"))


def test_spans_give_line_and_column_of_each_component() -> None:
    program = parse_program("b(1).\n  +!g <- a;\n     !h.\n", "x.asl")
    plan = program.items[1]
    assert str(plan.span) == "x.asl:2:3"
    assert (plan.span.end_line, plan.span.end_column) == (3, 9)
    assert str(plan.body.formulas[1].span) == "x.asl:3:6"


# ---------------------------------------------------------------- includes


def test_includes_resolve_relative_to_the_file_then_include_paths(tmp_path: Path) -> None:
    (tmp_path / "lib").mkdir()
    (tmp_path / "other").mkdir()
    (tmp_path / "main.asl").write_text('{ include("a.asl") }\n{ include("c.asl") }\n')
    (tmp_path / "a.asl").write_text('{ include("lib/b.asl") }\na.\n')
    (tmp_path / "lib" / "b.asl").write_text("b.\n")
    (tmp_path / "other" / "c.asl").write_text("c.\n")
    program = parse_file(tmp_path / "main.asl", [tmp_path / "other"])
    first, second = program.items
    assert isinstance(first, Directive) and first.included is not None
    assert first.included.items[1].literal == atom("a")
    assert first.included.items[0].included.items[0].literal == atom("b")
    assert second.included.items[0].literal == atom("c")


def test_missing_include_is_a_located_error(tmp_path: Path) -> None:
    (tmp_path / "main.asl").write_text('b.\n  { include("nope.asl") }\n')
    with pytest.raises(DiagnosticError) as caught:
        parse_file(tmp_path / "main.asl")
    (diagnostic,) = caught.value.diagnostics
    assert "nope.asl" in diagnostic.message
    assert (diagnostic.span.line, diagnostic.span.column) == (2, 3)


def test_include_cycle_is_a_located_error(tmp_path: Path) -> None:
    (tmp_path / "a.asl").write_text('{ include("b.asl") }\n')
    (tmp_path / "b.asl").write_text('x.\n{ include("a.asl") }\n')
    with pytest.raises(DiagnosticError) as caught:
        parse_file(tmp_path / "a.asl")
    (diagnostic,) = caught.value.diagnostics
    assert "cycle" in diagnostic.message and diagnostic.span.file.endswith("b.asl")
    assert diagnostic.span.line == 2


def test_syntax_error_in_included_file_is_located_there(tmp_path: Path) -> None:
    (tmp_path / "a.asl").write_text('{ include("b.asl") }\n')
    (tmp_path / "b.asl").write_text("x(.\n")
    with pytest.raises(DiagnosticError) as caught:
        parse_file(tmp_path / "a.asl")
    assert caught.value.diagnostics[0].span.file.endswith("b.asl")


def test_missing_file_is_a_diagnostic(tmp_path: Path) -> None:
    with pytest.raises(DiagnosticError):
        parse_file(tmp_path / "absent.asl")


# ---------------------------------------------------------------- mas2j

MAS = """// project
MAS uav {
    infrastructure: Centralised
    environment: my.Env(1, "x")
    agents:
        a1 file.asl [beliefs="b(1)", verbose=2] agentArchClass my.Arch agentClass my.Ag #3;
        bob;
        carl "src/carl.asl" at host1;
    directives: apply_ap = active_perception.Directive3; other = x.Y;
    aslSourcePath: "src/asl"; "lib";
}
"""


def test_mas2j_project_is_read() -> None:
    project = parse_mas2j(MAS, "uav.mas2j")
    assert project.name == "uav"
    assert project.infrastructure == "Centralised"
    assert project.environment == 'my.Env(1, "x")'
    a1, bob, carl = project.agents
    assert (a1.name, a1.source, a1.count) == ("a1", "file.asl", 3)
    assert a1.options == {"beliefs": "b(1)", "verbose": "2"}
    assert (a1.arch, a1.ag_class) == ("my.Arch", "my.Ag")
    assert (bob.source, bob.count) == ("bob.asl", 1)
    assert (carl.source, carl.host) == ("src/carl.asl", "host1")
    assert project.directives == {"apply_ap": "active_perception.Directive3", "other": "x.Y"}
    assert project.asl_source_path == ["src/asl", "lib"]
    assert str(a1.span) == "uav.mas2j:6:9"


@pytest.mark.parametrize(("text", "line", "column", "expected"), [
    ("MAS x {\n agents: a b.asl\n}", 3, 1, "';' to end the agent declaration"),
    ("MAS x {\n agents: a [beliefs] ;\n}", 2, 20, "'=' and the option's value"),
    ("MAS {", 1, 5, "the system's name"),
    ("MAS x {\n foo: 1\n}", 2, 2, "a section such as 'agents:'"),
    ("MAS x {\n agents: a #x;\n}", 2, 13, ""),
])
def test_mas2j_errors_are_located(text: str, line: int, column: int, expected: str) -> None:
    with pytest.raises(DiagnosticError) as caught:
        parse_mas2j(text, "p.mas2j")
    diagnostic = caught.value.diagnostics[0]
    assert (diagnostic.span.line, diagnostic.span.column) == (line, column)
    assert expected in ", ".join(diagnostic.expected)
