"""Point-mass copter kinematics with ArduCopter's modes, arming rules and limits.

No sockets, no MAVLink encoding: ``vehicle.py`` wraps a :class:`Copter` to
speak MAVLink over UDP, and the search-and-rescue back-end drives one directly
in-process. Time only moves in :meth:`Copter.step`, so a caller decides
whether a second of flight is a wall-clock second or a virtual one.

Coordinates: local NED metres (north, east, down) around the home point;
global positions are :class:`GeoPoint` (degrees, metres above mean sea level).
The local/global conversion is the flat-earth approximation ArduPilot itself
uses for short distances (``Location::get_distance_NED``), exact enough for
missions of a few kilometres.

>>> c = Copter(GeoPoint(-27.6045, -48.5187, 10.0))
>>> c.set_mode(CopterMode.GUIDED).ok, c.arm().ok, c.takeoff(10.0).ok
(True, True, True)
>>> c.step(10.0); round(c.altitude, 2)
10.0
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field
from enum import IntEnum

EARTH_RADIUS_M = 6378137.0
"""WGS-84 equatorial radius, as ArduPilot's ``Location`` scaling uses."""


@dataclass(frozen=True, slots=True)
class GeoPoint:
    """A global position: latitude and longitude in degrees, altitude in metres AMSL."""

    lat: float
    lon: float
    alt: float = 0.0


def ned_to_geo(origin: GeoPoint, north: float, east: float, down: float) -> GeoPoint:
    """The global position ``(north, east, down)`` metres away from ``origin``."""
    lat = origin.lat + math.degrees(north / EARTH_RADIUS_M)
    lon = origin.lon + math.degrees(east / (EARTH_RADIUS_M * math.cos(math.radians(origin.lat))))
    return GeoPoint(lat, lon, origin.alt - down)


def geo_to_ned(origin: GeoPoint, point: GeoPoint) -> tuple[float, float, float]:
    """``point`` as (north, east, down) metres from ``origin``; inverse of :func:`ned_to_geo`."""
    north = math.radians(point.lat - origin.lat) * EARTH_RADIUS_M
    east = (
        math.radians(point.lon - origin.lon) * EARTH_RADIUS_M * math.cos(math.radians(origin.lat))
    )
    return north, east, origin.alt - point.alt


def horizontal_distance_m(a: GeoPoint, b: GeoPoint) -> float:
    """Ground distance between two nearby global positions, in metres."""
    north, east, _ = geo_to_ned(a, b)
    return math.hypot(north, east)


class CopterMode(IntEnum):
    """ArduCopter flight modes (``custom_mode`` of HEARTBEAT, MAV_CMD_DO_SET_MODE param 2)."""

    STABILIZE = 0
    ACRO = 1
    ALT_HOLD = 2
    AUTO = 3
    GUIDED = 4
    LOITER = 5
    RTL = 6
    CIRCLE = 7
    LAND = 9
    DRIFT = 11
    SPORT = 13
    FLIP = 14
    AUTOTUNE = 15
    POSHOLD = 16
    BRAKE = 17
    THROW = 18
    AVOID_ADSB = 19
    GUIDED_NOGPS = 20
    SMART_RTL = 21
    FLOWHOLD = 22
    FOLLOW = 23
    ZIGZAG = 24
    SYSTEMID = 25
    AUTOROTATE = 26
    AUTO_RTL = 27
    TURTLE = 28


# ArduCopter's Mode::allows_arming() is false for these (ArduCopter 4.x).
NOT_ARMABLE = frozenset(
    {
        CopterMode.AUTO,
        CopterMode.RTL,
        CopterMode.CIRCLE,
        CopterMode.LAND,
        CopterMode.FLIP,
        CopterMode.AUTOTUNE,
        CopterMode.BRAKE,
        CopterMode.AVOID_ADSB,
        CopterMode.SMART_RTL,
        CopterMode.FOLLOW,
        CopterMode.AUTO_RTL,
        CopterMode.AUTOROTATE,
    }
)

# Modes whose Mode::requires_GPS() is true: refused until the position estimate exists.
NEEDS_POSITION = frozenset(
    {
        CopterMode.AUTO,
        CopterMode.GUIDED,
        CopterMode.LOITER,
        CopterMode.RTL,
        CopterMode.CIRCLE,
        CopterMode.DRIFT,
        CopterMode.POSHOLD,
        CopterMode.BRAKE,
        CopterMode.THROW,
        CopterMode.AVOID_ADSB,
        CopterMode.SMART_RTL,
        CopterMode.FOLLOW,
        CopterMode.ZIGZAG,
        CopterMode.AUTO_RTL,
    }
)


class Result(IntEnum):
    """Command outcomes; the numbers are MAVLink's MAV_RESULT."""

    ACCEPTED = 0
    TEMPORARILY_REJECTED = 1
    DENIED = 2
    UNSUPPORTED = 3
    FAILED = 4


class LandedState(IntEnum):
    """MAVLink's MAV_LANDED_STATE (EXTENDED_SYS_STATE.landed_state)."""

    UNDEFINED = 0
    ON_GROUND = 1
    IN_AIR = 2
    TAKEOFF = 3
    LANDING = 4


@dataclass(frozen=True, slots=True)
class CommandResult:
    """What a command did: ``result`` as MAV_RESULT, ``text`` the STATUSTEXT it sent, if any."""

    result: Result
    text: str | None = None

    @property
    def ok(self) -> bool:
        return self.result is Result.ACCEPTED


ACCEPTED = CommandResult(Result.ACCEPTED)


@dataclass(frozen=True, slots=True)
class Limits:
    """Speed limits and mode parameters, named after the ArduCopter parameters they stand for."""

    horizontal_speed: float = 10.0  # WPNAV_SPEED, m/s
    climb_speed: float = 2.5  # WPNAV_SPEED_UP, m/s
    descent_speed: float = 1.5  # WPNAV_SPEED_DN, m/s
    land_speed: float = 0.5  # LAND_SPEED, m/s, below land_alt_low
    land_alt_low: float = 10.0  # LAND_ALT_LOW, m
    rtl_alt: float = 15.0  # RTL_ALT, m
    max_step_s: float = 0.05  # integration sub-step
    battery_drain_per_s: float = 0.05  # percent per second while armed


@dataclass(slots=True)
class ServoEvent:
    """A DO_SET_SERVO or DO_SET_RELAY output change, with where and when it happened."""

    time_s: float
    kind: str  # "servo" or "relay"
    channel: int
    value: int
    position: GeoPoint


@dataclass(slots=True)
class Copter:
    """One simulated multicopter; call :meth:`step` to let time pass.

    Commands answer at once with a :class:`CommandResult` and change only the
    targets; the motion happens in :meth:`step`. Refusals also queue their
    STATUSTEXT in :attr:`status_texts` (drained by the owner), as ArduCopter
    sends "Arm: Mode not armable" before its COMMAND_ACK.

    ``speed_jitter`` (0..1) scales each new leg's speeds by a factor drawn
    uniformly from ``[1 - jitter, 1 + jitter]`` with the seeded generator, so
    repetitions differ but are reproducible.
    """

    home: GeoPoint
    limits: Limits = field(default_factory=Limits)
    speed_jitter: float = 0.0
    seed: int = 0
    gps_fix_delay_s: float = 0.0
    battery_pct: float = 100.0
    time_s: float = 0.0
    mode: CopterMode = CopterMode.STABILIZE
    armed: bool = False
    north: float = 0.0
    east: float = 0.0
    down: float = 0.0
    velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)
    landed_state: LandedState = LandedState.ON_GROUND
    prearm_failure: str | None = None
    status_texts: list[tuple[int, str]] = field(default_factory=list)
    outputs: list[ServoEvent] = field(default_factory=list)
    _target: tuple[float, float, float] | None = field(default=None, init=False, repr=False)
    _rtl_phase: str = field(default="", init=False, repr=False)
    _speed_factor: float = field(default=1.0, init=False, repr=False)
    _rng: random.Random = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self._rng = random.Random(self.seed)

    # ------------------------------------------------------------ observations

    @property
    def has_position(self) -> bool:
        """Whether the GPS fix (and so home and the global position) exists yet."""
        return self.time_s >= self.gps_fix_delay_s - 1e-9  # sub-steps accumulate rounding

    @property
    def altitude(self) -> float:
        """Height above home in metres."""
        return -self.down

    @property
    def position(self) -> GeoPoint:
        """The current global position."""
        return ned_to_geo(self.home, self.north, self.east, self.down)

    @property
    def on_ground(self) -> bool:
        return self.landed_state is LandedState.ON_GROUND

    @property
    def flying(self) -> bool:
        return not self.on_ground

    # ------------------------------------------------------------ commands

    def set_mode(self, mode: int) -> CommandResult:
        """MAV_CMD_DO_SET_MODE with the custom-mode flag: switch to ArduCopter ``mode``."""
        try:
            new = CopterMode(mode)
        except ValueError:
            return self._refuse(Result.FAILED, None)
        # Copter::set_mode skips its checks while disarmed; arming checks catch it then.
        if new in NEEDS_POSITION and self.armed and not self.has_position:
            text = f"Mode change to {new.name} failed: requires position"
            return self._refuse(Result.FAILED, text, severity=4)  # MAV_SEVERITY_WARNING
        self.mode = new
        self._enter_mode()
        return ACCEPTED

    def arm(self, force: bool = False) -> CommandResult:
        """MAV_CMD_COMPONENT_ARM_DISARM param1 = 1, with ArduCopter's arming checks."""
        if self.armed:
            return ACCEPTED
        if not force:
            if self.mode in NOT_ARMABLE:
                return self._refuse(Result.FAILED, "Arm: Mode not armable")
            if self.prearm_failure is not None:
                return self._refuse(Result.FAILED, f"PreArm: {self.prearm_failure}")
            if self.mode in NEEDS_POSITION and not self.has_position:
                return self._refuse(Result.FAILED, "PreArm: Need 3D Fix")
        self.armed = True
        return ACCEPTED

    def disarm(self, force: bool = False) -> CommandResult:
        """MAV_CMD_COMPONENT_ARM_DISARM param1 = 0; refused in flight unless forced."""
        if self.flying and not force:
            return self._refuse(Result.FAILED, None)  # ArduCopter refuses without a text
        self.armed = False
        self._target = None
        if self.flying:
            self.landed_state = LandedState.ON_GROUND
            self.down = 0.0
        return ACCEPTED

    def takeoff(self, alt: float) -> CommandResult:
        """MAV_CMD_NAV_TAKEOFF: climb to ``alt`` metres above home (GUIDED, armed, landed)."""
        if self.mode is not CopterMode.GUIDED or not self.armed or self.flying or alt <= 0:
            return self._refuse(Result.FAILED, None)
        self._new_leg((self.north, self.east, -alt))
        self.landed_state = LandedState.TAKEOFF
        return ACCEPTED

    def goto_local(self, north: float, east: float, down: float) -> bool:
        """A LOCAL_NED position target; ignored (False) unless flying in GUIDED, as ArduCopter."""
        if self.mode is not CopterMode.GUIDED or not self.armed or not self.flying:
            return False
        self._new_leg((north, east, min(down, 0.0)))
        return True

    def goto_global(self, lat: float, lon: float, rel_alt: float) -> bool:
        """A GLOBAL_RELATIVE_ALT position target (degrees, metres above home)."""
        north, east, _ = geo_to_ned(self.home, GeoPoint(lat, lon, self.home.alt))
        return self.goto_local(north, east, -rel_alt)

    def land(self) -> CommandResult:
        """MAV_CMD_NAV_LAND: switch to LAND (descend where it is, disarm on touchdown)."""
        return self.set_mode(CopterMode.LAND)

    def rtl(self) -> CommandResult:
        """MAV_CMD_NAV_RETURN_TO_LAUNCH: switch to RTL."""
        return self.set_mode(CopterMode.RTL)

    def set_servo(self, channel: int, pwm: int) -> CommandResult:
        """MAV_CMD_DO_SET_SERVO: record the output (the buoy release, for instance)."""
        self.outputs.append(ServoEvent(self.time_s, "servo", channel, pwm, self.position))
        return ACCEPTED

    def set_relay(self, relay: int, on: int) -> CommandResult:
        """MAV_CMD_DO_SET_RELAY: record the output (the camera switch)."""
        self.outputs.append(ServoEvent(self.time_s, "relay", relay, on, self.position))
        return ACCEPTED

    # ------------------------------------------------------------ time

    def step(self, dt_s: float) -> None:
        """Let ``dt_s`` seconds of flight pass."""
        while dt_s > 1e-12:
            h = min(dt_s, self.limits.max_step_s)
            self._integrate(h)
            self.time_s += h
            dt_s -= h

    def _integrate(self, h: float) -> None:
        if self.armed:
            self.battery_pct = max(0.0, self.battery_pct - self.limits.battery_drain_per_s * h)
        if self.armed and self.on_ground and self.mode in (CopterMode.LAND, CopterMode.RTL):
            self._touch_down()
        if not self.armed or self.on_ground:
            self.velocity = (0.0, 0.0, 0.0)
            return
        if self.mode is CopterMode.LAND:
            self._descend(h)
        elif self.mode is CopterMode.RTL:
            self._fly_rtl(h)
        elif self._target is not None:
            self._move_towards(self._target, h)
        else:
            self.velocity = (0.0, 0.0, 0.0)

    def _fly_rtl(self, h: float) -> None:
        if self._rtl_phase == "climb":
            target = (self.north, self.east, min(self.down, -self.limits.rtl_alt))
            if self._move_towards(target, h):
                self._rtl_phase = "return"
        elif self._rtl_phase == "return":
            if self._move_towards((0.0, 0.0, self.down), h):
                self._rtl_phase = "land"
        else:
            self._descend(h)

    def _descend(self, h: float) -> None:
        self.landed_state = LandedState.LANDING
        fast = self.altitude > self.limits.land_alt_low
        speed = (self.limits.descent_speed if fast else self.limits.land_speed) * self._speed_factor
        dz = min(speed * h, self.altitude)
        self.down += dz
        self.velocity = (0.0, 0.0, dz / h)
        if self.altitude <= 1e-9:
            self._touch_down()

    def _touch_down(self) -> None:
        # ArduCopter's land detector disarms after LAND and RTL touchdowns.
        self.down = 0.0
        self.velocity = (0.0, 0.0, 0.0)
        self.landed_state = LandedState.ON_GROUND
        self.armed = False
        self._target = None

    def _move_towards(self, target: tuple[float, float, float], h: float) -> bool:
        """Move at most the speed limits towards ``target``; True once there."""
        dn, de, dd = target[0] - self.north, target[1] - self.east, target[2] - self.down
        horizontal = math.hypot(dn, de)
        reach = self.limits.horizontal_speed * self._speed_factor * h
        if horizontal > reach:
            dn, de = dn * reach / horizontal, de * reach / horizontal
        vertical_limit = self.limits.climb_speed if dd < 0 else self.limits.descent_speed
        vreach = vertical_limit * self._speed_factor * h
        dd = max(-vreach, min(vreach, dd))
        self.north += dn
        self.east += de
        self.down += dd
        self.velocity = (dn / h, de / h, dd / h)
        arrived = horizontal <= reach and abs(target[2] - self.down) < 1e-9
        if arrived and self.landed_state is LandedState.TAKEOFF:
            self.landed_state = LandedState.IN_AIR
        if self.down >= 0.0 and dd > 0:
            self.down = 0.0
            self.landed_state = LandedState.ON_GROUND
        return arrived

    # ------------------------------------------------------------ helpers

    def _refuse(self, result: Result, text: str | None, severity: int = 2) -> CommandResult:
        # Arming checks report at MAV_SEVERITY_CRITICAL (2), mode changes at WARNING (4).
        if text is not None:
            self.status_texts.append((severity, text))
        return CommandResult(result, text)

    def _new_leg(self, target: tuple[float, float, float]) -> None:
        self._target = target
        if self.speed_jitter:
            self._speed_factor = 1.0 + self._rng.uniform(-self.speed_jitter, self.speed_jitter)

    def _enter_mode(self) -> None:
        """Initialise the new mode's targets, as each ArduCopter Mode::init does."""
        if self.mode is CopterMode.RTL:
            self._rtl_phase = "climb"
            self._new_leg((0.0, 0.0, self.down))
        elif self.mode is CopterMode.LAND:
            self._new_leg((self.north, self.east, 0.0))
        else:
            # GUIDED and the holding modes start by holding the current position.
            self._target = (self.north, self.east, self.down) if self.flying else None
