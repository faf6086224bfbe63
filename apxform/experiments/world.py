"""The search-and-rescue world of the thesis's section 5.2, without vehicles.

The world knows where the victims are, when they drown, what each camera
sees, where buoys land and which messages the radio carries. It never moves
a vehicle: the caller (``apxform.experiments.environment``) hands it the
vehicles' positions at every step, so the same world runs over the
in-process kinematics and over the MAVLink bridge.

Coordinates are the mission frame of the thesis's Gazebo world: metres,
x east, y north, z up, the scout's take-off point at the origin and the
water starting at y = 2.5. Times are milliseconds since the mission started.
"""

from __future__ import annotations

import heapq
import math
import random
from collections.abc import Mapping
from dataclasses import dataclass, field

from apxform.interpreter.environment import Percept
from apxform.syntax.ast import Literal, Number

Position = tuple[float, float, float]

EPSILON_MS = 0.01
"""Times closer than this are the same instant: converting between clock time (epoch
milliseconds, about 1.6e12, whose last bit is 2.4e-4 ms) and mission time rounds."""

VICTIM_POSITIONS: tuple[tuple[str, float, float], ...] = (
    ("v1", -7.0, 5.5),
    ("v2", 0.0, 6.5),
    ("v3", 10.0, 6.5),
    ("v4", -7.0, 11.5),
    ("v5", 0.0, 10.5),
    ("v6", 7.0, 10.0),
)
"""Figure 5.7 of the thesis: the six victims, in the mission frame."""

DROWNING_SETUPS: dict[int, tuple[int, ...]] = {
    1: (70000, 45000, 48000, 80000, 60000, 85000),
    2: (100000, 100000, 100000, 100000, 100000, 100000),
}
"""Table 5.6: drowning time of each victim (ms), per setup."""


@dataclass(frozen=True, slots=True)
class VictimSpec:
    """A victim as placed in the world: name, position, drowning time (``None``: never)."""

    name: str
    x: float
    y: float
    drowns_at: float | None = None


def thesis_victims(setup: int | None) -> tuple[VictimSpec, ...]:
    """The six victims of figure 5.7 with the drowning times of ``setup`` (``None``: no drowning)."""
    times: tuple[int | None, ...] = DROWNING_SETUPS[setup] if setup is not None else (None,) * 6
    return tuple(
        VictimSpec(name, x, y, float(t) if t is not None else None)
        for (name, x, y), t in zip(VICTIM_POSITIONS, times, strict=True)
    )


@dataclass(frozen=True, slots=True)
class WorldConfig:
    """The fixed rules of the world (the thesis's values unless a test needs others)."""

    victims: tuple[VictimSpec, ...]
    detection_radius: float = 1.25
    """The mock camera reports a victim closer than this, horizontally (m)."""
    buoy_radius: float = 2.5
    """A buoy rescues a living victim closer than this, horizontally (m)."""
    comm_range: float | None = None
    """Messages reach only agents closer than this, horizontally (m); ``None``: no limit."""
    detection_delay_ms: float = 80.0
    """A detection reaches the agent after a uniform random delay up to this."""
    position_sigma: float = 0.1
    """Standard deviation of the reported victim position (m), per axis."""
    reload_radius: float = 1.5
    """A rescuer landed this close to its home gets a new buoy (m)."""
    landed_altitude: float = 0.2
    """Below this altitude a vehicle counts as landed (m)."""


def horizontal_distance(a: Position, b: Position | tuple[float, float]) -> float:
    """Distance between two points projected on the water plane."""
    return math.hypot(a[0] - b[0], a[1] - b[1])


@dataclass(slots=True)
class _Victim:
    spec: VictimSpec
    state: str = "alive"  # alive | drowned | rescued
    since: float | None = None


@dataclass(slots=True)
class _Camera:
    on: bool = False
    reported: set[str] = field(default_factory=set)
    delivered: dict[str, Literal] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class WorldEvent:
    """Something that happened, for the mission log: ``kind`` and its details."""

    time: float
    kind: str  # detected | drowned | rescued | buoy_dropped | buoy_wasted | reloaded
    agent: str | None = None
    victim: str | None = None


@dataclass(frozen=True, slots=True)
class Outcome:
    """What a mission achieved, in the thesis's measures and a few more."""

    rescued: int
    buoys: int
    drowned: int
    wasted_buoys: int
    events: tuple[WorldEvent, ...]


class World:
    """Victims, cameras, buoys and the radio of one mission.

    ``rescuers`` maps each rescuer's name to its home position (it carries one
    buoy, reloaded on landing at home); every other agent with a camera may
    switch it on, but only rescuers drop buoys.
    """

    def __init__(
        self,
        config: WorldConfig,
        rescuers: Mapping[str, tuple[float, float]],
        rng: random.Random,
    ) -> None:
        self.config = config
        self._rng = rng
        self._victims = {v.name: _Victim(v) for v in config.victims}
        self._homes = dict(rescuers)
        self._has_buoy = {name: True for name in rescuers}
        self._cameras: dict[str, _Camera] = {}
        # (due time, sequence, agent, victim, reported x, reported y)
        self._pending: list[tuple[float, int, str, str, float, float]] = []
        self._sequence = 0
        self._percepts: dict[str, list[Percept]] = {}
        self._events: list[WorldEvent] = []
        self._buoys = 0
        self._wasted = 0

    # ------------------------------------------------------------ time

    def step(self, now: float, positions: Mapping[str, Position]) -> None:
        """Advance to ``now``: drown victims, deliver due detections, look through cameras, reload."""
        self._drown(now)
        self._deliver_detections(now)
        for agent, camera in self._cameras.items():
            if camera.on and agent in positions:
                self._look(agent, camera, now, positions[agent])
        self._reload(now, positions)

    def next_event_time(self) -> float | None:
        """The next time the world changes by itself: a drowning or a detection due."""
        times = [
            v.spec.drowns_at
            for v in self._victims.values()
            if v.state == "alive" and v.spec.drowns_at is not None
        ]
        if self._pending:
            times.append(self._pending[0][0])
        return min(times) if times else None

    def _drown(self, now: float) -> None:
        for victim in self._victims.values():
            drowns_at = victim.spec.drowns_at
            if victim.state == "alive" and drowns_at is not None and drowns_at <= now + EPSILON_MS:
                victim.state, victim.since = "drowned", drowns_at
                self._events.append(WorldEvent(drowns_at, "drowned", victim=victim.spec.name))

    # ------------------------------------------------------------ camera

    def camera_switch(self, agent: str, on: bool, now: float, position: Position) -> None:
        """Switch ``agent``'s camera; a camera reports each victim once while it stays on."""
        camera = self._cameras.setdefault(agent, _Camera())
        if on and not camera.on:
            camera.on, camera.reported, camera.delivered = True, set(), {}
            self._look(agent, camera, now, position)
        elif not on and camera.on:
            camera.on = False
            self._pending = [p for p in self._pending if p[2] != agent]
            heapq.heapify(self._pending)
            # What the camera no longer shows is no longer perceived.
            for name in sorted(camera.delivered):
                self._percepts.setdefault(agent, []).append(
                    Percept(camera.delivered[name], "remove")
                )

    def camera_on(self, agent: str) -> bool:
        """Whether ``agent``'s camera is on."""
        camera = self._cameras.get(agent)
        return camera is not None and camera.on

    def _look(self, agent: str, camera: _Camera, now: float, position: Position) -> None:
        for name, victim in self._victims.items():
            if victim.state != "alive" or name in camera.reported:
                continue
            if horizontal_distance(position, (victim.spec.x, victim.spec.y)) < (
                self.config.detection_radius
            ):
                camera.reported.add(name)
                due = now + self._rng.uniform(0.0, self.config.detection_delay_ms)
                x = victim.spec.x + self._rng.gauss(0.0, self.config.position_sigma)
                y = victim.spec.y + self._rng.gauss(0.0, self.config.position_sigma)
                heapq.heappush(self._pending, (due, self._sequence, agent, name, x, y))
                self._sequence += 1

    def _deliver_detections(self, now: float) -> None:
        while self._pending and self._pending[0][0] <= now + EPSILON_MS:
            due, _, agent, name, x, y = heapq.heappop(self._pending)
            if self._victims[name].state != "alive":
                # The victim went under between the frame and its processing.
                self._cameras[agent].reported.discard(name)
                continue
            literal = victim_literal(name, round(x, 2), round(y, 2))
            self._cameras[agent].delivered[name] = literal
            self._percepts.setdefault(agent, []).append(Percept(literal, "add"))
            self._events.append(WorldEvent(due, "detected", agent, name))

    # ------------------------------------------------------------ buoys

    def has_buoy(self, agent: str) -> bool:
        """Whether rescuer ``agent`` carries a buoy now."""
        return self._has_buoy.get(agent, False)

    def drop_buoy(self, agent: str, now: float, position: Position) -> str | None:
        """Drop ``agent``'s buoy where it is; ``None`` on success, else why it cannot.

        The buoy rescues the nearest living victim within ``buoy_radius``, if any;
        a buoy that rescues nobody is counted as wasted.
        """
        if agent not in self._has_buoy:
            return "no buoy on this vehicle"
        if not self._has_buoy[agent]:
            return "buoy already dropped"
        self._drown(now)
        self._has_buoy[agent] = False
        self._buoys += 1
        self._events.append(WorldEvent(now, "buoy_dropped", agent))
        candidates = [
            (horizontal_distance(position, (v.spec.x, v.spec.y)), name)
            for name, v in self._victims.items()
            if v.state == "alive"
        ]
        near = sorted(c for c in candidates if c[0] < self.config.buoy_radius)
        if not near:
            self._wasted += 1
            self._events.append(WorldEvent(now, "buoy_wasted", agent))
            return None
        victim = self._victims[near[0][1]]
        victim.state, victim.since = "rescued", now
        self._events.append(WorldEvent(now, "rescued", agent, victim.spec.name))
        return None

    def _reload(self, now: float, positions: Mapping[str, Position]) -> None:
        for agent, home in self._homes.items():
            position = positions.get(agent)
            if (
                not self._has_buoy[agent]
                and position is not None
                and position[2] < self.config.landed_altitude
                and horizontal_distance(position, home) < self.config.reload_radius
            ):
                self._has_buoy[agent] = True
                self._events.append(WorldEvent(now, "reloaded", agent))

    # ------------------------------------------------------------ radio

    def can_deliver(self, sender: str, receiver: str, positions: Mapping[str, Position]) -> bool:
        """Whether a message from ``sender`` reaches ``receiver`` now (the comm range rule)."""
        if self.config.comm_range is None:
            return True
        a, b = positions.get(sender), positions.get(receiver)
        if a is None or b is None:
            return False
        return horizontal_distance(a, b) <= self.config.comm_range

    # ------------------------------------------------------------ results

    def take_percepts(self, agent: str) -> list[Percept]:
        """The world's percept changes for ``agent`` since the last call."""
        return self._percepts.pop(agent, [])

    def victim_state(self, name: str) -> str:
        """``alive``, ``drowned`` or ``rescued``."""
        return self._victims[name].state

    def outcome(self) -> Outcome:
        """The mission's result so far."""
        states = [v.state for v in self._victims.values()]
        return Outcome(
            rescued=states.count("rescued"),
            buoys=self._buoys,
            drowned=states.count("drowned"),
            wasted_buoys=self._wasted,
            events=tuple(sorted(self._events, key=lambda e: e.time)),
        )


def victim_literal(name: str, x: float, y: float) -> Literal:
    """The camera's percept ``victim(N, X, Y)``."""
    return Literal("victim", (Literal(name), Number(x), Number(y)))


__all__ = [
    "DROWNING_SETUPS",
    "VICTIM_POSITIONS",
    "Outcome",
    "Position",
    "VictimSpec",
    "World",
    "WorldConfig",
    "WorldEvent",
    "horizontal_distance",
    "thesis_victims",
    "victim_literal",
]
