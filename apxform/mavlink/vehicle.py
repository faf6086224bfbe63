"""The embedded simulated vehicle: a :class:`~apxform.mavlink.kinematics.Copter` speaking MAVLink 2 over UDP.

It answers the way ArduCopter SITL does, as far as the bridge can tell:
HEARTBEAT with ArduCopter custom modes, COMMAND_ACK (after a STATUSTEXT for a
refusal), position targets without ACK, and only the HEARTBEAT until someone
asks for streams with MAV_CMD_SET_MESSAGE_INTERVAL (a bare SITL is as quiet).

Time does not pass by itself: :meth:`SimVehicle.advance_to` moves the
vehicle to a clock time (milliseconds, the interpreter's virtual or wall
clock), ``speedup`` vehicle seconds per clock second. So under the virtual
clock the physics advance exactly with clock time, and nothing waits on
wall-clock sleeps, while every message still crosses a real loopback socket.

Faults for tests: seeded packet loss in both directions, dropped ACKs, and
:meth:`SimVehicle.halt` (the vehicle stops dead: no more messages).
"""

from __future__ import annotations

import random
import socket
from dataclasses import dataclass

from pymavlink.dialects.v20 import ardupilotmega as mavlink

from apxform.mavlink.kinematics import Copter, CopterMode, Result

HEARTBEAT_INTERVAL_S = 1.0
RESEND_MEMORY_S = 5.0
"""How long a command's answer is kept for resends of it (longer than any ACK timeout)."""
UDP_MAX = 65535

# Message ids the vehicle sends on request (SET_MESSAGE_INTERVAL, REQUEST_MESSAGE).
STREAMABLE = (
    mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT,
    mavlink.MAVLINK_MSG_ID_LOCAL_POSITION_NED,
    mavlink.MAVLINK_MSG_ID_HOME_POSITION,
    mavlink.MAVLINK_MSG_ID_SYS_STATUS,
    mavlink.MAVLINK_MSG_ID_EXTENDED_SYS_STATE,
    mavlink.MAVLINK_MSG_ID_HEARTBEAT,
)

# As in ArduCopter's base_mode, GUIDED_ENABLED marks the modes that fly by themselves.
_AUTONOMOUS = frozenset(
    {
        CopterMode.AUTO,
        CopterMode.GUIDED,
        CopterMode.RTL,
        CopterMode.LAND,
        CopterMode.CIRCLE,
        CopterMode.SMART_RTL,
        CopterMode.AUTO_RTL,
    }
)


@dataclass(frozen=True, slots=True)
class Faults:
    """Fault injection: ``packet_loss`` drops each datagram in either direction with
    that probability; ``ack_loss`` additionally drops COMMAND_ACKs; seeded."""

    packet_loss: float = 0.0
    ack_loss: float = 0.0
    seed: int = 0


class SimVehicle:
    """One simulated copter on its own loopback UDP port with its own system id."""

    def __init__(
        self,
        copter: Copter,
        system_id: int = 1,
        host: str = "127.0.0.1",
        port: int = 0,
        faults: Faults = Faults(),
        speedup: float = 1.0,
        send_to: tuple[str, int] | None = None,
    ) -> None:
        """``send_to``: a ground station to talk to from the start, as SITL's
        ``--serial0 udpclient:HOST:PORT``; otherwise the vehicle answers whoever writes first."""
        self.copter = copter
        self.system_id = system_id
        self.faults = faults
        self.speedup = speedup
        self.halted = False
        self._rng = random.Random(faults.seed)
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self._sock.bind((host, port))
        self._sock.setblocking(False)
        self._peer: tuple[str, int] | None = send_to
        self._mav = mavlink.MAVLink(None, srcSystem=system_id, srcComponent=1)
        self._mav.robust_parsing = True
        self._clock_origin_ms: float | None = None
        self._intervals: dict[int, float] = {mavlink.MAVLINK_MSG_ID_HEARTBEAT: HEARTBEAT_INTERVAL_S}
        self._due: dict[int, float] = {mavlink.MAVLINK_MSG_ID_HEARTBEAT: 0.0}
        self._answered: dict[int, tuple[tuple[float, ...], float, Result]] = {}

    @property
    def address(self) -> tuple[str, int]:
        """The (host, port) the vehicle listens on."""
        host, port = self._sock.getsockname()
        return host, port

    @property
    def url(self) -> str:
        """The pymavlink connection string a ground station uses to reach this vehicle."""
        host, port = self.address
        return f"udpout:{host}:{port}"

    # ------------------------------------------------------------ time

    def advance_to(self, now_ms: float) -> None:
        """Handle what arrived, then fly to clock time ``now_ms``, sending telemetry as it falls due."""
        if self.halted:
            return
        if self._clock_origin_ms is None:
            self._clock_origin_ms = now_ms
        self._receive_all()
        target = (now_ms - self._clock_origin_ms) / 1000.0 * self.speedup
        while True:
            msg_id, due = min(self._due.items(), key=lambda item: (item[1], item[0]))
            if due > target + 1e-9:  # clock ms -> vehicle s round-trips are inexact
                break
            self.copter.step(max(0.0, due - self.copter.time_s))
            self._send(self._telemetry(msg_id))
            self._due[msg_id] = due + self._intervals[msg_id]
        self.copter.step(max(0.0, target - self.copter.time_s))
        self._send_status_texts()

    def next_event_ms(self) -> float | None:
        """Clock time (ms) of the next telemetry message, or ``None`` when halted or not started."""
        if self.halted or self._clock_origin_ms is None:
            return None
        due = min(self._due.values())
        return self._clock_origin_ms + due / self.speedup * 1000.0

    def halt(self) -> None:
        """Stop dead, mid-flight or not: no more messages in or out (fault injection)."""
        self.halted = True
        self._sock.close()

    def close(self) -> None:
        """Release the socket."""
        if not self.halted:
            self.halted = True
            self._sock.close()

    # ------------------------------------------------------------ input

    def _receive_all(self) -> None:
        while True:
            try:
                data, sender = self._sock.recvfrom(UDP_MAX)
            except (BlockingIOError, ConnectionRefusedError):
                return
            if self._lost(self.faults.packet_loss):
                continue
            self._peer = sender
            for msg in self._mav.parse_buffer(data) or ():
                self._handle(msg)

    def _handle(self, msg: mavlink.MAVLink_message) -> None:
        kind = msg.get_type()
        sender = (msg.get_srcSystem(), msg.get_srcComponent())
        if kind == "COMMAND_LONG" and self._for_me(msg):
            params = (msg.param1, msg.param2, msg.param3, msg.param4, msg.param5, msg.param6)
            self._command(sender, msg.command, msg.confirmation, (*params, msg.param7))
        elif kind == "COMMAND_INT" and self._for_me(msg):
            params = (msg.param1, msg.param2, msg.param3, msg.param4, msg.x, msg.y, msg.z)
            self._command(sender, msg.command, 0, params)
        elif kind.startswith("SET_POSITION_TARGET") and self._for_me(msg):
            if msg.type_mask & 0b111:
                return  # velocity or acceleration targets: not simulated
            if kind == "SET_POSITION_TARGET_GLOBAL_INT":
                self.copter.goto_global(msg.lat_int / 1e7, msg.lon_int / 1e7, msg.alt)
            elif kind == "SET_POSITION_TARGET_LOCAL_NED":
                self.copter.goto_local(msg.x, msg.y, msg.z)

    def _for_me(self, msg: mavlink.MAVLink_message) -> bool:
        return msg.target_system in (0, self.system_id)

    def _command(
        self, sender: tuple[int, int], command: int, confirmation: int, params: tuple[float, ...]
    ) -> None:
        previous = self._answered.get(command)
        now = self.copter.time_s
        if (
            confirmation > 0
            and previous is not None
            and previous[0] == params
            and now - previous[1] <= RESEND_MEMORY_S
        ):
            # A resend whose first copy arrived: answer again without acting twice.
            result = previous[2]
        else:
            result = self._execute(command, params)
            self._answered[command] = (params, now, result)
        self._send_status_texts()
        if not self._lost(self.faults.ack_loss):
            self._send(self._mav.command_ack_encode(command, result, 0, 0, *sender))

    def _execute(self, command: int, p: tuple[float, ...]) -> Result:
        copter = self.copter
        if command == mavlink.MAV_CMD_DO_SET_MODE:
            if not int(p[0]) & mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED:
                return Result.UNSUPPORTED
            return copter.set_mode(int(p[1])).result
        if command == mavlink.MAV_CMD_COMPONENT_ARM_DISARM:
            force = int(p[1]) == 21196  # ArduPilot's magic "force" value
            return (copter.arm(force) if p[0] >= 0.5 else copter.disarm(force)).result
        if command == mavlink.MAV_CMD_NAV_TAKEOFF:
            return copter.takeoff(p[6]).result
        if command == mavlink.MAV_CMD_NAV_LAND:
            return copter.land().result
        if command == mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            return copter.rtl().result
        if command == mavlink.MAV_CMD_DO_SET_SERVO:
            return copter.set_servo(int(p[0]), int(p[1])).result
        if command == mavlink.MAV_CMD_DO_SET_RELAY:
            return copter.set_relay(int(p[0]), int(p[1])).result
        if command == mavlink.MAV_CMD_SET_MESSAGE_INTERVAL:
            return self._set_interval(int(p[0]), p[1])
        if command == mavlink.MAV_CMD_REQUEST_MESSAGE:
            if int(p[0]) not in STREAMABLE:
                return Result.FAILED
            self._send(self._telemetry(int(p[0])))
            return Result.ACCEPTED
        return Result.UNSUPPORTED

    def _set_interval(self, msg_id: int, interval_us: float) -> Result:
        if msg_id not in STREAMABLE:
            return Result.FAILED
        if interval_us < 0 and msg_id != mavlink.MAVLINK_MSG_ID_HEARTBEAT:
            self._intervals.pop(msg_id, None)
            self._due.pop(msg_id, None)
            return Result.ACCEPTED
        default = HEARTBEAT_INTERVAL_S if msg_id == mavlink.MAVLINK_MSG_ID_HEARTBEAT else 0.25
        seconds = default if interval_us <= 0 else interval_us / 1e6
        self._intervals[msg_id] = seconds
        self._due[msg_id] = self.copter.time_s
        return Result.ACCEPTED

    # ------------------------------------------------------------ output

    def _lost(self, probability: float) -> bool:
        return probability > 0.0 and self._rng.random() < probability

    def _send(self, msg: mavlink.MAVLink_message | None) -> None:
        if msg is None:
            return
        data = msg.pack(self._mav)
        if self._peer is None or self._lost(self.faults.packet_loss):
            return
        try:
            self._sock.sendto(data, self._peer)
        except OSError:
            # The ground station went away: a real autopilot keeps flying regardless.
            pass

    def _send_status_texts(self) -> None:
        for severity, text in self.copter.status_texts:
            self._send(self._mav.statustext_encode(severity, text.encode()[:50]))
        self.copter.status_texts.clear()

    def _telemetry(self, msg_id: int) -> mavlink.MAVLink_message | None:
        """The message ``msg_id`` now; ``None`` for HOME_POSITION before home is set."""
        copter = self.copter
        mav = self._mav
        boot_ms = int(copter.time_s * 1000) & 0xFFFFFFFF
        if msg_id == mavlink.MAVLINK_MSG_ID_HEARTBEAT:
            base = (
                mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | mavlink.MAV_MODE_FLAG_STABILIZE_ENABLED
            )
            if copter.mode in _AUTONOMOUS:
                base |= mavlink.MAV_MODE_FLAG_GUIDED_ENABLED
            if copter.armed:
                base |= mavlink.MAV_MODE_FLAG_SAFETY_ARMED
            status = mavlink.MAV_STATE_ACTIVE if copter.armed else mavlink.MAV_STATE_STANDBY
            return mav.heartbeat_encode(
                mavlink.MAV_TYPE_QUADROTOR,
                mavlink.MAV_AUTOPILOT_ARDUPILOTMEGA,
                base,
                int(copter.mode),
                status,
            )
        vn, ve, vd = copter.velocity
        if msg_id == mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT:
            if not copter.has_position:
                return mav.global_position_int_encode(boot_ms, 0, 0, 0, 0, 0, 0, 0, 65535)
            here = copter.position
            return mav.global_position_int_encode(
                boot_ms,
                round(here.lat * 1e7),
                round(here.lon * 1e7),
                round(here.alt * 1000),
                round(copter.altitude * 1000),
                round(vn * 100),
                round(ve * 100),
                round(vd * 100),
                0,
            )
        if msg_id == mavlink.MAVLINK_MSG_ID_LOCAL_POSITION_NED:
            return mav.local_position_ned_encode(
                boot_ms, copter.north, copter.east, copter.down, vn, ve, vd
            )
        if msg_id == mavlink.MAVLINK_MSG_ID_HOME_POSITION:
            if not copter.has_position:
                return None
            home = copter.home
            return mav.home_position_encode(
                round(home.lat * 1e7),
                round(home.lon * 1e7),
                round(home.alt * 1000),
                *(0.0, 0.0, 0.0),
                [1.0, 0.0, 0.0, 0.0],
                *(0.0, 0.0, 0.0),
            )
        if msg_id == mavlink.MAVLINK_MSG_ID_SYS_STATUS:
            pct = copter.battery_pct
            millivolts = round(10500 + 21 * pct)  # 3S pack, 10.5 V empty to 12.6 V full
            return mav.sys_status_encode(0, 0, 0, 0, millivolts, -1, int(pct), 0, 0, 0, 0, 0, 0)
        return mav.extended_sys_state_encode(
            mavlink.MAV_VTOL_STATE_UNDEFINED, int(copter.landed_state)
        )


def main(argv: list[str] | None = None) -> None:
    """Run one simulated vehicle in wall time, as a stand-in for ArduCopter SITL.

    ``python -m apxform.mavlink.vehicle --send-to 127.0.0.1:14550`` talks to a ground
    station (or ``apxform run --vehicle udpin:127.0.0.1:14550 --wall-clock``) the way
    ``arducopter --serial0 udpclient:127.0.0.1:14550`` does; without ``--send-to`` it
    listens on ``--port`` and answers whoever writes first.
    """
    import argparse
    import time

    from apxform.mavlink.kinematics import GeoPoint

    parser = argparse.ArgumentParser(
        prog="python -m apxform.mavlink.vehicle", description=main.__doc__
    )
    parser.add_argument("--port", type=int, default=5770, help="UDP port to listen on")
    parser.add_argument("--send-to", metavar="HOST:PORT", help="ground station to send to")
    parser.add_argument("--speedup", type=float, default=1.0, help="vehicle seconds per second")
    parser.add_argument("--sysid", type=int, default=1, help="MAVLink system id")
    parser.add_argument(
        "--home", default="-27.6045,-48.5187,10", metavar="LAT,LON,ALT", help="home position"
    )
    args = parser.parse_args(argv)
    lat, lon, alt = (float(part) for part in args.home.split(","))
    peer = None
    if args.send_to:
        host, _, port = args.send_to.rpartition(":")
        peer = (host or "127.0.0.1", int(port))
    vehicle = SimVehicle(
        Copter(GeoPoint(lat, lon, alt)),
        system_id=args.sysid,
        port=args.port,
        speedup=args.speedup,
        send_to=peer,
    )
    host, port = vehicle.address
    print(f"simulated copter, system id {args.sysid}, on udp {host}:{port}", flush=True)
    try:
        while True:
            vehicle.advance_to(time.monotonic() * 1000.0)
            time.sleep(0.005)
    except KeyboardInterrupt:
        pass
    finally:
        vehicle.close()


if __name__ == "__main__":
    main()
