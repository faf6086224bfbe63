"""The rows of the thesis's Tables 5.7–5.9 as runnable configurations.

A ``Scenario`` is one table; each ``Row`` is one experiment of it: which AP
approach (``None``: passive perception only), the lifetimes of the timed AP
beliefs, the victims' drowning setup and the radio range. ``ThesisResult``
keeps what the thesis reported for the row, to print beside ours.
"""

from __future__ import annotations

from dataclasses import dataclass

from apxform.experiments.world import VictimSpec


@dataclass(frozen=True, slots=True)
class ThesisResult:
    """One row of the thesis's results: mean/std/mode of rescues and buoys, efficiency."""

    rescued: tuple[float, float, int]
    buoys: tuple[float, float, int]
    efficiency: float


@dataclass(frozen=True, slots=True)
class Row:
    """One experiment: the knobs the thesis varied, and what it measured."""

    experiment: int
    approach: int | None
    setup: int | None
    """Drowning setup of Table 5.6; ``None``: the victims never drown."""
    victim_lifetime: int | None = None
    """Lifetime of ``victim_position[ap(T)]`` in the rescuers (scenarios 1 and 3)."""
    scout_range_lifetime: int | None = None
    """Lifetime of ``range[ap(T)]`` in the scout (scenarios 2 and 3)."""
    rescuer_range_lifetime: int | None = None
    """Lifetime of ``range[ap(T)]`` in the rescuers (scenarios 2 and 3)."""
    thesis: ThesisResult | None = None

    @property
    def uses_ap(self) -> bool:
        return self.approach is not None


@dataclass(frozen=True, slots=True)
class Scenario:
    """One table of the thesis: its rows, the agents it flies and its radio range."""

    name: str
    title: str
    table: str
    comm_range: float | None
    projects: tuple[str, str]
    """The ``.mas2j`` projects (without AP, with AP) in ``examples/sar/``."""
    columns: tuple[str, ...]
    """Configuration columns shown in the table: ``setup``, ``ap``, ``victim_lifetime``,
    ``rescuer_range_lifetime``."""
    rows: tuple[Row, ...]
    mission_ms: float = 240_000.0
    """Mission time limit; missions normally end earlier, when everyone is home."""
    victims: tuple[VictimSpec, ...] | None = None
    """Victims other than the thesis's six (``None``: figure 5.7 with the row's setup)."""
    scout_beliefs: str = ""
    """Initial beliefs that replace the scout's own of the same name (e.g. a smaller
    ``search_area``), as AgentSpeak text."""

    def row(self, experiment: int) -> Row:
        """The row with this experiment number."""
        for row in self.rows:
            if row.experiment == experiment:
                return row
        raise KeyError(experiment)


def _t(
    rescued: tuple[float, float, int], buoys: tuple[float, float, int], eff: float
) -> ThesisResult:
    return ThesisResult(rescued, buoys, eff)


SCENARIO1 = Scenario(
    name="scenario1",
    title="Scenario 1: victims drown; AP on the victim's position before dropping a buoy",
    table="Table 5.7",
    comm_range=None,
    projects=("scenario1.mas2j", "scenario1_ap.mas2j"),
    columns=("setup", "ap", "victim_lifetime"),
    rows=(
        Row(1, None, 1, thesis=_t((2.80, 0.45, 3), (6.00, 0.00, 6), 0.5)),
        Row(2, 3, 1, victim_lifetime=25000, thesis=_t((2.80, 0.45, 3), (4.00, 0.71, 4), 0.75)),
        Row(3, 3, 1, victim_lifetime=5000, thesis=_t((3.80, 0.45, 4), (4.00, 0.71, 4), 1.0)),
        Row(4, 2, 1, victim_lifetime=5000, thesis=_t((3.60, 0.89, 4), (3.80, 0.45, 4), 1.0)),
        Row(5, None, 2, thesis=_t((6.00, 0.00, 6), (6.00, 0.00, 6), 1.0)),
        Row(6, 3, 2, victim_lifetime=5000, thesis=_t((6.00, 0.00, 6), (6.00, 0.00, 6), 1.0)),
    ),
)

SCENARIO2 = Scenario(
    name="scenario2",
    title="Scenario 2: 10 m radio range; AP on being in range before sending",
    table="Table 5.8",
    comm_range=10.0,
    projects=("scenario2.mas2j", "scenario2_ap.mas2j"),
    columns=("ap", "rescuer_range_lifetime"),
    rows=(
        Row(1, None, None, thesis=_t((1.80, 0.45, 2), (1.80, 0.45, 2), 1.00)),
        Row(
            2,
            2,
            None,
            scout_range_lifetime=1000,
            rescuer_range_lifetime=5000,
            thesis=_t((6.00, 0.00, 6), (6.40, 0.55, 6), 1.00),
        ),
        Row(
            3,
            3,
            None,
            scout_range_lifetime=1000,
            rescuer_range_lifetime=5000,
            thesis=_t((6.00, 0.00, 6), (6.60, 0.89, 6), 1.00),
        ),
        Row(
            4,
            3,
            None,
            scout_range_lifetime=1000,
            rescuer_range_lifetime=1000,
            thesis=_t((6.00, 0.00, 6), (6.20, 0.45, 6), 1.00),
        ),
        Row(
            5,
            3,
            None,
            scout_range_lifetime=1000,
            rescuer_range_lifetime=10000,
            thesis=_t((6.00, 0.00, 6), (7.40, 1.14, 7), 0.86),
        ),
    ),
)

SCENARIO3 = Scenario(
    name="scenario3",
    title="Scenario 3: victims drown and 10 m radio range; both APs",
    table="Table 5.9",
    comm_range=10.0,
    projects=("scenario3.mas2j", "scenario3_ap.mas2j"),
    columns=("setup", "ap", "rescuer_range_lifetime"),
    rows=tuple(
        Row(
            n,
            ap,
            setup,
            victim_lifetime=5000 if ap else None,
            scout_range_lifetime=1000 if ap else None,
            rescuer_range_lifetime=life,
            thesis=_t(r, b, e),
        )
        for n, setup, ap, life, r, b, e in (
            (1, 1, None, None, (1.60, 0.55, 2), (2.00, 0.00, 2), 1.00),
            (2, 1, 2, 5000, (1.20, 0.45, 1), (1.20, 0.45, 1), 1.00),
            (3, 1, 3, 5000, (1.20, 0.45, 1), (1.20, 0.45, 1), 1.00),
            (4, 1, 3, 10000, (1.60, 0.55, 2), (1.60, 0.55, 2), 1.00),
            (5, 1, 3, 1000, (1.00, 0.00, 1), (1.00, 0.00, 1), 1.00),
            (6, 2, None, None, (2.00, 0.00, 2), (2.00, 0.00, 2), 1.00),
            (7, 2, 3, 5000, (4.40, 0.55, 4), (5.20, 0.45, 5), 0.80),
            (8, 2, 3, 10000, (4.20, 0.45, 4), (4.60, 0.55, 5), 0.80),
            (9, 2, 3, 1000, (3.60, 0.55, 4), (4.20, 0.45, 4), 1.00),
        )
    ),
)

SCENARIOS: dict[str, Scenario] = {s.name: s for s in (SCENARIO1, SCENARIO2, SCENARIO3)}
