"""Search-and-rescue experiment benchmarks, each beside a baseline measured in the same run.

1. One mission per scenario row kind (in-process back-end): wall time beside the
   mission's own (virtual) duration, i.e. the speed-up, and beside the target
   of 2 s per mission of about two minutes.
2. The same mission over the MAVLink back-end (real loopback sockets): wall time
   beside the in-process one (the price of the sockets and the protocol).
3. The full scenario 1 table (6 rows x 5 runs) with ``--jobs`` workers beside
   the same table on one process, and beside the 60 s target on 2 cores.

Run: ``.venv/bin/python benchmarks/experiments.py [--quick] [--jobs 2]``.
"""

from __future__ import annotations

import argparse
import time

from apxform.experiments.runner import plan_tasks, run_mission, run_tasks
from apxform.experiments.scenarios import SCENARIO1, SCENARIOS


def missions(quick: bool) -> None:
    """Benchmarks 1 and 2."""
    cases = [("scenario1", 1), ("scenario1", 3), ("scenario2", 5), ("scenario3", 7)]
    if quick:
        cases = cases[:2]
    print("1-2. one mission: wall time, speed-up, MAVLink beside in-process")
    print(f"{'mission':16} {'mission s':>9} {'inproc s':>9} {'cpu s':>6} {'speed-up':>9} "
          f"{'mavlink s':>9} {'cpu s':>6} {'ratio':>6}")  # fmt: skip
    for name, experiment in cases:
        scenario = SCENARIOS[name]
        row = scenario.row(experiment)
        cpu = time.process_time()
        inproc = run_mission(scenario, row, 1)
        inproc_cpu = time.process_time() - cpu
        cpu = time.process_time()
        mav = run_mission(scenario, row, 1, backend="mavlink")
        mav_cpu = time.process_time() - cpu
        print(
            f"{name + ' #' + str(experiment):16} {inproc.mission_ms / 1000:9.1f} "
            f"{inproc.wall_s:9.2f} {inproc_cpu:6.2f} {inproc.mission_ms / 1000 / inproc.wall_s:8.0f}x "
            f"{mav.wall_s:9.2f} {mav_cpu:6.2f} {mav.wall_s / inproc.wall_s:5.1f}x"
        )
    print("   target: <= 2 s wall per in-process mission of about 2 minutes\n")


def table(jobs: int, quick: bool) -> None:
    """Benchmark 3."""
    runs = 1 if quick else 5
    tasks = plan_tasks(SCENARIO1, runs, 0, "inprocess")
    started = time.perf_counter()
    run_tasks(tasks, jobs=1)
    serial = time.perf_counter() - started
    started = time.perf_counter()
    run_tasks(tasks, jobs=jobs)
    parallel = time.perf_counter() - started
    print(f"3. scenario 1 table, {len(tasks)} missions")
    print(f"   1 process: {serial:6.1f} s    {jobs} processes: {parallel:6.1f} s    "
          f"ratio {serial / parallel:4.2f}x")  # fmt: skip
    print("   target: <= 60 s for 6 rows x 5 runs on 2 cores")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer missions")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    missions(args.quick)
    table(args.jobs, args.quick)


if __name__ == "__main__":
    main()
