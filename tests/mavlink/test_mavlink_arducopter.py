"""Optional: the single-UAV mission against a real ArduCopter SITL binary.

Set ``APXFORM_ARDUCOPTER=/path/to/arducopter`` (and, if the binary needs it,
``APXFORM_ARDUCOPTER_DEFAULTS=/path/to/Tools/autotest/default_params/copter.parm``;
``APXFORM_ARDUCOPTER_SPEEDUP``, default 5). Skipped otherwise, with the reason in
pytest's summary. Runs on the wall clock, as every real vehicle must.
"""

from __future__ import annotations

import os
import subprocess
import time
from collections.abc import Callable
from pathlib import Path

import pytest

from apxform.mavlink.bridge import MavlinkEnvironment, create_environment
from apxform.mavlink.kinematics import GeoPoint, horizontal_distance_m, ned_to_geo
from apxform.syntax.ast import Literal, Number, String

BINARY = os.environ.get("APXFORM_ARDUCOPTER")
HOME = GeoPoint(-27.6045, -48.5187, 10.0)
INSTANCE = 7  # SITL ports move by 10 per instance: SERIAL0 on TCP 5760 + 70

pytestmark = pytest.mark.skipif(
    not BINARY,
    reason="set APXFORM_ARDUCOPTER=/path/to/arducopter to fly against a real ArduCopter SITL",
)


class WallClock:
    def now(self) -> float:
        return time.time() * 1000.0


class Pilot:
    """Steps the bridge in wall time and remembers the latest percept of each name."""

    def __init__(self, env: MavlinkEnvironment) -> None:
        self.env = env
        self.beliefs: dict[str, Literal] = {}

    def pump(self) -> None:
        self.env.step(time.time() * 1000.0)
        for percept in self.env.perceive("uav"):
            self.beliefs[percept.literal.functor] = percept.literal
        time.sleep(0.01)

    def wait(self, predicate: Callable[[], bool], seconds: float, what: str) -> None:
        deadline = time.monotonic() + seconds
        while not predicate():
            assert time.monotonic() < deadline, f"no {what} within {seconds} s"
            self.pump()

    def act(self, functor: str, *args: Literal | Number | String) -> tuple[bool, Literal | None]:
        results: list[tuple[bool, Literal | None]] = []
        self.env.act("uav", Literal(functor, args), lambda ok, why: results.append((ok, why)))
        self.wait(lambda: bool(results), 10, f"answer to {functor}")
        return results[0]

    def insist(self, functor: str, *args: Literal | Number | String, seconds: float = 90) -> None:
        """Repeat a command ArduCopter refuses while its EKF and pre-arm checks settle."""
        deadline = time.monotonic() + seconds
        while True:
            ok, why = self.act(functor, *args)
            if ok:
                return
            assert time.monotonic() < deadline, f"{functor} still refused: {why}"
            end = time.monotonic() + 2
            while time.monotonic() < end:
                self.pump()

    def number(self, functor: str, index: int = 0) -> float:
        literal = self.beliefs.get(functor)
        if literal is None:
            return float("nan")
        arg = literal.args[index]
        assert isinstance(arg, Number)
        return float(arg.value)


def test_the_mission_flies_on_a_real_arducopter(tmp_path: Path) -> None:
    assert BINARY is not None
    command = [
        BINARY,
        "--model",
        "+",
        "--speedup",
        os.environ.get("APXFORM_ARDUCOPTER_SPEEDUP", "5"),
        f"-I{INSTANCE}",
        "--home",
        f"{HOME.lat},{HOME.lon},{HOME.alt},0",
    ]
    defaults = os.environ.get("APXFORM_ARDUCOPTER_DEFAULTS")
    if defaults:
        command += ["--defaults", defaults]
    sitl = subprocess.Popen(
        command, cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT
    )
    env: MavlinkEnvironment | None = None
    try:
        time.sleep(2)  # SITL opens its TCP server after loading parameters
        env = create_environment([f"tcp:127.0.0.1:{5760 + 10 * INSTANCE}"], ["uav"], WallClock())
        env.start(["uav"], WallClock())
        pilot = Pilot(env)
        pilot.wait(lambda: "home_pos" in pilot.beliefs, 120, "home position (EKF origin)")
        pilot.insist("set_mode", String("GUIDED"))
        pilot.insist("arm_motors", Literal("true"))
        assert pilot.act("takeoff", Number(10)) == (True, None)
        pilot.wait(lambda: pilot.number("altitude") >= 9.0, 60, "takeoff to 10 m")
        waypoint = ned_to_geo(HOME, 40.0, 30.0, -10.0)
        assert pilot.act("setpoint", Number(waypoint.lat), Number(waypoint.lon), Number(10))[0]

        def at_waypoint() -> bool:
            here = GeoPoint(pilot.number("global_pos", 0), pilot.number("global_pos", 1))
            return horizontal_distance_m(here, waypoint) < 3.0

        pilot.wait(at_waypoint, 90, "arrival at the waypoint")
        assert pilot.act("rtl") == (True, None)
        landed = Literal("landed", (Literal("true"),))
        pilot.wait(lambda: pilot.beliefs.get("landed") == landed, 180, "landing at home")
    finally:
        if env is not None:
            env.stop()
        sitl.terminate()
        try:
            sitl.wait(10)
        except subprocess.TimeoutExpired:
            sitl.kill()
