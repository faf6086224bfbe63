"""The search-and-rescue world's rules: drowning, camera, buoys, radio."""

from __future__ import annotations

import random

import pytest

from apxform.experiments.world import (
    VictimSpec,
    World,
    WorldConfig,
    thesis_victims,
    victim_literal,
)
from apxform.syntax.ast import Literal


def make_world(*victims: VictimSpec, comm_range: float | None = None) -> World:
    config = WorldConfig(
        victims=victims, comm_range=comm_range, detection_delay_ms=50.0, position_sigma=0.0
    )
    return World(config, {"r1": (3.0, -2.5)}, random.Random(1))


def test_thesis_victims_follow_table_5_6() -> None:
    setup1 = thesis_victims(1)
    assert [v.name for v in setup1] == ["v1", "v2", "v3", "v4", "v5", "v6"]
    assert [v.drowns_at for v in setup1] == [70000, 45000, 48000, 80000, 60000, 85000]
    assert {v.drowns_at for v in thesis_victims(2)} == {100000}
    assert {v.drowns_at for v in thesis_victims(None)} == {None}
    assert (setup1[2].x, setup1[2].y) == (10.0, 6.5)


def test_victim_drowns_at_its_time_and_disappears() -> None:
    world = make_world(VictimSpec("v1", 0, 5, drowns_at=1000))
    world.step(999, {})
    assert world.victim_state("v1") == "alive"
    world.step(1000, {})
    assert world.victim_state("v1") == "drowned"
    world.camera_switch("r1", True, 1000, (0, 5, 2))
    world.step(1200, {"r1": (0, 5, 2)})
    assert world.take_percepts("r1") == []


def test_next_event_is_the_next_drowning_or_detection() -> None:
    world = make_world(VictimSpec("v1", 0, 5, drowns_at=7000), VictimSpec("v2", 9, 9, 3000))
    assert world.next_event_time() == 3000
    world.camera_switch("r1", True, 100, (0, 5, 2))
    assert 100 <= world.next_event_time() <= 150


def test_camera_reports_victim_within_radius_after_a_delay() -> None:
    world = make_world(VictimSpec("v1", 0.0, 5.0))
    world.camera_switch("scout", True, 0, (0.0, 3.0, 3.0))
    world.step(100, {"scout": (0.0, 3.0, 3.0)})  # 2 m away: not seen
    assert world.take_percepts("scout") == []
    world.step(200, {"scout": (0.0, 3.8, 3.0)})  # 1.2 m away: seen, delivered later
    due = world.next_event_time()
    assert due is not None and 200 <= due <= 250
    world.step(due, {"scout": (0.0, 4.0, 3.0)})
    [percept] = world.take_percepts("scout")
    assert percept.mode == "add"
    assert percept.literal == victim_literal("v1", 0.0, 5.0)


def test_camera_reports_each_victim_once_while_on() -> None:
    world = make_world(VictimSpec("v1", 0.0, 5.0))
    world.camera_switch("scout", True, 0, (0.0, 5.0, 3.0))
    for t in range(100, 2000, 100):
        world.step(t, {"scout": (0.0, 5.0, 3.0)})
    assert len(world.take_percepts("scout")) == 1


def test_switching_the_camera_off_removes_what_it_showed_and_on_again_sees_again() -> None:
    world = make_world(VictimSpec("v1", 0.0, 5.0))
    world.camera_switch("r1", True, 0, (0.0, 5.0, 2.0))
    world.step(100, {"r1": (0.0, 5.0, 2.0)})
    [seen] = world.take_percepts("r1")
    world.camera_switch("r1", False, 100, (0.0, 5.0, 2.0))
    [gone] = world.take_percepts("r1")
    assert (gone.mode, gone.literal) == ("remove", seen.literal)
    world.camera_switch("r1", True, 200, (0.0, 5.0, 2.0))
    world.step(300, {"r1": (0.0, 5.0, 2.0)})
    assert [p.mode for p in world.take_percepts("r1")] == ["add"]


def test_camera_off_before_the_detection_is_processed_reports_nothing() -> None:
    world = make_world(VictimSpec("v1", 0.0, 5.0))
    world.camera_switch("r1", True, 0, (0.0, 5.0, 2.0))
    world.camera_switch("r1", False, 1, (0.0, 5.0, 2.0))
    world.step(500, {"r1": (0.0, 5.0, 2.0)})
    assert world.take_percepts("r1") == []


def test_buoy_rescues_nearest_living_victim_within_radius() -> None:
    world = make_world(VictimSpec("v1", 0.0, 5.0), VictimSpec("v2", 2.0, 5.0))
    assert world.drop_buoy("r1", 10, (1.6, 5.0, 2.0)) is None
    assert world.victim_state("v2") == "rescued"
    assert world.victim_state("v1") == "alive"
    outcome = world.outcome()
    assert (outcome.rescued, outcome.buoys, outcome.wasted_buoys) == (1, 1, 0)


def test_buoy_for_a_drowned_victim_is_wasted() -> None:
    world = make_world(VictimSpec("v1", 0.0, 5.0, drowns_at=1000))
    assert world.drop_buoy("r1", 1500, (0.0, 5.0, 2.0)) is None
    outcome = world.outcome()
    assert (outcome.rescued, outcome.buoys, outcome.wasted_buoys, outcome.drowned) == (0, 1, 1, 1)


def test_buoy_beyond_radius_is_wasted() -> None:
    world = make_world(VictimSpec("v1", 0.0, 5.0))
    world.drop_buoy("r1", 10, (0.0, 7.6, 2.0))
    assert world.victim_state("v1") == "alive"
    assert world.outcome().wasted_buoys == 1


def test_one_buoy_until_landed_at_home() -> None:
    world = make_world(VictimSpec("v1", 0.0, 5.0))
    assert world.drop_buoy("r1", 10, (0.0, 5.0, 2.0)) is None
    assert world.drop_buoy("r1", 20, (0.0, 5.0, 2.0)) == "buoy already dropped"
    world.step(30, {"r1": (3.0, -2.5, 1.0)})  # over home but flying
    assert not world.has_buoy("r1")
    world.step(40, {"r1": (3.2, -2.4, 0.0)})
    assert world.has_buoy("r1")
    assert world.drop_buoy("scout", 50, (0.0, 5.0, 3.0)) == "no buoy on this vehicle"


@pytest.mark.parametrize(
    ("range_m", "distance", "delivered"),
    [(None, 100.0, True), (10.0, 9.99, True), (10.0, 10.0, True), (10.0, 10.01, False)],
)
def test_radio_range_is_horizontal_distance(
    range_m: float | None, distance: float, delivered: bool
) -> None:
    world = make_world(comm_range=range_m)
    positions = {"a": (0.0, 0.0, 3.0), "b": (0.0, distance, 0.0)}
    assert world.can_deliver("a", "b", positions) is delivered
    assert world.can_deliver("b", "a", positions) is delivered


def test_same_seed_same_detections_other_seed_other_ones() -> None:
    def detections(seed: int) -> list[Literal]:
        config = WorldConfig(victims=thesis_victims(None))
        world = World(config, {}, random.Random(seed))
        world.camera_switch("scout", True, 0, (0.0, 6.5, 3.0))
        world.step(200, {"scout": (0.0, 6.5, 3.0)})
        return [p.literal for p in world.take_percepts("scout")]

    assert detections(4) == detections(4)
    assert detections(4) != detections(5)
