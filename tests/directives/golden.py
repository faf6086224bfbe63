"""Golden files: ``golden/<case>/input.asl`` and one expected output per approach and runtime.

Expected files are ``approach<N>.asl`` (runtime ``internal-action``) and
``approach<N>.portable.asl``; a case the rewrite refuses has ``approach<N>.err``
with the rendered diagnostics instead. Regenerate after an intended change with

    .venv/bin/python tests/directives/golden.py --update

and review the result as a diff (a golden change is a commit of its own).
``tests/directives/test_golden.py`` compares and shows a unified diff.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "golden"
APPROACHES = (1, 2, 3, 4, 5)
RUNTIMES = {"internal-action": "", "portable": ".portable"}


def cases() -> list[Path]:
    """Every case folder, sorted."""
    return sorted(p for p in GOLDEN.iterdir() if (p / "input.asl").is_file())


def render_case(case: Path, approach: int, runtime: str) -> tuple[str, str]:
    """(file name, expected text) for one case, approach and runtime."""
    from apxform.directives import Options, rewrite
    from apxform.syntax.errors import DiagnosticError, render
    from apxform.syntax.parser import parse_program
    from apxform.syntax.printer import print_program

    source = (case / "input.asl").read_text(encoding="utf-8")
    name = f"{case.name}/input.asl"
    stem = f"approach{approach}{RUNTIMES[runtime]}"
    try:
        result = rewrite(parse_program(source, name), Options.preset(approach), runtime)
    except DiagnosticError as exc:
        return f"{stem}.err", "".join(render(d, source) + "\n" for d in exc.diagnostics)
    return f"{stem}.asl", print_program(result.program)


def expected_files(case: Path) -> dict[str, str]:
    """Every expected file of a case, freshly computed."""
    files = {}
    for approach in APPROACHES:
        for runtime in RUNTIMES:
            name, text = render_case(case, approach, runtime)
            files[name] = text
    return files


def update() -> int:
    """Rewrite every expected file; remove stale ones."""
    for case in cases():
        fresh = expected_files(case)
        for old in case.glob("approach*"):
            if old.name not in fresh:
                old.unlink()
        for name, text in fresh.items():
            (case / name).write_text(text, encoding="utf-8")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Command line: ``--update`` rewrites the expected files."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--update", action="store_true", help="rewrite the expected files")
    args = parser.parse_args(argv)
    if not args.update:
        parser.print_help()
        return 2
    return update()


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    sys.exit(main())
