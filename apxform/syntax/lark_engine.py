"""The reference parse: lark's own LALR parser and contextual lexer, same grammar, same builder.

``parse_program(text, file, engine="lark")`` runs
``Lark(grammar, parser="lalr", lexer="contextual", transformer=...)`` whose
inline transformer hands every reduction to the same
:class:`~apxform.syntax.builder.Builder` methods the fast driver calls. It is
slower (lark's lexer and tree-builder wrappers run per token and per rule) and
imports lark, so it is not the default; the tests parse the corpus, the
examples and generated programs with both engines and require equal trees
and error positions, which keeps the fast driver honest about the grammar.
"""

from __future__ import annotations

from collections.abc import Callable

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from apxform.syntax.builder import Builder
from apxform.syntax.tables import Tables, grammar_text

__all__ = ["LarkEngine"]

START_SYMBOLS = ["start", "term_only", "body_only", "plan_only"]


def _token(value: object) -> object:
    # the builder reads tokens as (terminal, text, offset), as the fast driver makes them
    if type(value) is Token:
        return (value.type, str(value), value.start_pos)
    return value


def _adapter(builder: Builder, names: set[str]) -> Transformer:
    """A lark inline transformer whose rule callbacks call ``builder``'s methods."""

    def callback(method: Callable[[list], object]) -> Callable[[object, list], object]:
        def call(self: object, children: list) -> object:
            return method([_token(child) for child in children])

        return call

    namespace = {name: callback(getattr(builder, name)) for name in names}
    return type("BuilderTransformer", (Transformer,), namespace)()


class LarkEngine:
    """lark's parser for the grammar, building the AST with ``builder`` during the parse."""

    def __init__(self, tables: Tables) -> None:
        self.builder = Builder()
        names = {name for name, _, _ in tables.rules if name}
        # keep_all_tokens: the builder sees every symbol of a rule, as the fast driver gives
        # them; no placeholders for missing [optional] parts, as in the tables
        self.lark = Lark(grammar_text(), parser="lalr", lexer="contextual",
                         start=START_SYMBOLS, keep_all_tokens=True, maybe_placeholders=False,
                         transformer=_adapter(self.builder, names))

    def run(self, text: str, start: str) -> object:
        """Parse ``text`` from ``start``; raises lark's ``UnexpectedInput`` or ``BuildError``."""
        return self.lark.parse(text, start=start)


def error_token(exc: UnexpectedInput, text: str) -> tuple[str, str, int] | None:
    """The offending token of a lark error as ``(terminal, text, offset)``; ``None`` for a
    character no terminal matches."""
    if isinstance(exc, UnexpectedCharacters):
        return None
    if isinstance(exc, UnexpectedEOF):
        return ("$END", "", len(text))
    assert isinstance(exc, UnexpectedToken)
    tok = exc.token
    if tok.type == "$END":
        return ("$END", "", len(text))
    return (tok.type, str(tok), tok.start_pos)


def error_offset(exc: UnexpectedInput) -> int:
    """Where lark stopped, as a character offset."""
    return exc.pos_in_stream if exc.pos_in_stream is not None else 0


def expected_terminals(exc: UnexpectedInput) -> set[str]:
    """The terminals lark says it expected."""
    if isinstance(exc, UnexpectedCharacters):
        return set(exc.allowed or ())
    return set(getattr(exc, "accepts", None) or getattr(exc, "expected", None) or ())


def value_stack(exc: UnexpectedInput) -> list:
    """The values parsed before the error (for the notes on a missing '.')."""
    interactive = getattr(exc, "interactive_parser", None)
    if interactive is None:
        return []
    return [_token(v) for v in interactive.parser_state.value_stack]
