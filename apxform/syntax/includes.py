"""Resolve ``{ include("f.asl") }`` directives: read the files, parse them, attach them.

A file is looked up relative to the including file, then in each ``-I``
include path, in order. A missing file or an include cycle is a located error
at the directive.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Sequence
from pathlib import Path

from apxform.syntax.ast import Directive, DirectiveBlock, Program, String
from apxform.syntax.errors import Diagnostic, DiagnosticError, error

__all__ = ["load_program", "read_source", "resolve_includes"]


def read_source(path: str | os.PathLike[str], span: object = None) -> str:
    """The UTF-8 text of ``path``; unreadable files are a located error (at ``span`` if given)."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise DiagnosticError([error(f"file not found: {os.fspath(path)}", span)]) from None
    except UnicodeDecodeError as exc:
        raise DiagnosticError([error(f"{os.fspath(path)} is not UTF-8 text: {exc.reason}",
                                     span)]) from None
    except OSError as exc:
        raise DiagnosticError([error(f"cannot read {os.fspath(path)}: {exc.strerror}",
                                     span)]) from None


def load_program(path: str | os.PathLike[str],
                 include_paths: Sequence[str | os.PathLike[str]] = ()) -> Program:
    """Parse the file at ``path`` and, recursively, every file it includes."""
    from apxform.syntax.parser import parse_program

    file = os.fspath(path)
    program = parse_program(read_source(file), file)
    return resolve_includes(program, include_paths, (os.path.realpath(file),))


def _find(name: str, including: str, include_paths: Sequence[str | os.PathLike[str]]
          ) -> Path | None:
    candidates = [Path(including).parent / name] if including != "<string>" else [Path(name)]
    candidates += [Path(p) / name for p in include_paths]
    for candidate in candidates:
        if candidate.is_file():
            return candidate
    return None


def resolve_includes(program: Program, include_paths: Sequence[str | os.PathLike[str]] = (),
                     chain: tuple[str, ...] = ()) -> Program:
    """``program`` with ``Directive.included`` set for every include, recursively.

    ``chain`` holds the real paths of the files being included (cycle detection).
    """
    from apxform.syntax.parser import parse_program

    diagnostics: list[Diagnostic] = []

    def resolve(items: tuple) -> tuple:
        out = []
        for item in items:
            if type(item) is DirectiveBlock:
                item = dataclasses.replace(item, items=resolve(item.items))
            elif type(item) is Directive and item.name == "include":
                item = include(item)
            out.append(item)
        return tuple(out)

    def include(directive: Directive) -> Directive:
        if not directive.args or type(directive.args[0]) is not String:
            diagnostics.append(error("include needs a file name string: { include(\"f.asl\") }",
                                     directive.span))
            return directive
        name = directive.args[0].value
        found = _find(name, program.file, include_paths)
        if found is None:
            where = ", ".join([str(Path(program.file).parent)] + [os.fspath(p) for p in include_paths])
            diagnostics.append(error(f"included file not found: {name}", directive.span,
                                     notes=(f"looked in: {where}",)))
            return directive
        real = os.path.realpath(found)
        if real in chain:
            cycle = " -> ".join([*chain, real])
            diagnostics.append(error(f"include cycle: {name} is already being included",
                                     directive.span, notes=(cycle,)))
            return directive
        try:
            included = parse_program(read_source(found, directive.span), os.fspath(found))
            included = resolve_includes(included, include_paths, (*chain, real))
        except DiagnosticError as exc:
            diagnostics.extend(exc.diagnostics)
            return directive
        return dataclasses.replace(directive, included=included)

    items = resolve(program.items)
    if diagnostics:
        raise DiagnosticError(diagnostics)
    return dataclasses.replace(program, items=items)
