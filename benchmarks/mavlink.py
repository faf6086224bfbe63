"""MAVLink shim benchmarks, each beside a baseline measured in the same run.

1. Command round trip (wall time from ``act`` to ``done`` for set_mode through
   the bridge, the embedded vehicle and two loopback sockets) beside a bare
   pymavlink round trip over the same kind of socket pair (encode, send,
   receive, parse, answer, parse) with no bridge or vehicle logic.
2. The single-UAV mission under the virtual clock at full speed-up: wall time
   beside the mission's own (virtual) duration, i.e. the speed-up factor.
3. Vehicles served per process at 10 Hz telemetry: N embedded vehicles, each
   streaming its percept messages at 10 Hz to its own bridge link, advanced
   one simulated second; the process keeps up with real time while that
   takes under a second of CPU. Baseline: the vehicles alone (telemetry sent,
   nobody decoding it).

Run: ``.venv/bin/python benchmarks/mavlink.py [--quick]``.
"""

from __future__ import annotations

import argparse
import re
import socket
import statistics
import time
from collections.abc import Callable
from importlib import resources

from pymavlink.dialects.v20 import ardupilotmega as mavlink

from apxform.mavlink.bridge import DEFAULT_HOME, create_environment
from apxform.mavlink.kinematics import Copter, ned_to_geo
from apxform.mavlink.manifest import Manifest, parse_manifest
from apxform.mavlink.vehicle import SimVehicle
from apxform.syntax.ast import Literal, Number, String


class Clock:
    def __init__(self) -> None:
        self.ms = 0.0

    def now(self) -> float:
        return self.ms


def run_until(env: object, clock: Clock, predicate: Callable[[], bool], limit_ms: float) -> None:
    """Jump the virtual clock to each wake-up until ``predicate`` holds."""
    start = clock.ms
    while not predicate():
        wakeup = env.next_wakeup()  # type: ignore[attr-defined]
        clock.ms = max(clock.ms, wakeup)
        env.step(clock.ms)  # type: ignore[attr-defined]
        if clock.ms - start > limit_ms:
            raise RuntimeError("benchmark mission did not finish")


class Percepts:
    """The latest percept of each functor, for one agent."""

    def __init__(self, env: object, agent: str) -> None:
        self.env, self.agent, self.latest = env, agent, {}

    def get(self, functor: str) -> Literal | None:
        for percept in self.env.perceive(self.agent):  # type: ignore[attr-defined]
            self.latest[percept.literal.functor] = percept.literal
        return self.latest.get(functor)


def act(env: object, clock: Clock, action: Literal) -> None:
    result: list[bool] = []
    env.act("uav", action, lambda ok, why: result.append(ok))  # type: ignore[attr-defined]
    run_until(env, clock, lambda: bool(result), 10_000)
    if not result[0]:
        raise RuntimeError(f"{action.functor} failed")


# ---------------------------------------------------------------- 1. round trip


def bridge_round_trip(samples: int) -> list[float]:
    clock = Clock()
    env = create_environment(["sim"], ["uav"], clock)
    env.start(["uav"], clock)
    percepts = Percepts(env, "uav")
    run_until(env, clock, lambda: percepts.get("state") is not None, 5000)
    run_until(env, clock, lambda: clock.ms > 3000, 5000)  # streams requested and answered
    times = []
    for i in range(samples):
        mode = String("LOITER" if i % 2 else "GUIDED")
        start = time.perf_counter()
        act(env, clock, Literal("set_mode", (mode,)))
        times.append(time.perf_counter() - start)
    env.stop()
    return times


def raw_round_trip(samples: int) -> list[float]:
    server = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    server.bind(("127.0.0.1", 0))
    client = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    client.bind(("127.0.0.1", 0))
    gcs = mavlink.MAVLink(None, srcSystem=255, srcComponent=190)
    autopilot = mavlink.MAVLink(None, srcSystem=1, srcComponent=1)
    times = []
    for i in range(samples):
        start = time.perf_counter()
        command = gcs.command_long_encode(1, 1, 176, 0, 1, 4 + i % 2, 0, 0, 0, 0, 0)
        client.sendto(command.pack(gcs), server.getsockname())
        data, peer = server.recvfrom(65535)
        received = autopilot.parse_buffer(data)[0]
        ack = autopilot.command_ack_encode(received.command, 0, 0, 0, 255, 0)
        server.sendto(ack.pack(autopilot), peer)
        gcs.parse_buffer(client.recv(65535))
        times.append(time.perf_counter() - start)
    server.close()
    client.close()
    return times


# ---------------------------------------------------------------- 2. mission


def mission() -> tuple[float, float, float]:
    """(wall s, CPU s, virtual s) of GUIDED, arm, takeoff, waypoint, RTL, landed."""
    wall = time.perf_counter()
    cpu = time.process_time()
    clock = Clock()
    env = create_environment(["sim"], ["uav"], clock)
    env.start(["uav"], clock)
    seen = Percepts(env, "uav")

    def value(functor: str, index: int = 0) -> float:
        literal = seen.get(functor)
        if literal is None:
            return float("nan")
        arg = literal.args[index]
        return float(arg.value) if isinstance(arg, Number) else float("nan")

    run_until(env, clock, lambda: seen.get("home_pos") is not None, 5000)
    act(env, clock, Literal("set_mode", (String("GUIDED"),)))
    act(env, clock, Literal("arm_motors", (Literal("true"),)))
    act(env, clock, Literal("takeoff", (Number(20),)))
    run_until(env, clock, lambda: value("altitude") >= 19.0, 60_000)
    target = ned_to_geo(DEFAULT_HOME, 90.0, 64.0, -20.0)
    act(env, clock, Literal("setpoint", (Number(target.lat), Number(target.lon), Number(20))))
    run_until(env, clock, lambda: abs(value("global_pos") - target.lat) < 1e-5, 60_000)
    act(env, clock, Literal("rtl", ()))
    run_until(
        env, clock, lambda: seen.get("landed") == Literal("landed", (Literal("true"),)), 200_000
    )
    virtual = clock.ms / 1000.0
    env.stop()
    return time.perf_counter() - wall, time.process_time() - cpu, virtual


# ---------------------------------------------------------------- 3. vehicles per process


def ten_hz_manifest() -> Manifest:
    """The default manifest with every percept stream at 10 Hz."""
    source = resources.files("apxform.mavlink").joinpath("manifests/arducopter.ini")
    text = re.sub(r"interval_ms = \d+", "interval_ms = 100", source.read_text(encoding="utf-8"))
    return parse_manifest(text, "arducopter-10hz.ini")


def serve(count: int, with_bridge: bool) -> float:
    """CPU seconds to advance ``count`` vehicles by one simulated second at 10 Hz telemetry.

    CPU rather than wall time: the capacity of one process, whatever else the machine runs.
    """
    manifest = ten_hz_manifest()
    if with_bridge:
        clock = Clock()
        agents = [f"uav{i}" for i in range(count)]
        env = create_environment(["sim"], agents, clock, manifest=manifest)
        env.start(agents, clock)
        run_until(env, clock, lambda: clock.ms >= 5000, 10_000)  # streams set up
        cpu = time.process_time()
        run_until(env, clock, lambda: clock.ms >= 6000, 10_000)
        for agent in agents:
            env.perceive(agent)
        elapsed = time.process_time() - cpu
        env.stop()
        return elapsed
    # Baseline: the same vehicles and streams, asked for by a bare socket that never decodes.
    sink = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sink.bind(("127.0.0.1", 0))
    sink.setblocking(False)
    gcs = mavlink.MAVLink(None, srcSystem=255, srcComponent=190)
    vehicles = [SimVehicle(Copter(DEFAULT_HOME), system_id=i + 1) for i in range(count)]
    for vehicle in vehicles:
        for msg_id, interval_ms in manifest.stream_requests().items():
            request = gcs.command_long_encode(
                vehicle.system_id, 1, 511, 0, msg_id, interval_ms * 1000, 0, 0, 0, 0, 0
            )
            sink.sendto(request.pack(gcs), vehicle.address)
        vehicle.advance_to(0.0)
    _drain(sink)
    cpu = time.process_time()
    for tick in range(1, 11):
        for vehicle in vehicles:
            vehicle.advance_to(tick * 100.0)
        _drain(sink)
    elapsed = time.process_time() - cpu
    for vehicle in vehicles:
        vehicle.close()
    sink.close()
    return elapsed


def _drain(sock: socket.socket) -> None:
    while True:
        try:
            sock.recv(65535)
        except BlockingIOError:
            return


# ---------------------------------------------------------------- report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer samples")
    args = parser.parse_args()
    samples = 200 if args.quick else 2000

    bridge = statistics.median(bridge_round_trip(samples)) * 1e6
    raw = statistics.median(raw_round_trip(samples)) * 1e6
    print(f"command round trip (median of {samples}):")
    print(f"  bridge + embedded vehicle  {bridge:8.0f} us")
    print(f"  bare pymavlink over UDP    {raw:8.0f} us   ratio {bridge / raw:.1f}x")

    wall, cpu, virtual = mission()
    print("single-UAV mission, virtual clock, full speed-up:")
    print(
        f"  mission time {virtual:6.1f} s   wall time {wall:6.3f} s (CPU {cpu:.3f} s)"
        f"   speed-up {virtual / wall:.0f}x"
    )

    print("vehicles advanced one simulated second at 10 Hz telemetry (CPU seconds):")
    print("  vehicles   bridge+vehicles   vehicles alone   ratio   real-time capacity")
    for count in (1, 10, 50) if args.quick else (1, 10, 50, 100, 200):
        with_bridge = serve(count, True)
        alone = serve(count, False)
        capacity = count / with_bridge
        print(
            f"  {count:8d}   {with_bridge:15.3f}   {alone:14.3f}   {with_bridge / alone:5.1f}x"
            f"   ~{capacity:.0f} vehicles"
        )


if __name__ == "__main__":
    main()
