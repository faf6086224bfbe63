"""The five active-perception options, the presets of approaches 1–5, and validation.

The meaning of every value is fixed by AP-SEMANTICS.md, sections 2 and 3.

>>> Options.preset(3)
Options(annotation='beliefs', mode='individual', context='all', expiry='time', order='natural')
>>> len(all_valid_options())
32
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, fields
from typing import Literal as TypingLiteral

Annotation = TypingLiteral["beliefs", "plans"]
Mode = TypingLiteral["grouped", "individual"]
Context = TypingLiteral["all", "one-by-one"]
Expiry = TypingLiteral["time", "relevant-plans", "end-of-context"]
Order = TypingLiteral["natural", "lifetime"]

#: every value each option may take, in the order the docs list them
CHOICES: dict[str, tuple[str, ...]] = {
    "annotation": ("beliefs", "plans"),
    "mode": ("grouped", "individual"),
    "context": ("all", "one-by-one"),
    "expiry": ("time", "relevant-plans", "end-of-context"),
    "order": ("natural", "lifetime"),
}


class InvalidOptions(ValueError):
    """An option value or combination the contract does not allow; the message names the rule."""


@dataclass(frozen=True, slots=True)
class Options:
    """One point of the option space (AP-SEMANTICS.md section 2)."""

    annotation: Annotation = "beliefs"
    mode: Mode = "grouped"
    context: Context = "all"
    expiry: Expiry = "time"
    order: Order = "natural"

    @classmethod
    def preset(cls, approach: int) -> Options:
        """The options of approach ``approach`` (1–5) of the thesis's Table 3.1."""
        try:
            return PRESETS[approach]
        except KeyError:
            raise InvalidOptions(f"approach must be 1, 2, 3, 4 or 5, not {approach!r}") from None

    def validate(self) -> Options:
        """Return ``self`` if valid, else raise :class:`InvalidOptions` naming the violated rule."""
        for f in fields(self):
            value = getattr(self, f.name)
            if value not in CHOICES[f.name]:
                allowed = ", ".join(CHOICES[f.name])
                raise InvalidOptions(f"{f.name} must be one of {allowed}, not {value!r}")
        if self.mode == "grouped" and self.context != "all":
            raise InvalidOptions(
                "grouped mode allows only context = all (one-by-one needs individual mode)"
            )
        if self.mode == "grouped" and self.expiry == "end-of-context":
            raise InvalidOptions(
                "grouped mode allows only expiry time or relevant-plans "
                "(end-of-context needs individual mode)"
            )
        return self

    def approach(self) -> int | None:
        """The approach number this combination is the preset of, if any."""
        for number, preset in PRESETS.items():
            if preset == self:
                return number
        return None

    def describe(self) -> str:
        """``annotation=beliefs mode=grouped ...``: for messages and docs."""
        return " ".join(f"{f.name}={getattr(self, f.name)}" for f in fields(self))


PRESETS: dict[int, Options] = {
    1: Options("beliefs", "grouped", "all", "relevant-plans", "natural"),
    2: Options("beliefs", "grouped", "all", "time", "natural"),
    3: Options("beliefs", "individual", "all", "time", "natural"),
    4: Options("beliefs", "individual", "one-by-one", "end-of-context", "lifetime"),
    5: Options("beliefs", "individual", "one-by-one", "time", "lifetime"),
}


def all_valid_options() -> list[Options]:
    """The 32 valid combinations, in a fixed order (option by option, values as in CHOICES)."""
    result = []
    for values in itertools.product(*CHOICES.values()):
        options = Options(*values)  # type: ignore[arg-type]
        try:
            options.validate()
        except InvalidOptions:
            continue
        result.append(options)
    return result


_MAS2J_DIRECTIVE = re.compile(r"active_perception\.Directive(\d+)$")


def preset_of_directive(directive: str) -> Options:
    """The preset a ``.mas2j`` line ``apply_ap = active_perception.DirectiveN;`` selects.

    >>> preset_of_directive("active_perception.Directive3") == Options.preset(3)
    True
    """
    match = _MAS2J_DIRECTIVE.search(directive.strip())
    if match is None or not 1 <= int(match.group(1)) <= 5:
        raise InvalidOptions(f"apply_ap = {directive} is not active_perception.Directive1..5")
    return Options.preset(int(match.group(1)))


def options_from(approach: int | None, flags: dict[str, str | None]) -> Options | None:
    """A preset (or the defaults) with the explicitly given option values, validated.

    ``None`` when neither an approach nor any flag is given; raises
    :class:`InvalidOptions` naming the violated constraint.

    >>> options_from(3, {"order": "lifetime"}).order
    'lifetime'
    """
    given = {name: value for name, value in flags.items() if value is not None}
    if approach is None and not given:
        return None
    base = Options.preset(approach) if approach is not None else Options()
    values = {name: getattr(base, name) for name in CHOICES}
    return Options(**{**values, **given}).validate()
