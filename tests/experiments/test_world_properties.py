"""World invariants under any sequence of moves, camera switches and buoy drops."""

from __future__ import annotations

import random

from hypothesis import given
from hypothesis import strategies as st

from apxform.experiments.world import (
    World,
    WorldConfig,
    horizontal_distance,
    thesis_victims,
)

AGENTS = ("scout", "r1", "r2")
HOMES = {"r1": (3.0, -2.5), "r2": (-3.0, -2.5)}

coordinate = st.floats(-14.0, 14.0, allow_nan=False)
step = st.tuples(
    st.sampled_from(AGENTS),
    st.tuples(coordinate, coordinate, st.sampled_from([0.0, 2.0, 3.0])),
    st.sampled_from(["move", "camera_on", "camera_off", "drop"]),
    st.floats(0.0, 5000.0, allow_nan=False),
)


@given(st.lists(step, max_size=60), st.sampled_from([1, 2, None]), st.integers(0, 2**16))
def test_world_invariants(
    steps: list[tuple[str, tuple[float, float, float], str, float]],
    setup: int | None,
    seed: int,
) -> None:
    config = WorldConfig(victims=thesis_victims(setup))
    world = World(config, HOMES, random.Random(seed))
    positions = {a: (*HOMES.get(a, (0.0, 0.0)), 0.0) for a in AGENTS}
    now = 0.0
    seen: dict[str, list[str]] = {a: [] for a in AGENTS}
    for agent, position, what, dt in steps:
        now += dt
        positions[agent] = position
        if what == "camera_on":
            if not world.camera_on(agent):
                seen[agent] = []
            world.camera_switch(agent, True, now, position)
        elif what == "camera_off":
            world.camera_switch(agent, False, now, position)
        elif what == "drop":
            before = {v.name: world.victim_state(v.name) for v in config.victims}
            world.drop_buoy(agent, now, position)
            for v in config.victims:
                if before[v.name] == "alive" and world.victim_state(v.name) == "rescued":
                    # A buoy rescues only a living victim within its radius.
                    assert horizontal_distance(position, (v.x, v.y)) < config.buoy_radius
        world.step(now, positions)
        for other in AGENTS:
            for percept in world.take_percepts(other):
                if percept.mode == "add":
                    name = percept.literal.args[0].functor  # type: ignore[union-attr]
                    # Each victim once while the camera stays on, and only while it is on.
                    assert name not in seen[other]
                    assert world.camera_on(other)
                    seen[other].append(name)
    outcome = world.outcome()
    assert outcome.rescued + outcome.drowned <= len(config.victims)
    assert outcome.wasted_buoys <= outcome.buoys
    assert outcome.rescued == outcome.buoys - outcome.wasted_buoys
    for v in config.victims:
        if v.drowns_at is not None and now >= v.drowns_at:
            assert world.victim_state(v.name) != "alive"
    times = [e.time for e in outcome.events]
    assert times == sorted(times)
