"""Fixtures for the MAVLink tests: ``bridge(...)`` builds a bridge and its :class:`Driver`."""

from __future__ import annotations

from collections.abc import Callable, Iterator

import pytest
from mavlink_driver import Driver, VirtualClock

from apxform.mavlink.bridge import create_environment


@pytest.fixture
def bridge() -> Iterator[Callable[..., Driver]]:
    """``bridge(agents=["uav"], urls=["sim"], **create_environment_options) -> Driver``."""
    made: list[Driver] = []

    def make(
        agents: list[str] | None = None, urls: list[str] | None = None, **kwargs: object
    ) -> Driver:
        agents = agents or ["uav"]
        clock = VirtualClock()
        env = create_environment(urls or ["sim"], agents, clock, **kwargs)  # type: ignore[arg-type]
        driver = Driver(env, clock, agents)
        made.append(driver)
        return driver

    yield make
    for driver in made:
        driver.env.stop()
