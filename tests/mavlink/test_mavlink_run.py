"""End to end: ``apxform run`` flies Jason agents on the embedded simulated vehicle."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from apxform.cli import cli
from apxform.mavlink.bridge import DEFAULT_HOME
from apxform.mavlink.kinematics import Copter
from apxform.mavlink.vehicle import Faults, SimVehicle

EXAMPLE = Path(__file__).parents[2] / "examples" / "single_uav" / "single_uav.mas2j"

MISSION_OUTPUT = [
    "[uav] connected, home known: starting the mission",
    "[uav] mode GUIDED",
    "[uav] motors armed",
    "[uav] taking off to 20 m",
    "[uav] reached 20 m",
    "[uav] flying to the waypoint -27.603683, -48.518052",
    "[uav] waypoint reached",
    "[uav] returning home",
    "[uav] over home",
    "[uav] landing",
    "[uav] landed and disarmed: mission complete",
]


def run(*args: str) -> tuple[int, list[str]]:
    result = CliRunner().invoke(cli, ["run", *args])
    return result.exit_code, result.output.splitlines()


def test_apxform_run_flies_the_single_uav_example() -> None:
    assert run(str(EXAMPLE)) == (0, MISSION_OUTPUT)


def test_the_example_flies_with_an_explicit_sim_vehicle_too() -> None:
    assert run(str(EXAMPLE), "--vehicle", "sim") == (0, MISSION_OUTPUT)


def test_a_refused_arming_reaches_the_agent_as_the_failure_reason(tmp_path: Path) -> None:
    agent = tmp_path / "uav.asl"
    agent.write_text(
        "!go.\n"
        '+!go : state(_, true, _) <- set_mode("RTL"); arm_motors(true).\n'
        "+!go <- .wait(100); !go.\n"
        '-!go[reason(R)] <- .print("refused: ", R); .stopMAS.\n'
    )
    code, lines = run(str(agent), "--vehicle", "sim")
    assert (code, lines) == (0, ['[uav] refused: failed("Arm: Mode not armable")'])


def test_two_agents_fly_two_vehicles(tmp_path: Path) -> None:
    agent = tmp_path / "uav.asl"
    agent.write_text(
        "!go.\n"
        "+!go : state(_, true, _) <- set_mode(guided); arm_motors(true); takeoff(5); !up.\n"
        "+!go <- .wait(100); !go.\n"
        '+!up : altitude(A) & A >= 4.9 <- .my_name(N); .print(N, " up"); .wait(5000); .stopMAS.\n'
        "+!up <- .wait(100); !up.\n"
    )
    project = tmp_path / "two.mas2j"
    project.write_text("MAS two {\n    agents:\n        uav uav.asl #2;\n}\n")
    code, lines = run(str(project), "--vehicle", "sim")
    assert code == 0 and sorted(lines) == ["[uav1] uav1 up", "[uav2] uav2 up"]


def test_the_example_flies_in_wall_time_over_a_pymavlink_url() -> None:
    """The real-vehicle path end to end: a URL, the wall clock, a vehicle living in real time
    (here the embedded one at 50x in its own thread, standing in for a SITL)."""
    vehicle = SimVehicle(Copter(DEFAULT_HOME), speedup=50.0)
    stop = threading.Event()

    def fly() -> None:
        while not stop.is_set():
            vehicle.advance_to(time.monotonic() * 1000.0)
            time.sleep(0.002)

    thread = threading.Thread(target=fly, daemon=True)
    thread.start()
    try:
        assert run(str(EXAMPLE), "--vehicle", vehicle.url, "--wall-clock") == (0, MISSION_OUTPUT)
    finally:
        stop.set()
        thread.join(2)
        vehicle.close()


def test_an_unusable_vehicle_url_is_an_error_not_a_traceback() -> None:
    code, lines = run(str(EXAMPLE), "--vehicle", "udpin:192.0.2.1:14550")
    assert code == 2
    assert lines[-1].startswith("error: cannot open vehicle 'udpin:192.0.2.1:14550': ")


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_example_completes_with_twenty_percent_packet_loss(seed: int) -> None:
    from apxform.interpreter.clock import VirtualClock
    from apxform.interpreter.project import build_mas, specs_from_mas2j
    from apxform.mavlink.bridge import create_environment

    _, specs = specs_from_mas2j(str(EXAMPLE))
    clock = VirtualClock()
    env = create_environment(["sim"], ["uav"], clock, faults=Faults(packet_loss=0.2, seed=seed))
    lines: list[str] = []
    mas = build_mas(specs, clock=clock, env=env, output=lambda agent, text: lines.append(text))
    assert mas.run(max_cycles=100_000) == "stopMAS"
    assert lines[-1] == "landed and disarmed: mission complete"


def test_a_vehicle_url_count_that_does_not_match_the_agents_is_an_error() -> None:
    code, lines = run(str(EXAMPLE), "--vehicle", "sim", "--vehicle", "sim")
    assert (code, lines[-1]) == (
        2,
        "error: 2 vehicle URLs for 1 agent: give one per agent, in agent order, or a single 'sim'",
    )
