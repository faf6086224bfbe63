"""Benchmark of the rewrite: a ~1 MB program end to end, side by side with parsing alone.

    .venv/bin/python benchmarks/transform.py [--size-kb 1000] [--repeat 3]

Prints, for the same generated program in the same run (CPU seconds): read+parse,
the rewrite alone, printing, and the whole pipeline, with the rewrite's share of
the parse time (target: the rewrite adds at most 50 %); then the wall time of
the whole `apxform` command on a 10 KB agent (target: at most 0.15 s) next to
a bare `python -c pass` start.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

GOAL = """\
// goal {i}: three plans, AP literals with and without lifetimes, a failure plan
+!patrol{i}(Area) : obstacle{i}(Area, D)[ap(500)] & D < 10 & battery(B) & B > 20
    <- turn(Area);
       !patrol{i}(Area).
+!patrol{i}(Area) : clear{i}(Area)[ap] & not busy{i}(Area)[ap(2000)]
    <- forward(Area);
       if (done(Area)) {{ !!report{i}(Area) }} else {{ !patrol{i}(Area) }}.
+!patrol{i}(_)
    <- .print("nothing to do").
-!patrol{i}(Area)[error(E)]
    <- .print("failed ", Area, E).
+?obstacle{i}(A, _)[ap] <- sonar(A).
+?clear{i}(A)[ap] <- look(A).
+?busy{i}(A)[ap] <- ask(A).
+!report{i}(A) <- .send(base, tell, done(A)).
"""


def program(size: int) -> str:
    """A program of at least ``size`` bytes: initial goals, then goals as in GOAL."""
    parts = ["battery(100).\n"]
    total = len(parts[0])
    i = 0
    while total < size:
        chunk = f"!patrol{i}(a{i}).\n" + GOAL.format(i=i)
        parts.append(chunk)
        total += len(chunk)
        i += 1
    return "".join(parts)


def best(stages: dict[str, Callable[[], object]], repeat: int) -> dict[str, float]:
    """The fastest of ``repeat`` runs of each stage, in CPU seconds of this process.

    CPU time, not wall time: on a shared machine the wall time of a stage swings
    with the load, the CPU it needs much less. The stages run in turn, round after
    round, so a change of load touches all of them alike.
    """
    times: dict[str, list[float]] = {name: [] for name in stages}
    for _ in range(repeat):
        for name, function in stages.items():
            start = time.process_time()
            function()
            times[name].append(time.process_time() - start)
    return {name: min(values) for name, values in times.items()}


def pipeline(path: Path, repeat: int) -> dict[str, float]:
    """Seconds for each stage on the file at ``path``."""
    from apxform.directives import Options, rewrite
    from apxform.syntax.parser import parse_program
    from apxform.syntax.printer import print_program

    options = Options.preset(3)
    parsed = parse_program(path.read_text(), str(path))
    rewritten = rewrite(parsed, options).program
    return best(
        {
            "read+parse": lambda: parse_program(path.read_text(), str(path)),
            "rewrite": lambda: rewrite(parsed, options),
            "print": lambda: print_program(rewritten),
            "end to end": lambda: print_program(
                rewrite(parse_program(path.read_text(), str(path)), options).program
            ),
        },
        repeat,
    )


def command_wall(path: Path, repeat: int) -> tuple[float, float]:
    """(whole command, bare interpreter start): median wall seconds of ``repeat`` runs."""
    apxform = [sys.executable, "-m", "apxform.cli", "--approach", "3", str(path)]
    bare = [sys.executable, "-c", "pass"]

    # as an installed command runs: with bytecode caches (a shell that sets
    # PYTHONDONTWRITEBYTECODE would otherwise recompile every module on every run)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}

    def wall(command: list[str]) -> float:
        times = []
        for _ in range(repeat):
            start = time.perf_counter()
            subprocess.run(command, check=True, capture_output=True, cwd=ROOT, env=env)
            times.append(time.perf_counter() - start)
        return statistics.median(times)

    wall(apxform)  # warm the parse-table and bytecode caches and the OS file cache
    return wall(apxform), wall(bare)


def main() -> int:
    """Run both measurements and print the tables."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size-kb", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        big = Path(folder) / "big.asl"
        big.write_text(program(args.size_kb * 1000))
        small = Path(folder) / "small.asl"
        small.write_text(program(10_000))
        stages = pipeline(big, args.repeat)
        parse = stages["read+parse"]
        size = big.stat().st_size / 1e6
        load = " ".join(f"{x:.2f}" for x in os.getloadavg())
        print(f"program: {size:.2f} MB, approach 3, CPU seconds, best of {args.repeat}")
        print(f"load average: {load}")
        print(f"{'stage':<12} {'seconds':>9} {'x parse':>8}")
        for name, seconds in stages.items():
            print(f"{name:<12} {seconds:9.3f} {seconds / parse:8.2f}")
        share = stages["rewrite"] / parse
        verdict = "ok" if share <= 0.5 else "over"
        print(f"rewrite adds {share:.0%} to the parse time (target <= 50 %): {verdict}")
        whole, bare = command_wall(small, max(args.repeat, 5))
        verdict = "ok" if whole <= 0.15 else "over"
        print(f"\ncommand on a {small.stat().st_size / 1e3:.1f} KB agent (median wall):")
        print(f"{'apxform -a 3':<14} {whole:6.3f} s   (target <= 0.150 s: {verdict})")
        print(f"{'python -c pass':<14} {bare:6.3f} s   ({whole / bare:.1f}x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
