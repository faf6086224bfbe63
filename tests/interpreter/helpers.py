"""Shared by the interpreter tests: run one agent and collect what it prints."""

from __future__ import annotations

from apxform.interpreter.mas import Mas
from apxform.syntax.parser import parse_program


def printed(src: str, max_cycles: int = 10_000) -> list[str]:
    """The ``.print`` lines of agent ``ag`` running ``src`` to the end."""
    lines: list[str] = []
    mas = Mas(output=lambda a, t: lines.append(t))
    mas.add_agent("ag", parse_program(src))
    mas.run(max_cycles=max_cycles)
    return lines
