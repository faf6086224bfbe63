"""The SAR environment over the in-process fleet: frames, world actions, radio, mission end."""

from __future__ import annotations

import random

import pytest

from apxform.experiments.environment import MissionEnd, SarEnvironment
from apxform.experiments.fleet import InProcessFleet, VehicleSpec
from apxform.experiments.world import VictimSpec, World, WorldConfig
from apxform.interpreter.cycle import StopMAS
from apxform.interpreter.environment import Percept
from apxform.mavlink.kinematics import Limits
from apxform.syntax.ast import Literal, Number, String

HOMES = {"scout": (0.0, 0.0), "r1": (3.0, -2.5)}


class Clock:
    def __init__(self) -> None:
        self.t = 1_000_000.0

    def now(self) -> float:
        return self.t


def lit(functor: str, *args: object) -> Literal:
    terms = []
    for a in args:
        if isinstance(a, bool):
            terms.append(Literal("true" if a else "false"))
        elif isinstance(a, (int, float)):
            terms.append(Number(a))
        else:
            terms.append(String(str(a)))
    return Literal(functor, tuple(terms))


def make_env(comm_range: float | None = None) -> tuple[SarEnvironment, Clock]:
    limits = Limits(horizontal_speed=3.0)
    fleet = InProcessFleet({n: VehicleSpec(x, y, limits) for n, (x, y) in HOMES.items()})
    world = World(
        WorldConfig(
            victims=(VictimSpec("v1", 3.0, 4.0),), comm_range=comm_range, position_sigma=0.0
        ),
        {"r1": HOMES["r1"]},
        random.Random(0),
    )
    env = SarEnvironment(fleet, world, HOMES, MissionEnd(scout="scout", quiet_ms=2000))
    clock = Clock()
    env.start(list(HOMES), clock)
    return env, clock


def run(env: SarEnvironment, clock: Clock, ms: float) -> dict[str, list[Percept]]:
    """Advance as the interpreter does, reading percepts; returns what each agent read."""
    end = clock.t + ms
    unread: dict[str, list[Percept]] = {name: [] for name in HOMES}
    while True:
        for name in HOMES:
            unread[name].extend(env.perceive(name))
        wake = env.next_wakeup()
        if wake is None or wake > end:
            clock.t = end
            env.step(end)
            for name in HOMES:
                unread[name].extend(env.perceive(name))
            return unread
        clock.t = max(wake, clock.t)
        env.step(clock.t)


def act(env: SarEnvironment, agent: str, action: Literal) -> tuple[bool, Literal | None]:
    answers: list[tuple[bool, Literal | None]] = []
    env.act(agent, action, lambda ok, reason: answers.append((ok, reason)))
    assert len(answers) == 1
    return answers[0]


def local_pos(percepts: list[Percept]) -> tuple[float, ...]:
    p = [p for p in percepts if p.literal.functor == "local_pos"][-1]
    return tuple(a.value for a in p.literal.args)  # type: ignore[union-attr]


def take_off(env: SarEnvironment, clock: Clock, agent: str, alt: float) -> dict[str, list[Percept]]:
    assert act(env, agent, lit("set_mode", "GUIDED")) == (True, None)
    assert act(env, agent, lit("arm_motors", True)) == (True, None)
    assert act(env, agent, lit("takeoff", alt)) == (True, None)
    return run(env, clock, 3000)


def test_local_pos_is_in_the_mission_frame() -> None:
    env, clock = make_env()
    assert local_pos(env.perceive("r1")) == (3.0, -2.5, 0.0)
    assert local_pos(take_off(env, clock, "r1", 2.0)["r1"]) == (3.0, -2.5, 2.0)
    assert act(env, "r1", lit("setpoint_local", 3.0, 4.0, 2.0))[0]
    assert local_pos(run(env, clock, 3000)["r1"]) == (3.0, 4.0, 2.0)
    assert env.positions["r1"] == (3.0, 4.0, 2.0)


def test_refused_command_fails_with_the_vehicle_reason() -> None:
    env, _ = make_env()
    ok, reason = act(env, "r1", lit("takeoff", 2.0))
    assert not ok and reason is not None and reason.functor == "reason"


def test_camera_switch_reveals_victim_under_the_vehicle() -> None:
    env, clock = make_env()
    take_off(env, clock, "r1", 2.0)
    act(env, "r1", lit("setpoint_local", 3.0, 4.0, 2.0))
    run(env, clock, 3000)
    assert act(env, "r1", lit("camera_switch", True)) == (True, None)
    seen = [p for p in run(env, clock, 100)["r1"] if p.literal.functor == "victim"]
    assert [p.mode for p in seen] == ["add"]


def test_drop_buoy_rescues_and_second_drop_fails() -> None:
    env, clock = make_env()
    take_off(env, clock, "r1", 2.0)
    act(env, "r1", lit("setpoint_local", 3.0, 4.0, 2.0))
    run(env, clock, 3000)
    assert act(env, "r1", Literal("drop_buoy")) == (True, None)
    assert env.world.victim_state("v1") == "rescued"
    ok, _ = act(env, "r1", Literal("drop_buoy"))
    assert not ok


def test_radio_follows_vehicle_positions() -> None:
    env, clock = make_env(comm_range=10.0)
    assert env.delivers("scout", "r1")
    take_off(env, clock, "scout", 3.0)
    act(env, "scout", lit("setpoint_local", 0.0, 12.0, 3.0))
    run(env, clock, 5000)
    assert not env.delivers("scout", "r1")
    assert not env.delivers("r1", "scout")


def test_mission_ends_when_scout_landed_and_all_quiet() -> None:
    env, clock = make_env()
    take_off(env, clock, "scout", 3.0)
    assert not env.finished()
    act(env, "scout", lit("land"))
    run(env, clock, 7000)  # landed after about 6 s, quiet for 1 s: not yet
    assert not env.finished()
    with pytest.raises(StopMAS):
        run(env, clock, 2000)
    assert env.finished()


def test_unread_percepts_wake_now_then_the_clock_can_jump_when_nothing_flies() -> None:
    env, clock = make_env()
    assert env.next_wakeup() == clock.t  # the first telemetry is waiting
    env.perceive("scout")
    env.perceive("r1")
    assert env.next_wakeup() is None
