"""Shared helpers for the directive tests: parse, rewrite, print."""

from __future__ import annotations

from apxform.directives import BarePosts, Options, RewriteResult, rewrite
from apxform.syntax.ast import Plan, Program
from apxform.syntax.parser import parse_program
from apxform.syntax.printer import print_program


def run(
    source: str,
    approach: int | Options = 3,
    runtime: str = "internal-action",
    entry_plans: str = "auto",
    project: BarePosts | None = None,
) -> RewriteResult:
    """Rewrite ``source`` with an approach number or explicit options."""
    options = Options.preset(approach) if isinstance(approach, int) else approach
    program = parse_program(source, "agent.asl")
    return rewrite(program, options, runtime, entry_plans=entry_plans, project=project)


def text(source: str, approach: int | Options = 3, runtime: str = "internal-action") -> str:
    """The rewritten source text."""
    return print_program(run(source, approach, runtime).program)


def flat(source: str) -> str:
    """``source`` with every run of whitespace made one space: layout-free comparisons."""
    return " ".join(source.split())


def plans(program: Program) -> list[Plan]:
    """The plans of ``program`` in load order (no blocks or includes in these tests)."""
    return [item for item in program.items if isinstance(item, Plan)]


def items_of(source: str) -> tuple:
    """Parsed items of ``source``: compared structurally (spans are ignored)."""
    return parse_program(source, "expected.asl").items
