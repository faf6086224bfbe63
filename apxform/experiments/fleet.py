"""The in-process vehicle back-end: simulated copters stepped by the clock, no sockets.

``InProcessFleet`` is an interpreter environment over one
:class:`apxform.mavlink.kinematics.Copter` per agent, the same kinematics the
MAVLink back-end's embedded vehicle flies. It understands the MAVLink
manifest's action vocabulary and produces its telemetry percepts, in each
vehicle's own local NED frame (origin at its home), so agents and the
search-and-rescue layer above cannot tell the two back-ends apart, except
that here a command's answer takes no time.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from apxform.interpreter.environment import ActionDone, Clock, Percept
from apxform.mavlink.kinematics import Copter, CopterMode, GeoPoint, Limits, ned_to_geo
from apxform.syntax.ast import Literal, Number, String

TELEMETRY_PERIOD_MS = 100.0
"""10 Hz, the rate the bridge requests its position streams at."""

BUOY_SERVO = (9, 1900)
"""The servo channel and PWM that release the buoy (DO_SET_SERVO)."""
CAMERA_RELAY = 0
"""The relay that powers the camera (DO_SET_RELAY)."""


@dataclass(frozen=True, slots=True)
class VehicleSpec:
    """Where a vehicle starts in the mission frame (x east, y north, metres) and how fast it flies."""

    x: float
    y: float
    limits: Limits
    speed_jitter: float = 0.0
    seed: int = 0


MISSION_ORIGIN = GeoPoint(-27.6045, -48.5187, 10.0)
"""Where the mission frame's origin is on Earth (any point will do; Florianópolis here)."""


def home_of(spec: VehicleSpec) -> GeoPoint:
    """The global home point of a vehicle starting at ``spec``'s mission position."""
    return ned_to_geo(MISSION_ORIGIN, spec.y, spec.x, 0.0)


def _truth(term: object) -> bool | None:
    if isinstance(term, Literal) and not term.args and term.functor in ("true", "false"):
        return term.functor == "true"
    if isinstance(term, String) and term.value.lower() in ("true", "false"):
        return term.value.lower() == "true"
    return None


def _number(term: object) -> float | None:
    return float(term.value) if isinstance(term, Number) else None


def _mode(term: object) -> CopterMode | None:
    name = term.value if isinstance(term, String) else getattr(term, "functor", None)
    if not isinstance(name, str):
        return None
    try:
        return CopterMode[name.upper()]
    except KeyError:
        return None


def _reason(text: str) -> Literal:
    return Literal("reason", (String(text),))


def _boolean(value: bool) -> Literal:
    return Literal("true" if value else "false")


def telemetry(copter: Copter) -> list[Literal]:
    """The telemetry percepts of the MAVLink manifest for ``copter`` (local NED frame)."""
    position = copter.position
    return [
        Literal("state", (String(copter.mode.name), _boolean(True), _boolean(copter.armed))),
        Literal("altitude", (Number(round(copter.altitude, 3)),)),
        Literal("global_pos", (Number(round(position.lat, 7)), Number(round(position.lon, 7)))),
        Literal("home_pos", (Number(round(copter.home.lat, 7)), Number(round(copter.home.lon, 7)))),
        Literal(
            "local_pos",
            (
                Number(round(copter.north, 3)),
                Number(round(copter.east, 3)),
                Number(round(copter.down, 3)),
            ),
        ),
        Literal("landed", (_boolean(copter.on_ground),)),
    ]


class InProcessFleet:
    """An environment of simulated copters, one per agent named in ``vehicles``."""

    def __init__(self, vehicles: Mapping[str, VehicleSpec]) -> None:
        self.copters = {
            name: Copter(
                home_of(spec), limits=spec.limits, speed_jitter=spec.speed_jitter, seed=spec.seed
            )
            for name, spec in vehicles.items()
        }
        self._last: dict[str, dict[tuple[str, int], Literal]] = {n: {} for n in self.copters}
        self._seen: dict[str, tuple[float, CopterMode, bool]] = {}
        self._now = 0.0
        self._next_telemetry = 0.0

    def start(self, agents: Sequence[str], clock: Clock) -> None:
        """Align the vehicles' time with the clock."""
        self._now = clock.now()
        self._next_telemetry = self._now

    def act(self, agent: str, action: Literal, done: ActionDone) -> None:
        """Run one manifest action on ``agent``'s copter; answers at once."""
        copter = self.copters.get(agent)
        if copter is None:
            done(False, _reason(f"no vehicle for agent {agent}"))
            return
        error = self._command(copter, action)
        if error is None:
            done(True, None)
        else:
            done(False, _reason(error))

    def _command(self, copter: Copter, action: Literal) -> str | None:
        """Apply ``action``; ``None`` on success, else the refusal's text."""
        name, args = action.functor, action.args
        if name == "set_mode" and len(args) == 1:
            mode = _mode(args[0])
            if mode is None:
                return f"unknown mode {args[0]}"
            result = copter.set_mode(mode)
        elif name == "arm_motors" and len(args) == 1 and _truth(args[0]) is not None:
            result = copter.arm() if _truth(args[0]) else copter.disarm()
        elif name == "takeoff" and len(args) == 1 and _number(args[0]) is not None:
            result = copter.takeoff(_number(args[0]) or 0.0)
        elif name == "setpoint_local" and len(args) == 3:
            north, east, down = (_number(a) for a in args)
            if north is None or east is None or down is None:
                return "setpoint_local needs three numbers"
            # A position target has no acknowledgement; ArduCopter ignores it when not flying.
            copter.goto_local(north, east, down)
            return None
        elif name == "land" and not args:
            result = copter.land()
        elif name == "rtl" and not args:
            result = copter.rtl()
        elif name == "drop_buoy" and not args:
            result = copter.set_servo(*BUOY_SERVO)
        elif name == "camera_switch" and len(args) == 1 and _truth(args[0]) is not None:
            result = copter.set_relay(CAMERA_RELAY, int(bool(_truth(args[0]))))
        else:
            return f"unknown action {name}/{len(args)}"
        copter.status_texts.clear()
        return None if result.ok else (result.text or result.result.name)

    def perceive(self, agent: str) -> list[Percept]:
        """The telemetry percepts that changed since the last call."""
        copter = self.copters.get(agent)
        if copter is None:
            return []
        # Telemetry changes only when time passes or a command changes mode or arming.
        key = (copter.time_s, copter.mode, copter.armed)
        if self._seen.get(agent) == key:
            return []
        self._seen[agent] = key
        last = self._last[agent]
        changes = []
        for literal in telemetry(copter):
            key = (literal.functor, len(literal.args))
            if last.get(key) != literal:
                last[key] = literal
                changes.append(Percept(literal, "update"))
        return changes

    def step(self, now: float) -> None:
        """Fly every copter up to ``now``."""
        if now > self._now:
            for copter in self.copters.values():
                copter.step((now - self._now) / 1000.0)
            self._now = now
        if now >= self._next_telemetry:
            self._next_telemetry = now + TELEMETRY_PERIOD_MS

    def next_wakeup(self) -> float | None:
        """The next telemetry tick while any vehicle is armed; nothing changes otherwise."""
        if any(c.armed for c in self.copters.values()):
            return self._next_telemetry
        return None

    def stop(self) -> None:
        """Nothing to release."""

    def position(self, agent: str) -> tuple[float, float, float]:
        """``agent``'s vehicle in its local NED frame (north, east, down)."""
        copter = self.copters[agent]
        return (copter.north, copter.east, copter.down)
