"""The long equivalence run: every generated program checked under every combination.

    python -m tests.ap.long_run --annotation beliefs --programs 2000 --out long-beliefs.json

Each program is generated once (the strategies of ``tests/ap/strategies.py``),
parsed once, then run on the direct cycle and, rewritten, on the plain cycle for
each of the 16 combinations of its annotation, alternating the freshness
runtime program by program. Unlike the pytest property it does not stop at the
first difference: it counts them per combination and keeps the first few, and it
rewrites ``--out`` as it goes, so an interrupted run still has a record.
``APXFORM_HYPOTHESIS_EXAMPLES`` gives the default number of programs.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from typing import Any

from hypothesis import HealthCheck, Phase, given, seed, settings

from apxform.directives import all_valid_options

from .harness import compare, parse_case
from .strategies import Case, cases

RUNTIMES = ("internal-action", "portable")


def main(argv: list[str] | None = None) -> int:
    """Run the programs; exit 1 when any combination behaved differently."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--annotation", choices=("beliefs", "plans"), required=True)
    parser.add_argument(
        "--programs", type=int, default=int(os.environ.get("APXFORM_HYPOTHESIS_EXAMPLES", "2000"))
    )
    parser.add_argument("--seed", type=int, default=20261213)
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    combos = [o for o in all_valid_options() if o.annotation == args.annotation]
    record: dict[str, Any] = {
        "annotation": args.annotation,
        "seed": args.seed,
        "programs": 0,
        "started": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
        "combinations": {o.describe(): {"checked": 0, "differ": 0, "examples": []} for o in combos},
    }

    def save() -> None:
        record["elapsed_s"] = round(time.time() - start, 1)
        with open(args.out + ".tmp", "w", encoding="utf-8") as f:
            json.dump(record, f, indent=1)
        os.replace(args.out + ".tmp", args.out)

    @seed(args.seed)
    @settings(
        max_examples=args.programs,
        derandomize=False,
        database=None,
        deadline=None,
        phases=[Phase.generate],
        suppress_health_check=list(HealthCheck),
    )
    @given(cases(annotation=args.annotation))
    def check(case: Case) -> None:
        number = record["programs"]
        runtime = RUNTIMES[number % 2]
        parsed = parse_case(case)
        for options in combos:
            entry = record["combinations"][options.describe()]
            entry["checked"] += 1
            try:
                difference = compare(case, options, runtime, parsed)
            except Exception as exc:  # noqa: BLE001 - a crash is a difference worth keeping
                difference = f"error: {exc!r}"
            if difference is not None:
                entry["differ"] += 1
                if len(entry["examples"]) < 3:
                    entry["examples"].append(
                        {"runtime": runtime, "difference": difference, "case": case.describe()}
                    )
        record["programs"] = number + 1
        if record["programs"] % 25 == 0:
            save()

    start = time.time()
    check()
    record["finished"] = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())
    save()
    differ = sum(c["differ"] for c in record["combinations"].values())
    print(f"{args.annotation}: {record['programs']} programs x {len(combos)} combinations, "
          f"{differ} differences, {record['elapsed_s']} s")
    return 1 if differ else 0


if __name__ == "__main__":
    raise SystemExit(main())
