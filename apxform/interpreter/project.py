"""Building a :class:`~apxform.interpreter.mas.Mas` from a ``.asl`` file or a ``.mas2j`` project.

``#N`` copies of an agent are named ``name1`` .. ``nameN`` as in Jason;
``beliefs="..."`` and ``goals="..."`` options add initial beliefs and goals.
The ``environment:`` line may name an importable Python class
(``package.module:Class`` or ``package.module.Class``); it is instantiated
with no arguments.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from apxform.interpreter.mas import Mas
from apxform.syntax import ast
from apxform.syntax.errors import DiagnosticError, error


@dataclass(frozen=True, slots=True)
class AgentSpec:
    """One agent to create: its name, its program and extra initial beliefs/goals."""

    name: str
    program: ast.Program
    beliefs: tuple[ast.Literal, ...] = ()
    goals: tuple[ast.Literal, ...] = ()


def specs_from_asl(path: str, include_paths: tuple[str, ...] = ()) -> list[AgentSpec]:
    """A single agent named after the file (``ag`` for the conformance suite's convention)."""
    from apxform.syntax.parser import parse_file

    program = parse_file(path, include_paths=(os.path.dirname(path) or ".", *include_paths))
    name = os.path.splitext(os.path.basename(path))[0]
    return [AgentSpec(name, program)]


def _literals(text: str, file: str) -> tuple[ast.Literal, ...]:
    from apxform.syntax.parser import parse_term

    text = text.strip()
    if not text:
        return ()
    term = parse_term("[" + text + "]", file)
    return tuple(t for t in getattr(term, "items", ()) if type(t) is ast.Literal)


def specs_from_mas2j(path: str, include_paths: tuple[str, ...] = (),
                     transform: Callable[[ast.Program], ast.Program] | None = None) -> tuple[Any, list[AgentSpec]]:
    """The project and one spec per agent (copies expanded)."""
    from apxform.syntax.mas2j import parse_mas2j
    from apxform.syntax.parser import parse_file

    with open(path, encoding="utf-8") as f:
        project = parse_mas2j(f.read(), path)
    base = os.path.dirname(path) or "."
    dirs = [os.path.join(base, d) for d in project.asl_source_path] + [base]
    specs: list[AgentSpec] = []
    for decl in project.agents:
        source = decl.source or decl.name + ".asl"
        found = next((os.path.join(d, source) for d in dirs if os.path.exists(os.path.join(d, source))), None)
        if found is None:
            raise DiagnosticError([error(f"agent source '{source}' not found", decl.span)])
        program = parse_file(found, include_paths=(os.path.dirname(found), *include_paths))
        if transform is not None:
            program = transform(program)
        beliefs = _literals(decl.options.get("beliefs", ""), path)
        goals = _literals(decl.options.get("goals", ""), path)
        names = [decl.name] if decl.count <= 1 else [f"{decl.name}{i}" for i in range(1, decl.count + 1)]
        for name in names:
            specs.append(AgentSpec(name, program, beliefs, goals))
    return project, specs


def environment_from_project(project: Any) -> Any:
    """Instantiate the environment class a project names, if it is importable Python."""
    name = getattr(project, "environment", None)
    if not name:
        return None
    name = name.split("(")[0].strip()
    if ":" in name:
        module_name, attr = name.split(":", 1)
    else:
        module_name, _, attr = name.rpartition(".")
    if not module_name:
        return None
    try:
        module = importlib.import_module(module_name)
    except ImportError:
        return None
    cls = getattr(module, attr, None)
    return cls() if cls is not None else None


def build_mas(specs: list[AgentSpec], **kwargs: Any) -> Mas:
    """A MAS with one agent per spec."""
    mas = Mas(**kwargs)
    for s in specs:
        mas.add_agent(s.name, s.program, s.beliefs, s.goals)
    return mas
