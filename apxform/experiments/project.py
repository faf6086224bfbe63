"""Environments the ``.mas2j`` files of ``examples/sar/`` name, for ``apxform run``.

``apxform run examples/sar/scenario1.mas2j`` instantiates the class on the
project's ``environment:`` line with no arguments: each class here is the
scenario's world (its first row's victims: setup 1 where the victims drown)
over the in-process vehicles, seed 0, run 1. ``apxform experiment`` does not
use them: it builds one environment per mission itself.
"""

from __future__ import annotations

from apxform.experiments.environment import SarEnvironment
from apxform.experiments.runner import environment_parts
from apxform.experiments.scenarios import SCENARIO1, SCENARIO2, SCENARIO3


class Scenario1World(SarEnvironment):
    """Scenario 1: victims drowning as in setup 1, no radio limit."""

    def __init__(self) -> None:
        super().__init__(*environment_parts(SCENARIO1, SCENARIO1.row(1), 1, 0, "inprocess"))


class Scenario2World(SarEnvironment):
    """Scenario 2: victims that do not drown, 10 m radio range (``apxform run`` applies the
    range only if it uses the environment's ``transport``)."""

    def __init__(self) -> None:
        super().__init__(*environment_parts(SCENARIO2, SCENARIO2.row(1), 1, 0, "inprocess"))


class Scenario3World(SarEnvironment):
    """Scenario 3: setup 1 drowning and 10 m radio range."""

    def __init__(self) -> None:
        super().__init__(*environment_parts(SCENARIO3, SCENARIO3.row(1), 1, 0, "inprocess"))
