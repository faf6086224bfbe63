"""The bridge over real loopback sockets with the embedded vehicle, driven like the interpreter does."""

from __future__ import annotations

import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable

import pytest
from mavlink_driver import Driver, VirtualClock, atom, num, string
from pymavlink.dialects.v20 import ardupilotmega as mavlink

from apxform.mavlink.bridge import (
    DEFAULT_HOME,
    BridgeError,
    MavlinkEnvironment,
    create_environment,
)
from apxform.mavlink.kinematics import Copter, GeoPoint, horizontal_distance_m, ned_to_geo
from apxform.mavlink.vehicle import Faults, SimVehicle
from apxform.syntax.ast import Literal, Number

WAYPOINT = ned_to_geo(DEFAULT_HOME, 80.0, 60.0, -10.0)
LANDED = Literal("landed", (atom("true"),))

Make = Callable[..., Driver]


def connected(driver: Driver, agent: str = "uav") -> bool:
    state = driver.state(agent)
    return state is not None and state[1]


def must_succeed(driver: Driver, agent: str, functor: str, *args: Literal | Number) -> None:
    outcome = driver.finish(driver.act(agent, functor, *args))
    assert outcome.ok, f"{functor} failed: {outcome.reason}"


def near(driver: Driver, agent: str, point: GeoPoint, metres: float = 1.0) -> bool:
    if driver.belief(agent, "global_pos") is None:
        return False
    here = GeoPoint(driver.number(agent, "global_pos", 0), driver.number(agent, "global_pos", 1))
    return horizontal_distance_m(here, point) <= metres


def take_off(driver: Driver, agent: str = "uav", alt: float = 10.0) -> None:
    driver.run_until(lambda: connected(driver, agent), 5)
    must_succeed(driver, agent, "set_mode", string("GUIDED"))
    must_succeed(driver, agent, "arm_motors", atom("true"))
    must_succeed(driver, agent, "takeoff", num(alt))
    driver.run_until(lambda: altitude(driver, agent) >= alt - 0.2, 30)


def altitude(driver: Driver, agent: str) -> float:
    return driver.number(agent, "altitude") if driver.belief(agent, "altitude") else -1.0


def fly_mission(driver: Driver, agent: str = "uav", waypoint: GeoPoint = WAYPOINT) -> None:
    """The thesis's single-UAV mission: GUIDED, arm, take off, waypoint, return home, land."""
    take_off(driver, agent)
    must_succeed(driver, agent, "setpoint", num(waypoint.lat), num(waypoint.lon), num(10))
    driver.run_until(lambda: near(driver, agent, waypoint), 60)
    must_succeed(driver, agent, "rtl")
    driver.run_until(lambda: driver.belief(agent, "landed") == LANDED, 120)
    driver.run_until(lambda: driver.state(agent) == ("RTL", True, False), 5)


def test_the_single_uav_mission_completes(bridge: Make) -> None:
    driver = bridge()
    fly_mission(driver)
    home = driver.env.vehicles["uav"].copter.home
    assert near(driver, "uav", home)
    assert driver.belief("uav", "home_pos") == Literal("home_pos", (num(home.lat), num(home.lon)))
    # Every percept of the manifest arrived; the vehicle only streams what the bridge asked for.
    assert set(driver.beliefs["uav"]) == {
        "state",
        "altitude",
        "global_pos",
        "home_pos",
        "local_pos",
        "battery",
        "landed",
    }


def test_the_mission_is_deterministic_under_the_virtual_clock(bridge: Make) -> None:
    first, second = bridge(), bridge()
    fly_mission(first)
    fly_mission(second)
    assert first.clock.ms == second.clock.ms
    assert first.history == second.history


def test_arming_in_a_mode_that_refuses_it_fails_with_the_statustext(bridge: Make) -> None:
    driver = bridge()
    driver.run_until(lambda: connected(driver), 5)
    must_succeed(driver, "uav", "set_mode", string("RTL"))
    outcome = driver.finish(driver.act("uav", "arm_motors", atom("true")))
    assert outcome.ok is False
    assert (outcome.reason_kind, outcome.reason_text) == ("failed", "Arm: Mode not armable")
    driver.run_until(lambda: driver.state("uav") == ("RTL", True, False), 1.5)


def test_a_refusal_without_statustext_gives_the_result(bridge: Make) -> None:
    driver = bridge()
    driver.run_until(lambda: connected(driver), 5)
    outcome = driver.finish(driver.act("uav", "takeoff", num(10)))  # not GUIDED, not armed
    assert (outcome.ok, outcome.reason_kind, outcome.reason_text) == (
        False,
        "failed",
        "command failed",
    )


def test_twenty_percent_packet_loss_still_completes(bridge: Make) -> None:
    driver = bridge(faults=Faults(packet_loss=0.2, seed=7))
    fly_mission(driver)


def test_resends_survive_dropped_acks_without_acting_twice(bridge: Make) -> None:
    driver = bridge(faults=Faults(ack_loss=0.6, seed=3))
    take_off(driver)  # a repeated takeoff would be refused: the vehicle answers resends from cache
    assert driver.env.vehicles["uav"].copter.armed


def test_no_ack_at_all_fails_after_the_timeout(bridge: Make) -> None:
    driver = bridge(faults=Faults(ack_loss=1.0))
    driver.run_until(lambda: connected(driver), 5)
    outcome = driver.act("uav", "set_mode", string("GUIDED"))
    waited = driver.run_until(lambda: outcome.finished, 10)
    assert outcome.ok is False and outcome.reason_kind == "timeout"
    assert 2.9 <= waited <= 3.1
    assert outcome.reason_text == "no COMMAND_ACK after 6 tries in 3 s"


def test_a_vehicle_stopped_mid_flight_is_disconnected_within_3_s(bridge: Make) -> None:
    driver = bridge()
    take_off(driver)
    pending = driver.act("uav", "set_mode", string("LOITER"))
    driver.env.vehicles["uav"].halt()
    stopped_at = driver.clock.ms
    driver.run_until(lambda: not connected(driver), 3.0)
    assert driver.clock.ms - stopped_at <= 3000.0
    assert driver.state("uav") == ("GUIDED", False, True)
    assert pending.ok is False and pending.reason_kind == "link_lost"
    later = driver.act("uav", "land")
    waited = driver.run_until(lambda: later.finished, 5)
    assert later.ok is False and later.reason_kind == "not_connected"
    assert waited <= 3.0
    setpoint = driver.act("uav", "setpoint", num(1), num(2), num(3))
    assert setpoint.ok is False and setpoint.reason_kind == "not_connected"
    driver.run_until(lambda: driver.clock.ms - stopped_at >= 20_000, 30)  # no stall, no spin


def test_two_vehicles_fly_at_once(bridge: Make) -> None:
    driver = bridge(agents=["uav1", "uav2"])
    vehicles = driver.env.vehicles
    assert (vehicles["uav1"].system_id, vehicles["uav2"].system_id) == (1, 2)
    assert vehicles["uav1"].address != vehicles["uav2"].address
    for agent in ("uav1", "uav2"):
        driver.run_until(lambda agent=agent: connected(driver, agent), 5)
        must_succeed(driver, agent, "set_mode", string("GUIDED"))
        must_succeed(driver, agent, "arm_motors", atom("true"))
        must_succeed(driver, agent, "takeoff", num(10))
    targets = {"uav1": WAYPOINT, "uav2": ned_to_geo(DEFAULT_HOME, -50.0, 20.0, -10.0)}
    driver.run_until(lambda: all(altitude(driver, a) >= 9.8 for a in targets), 30)
    for agent, target in targets.items():
        must_succeed(driver, agent, "setpoint", num(target.lat), num(target.lon), num(10))
    driver.run_until(lambda: all(near(driver, a, t) for a, t in targets.items()), 60)
    assert horizontal_distance_m(vehicles["uav1"].copter.position, targets["uav2"]) > 100


def test_actions_before_the_first_heartbeat_wait_for_it(bridge: Make) -> None:
    driver = bridge()
    outcome = driver.act("uav", "set_mode", string("GUIDED"))
    driver.finish(outcome, 3)
    assert outcome.ok is True


def test_bad_arguments_and_unknown_actions_fail_at_once(bridge: Make) -> None:
    driver = bridge()
    driver.run_until(lambda: connected(driver), 5)
    cases = {
        ("takeoff", (atom("high"),)): "bad_arguments",
        ("set_mode", (string("NOPE"),)): "bad_arguments",
        ("takeoff", ()): "bad_arguments",
        ("fly_to_the_moon", ()): "unknown_action",
    }
    for (functor, args), kind in cases.items():
        outcome = driver.act("uav", functor, *args)
        assert outcome.ok is False and outcome.reason_kind == kind, (functor, outcome)


def test_set_mode_accepts_atoms_and_numbers(bridge: Make) -> None:
    driver = bridge()
    driver.run_until(lambda: connected(driver), 5)
    must_succeed(driver, "uav", "set_mode", atom("loiter"))
    driver.run_until(lambda: driver.state("uav") == ("LOITER", True, False), 2)
    must_succeed(driver, "uav", "set_mode", num(4))
    driver.run_until(lambda: driver.state("uav") == ("GUIDED", True, False), 2)


def test_drop_buoy_and_camera_switch_reach_the_vehicle_outputs(bridge: Make) -> None:
    driver = bridge()
    take_off(driver)
    must_succeed(driver, "uav", "drop_buoy")
    must_succeed(driver, "uav", "camera_switch", atom("true"))
    outputs = driver.env.vehicles["uav"].copter.outputs
    assert [(e.kind, e.channel, e.value) for e in outputs] == [("servo", 9, 1900), ("relay", 0, 1)]


def test_setpoint_local_flies_in_ned(bridge: Make) -> None:
    driver = bridge()
    take_off(driver)
    must_succeed(driver, "uav", "setpoint_local", num(20), num(-10), num(-15))
    expected = Literal("local_pos", (num(20.0), num(-10.0), num(-15.0)))
    driver.run_until(lambda: driver.belief("uav", "local_pos") == expected, 20)


def test_no_global_position_before_the_gps_fix(bridge: Make) -> None:
    env = MavlinkEnvironment([(v.url, v) for v in [_vehicle(gps_fix_delay_s=4.0)]])
    driver = Driver(env, VirtualClock(), ["uav"])
    try:
        driver.run_until(lambda: connected(driver), 2)
        driver.run_until(lambda: driver.belief("uav", "altitude") is not None, 2)
        assert driver.belief("uav", "global_pos") is None
        assert driver.belief("uav", "home_pos") is None
        must_succeed(driver, "uav", "set_mode", string("GUIDED"))
        refused = driver.finish(driver.act("uav", "arm_motors", atom("true")))
        assert (refused.reason_kind, refused.reason_text) == ("failed", "PreArm: Need 3D Fix")
        driver.run_until(lambda: driver.belief("uav", "home_pos") is not None, 6)
        assert driver.belief("uav", "global_pos") is not None
    finally:
        env.stop()


def test_the_vehicle_sends_only_heartbeats_until_streams_are_requested() -> None:
    vehicle = _vehicle()
    client = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    client.settimeout(1.0)
    gcs = mavlink.MAVLink(None, srcSystem=255, srcComponent=190)
    try:
        client.sendto(gcs.heartbeat_encode(6, 8, 0, 0, 4).pack(gcs), vehicle.address)
        vehicle.advance_to(0.0)
        vehicle.advance_to(5000.0)
        assert {m.get_type() for m in _drain(client)} == {"HEARTBEAT"}
        request = gcs.command_long_encode(1, 1, 511, 0, 33, 200_000, 0, 0, 0, 0, 0)
        client.sendto(request.pack(gcs), vehicle.address)
        vehicle.advance_to(6000.0)
        received = _drain(client)
        acks = [m for m in received if m.get_type() == "COMMAND_ACK"]
        assert [(a.command, a.result) for a in acks] == [(511, 0)]
        # Asked at vehicle time 5 s for 5 Hz: 5.0, 5.2, ..., 6.0.
        assert sum(m.get_type() == "GLOBAL_POSITION_INT" for m in received) == 6
        vehicle.advance_to(7000.0)
        assert sum(m.get_type() == "GLOBAL_POSITION_INT" for m in _drain(client)) == 5
    finally:
        client.close()
        vehicle.close()


def _free_udp_port() -> int:
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    return port


@pytest.mark.parametrize("style", ["udpout", "udpin"])
def test_a_pymavlink_url_in_wall_time_works_like_a_real_sitl(style: str) -> None:
    """The non-sim path: a vehicle in another thread, reached by a pymavlink URL, on the wall
    clock; ``udpin`` is the bridge listening and the vehicle sending to it, as SITL's
    ``--serial0 udpclient:127.0.0.1:PORT``."""
    # 10x: 10 Hz heartbeats in wall time, so the test takes a fraction of a second.
    if style == "udpout":
        vehicle = SimVehicle(Copter(DEFAULT_HOME), speedup=10.0)
        url = vehicle.url
    else:
        port = _free_udp_port()
        vehicle = SimVehicle(Copter(DEFAULT_HOME), speedup=10.0, send_to=("127.0.0.1", port))
        url = f"udpin:{port}"
    stop = threading.Event()

    def run_vehicle() -> None:
        while not stop.is_set():
            vehicle.advance_to(time.monotonic() * 1000.0)
            time.sleep(0.005)

    class WallClock:
        def now(self) -> float:
            return time.time() * 1000.0

    thread = threading.Thread(target=run_vehicle, daemon=True)
    thread.start()
    env = create_environment([url], ["uav"], WallClock())
    assert env.requires_wall_clock
    env.start(["uav"], WallClock())
    results: list[tuple[bool, Literal | None]] = []
    deadline = time.monotonic() + 5.0
    try:
        sent = False
        while time.monotonic() < deadline and not results:
            env.step(time.time() * 1000.0)
            states = [p.literal for p in env.perceive("uav") if p.literal.functor == "state"]
            if not sent and states and states[-1].args[0] == string("RTL"):
                env.act("uav", Literal("arm_motors", (atom("true"),)), lambda *r: results.append(r))
                sent = True
            elif not sent and states:
                env.act("uav", Literal("set_mode", (string("RTL"),)), lambda *r: None)
            time.sleep(0.005)
        assert results, "no answer from the vehicle within 5 s"
        ok, why = results[0]
        assert ok is False and why == Literal("failed", (string("Arm: Mode not armable"),))
    finally:
        stop.set()
        thread.join(2)
        env.stop()
        vehicle.close()


# ---------------------------------------------------------------- helpers


def _vehicle(**copter_options: float) -> SimVehicle:
    return SimVehicle(Copter(DEFAULT_HOME, **copter_options))  # type: ignore[arg-type]


def _drain(client: socket.socket) -> list[mavlink.MAVLink_message]:
    parser = mavlink.MAVLink(None)
    messages = []
    client.settimeout(0.05)
    while True:
        try:
            data = client.recv(65535)
        except TimeoutError:
            return messages
        messages.extend(parser.parse_buffer(data) or [])


def test_one_url_per_agent_or_a_single_sim() -> None:
    clock = VirtualClock()
    mismatched = create_environment(["sim", "sim", "sim"], ["a", "b"], clock)
    with pytest.raises(BridgeError, match="3 vehicle URLs for 2 agents"):
        mismatched.start(["a", "b"], clock)
    env = create_environment(["sim"], ["a", "b", "c"], clock)
    env.start(["a", "b", "c"], clock)
    try:
        assert [v.system_id for v in env.vehicles.values()] == [1, 2, 3]
        assert len({v.address for v in env.vehicles.values()}) == 3
    finally:
        env.stop()


def test_a_setpoint_is_repeated_until_the_next_command(bridge: Make) -> None:
    driver = bridge()
    take_off(driver)
    copter = driver.env.vehicles["uav"].copter
    far = ned_to_geo(DEFAULT_HOME, 300.0, 0.0, -10.0)
    must_succeed(driver, "uav", "setpoint", num(far.lat), num(far.lon), num(10))
    driver.run_until(lambda: copter.north > 20.0, 10)
    # The vehicle forgets its target (as if the datagram were lost); the repetition restores it.
    copter.set_mode(5)
    copter.set_mode(4)
    driver.run_until(lambda: copter.north > 60.0, 5)
    # A command ends the repetition: back in GUIDED the copter holds instead of resuming.
    must_succeed(driver, "uav", "set_mode", string("LOITER"))
    must_succeed(driver, "uav", "set_mode", string("GUIDED"))
    held = copter.north
    start = driver.clock.ms
    driver.run_until(lambda: driver.clock.ms - start >= 5000, 6)
    assert abs(copter.north - held) < 1e-6


def test_the_standalone_vehicle_answers_a_bridge() -> None:
    """``python -m apxform.mavlink.vehicle`` stands in for a SITL binary."""
    command = [sys.executable, "-m", "apxform.mavlink.vehicle", "--port", "0", "--speedup", "10"]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, text=True)
    try:
        assert process.stdout is not None
        banner = process.stdout.readline()
        assert banner.startswith("simulated copter, system id 1, on udp 127.0.0.1:")
        port = int(banner.rsplit(":", 1)[1])

        class WallClock:
            def now(self) -> float:
                return time.time() * 1000.0

        env = create_environment([f"udpout:127.0.0.1:{port}"], ["uav"], WallClock())
        env.start(["uav"], WallClock())
        seen: list[Literal] = []
        deadline = time.monotonic() + 5.0
        while time.monotonic() < deadline and not seen:
            env.step(time.time() * 1000.0)
            seen = [p.literal for p in env.perceive("uav") if p.literal.functor == "state"]
            time.sleep(0.01)
        env.stop()
        assert seen and seen[-1] == Literal(
            "state", (string("STABILIZE"), atom("true"), atom("false"))
        )
    finally:
        process.terminate()
        process.wait(5)
