"""``apxform run``: run agents on the reference interpreter.

Prints ``.print`` output as Jason does (``[agent] text``); ``--trace`` prints the
structured trace instead. Syntax and load errors are rendered with their
location and exit with status 2; a runaway program (cycle limit, intention
depth) stops with a clear message and status 2 too.
"""

from __future__ import annotations

import os
import sys
from typing import Any

import click

from apxform.syntax.errors import DiagnosticError, render


def _fail(diagnostics: list[Any]) -> None:
    for d in diagnostics:
        source = None
        if d.span is not None and os.path.exists(str(d.span.file)):
            with open(d.span.file, encoding="utf-8") as f:
                source = f.read()
        click.echo(render(d, source), err=True)
    sys.exit(2)


def _transformer(approach: int | None) -> Any:
    if approach is None:
        return None
    from apxform.directives import rewrite
    from apxform.directives.options import Options

    options = Options.preset(approach)

    def transform(program: Any) -> Any:
        result = rewrite(program, options)
        errors = [d for d in result.diagnostics if d.severity == "error"]
        if errors:
            raise DiagnosticError(errors)
        for d in result.diagnostics:
            click.echo(render(d, program.source), err=True)
        return result.program

    return transform


@click.command()
@click.argument("source", type=click.Path(exists=True, dir_okay=False))
@click.option("--approach", type=click.IntRange(1, 5), default=None,
              help="Rewrite with active-perception approach N (1-5) before running.")
@click.option("--max-cycles", type=int, default=5_000_000, show_default=True,
              help="Stop with an error after this many reasoning cycles.")
@click.option("--trace", "show_trace", is_flag=True, help="Print the structured trace.")
@click.option("--vehicle", "vehicles", multiple=True,
              help="MAVLink URL of each agent's vehicle ('sim' = built-in simulated vehicle).")
@click.option("-I", "include_paths", multiple=True, type=click.Path(file_okay=False),
              help="Directory searched by { include(...) }.")
@click.option("--wall-clock", is_flag=True, help="Use real time instead of the virtual clock.")
def run(source: str, approach: int | None, max_cycles: int, show_trace: bool,
        vehicles: tuple[str, ...], include_paths: tuple[str, ...], wall_clock: bool) -> None:
    """Run SOURCE (an agent .asl, named after the file, or a .mas2j project)."""
    from apxform.interpreter.clock import VirtualClock, WallClock
    from apxform.interpreter.cycle import RunawayError
    from apxform.interpreter.project import (
        build_mas,
        environment_from_project,
        specs_from_asl,
        specs_from_mas2j,
    )
    from apxform.interpreter.trace import Trace

    sys.setrecursionlimit(max(sys.getrecursionlimit(), 20_000))
    transform = _transformer(approach)
    project = None
    try:
        if source.endswith(".mas2j"):
            project, specs = specs_from_mas2j(source, include_paths, transform)
        else:
            specs = specs_from_asl(source, include_paths)
            if transform is not None:
                specs = [type(s)(s.name, transform(s.program), s.beliefs, s.goals) for s in specs]
    except DiagnosticError as e:
        _fail(e.diagnostics)
        return
    clock = WallClock() if wall_clock else VirtualClock()
    env = None
    names = [s.name for s in specs]
    env_name = getattr(project, "environment", None) or ""
    if vehicles or "mavlink" in env_name.lower():
        from apxform.mavlink.bridge import create_environment

        env = create_environment(list(vehicles) or ["sim"], names, clock)
    elif project is not None:
        env = environment_from_project(project)
    trace = Trace() if show_trace else None
    output = (lambda agent, text: None) if show_trace else _print_line
    try:
        mas = build_mas(specs, clock=clock, env=env, output=output, trace=trace)
        mas.run(max_cycles=max_cycles)
    except DiagnosticError as e:
        _fail(e.diagnostics)
    except RunawayError as e:
        click.echo(f"error: {e}", err=True)
        sys.exit(2)
    finally:
        if trace is not None:
            for line in trace.lines():
                click.echo(line)


def _print_line(agent: str, text: str) -> None:
    click.echo(f"[{agent}] {text}")
