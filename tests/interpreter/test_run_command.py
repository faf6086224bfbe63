"""``apxform run``: Jason-style output, trace, located errors with exit status 2."""

from __future__ import annotations

import pathlib

from click.testing import CliRunner

from apxform.commands.run import run


def write(tmp_path: pathlib.Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_prints_like_jason_with_the_agent_name(tmp_path: pathlib.Path) -> None:
    src = write(tmp_path, "bob.asl", '!g.\n+!g <- .print("hi ", 1.5); .stopMAS.\n')
    result = CliRunner().invoke(run, [src])
    assert result.exit_code == 0
    assert result.output == "[bob] hi 1.5\n"


def test_trace_lists_plan_and_print(tmp_path: pathlib.Path) -> None:
    src = write(tmp_path, "ag.asl", "!g.\n@p1 +!g <- .print(x).\n")
    result = CliRunner().invoke(run, ["--trace", src])
    assert result.exit_code == 0
    assert result.output.splitlines() == [
        "1622548800000 ag plan #0 @p1 +!g[source(self)]",
        "1622548800000 ag print x",
    ]


def test_unknown_internal_action_is_a_located_error(tmp_path: pathlib.Path) -> None:
    src = write(tmp_path, "ag.asl", "!g.\n+!g <- .nope.\n")
    result = CliRunner().invoke(run, [src])
    assert result.exit_code == 2
    assert "ag.asl:2:8: error: unknown internal action or function '.nope'" in result.output
    assert "Traceback" not in result.output


def test_runaway_recursion_stops_with_a_clear_error(tmp_path: pathlib.Path) -> None:
    src = write(tmp_path, "ag.asl", "!g(0).\n+!g(N) <- !g(N + 1); .print(N).\n")
    result = CliRunner().invoke(run, [src])
    assert result.exit_code == 2
    assert "intention depth exceeded 10000" in result.output


def test_cycle_limit(tmp_path: pathlib.Path) -> None:
    src = write(tmp_path, "ag.asl", "!g.\n+!g <- !g.\n")
    result = CliRunner().invoke(run, ["--max-cycles", "500", src])
    assert result.exit_code == 2
    assert "stopped after 500 reasoning cycles" in result.output


def test_mas2j_copies_and_options(tmp_path: pathlib.Path) -> None:
    write(tmp_path, "w.asl", "+!hello : n(N) <- .my_name(M); .print(M, \" \", N).\n")
    proj = write(tmp_path, "p.mas2j",
                 'MAS p { agents: w w.asl [beliefs="n(7)", goals="hello"] #2; }\n')
    result = CliRunner().invoke(run, [proj])
    assert result.exit_code == 0
    assert sorted(result.output.splitlines()) == ["[w1] w1 7", "[w2] w2 7"]


def test_mas2j_environment_names_a_python_class(tmp_path: pathlib.Path) -> None:
    write(tmp_path, "a.asl", "!g.\n+!g <- move(north); .print(moved); .stopMAS.\n")
    proj = write(tmp_path, "p.mas2j", "MAS p {\n environment: apxform.interpreter.logging_env.LoggingEnvironment\n"
                                      " agents: a a.asl;\n}\n")
    result = CliRunner().invoke(run, [proj])
    assert result.exit_code == 0
    assert result.output == "[a] moved\n"


def test_without_environment_actions_fail(tmp_path: pathlib.Path) -> None:
    src = write(tmp_path, "a.asl", "!g.\n+!g <- move(north); .print(never).\n-!g[error(E)] <- .print(E).\n")
    result = CliRunner().invoke(run, [src])
    assert result.output == "[a] action_failed\n"
