"""The search-and-rescue environment: the world on top of a vehicle back-end.

``SarEnvironment`` is what the interpreter talks to. It passes flight
actions to an inner environment that flies the vehicles (the in-process
fleet, or the MAVLink bridge over real sockets), handles the world's own
actions (``camera_switch(B)`` and ``drop_buoy`` also reach the vehicle, as
the relay and servo commands they are, and take effect in the world once the
vehicle accepted them), adds the camera's percepts, and decides which
messages the radio carries.

Frames: the agents fly in the shared mission frame of the thesis (metres, x
east, y north, z up, origin at the scout's take-off point), as the
thesis's agents did through mavros. Each vehicle's own local frame is NED
around its home; this layer converts ``setpoint_local`` and ``local_pos``
between the two, the job a shared EKF origin does on real vehicles.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from apxform.experiments.world import Position, World
from apxform.interpreter.cycle import StopMAS
from apxform.interpreter.environment import ActionDone, Clock, Environment, Percept
from apxform.interpreter.mas import Message
from apxform.syntax.ast import Literal, Number

WORLD_ACTIONS = frozenset({"camera_switch", "drop_buoy"})


@dataclass(frozen=True, slots=True)
class MissionEnd:
    """When a mission is over: the scout ``scout`` landed after flying, and nothing
    moved for ``quiet_ms``; or ``limit_ms`` of mission time passed."""

    scout: str
    quiet_ms: float = 5000.0
    limit_ms: float = 240_000.0


def _num(term: object) -> float | None:
    return float(term.value) if isinstance(term, Number) else None


class SarEnvironment:
    """The world of ``world`` over the vehicles of ``inner``; ``homes`` in the mission frame."""

    def __init__(
        self,
        inner: Environment,
        world: World,
        homes: Mapping[str, tuple[float, float]],
        end: MissionEnd,
    ) -> None:
        self.inner = inner
        self.world = world
        self.homes = dict(homes)
        self.end = end
        self.positions: dict[str, Position] = {
            name: (x, y, 0.0) for name, (x, y) in self.homes.items()
        }
        self._buffers: dict[str, dict[tuple[str, int] | int, Percept]] = {n: {} for n in homes}
        self._serial = 0
        self._t0 = 0.0
        self._now = 0.0
        self._last_motion = 0.0
        self._scout_flew = False
        self._scout_landed = False
        self._agents: tuple[str, ...] = ()

    # ------------------------------------------------------------ protocol

    def start(self, agents: Sequence[str], clock: Clock) -> None:
        """Start the vehicles; mission time starts now."""
        self._agents = tuple(agents)
        self._t0 = self._now = clock.now()
        self._last_motion = self._t0
        self.inner.start(agents, clock)
        self._collect()

    def act(self, agent: str, action: Literal, done: ActionDone) -> None:
        """Flight actions go to the vehicle; camera and buoy also take effect in the world."""
        if action.functor == "setpoint_local" and len(action.args) == 3:
            action = self._to_vehicle_frame(agent, action)
            if action is None:
                done(False, Literal("reason", (Literal("not_a_number"),)))
                return
        if action.functor not in WORLD_ACTIONS:
            self.inner.act(agent, action, done)
            return

        def vehicle_done(ok: bool, reason: Literal | None) -> None:
            error = self._world_action(agent, action) if ok else None
            if error is not None:
                done(False, Literal("reason", (Literal(error.replace(" ", "_")),)))
            else:
                done(ok, reason)

        self.inner.act(agent, action, vehicle_done)

    def perceive(self, agent: str) -> list[Percept]:
        """Telemetry (in the mission frame) and camera percepts since the last call."""
        buffer = self._buffers.get(agent)
        if not buffer:
            return []
        percepts = list(buffer.values())
        buffer.clear()
        return percepts

    def step(self, now: float) -> None:
        """Fly the vehicles to ``now``, then let the world react to where they are.

        Raises :class:`StopMAS` once the mission is over, which ends the run.
        """
        self._now = now
        self.inner.step(now)
        self._collect()
        self.world.step(now - self._t0, self.positions)
        self._collect_world()
        if self.finished():
            raise StopMAS()

    def next_wakeup(self) -> float | None:
        """Now when percepts wait to be perceived, else the earliest of the vehicles'
        next telemetry and the world's next event."""
        if any(self._buffers.values()):
            # The interpreter steps the world after the agents' cycles: without this,
            # a detection made at a jump target would be perceived only at the next one.
            return self._now
        times = [t for t in (self.inner.next_wakeup(),) if t is not None]
        world_next = self.world.next_event_time()
        if world_next is not None:
            times.append(world_next + self._t0)
        return min(times) if times else None

    def stop(self) -> None:
        """Stop the vehicle back-end."""
        self.inner.stop()

    # ------------------------------------------------------------ radio and mission

    def delivers(self, sender: str, receiver: str) -> bool:
        """The transport rule: does a message from ``sender`` reach ``receiver`` now?"""
        return self.world.can_deliver(sender, receiver, self.positions)

    def transport(self, message: Message, mas: object) -> bool:
        """:meth:`delivers` as an interpreter transport (``Mas(transport=env.transport)``)."""
        return self.delivers(message.sender, message.receiver)

    def mission_time(self) -> float:
        """Milliseconds since the mission started."""
        return self._now - self._t0

    def finished(self) -> bool:
        """Whether the mission is over (see :class:`MissionEnd`)."""
        elapsed = self.mission_time()
        if elapsed >= self.end.limit_ms:
            return True
        return self._scout_landed and self._now - self._last_motion >= self.end.quiet_ms

    # ------------------------------------------------------------ internals

    def _collect(self) -> None:
        """Drain the vehicles' percepts into the buffers, converting frames."""
        for agent in self._agents:
            if agent not in self._buffers:
                continue
            for percept in self.inner.perceive(agent):
                literal = percept.literal
                if literal.functor == "local_pos" and len(literal.args) >= 3:
                    literal = self._to_mission_frame(agent, literal)
                self._put(agent, Percept(literal, percept.mode))

    def _collect_world(self) -> None:
        for agent in self._agents:
            if agent in self._buffers:
                for percept in self.world.take_percepts(agent):
                    self._put(agent, percept)

    def _put(self, agent: str, percept: Percept) -> None:
        # A newer "update" of the same percept replaces an unread older one.
        literal = percept.literal
        if percept.mode == "update":
            key: tuple[str, int] | int = (literal.functor, len(literal.args))
            self._buffers[agent].pop(key, None)
        else:
            self._serial += 1
            key = self._serial
        self._buffers[agent][key] = percept

    def _to_mission_frame(self, agent: str, literal: Literal) -> Literal:
        north, east, down = (_num(a) for a in literal.args[:3])
        if north is None or east is None or down is None:
            return literal
        hx, hy = self.homes[agent]
        position = (round(hx + east, 3), round(hy + north, 3), round(-down, 3))
        self._track(agent, position)
        return Literal("local_pos", tuple(Number(v) for v in position), literal.annots)

    def _to_vehicle_frame(self, agent: str, action: Literal) -> Literal | None:
        x, y, z = (_num(a) for a in action.args)
        if x is None or y is None or z is None:
            return None
        hx, hy = self.homes.get(agent, (0.0, 0.0))
        return Literal("setpoint_local", (Number(y - hy), Number(x - hx), Number(-z)))

    def _track(self, agent: str, position: Position) -> None:
        old = self.positions.get(agent)
        if old is None or max(abs(a - b) for a, b in zip(old, position, strict=True)) > 0.01:
            self._last_motion = self._now
        self.positions[agent] = position
        if agent == self.end.scout:
            if position[2] > 0.5:
                self._scout_flew = True
            elif self._scout_flew and position[2] < self.world.config.landed_altitude:
                self._scout_landed = True

    def _world_action(self, agent: str, action: Literal) -> str | None:
        position = self.positions[agent]
        now = self._now - self._t0
        if action.functor == "drop_buoy":
            return self.world.drop_buoy(agent, now, position)
        on = (
            action.args and isinstance(action.args[0], Literal) and action.args[0].functor == "true"
        )
        if on:
            self._last_motion = self._now
        self.world.camera_switch(agent, bool(on), now, position)
        self._collect_world()
        return None
