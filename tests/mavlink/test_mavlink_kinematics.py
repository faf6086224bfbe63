"""The socket-free copter model: frames, limits, ArduCopter's mode and arming rules."""

from __future__ import annotations

import doctest
import math

from hypothesis import given
from hypothesis import strategies as st

from apxform.mavlink import kinematics
from apxform.mavlink.kinematics import (
    Copter,
    CopterMode,
    GeoPoint,
    LandedState,
    Limits,
    Result,
    geo_to_ned,
    horizontal_distance_m,
    ned_to_geo,
)

HOME = GeoPoint(-27.6045, -48.5187, 10.0)


def flying_copter(alt: float = 10.0, **kwargs: object) -> Copter:
    copter = Copter(HOME, **kwargs)  # type: ignore[arg-type]
    assert copter.set_mode(CopterMode.GUIDED).ok
    assert copter.arm().ok
    assert copter.takeoff(alt).ok
    copter.step(60.0)
    return copter


def test_module_doctest() -> None:
    assert doctest.testmod(kinematics).failed == 0


@given(st.floats(-5000, 5000), st.floats(-5000, 5000), st.floats(-500, 500), st.floats(-80, 80))
def test_ned_and_geo_round_trip(north: float, east: float, down: float, lat: float) -> None:
    origin = GeoPoint(lat, 10.0, 100.0)
    back = geo_to_ned(origin, ned_to_geo(origin, north, east, down))
    assert all(math.isclose(a, b, abs_tol=1e-6) for a, b in zip(back, (north, east, down)))


def test_one_millidegree_of_latitude_is_about_111_metres() -> None:
    north = GeoPoint(HOME.lat + 0.001, HOME.lon, HOME.alt)
    assert 110.0 < horizontal_distance_m(HOME, north) < 112.0


def test_takeoff_climbs_at_the_climb_limit() -> None:
    copter = Copter(HOME)
    copter.set_mode(CopterMode.GUIDED)
    copter.arm()
    copter.takeoff(10.0)
    copter.step(2.0)
    assert math.isclose(copter.altitude, 5.0, abs_tol=1e-6)
    assert copter.landed_state is LandedState.TAKEOFF
    copter.step(2.0)
    assert math.isclose(copter.altitude, 10.0, abs_tol=1e-6)
    assert copter.landed_state is LandedState.IN_AIR


def test_goto_respects_the_horizontal_speed_limit() -> None:
    copter = flying_copter()
    assert copter.goto_local(100.0, 0.0, -10.0)
    copter.step(5.0)
    assert math.isclose(copter.north, 50.0, abs_tol=1e-6)
    copter.step(10.0)
    assert math.isclose(copter.north, 100.0, abs_tol=1e-6)


def test_goto_global_reaches_the_target() -> None:
    copter = flying_copter()
    target = ned_to_geo(HOME, 40.0, -30.0, -20.0)
    assert copter.goto_global(target.lat, target.lon, 20.0)
    copter.step(30.0)
    assert horizontal_distance_m(copter.position, target) < 1e-3
    assert math.isclose(copter.altitude, 20.0, abs_tol=1e-6)


def test_position_targets_are_ignored_outside_guided_or_on_the_ground() -> None:
    grounded = Copter(HOME)
    grounded.set_mode(CopterMode.GUIDED)
    grounded.arm()
    assert not grounded.goto_local(10.0, 0.0, -5.0)
    loitering = flying_copter()
    loitering.set_mode(CopterMode.LOITER)
    assert not loitering.goto_local(10.0, 0.0, -5.0)


def test_arming_in_a_mode_that_refuses_it_fails_with_arducopters_text() -> None:
    copter = Copter(HOME)
    copter.set_mode(CopterMode.RTL)
    outcome = copter.arm()
    assert outcome.result is Result.FAILED
    assert outcome.text == "Arm: Mode not armable"
    assert copter.status_texts == [(2, "Arm: Mode not armable")]
    assert not copter.armed


def test_no_gps_fix_refuses_arming_in_guided_and_guided_once_armed() -> None:
    copter = Copter(HOME, gps_fix_delay_s=2.0)
    assert copter.set_mode(CopterMode.GUIDED).ok  # disarmed: Copter::set_mode skips the checks
    assert copter.arm().text == "PreArm: Need 3D Fix"
    copter.set_mode(CopterMode.STABILIZE)
    assert copter.arm().ok  # STABILIZE arms without a fix, as in ArduCopter
    refused = copter.set_mode(CopterMode.GUIDED)
    assert refused.text == "Mode change to GUIDED failed: requires position"
    assert copter.status_texts[-1] == (4, refused.text)
    copter.step(2.0)
    assert copter.set_mode(CopterMode.GUIDED).ok


def test_takeoff_needs_guided_and_armed() -> None:
    copter = Copter(HOME)
    assert copter.takeoff(10.0).result is Result.FAILED
    copter.set_mode(CopterMode.GUIDED)
    assert copter.takeoff(10.0).result is Result.FAILED


def test_disarm_in_flight_is_refused() -> None:
    copter = flying_copter()
    assert copter.disarm().result is Result.FAILED
    assert copter.armed


def test_land_descends_slowly_near_the_ground_and_disarms() -> None:
    copter = flying_copter(20.0)
    copter.land()
    copter.step(5.0)
    assert math.isclose(copter.altitude, 12.5, abs_tol=1e-6)
    assert copter.landed_state is LandedState.LANDING
    copter.step(60.0)
    assert copter.on_ground and not copter.armed and copter.altitude == 0.0


def test_rtl_climbs_to_rtl_alt_returns_home_and_lands() -> None:
    copter = flying_copter(5.0)
    copter.goto_local(60.0, 80.0, -5.0)
    copter.step(30.0)
    copter.rtl()
    copter.step(3.0)
    assert copter.altitude > 5.0 and math.isclose(copter.north, 60.0)
    copter.step(200.0)
    assert copter.on_ground and not copter.armed
    assert math.hypot(copter.north, copter.east) < 1e-6


def test_servo_and_relay_outputs_are_recorded_with_position() -> None:
    copter = flying_copter()
    copter.set_servo(9, 1900)
    copter.set_relay(0, 1)
    assert [(e.kind, e.channel, e.value) for e in copter.outputs] == [
        ("servo", 9, 1900),
        ("relay", 0, 1),
    ]
    assert math.isclose(copter.outputs[0].position.alt, HOME.alt + 10.0)


def test_speed_jitter_is_seeded() -> None:
    def north_after_leg(seed: int) -> float:
        copter = flying_copter(speed_jitter=0.2, seed=seed)
        copter.goto_local(1000.0, 0.0, -10.0)
        copter.step(10.0)
        return copter.north

    assert north_after_leg(1) == north_after_leg(1)
    assert north_after_leg(1) != north_after_leg(2)
    assert 80.0 <= north_after_leg(3) <= 120.0


def test_battery_drains_only_while_armed() -> None:
    copter = Copter(HOME, limits=Limits(battery_drain_per_s=1.0))
    copter.step(10.0)
    assert copter.battery_pct == 100.0
    copter.arm()
    copter.step(10.0)
    assert math.isclose(copter.battery_pct, 90.0)


legs = st.lists(
    st.tuples(st.floats(-300, 300), st.floats(-300, 300), st.floats(-60, -1), st.floats(0.01, 20)),
    min_size=1,
    max_size=6,
)


@given(legs, st.floats(0.0, 0.5), st.integers(0, 10))
def test_speed_limits_hold_on_any_flight(
    plan: list[tuple[float, ...]], jitter: float, seed: int
) -> None:
    limits = Limits()
    copter = flying_copter(speed_jitter=jitter, seed=seed)
    top = 1.0 + jitter + 1e-9
    for north, east, down, seconds in plan:
        copter.goto_local(north, east, down)
        for _ in range(int(seconds / 0.5) + 1):
            before = (copter.north, copter.east, copter.down)
            copter.step(0.5)
            horizontal = math.hypot(copter.north - before[0], copter.east - before[1])
            vertical = copter.down - before[2]
            assert horizontal <= limits.horizontal_speed * top * 0.5 + 1e-6
            assert -limits.climb_speed * top * 0.5 - 1e-6 <= vertical
            assert vertical <= limits.descent_speed * top * 0.5 + 1e-6
    assert copter.armed and copter.altitude > 0.0
