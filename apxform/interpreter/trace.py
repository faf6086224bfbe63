"""The structured trace: what the AP contract (section 4) compares between two runs.

Every record has the virtual time in milliseconds, the agent and a kind:

* ``action``: an environment action (the literal with its arguments);
* ``print``: the text of a ``.print``/``.println``;
* ``reveal``: a literal whose active-perception plan ran (a handled ``+?b[ap]``
  test-goal event, recorded as ``b`` without the ``ap`` annotation);
* ``plan``: the plan chosen in a deliberation: its index in the agent's
  plan library as loaded (source order, from 0), its label, the event;
* ``failure``: a goal failure: the goal and its ``error`` annotation.

``format_record`` gives the stable one-line form ``apxform run --trace`` prints.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class TraceRecord:
    """One observed event of a run."""

    time: float
    agent: str
    kind: str
    text: str
    plan_index: int | None = None
    label: str | None = None


def format_record(r: TraceRecord) -> str:
    """``<ms> <agent> <kind> <details>``, one line (newlines in prints escaped)."""
    text = r.text.replace("\\", "\\\\").replace("\n", "\\n")
    if r.kind == "plan":
        label = r.label if r.label is not None else "-"
        return f"{int(r.time)} {r.agent} plan #{r.plan_index} @{label} {text}"
    return f"{int(r.time)} {r.agent} {r.kind} {text}"


class Trace:
    """A list of records with the clock that stamps them."""

    def __init__(self) -> None:
        self.records: list[TraceRecord] = []

    def add(self, record: TraceRecord) -> None:
        """Append a record."""
        self.records.append(record)

    def of_kind(self, *kinds: str) -> list[TraceRecord]:
        """The records of the given kinds, in order."""
        return [r for r in self.records if r.kind in kinds]

    def lines(self) -> list[str]:
        """Every record formatted."""
        return [format_record(r) for r in self.records]
