"""The mission's agents: ``examples/sar/``, set to a table row's lifetimes and approach.

The example agents carry the thesis's usual lifetimes (``victim_position``
5000 ms, ``range`` 1000 ms in the scout and 5000 ms in the rescuers). A row
of Tables 5.7–5.9 varies them, so :func:`with_lifetimes` rewrites the ``ap(T)``
annotations of the named beliefs (a tree-to-tree pass, like the directives),
then :func:`mission_agents` applies the row's AP approach with
:func:`apxform.directives.rewrite`.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping
from functools import cache
from pathlib import Path

from apxform.directives import Options, rewrite
from apxform.experiments.scenarios import Row, Scenario
from apxform.interpreter.project import AgentSpec, specs_from_mas2j
from apxform.syntax.ast import Belief, Literal, Number, Program
from apxform.syntax.errors import DiagnosticError, error
from apxform.syntax.parser import parse_program

EXAMPLES_DIR = Path(__file__).resolve().parents[2] / "examples" / "sar"
"""Where the agents live in a source checkout."""
PACKAGED_DIR = Path(__file__).resolve().parents[1] / "examples" / "sar"
"""Where an installed wheel ships them (``pyproject.toml`` force-includes ``examples/sar``)."""


def agents_dir(override: str | os.PathLike[str] | None = None) -> Path:
    """The directory holding the SAR agents and ``.mas2j`` files: ``override``, else the
    source checkout's ``examples/sar``, else the copy shipped in the wheel, else
    ``examples/sar`` below the working directory."""
    candidates = (
        [Path(override)]
        if override is not None
        else [EXAMPLES_DIR, PACKAGED_DIR, Path("examples", "sar")]
    )
    for path in candidates:
        if (path / "scenario1.mas2j").is_file():
            return path.resolve()
    raise DiagnosticError(
        [
            error(
                f"the search-and-rescue agents are not in {candidates[0]} (give --agents DIR)", None
            )
        ]
    )


def _is_ap(term: object) -> bool:
    return isinstance(term, Literal) and term.functor == "ap" and len(term.args) <= 1


def _set_lifetime(literal: Literal, lifetimes: Mapping[str, int]) -> Literal:
    lifetime = lifetimes.get(literal.functor)
    if lifetime is None or not any(_is_ap(a) for a in literal.annots):
        return literal
    annots = tuple(
        Literal("ap", (Number(lifetime),), span=a.span) if _is_ap(a) else a  # type: ignore[union-attr]
        for a in literal.annots
    )
    return dataclasses.replace(literal, annots=annots)


def _map_literals(node: object, lifetimes: Mapping[str, int]) -> object:
    """``node`` with every literal's ``ap(T)`` set from ``lifetimes``; unchanged parts shared."""
    if isinstance(node, tuple):
        mapped = tuple(_map_literals(x, lifetimes) for x in node)
        return node if all(a is b for a, b in zip(mapped, node, strict=True)) else mapped
    if not dataclasses.is_dataclass(node) or isinstance(node, type):
        return node
    changes = {}
    for f in dataclasses.fields(node):
        if f.name in ("span", "included", "source"):
            continue
        value = getattr(node, f.name)
        new = _map_literals(value, lifetimes)
        if new is not value:
            changes[f.name] = new
    result = dataclasses.replace(node, **changes) if changes else node
    if isinstance(result, Literal):
        return _set_lifetime(result, lifetimes)
    return result


def with_lifetimes(program: Program, lifetimes: Mapping[str, int]) -> Program:
    """``program`` with the ``ap(T)`` annotation of each belief named in ``lifetimes`` set to it.

    >>> from apxform.syntax.parser import parse_program
    >>> from apxform.syntax.printer import print_program
    >>> p = parse_program("+!g : b[ap(5000)] & c[ap] <- a.")
    >>> print(print_program(with_lifetimes(p, {"b": 25000})).strip())
    +!g : b[ap(25000)] & c[ap] <- a.
    """
    mapped = _map_literals(program, lifetimes)
    assert isinstance(mapped, Program)
    return mapped


def with_beliefs(program: Program, beliefs: str) -> Program:
    """``program`` with each initial belief replaced by the one of ``beliefs`` (AgentSpeak
    text) with the same functor and arity; beliefs it does not have are added first.

    >>> from apxform.syntax.parser import parse_program
    >>> from apxform.syntax.printer import print_program
    >>> p = parse_program("a(1). b(2). !g.")
    >>> print(print_program(with_beliefs(p, "b(3).")).split())
    ['a(1).', 'b(3).', '!g.']
    """
    if not beliefs.strip():
        return program
    new = {
        item.literal.indicator: item
        for item in parse_program(beliefs, "<beliefs>").items
        if isinstance(item, Belief)
    }
    items = []
    for item in program.items:
        if isinstance(item, Belief) and item.literal.indicator in new:
            item = new.pop(item.literal.indicator)
        items.append(item)
    return dataclasses.replace(program, items=(*new.values(), *items), source=None)


def lifetimes_for(row: Row, role: str) -> dict[str, int]:
    """The lifetimes ``row`` gives the scout or a rescuer."""
    lifetimes: dict[str, int] = {}
    range_lifetime = row.scout_range_lifetime if role == "scout" else row.rescuer_range_lifetime
    if range_lifetime is not None:
        lifetimes["range"] = range_lifetime
    if row.victim_lifetime is not None and role == "rescuer":
        lifetimes["victim_position"] = row.victim_lifetime
    return lifetimes


def role_of(agent: str) -> str:
    """``scout`` or ``rescuer`` (``rescuer1``, ``rescuer2`` are copies of one declaration)."""
    return "scout" if agent.startswith("scout") else "rescuer"


def mission_agents(
    scenario: Scenario, row: Row, directory: str | os.PathLike[str] | None = None
) -> list[AgentSpec]:
    """The scout and rescuers for ``row``: the scenario's project, lifetimes set, AP applied."""
    return list(_mission_agents(scenario, row, str(agents_dir(directory))))


@cache
def _mission_agents(scenario: Scenario, row: Row, directory: str) -> tuple[AgentSpec, ...]:
    project = scenario.projects[1 if row.uses_ap else 0]
    _, specs = specs_from_mas2j(os.path.join(directory, project))
    rewritten: dict[str, Program] = {}
    result = []
    for spec in specs:
        role = role_of(spec.name)
        if role not in rewritten:
            program = spec.program
            if role == "scout":
                program = with_beliefs(program, scenario.scout_beliefs)
            if row.approach is not None:
                program = with_lifetimes(program, lifetimes_for(row, role))
                outcome = rewrite(program, Options.preset(row.approach))
                errors = [d for d in outcome.diagnostics if d.severity == "error"]
                if errors:
                    raise DiagnosticError(errors)
                program = outcome.program
            rewritten[role] = program
        result.append(dataclasses.replace(spec, program=rewritten[role]))
    return tuple(result)
