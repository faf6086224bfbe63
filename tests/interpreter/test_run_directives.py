"""``apxform run`` honours a program's own AP directives and the project's transport."""

from __future__ import annotations

import pathlib

from click.testing import CliRunner

from apxform.cli import cli

AGENT = """!g.
+!g : b[ap(10)] <- .print(yes).
+!g <- .print(no).
+?b[ap] <- +b[lu(1)]; .print(looked).
{ apply_ap }
"""


def invoke(*args: str) -> tuple[int, str]:
    result = CliRunner().invoke(cli, ["run", *args])
    return result.exit_code, result.output


def write(tmp_path: pathlib.Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_mas2j_apply_ap_directive_selects_the_approach(tmp_path: pathlib.Path) -> None:
    write(tmp_path, "ag.asl", AGENT)
    project = write(
        tmp_path,
        "p.mas2j",
        "MAS p { agents: ag; directives: apply_ap = active_perception.Directive3; }",
    )
    code, output = invoke(project)
    assert code == 0
    assert output.splitlines() == ["[ag] looked", "[ag] yes"]


def test_apply_ap_without_an_approach_is_a_located_error(tmp_path: pathlib.Path) -> None:
    agent = write(tmp_path, "ag.asl", AGENT)
    code, output = invoke(agent)
    assert code == 2
    assert "ag.asl:5:1: error: { apply_ap } needs an approach" in output


def test_ap_block_runs_rewritten_without_flags(tmp_path: pathlib.Path) -> None:
    text = "{ begin ap(2) }\n" + AGENT.replace("{ apply_ap }\n", "") + "{ end }\n"
    code, output = invoke(write(tmp_path, "ag.asl", text))
    assert code == 0
    assert output.splitlines() == ["[ag] looked", "[ag] yes"]


def test_program_without_ap_directives_runs_unchanged(tmp_path: pathlib.Path) -> None:
    code, output = invoke(write(tmp_path, "ag.asl", AGENT.replace("{ apply_ap }\n", "")))
    assert code == 0
    # No rewrite: the context is queried with its ap annotation and fails.
    assert output.splitlines() == ["[ag] no"]


class Deaf:
    """An environment whose transport delivers nothing."""

    def start(self, agents: object, clock: object) -> None: ...

    def act(self, agent: str, action: object, done: object) -> None: ...

    def perceive(self, agent: str) -> list[object]:
        return []

    def step(self, now: float) -> None: ...

    def next_wakeup(self) -> None:
        return None

    def stop(self) -> None: ...

    def transport(self, message: object, mas: object) -> bool:
        return False


def test_the_environment_transport_filters_messages(tmp_path: pathlib.Path) -> None:
    write(tmp_path, "a.asl", '!s.\n+!s <- .send(b, tell, hello); .print(sent).\n')
    write(tmp_path, "b.asl", '+hello[source(A)] <- .print("heard ", A).\n')
    agents = "agents: a; b;"
    open_project = write(tmp_path, "open.mas2j", f"MAS o {{ {agents} }}")
    deaf_project = write(
        tmp_path,
        "deaf.mas2j",
        f"MAS d {{ environment: tests.interpreter.test_run_directives.Deaf {agents} }}",
    )
    assert sorted(invoke(open_project)[1].splitlines()) == ["[a] sent", "[b] heard a"]
    assert invoke(deaf_project)[1].splitlines() == ["[a] sent"]


def test_an_unknown_mas2j_directive_is_refused(tmp_path: pathlib.Path) -> None:
    write(tmp_path, "ag.asl", AGENT)
    project = write(
        tmp_path, "p.mas2j", "MAS p { agents: ag; directives: apply_ap = active_perception.Directive9; }"
    )
    code, output = invoke(project)
    assert code == 2
    assert "apply_ap = active_perception.Directive9 is not active_perception.Directive1..5" in output
