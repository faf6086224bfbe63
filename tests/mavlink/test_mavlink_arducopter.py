"""Optional: ``apxform run`` flies the single-UAV example against a real ArduCopter SITL binary.

Set ``APXFORM_ARDUCOPTER=/path/to/arducopter`` (and, if the binary needs it,
``APXFORM_ARDUCOPTER_DEFAULTS=/path/to/Tools/autotest/default_params/copter.parm``;
``APXFORM_ARDUCOPTER_SPEEDUP``, default 5). Skipped otherwise, with the reason in
pytest's summary. Runs on the wall clock, as every real vehicle must; the
example retries GUIDED and arming while the EKF settles.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from apxform.mavlink.bridge import DEFAULT_HOME

BINARY = os.environ.get("APXFORM_ARDUCOPTER")
EXAMPLE = Path(__file__).parents[2] / "examples" / "single_uav" / "single_uav.mas2j"
INSTANCE = 7  # SITL ports move by 10 per instance: SERIAL0 on TCP 5760 + 70

pytestmark = pytest.mark.skipif(
    not BINARY,
    reason="set APXFORM_ARDUCOPTER=/path/to/arducopter to fly against a real ArduCopter SITL",
)


def test_the_example_flies_on_a_real_arducopter(tmp_path: Path) -> None:
    assert BINARY is not None
    command = [
        BINARY,
        "--model",
        "+",
        "--speedup",
        os.environ.get("APXFORM_ARDUCOPTER_SPEEDUP", "5"),
        f"-I{INSTANCE}",
        "--home",
        f"{DEFAULT_HOME.lat},{DEFAULT_HOME.lon},{DEFAULT_HOME.alt},0",
    ]
    defaults = os.environ.get("APXFORM_ARDUCOPTER_DEFAULTS")
    if defaults:
        command += ["--defaults", defaults]
    sitl = subprocess.Popen(
        command, cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT
    )
    try:
        time.sleep(2)  # SITL opens its TCP server after loading its parameters
        run = subprocess.run(
            [
                sys.executable,
                "-m",
                "apxform.cli",
                "run",
                str(EXAMPLE),
                "--vehicle",
                f"tcp:127.0.0.1:{5760 + 10 * INSTANCE}",
                "--wall-clock",
            ],
            capture_output=True,
            text=True,
            timeout=600,
            check=False,
        )
        assert run.returncode == 0, run.stderr
        lines = run.stdout.splitlines()
        assert lines[0] == "[uav] connected, home known: starting the mission"
        assert lines[-1] == "[uav] landed and disarmed: mission complete"
    finally:
        sitl.terminate()
        try:
            sitl.wait(10)
        except subprocess.TimeoutExpired:
            sitl.kill()
