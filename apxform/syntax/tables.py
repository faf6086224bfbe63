"""The LALR tables of ``grammars/agentspeak.lark``, built by lark and cached on disk.

lark computes the LALR(1) tables once per grammar version; they are stored
as plain Python data in the user's cache directory (keyed by a hash of the
grammar) so that starting ``apxform`` needs neither the
grammar analysis nor, usually, importing lark at all.
"""

from __future__ import annotations

import marshal
import os
import sys
import zlib
from dataclasses import astuple, dataclass

__all__ = ["Tables", "grammar_text", "load_tables"]

_FORMAT = 4


@dataclass(frozen=True, slots=True)
class Tables:
    """What the parser driver needs from the grammar.

    ``actions[state][terminal]`` is a shift (the next state, ``>= 0``) or a
    reduce (``-1 - rule``). ``rules[i]`` is ``(builder name or "", size,
    nonterminal)``: an empty name passes the single child through.
    ``gotos[state][nonterminal]`` is the state after a reduction.
    """

    actions: dict[int, dict[str, int]]
    gotos: dict[int, dict[str, int]]
    rules: list[tuple[str, int, str]]
    starts: dict[str, int]
    ends: dict[str, int]
    punctuation: dict[str, str]  # source text -> terminal name ("+" -> "PLUS")
    keywords: dict[str, str]  # keyword -> terminal name ("not" -> "NOT")
    terminal_words: dict[str, str]  # terminal name -> how it is written ("PLUS" -> "+")
    patterns: dict[str, str]  # regular-expression terminals (NUMBER, ATOM...) -> their regex


def grammar_text() -> str:
    """The grammar: from the installed package, else from the source tree (editable install)."""
    package = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    for candidate in (os.path.join(package, "grammars", "agentspeak.lark"),
                      os.path.join(os.path.dirname(package), "grammars", "agentspeak.lark")):
        if os.path.isfile(candidate):
            with open(candidate, encoding="utf-8") as handle:
                return handle.read()
    from importlib.resources import files  # e.g. a zipped install

    return (files("apxform") / "grammars" / "agentspeak.lark").read_text(encoding="utf-8")


def _cache_file(grammar: str) -> str:
    # the tables depend only on the grammar (any lark computes the same LALR(1) tables);
    # marshal's format depends on the Python version. The checksum only spreads grammar
    # versions over files: the cached grammar text itself is compared on loading.
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    major, minor = sys.version_info[:2]
    name = f"agentspeak-tables-{_FORMAT}-py{major}{minor}-{zlib.crc32(grammar.encode()):08x}"
    return os.path.join(base, "apxform", name + ".marshal")


def _build(grammar: str) -> Tables:
    from lark import Lark
    from lark.parsers.lalr_analysis import Shift

    lark = Lark(grammar, parser="lalr", lexer="basic",
                start=["start", "term_only", "body_only", "plan_only"])
    table = lark.parser.parser.parser.parse_table
    rule_index: dict[object, int] = {}
    rules: list[tuple[str, int, str]] = []
    for rule in lark.rules:
        rule_index[rule] = len(rules)
        size = len(rule.expansion)
        passthrough = rule.options.expand1 and size == 1 and rule.alias is None
        name = "" if passthrough else str(rule.alias or rule.origin.name)
        # plain str, not lark's Token: dictionary lookups stay in C
        rules.append((name, size, str(rule.origin.name)))
    actions: dict[int, dict[str, int]] = {}
    gotos: dict[int, dict[str, int]] = {}
    for state, row in table.states.items():
        acts: dict[str, int] = {}
        goes: dict[str, int] = {}
        for key, (action, arg) in row.items():
            symbol = str(key)
            if action is Shift:
                if symbol.isupper():
                    acts[symbol] = arg
                else:
                    goes[symbol] = arg
            else:
                acts[symbol] = -1 - rule_index[arg]
        actions[state] = acts
        gotos[state] = goes
    punctuation: dict[str, str] = {}
    keywords: dict[str, str] = {}
    words: dict[str, str] = {}
    patterns: dict[str, str] = {}
    for terminal in lark.terminals:
        if terminal.pattern.type != "str":
            patterns[str(terminal.name)] = str(terminal.pattern.to_regexp())
            continue
        value, name = str(terminal.pattern.value), str(terminal.name)
        words[name] = value
        if value.isalpha():
            keywords[value] = name
        else:
            punctuation[value] = name
    starts = {str(k): int(v) for k, v in table.start_states.items()}
    ends = {str(k): int(v) for k, v in table.end_states.items()}
    return Tables(actions, gotos, rules, starts, ends,
                  punctuation, keywords, words, patterns)


def load_tables() -> Tables:
    """The tables for the current grammar: from the cache, else built with lark (and cached)."""
    grammar = grammar_text()
    path = _cache_file(grammar)
    try:
        with open(path, "rb") as handle:
            cached_grammar, fields = marshal.loads(handle.read())
        if cached_grammar == grammar:
            return Tables(*fields)
    except (OSError, ValueError, EOFError, TypeError):
        pass  # no cache yet, or a broken one: build below
    tables = _build(grammar)
    try:
        import tempfile

        folder = os.path.dirname(path)
        os.makedirs(folder, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp")
        with os.fdopen(fd, "wb") as handle:
            handle.write(marshal.dumps((grammar, astuple(tables))))
        os.replace(tmp, path)
    except OSError:
        pass  # read-only home: build the tables every time
    return tables
