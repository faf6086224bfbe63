"""Jason's operator precedence, shared by the parser (to build) and the printer (to parenthesise).

Levels, loosest first: ``|`` ``&`` ``not`` relational (non-associative) ``+ -``
``* / div mod`` ``**`` unary ``+ -``, then primaries. ``|``, ``&`` and ``**``
group to the right, the others to the left.
"""

from __future__ import annotations

__all__ = ["ADD", "AND", "BINARY", "MUL", "NOT", "OR", "POW", "PRIMARY", "REL", "RIGHT", "UNARY"]

OR, AND, NOT, REL, ADD, MUL, POW, UNARY, PRIMARY = range(1, 10)
BINARY = {
    "|": OR, "&": AND,
    "<": REL, "<=": REL, ">": REL, ">=": REL, "==": REL, "\\==": REL, "=": REL, "=..": REL,
    "+": ADD, "-": ADD, "*": MUL, "/": MUL, "div": MUL, "mod": MUL, "**": POW,
}
RIGHT = frozenset({OR, AND, POW})
