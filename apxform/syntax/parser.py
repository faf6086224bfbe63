"""Parse Jason AgentSpeak source text into :mod:`apxform.syntax.ast` nodes.

The grammar is ``grammars/agentspeak.lark`` (shipped in the wheel as
``apxform/grammars/agentspeak.lark``); lark builds the AST with an inline
transformer during the LALR parse, so no parse tree is ever built. The
parse tables are cached in the user's cache directory.

Syntax errors are raised as :class:`~apxform.syntax.errors.DiagnosticError`
with every error found in the text (the parser resynchronises at the next
``.`` that ends a component).
"""

from __future__ import annotations

import os
import re
import threading
from collections.abc import Sequence
from pathlib import Path

from lark import Lark, Token
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.parsers.lalr_interactive_parser import InteractiveParser
from lark.parsers.lalr_parser_state import ParserState

from apxform.syntax import ast
from apxform.syntax.ast import (
    Belief,
    BinOp,
    Body,
    BodyLiteral,
    Directive,
    DirectiveBlock,
    For,
    Fork,
    If,
    InitialGoal,
    ListTerm,
    Literal,
    Number,
    Plan,
    Program,
    Rule,
    Span,
    String,
    Trigger,
    UnOp,
    Var,
    While,
)
from apxform.syntax.errors import Diagnostic, DiagnosticError, error

__all__ = ["grammar_text", "parse_body", "parse_file", "parse_plan", "parse_program", "parse_term"]

_TRIGGER_TYPES = {"!": "achieve", "?": "test"}
_ESCAPE = re.compile(r"\\(.)")
_MAX_ERRORS = 20


def _unescape(text: str) -> str:
    """Jason turns only ``\\"`` and ``\\n`` into characters; other pairs stay as written."""
    if "\\" not in text:
        return text

    def one(match: re.Match[str]) -> str:
        ch = match.group(1)
        if ch == '"':
            return '"'
        if ch == "n":
            return "\n"
        return match.group(0)

    return _ESCAPE.sub(one, text)


class _Tag(tuple):
    """A tagged part of a plan (``("context", term)``) passed between callbacks."""

    __slots__ = ()


class _Args:
    """The argument list of a literal, as returned by the ``args`` callback."""

    __slots__ = ("items", "span")

    def __init__(self, items: tuple, span: Span) -> None:
        self.items = items
        self.span = span


class _Builder:
    """Lark inline-transformer callbacks: each builds one AST node with its span."""

    def __init__(self) -> None:
        self.file = "<string>"
        self.text = ""

    # ------------------------------------------------------------ spans

    def _span(self, first: object, last: object) -> Span:
        if type(first) is Token:
            start, line, column = first.start_pos, first.line, first.column
        else:
            s = first.span  # type: ignore[attr-defined]
            start, line, column = s.start, s.line, s.column
        if type(last) is Token:
            end, end_line, end_column = last.end_pos, last.end_line, last.end_column
        else:
            s = last.span  # type: ignore[attr-defined]
            end, end_line, end_column = s.end, s.end_line, s.end_column
        return Span(self.file, start, end, line, column, end_line, end_column)  # type: ignore[arg-type]

    def _whole(self, children: list) -> Span | None:
        first = next((c for c in children if _spanned(c)), None)
        if first is None:
            return None
        last = next(c for c in reversed(children) if _spanned(c))
        return self._span(first, last)

    # ------------------------------------------------------------ program

    def start(self, children: list) -> list:
        return children

    def belief(self, c: list) -> Belief:
        return Belief(c[0], span=self._span(c[0], c[-1]))

    def rule(self, c: list) -> Rule:
        end = c[3] if len(c) > 3 else c[2]
        return Rule(c[0], c[2], span=self._span(c[0], end))

    def initial_goal(self, c: list) -> InitialGoal:
        return InitialGoal(c[1], c[0].value, span=self._span(c[0], c[2]))

    def directive(self, c: list) -> Directive:
        args = c[2].items if isinstance(c[2], _Args) else ()
        return Directive(_atom_text(c[1])[0], args, span=self._span(c[0], c[-1]))

    def directive_block(self, c: list) -> DirectiveBlock:
        name = _atom_text(c[2])[0]
        i = 3
        args: tuple = ()
        if isinstance(c[3], _Args):
            args = c[3].items
            i = 4
        items = tuple(x for x in c[i + 1 : -3])
        return DirectiveBlock(name, args, items, span=self._span(c[0], c[-1]))

    # ------------------------------------------------------------ plans

    def plan(self, c: list) -> Plan:
        label = None
        context = goal = None
        body = Body()
        subplans = None
        trigger = None
        for x in c:
            if type(x) is _Tag:
                kind = x[0]
                if kind == "context":
                    context = x[1]
                elif kind == "goal":
                    goal = x[1]
                elif kind == "body":
                    body = x[1]
                else:
                    subplans = x[1]
            elif type(x) is Trigger:
                trigger = x
            elif type(x) is Literal or type(x) is Var:
                label = x
        end = c[-1][-1] if type(c[-1]) is _Tag else c[-1]  # a tag's last value has a span
        return Plan(trigger, context, body, label, goal, subplans, span=self._span(c[0], end))  # type: ignore[arg-type]

    def label(self, c: list) -> Literal | Var:
        if type(c[1]) is Var:
            return c[1]
        if type(c[1]) is ListTerm:
            return Literal("", (), c[1].items, annots_tail=c[1].tail, span=self._span(c[0], c[-1]))
        functor, quoted = _atom_text(c[1])
        args: tuple = ()
        annots: tuple = ()
        tail = None
        for x in c[2:]:
            if type(x) is _Args:
                args = x.items
            else:
                annots, tail = x.items, x.tail
        return Literal(functor, args, annots, annots_tail=tail, quoted=quoted,
                       span=self._span(c[0], c[-1]))

    def trigger(self, c: list) -> Trigger:
        if len(c) == 3:
            return Trigger(c[0].value, _TRIGGER_TYPES[c[1].value], c[2], span=self._span(c[0], c[2]))
        return Trigger(c[0].value, "belief", c[1], span=self._span(c[0], c[1]))

    def context(self, c: list) -> _Tag:
        return _Tag(("context", c[1]))

    def goal_condition(self, c: list) -> _Tag:
        return _Tag(("goal", c[1]))

    def plan_body(self, c: list) -> _Tag:
        body = c[1]
        if body.span is None:
            body = Body((), span=self._span(c[0], c[0]))
        return _Tag(("body", body))

    def subplans(self, c: list) -> _Tag:
        return _Tag(("subplans", tuple(c[1:-1]), c[-1]))

    # ------------------------------------------------------------ bodies

    def body(self, c: list) -> Body:
        formulas = tuple(x for x in c if type(x) is not Token)
        return Body(formulas, span=self._whole(c))

    def body_only(self, c: list) -> Body:
        return c[0]

    def term_only(self, c: list) -> object:
        return c[0]

    def group(self, c: list) -> Body:
        return Body(c[1].formulas, span=self._span(c[0], c[2]))

    block = group

    def fork(self, c: list) -> Fork:
        node: Fork | None = None
        branches = [_as_branch(c[0])]
        op = c[1].value
        for i in range(1, len(c), 2):
            this_op = c[i].value
            if this_op != op:
                node = Fork(op, tuple(branches), span=self._span(c[0], c[i - 1]))
                branches = [Body((node,), span=node.span)]
                op = this_op
            branches.append(_as_branch(c[i + 1]))
        return Fork(op, tuple(branches), span=self._span(c[0], c[-1]))

    def op_formula(self, c: list) -> BodyLiteral:
        return BodyLiteral(c[0].value, c[1], span=self._span(c[0], c[1]))

    def expr_formula(self, c: list) -> BodyLiteral:
        return BodyLiteral("", c[0], span=c[0].span)

    def if_(self, c: list) -> If:
        branches = [(c[2], c[4])]
        else_body = None
        for x in c[5:]:
            if type(x) is Body:
                else_body = x
            else:
                branches.append(x)
        last = else_body if else_body is not None else branches[-1][1]
        return If(tuple(branches), else_body, span=self._span(c[0], last))

    def elif_(self, c: list) -> tuple:
        return (c[2], c[4])

    def else_(self, c: list) -> Body:
        return c[1]

    def while_(self, c: list) -> While:
        return While(c[2], c[4], span=self._span(c[0], c[4]))

    def for_(self, c: list) -> For:
        return For(c[2], c[4], span=self._span(c[0], c[4]))

    # ------------------------------------------------------------ code terms

    def code_empty(self, c: list) -> Body:
        return Body((), span=self._span(c[0], c[1]))

    def code_plan(self, c: list) -> Plan:
        return self.plan(c)

    def code_trigger(self, c: list) -> Trigger:
        t = c[1]
        return Trigger(t.op, t.type, t.literal, span=self._span(c[0], c[2]))

    def code_rule(self, c: list) -> Rule:
        return Rule(c[1], c[3], span=self._span(c[0], c[4]))

    def code_body(self, c: list) -> Body:
        formulas: list = []
        for x in c[1:-1]:
            if type(x) is Body and x is not c[1]:
                formulas.extend(x.formulas)
            elif type(x) is not Token:
                formulas.append(x)
        return Body(tuple(formulas), span=self._span(c[0], c[-1]))

    def belief_trigger(self, c: list) -> BodyLiteral:
        return BodyLiteral(c[0].value, c[1], span=self._span(c[0], c[1]))

    # ------------------------------------------------------------ terms

    def binop(self, c: list) -> BinOp:
        return BinOp(c[1].value, c[0], c[2], span=self._span(c[0], c[2]))

    def unop(self, c: list) -> UnOp | Number:
        op = c[0].value
        operand = c[1]
        if op == "-" and type(operand) is Number and operand.value >= 0:
            # `-2` is a negative number, `-(2)` a negation: look at what lies between
            gap = self.text[c[0].end_pos : operand.span.start]  # type: ignore[union-attr]
            if "(" not in gap:
                return Number(-operand.value, span=self._span(c[0], operand))
        return UnOp(op, operand, span=self._span(c[0], operand))

    def paren(self, c: list) -> object:
        return c[1]

    def number(self, c: list) -> Number:
        tok = c[0]
        text = tok.value
        value: int | float = int(text) if text.isdigit() else float(text)
        return Number(value, span=self._span(tok, tok))

    def string(self, c: list) -> String:
        tok = c[0]
        return String(_unescape(tok.value[1:-1]), span=self._span(tok, tok))

    def literal(self, c: list) -> Literal:
        namespace = None
        negated = False
        i = 0
        first = c[0]
        if first.type != "ATOM" or (len(c) > 1 and type(c[1]) is Token and c[1].value == "::"):
            # namespace and/or strong negation before the predicate
            if first.value == "::":
                namespace = ""
                i = 1
            elif first.value != "~":
                namespace = _atom_text(first)[0] if first.type == "ATOM" else first.value
                i = 2
            if c[i].value == "~":
                negated = True
                i += 1
        functor, quoted = _atom_text(c[i])
        args: tuple = ()
        annots: tuple = ()
        tail = None
        for x in c[i + 1 :]:
            if type(x) is _Args:
                args = x.items
            else:
                annots, tail = x.items, x.tail
        return Literal(functor, args, annots, negated, namespace, tail, quoted,
                       span=self._span(first, c[-1]))

    def args(self, c: list) -> _Args:
        return _Args(tuple(c[1::2]), self._span(c[0], c[-1]))

    def var(self, c: list) -> Var:
        tok = c[0]
        if len(c) == 1:
            return Var(tok.value, span=self._span(tok, tok))
        annots = c[1]
        return Var(tok.value, annots.items, annots.tail, span=self._span(tok, annots))

    def list(self, c: list) -> ListTerm:
        if len(c) == 2:
            return ListTerm((), None, span=self._span(c[0], c[1]))
        items = []
        tail = None
        i = 1
        n = len(c) - 1
        while i < n:
            items.append(c[i])
            sep = c[i + 1]
            if sep.value == "|":
                tail = c[i + 2]
                break
            i += 2
        return ListTerm(tuple(items), tail, span=self._span(c[0], c[-1]))


def _spanned(x: object) -> bool:
    return type(x) is Token or getattr(x, "span", None) is not None


def _atom_text(tok: Token) -> tuple[str, bool]:
    text = tok.value
    if text.startswith("'"):
        return text[1:-1], True
    return text, False


def _as_branch(x: object) -> Body:
    if type(x) is Body:
        return x
    return Body((x,), span=x.span)  # type: ignore[attr-defined]


# ---------------------------------------------------------------- loading the grammar


def grammar_text() -> str:
    """The grammar: from the installed package, else from the source tree (editable install)."""
    try:
        from importlib.resources import files

        return (files("apxform") / "grammars" / "agentspeak.lark").read_text(encoding="utf-8")
    except (FileNotFoundError, ModuleNotFoundError, NotADirectoryError):
        root = Path(__file__).resolve().parents[2]
        return (root / "grammars" / "agentspeak.lark").read_text(encoding="utf-8")


def _cache_path() -> str | bool:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    directory = os.path.join(base, "apxform")
    try:
        os.makedirs(directory, exist_ok=True)
    except OSError:
        return False
    if not os.access(directory, os.W_OK):
        return False
    import hashlib

    import lark

    key = hashlib.sha256((grammar_text() + lark.__version__).encode()).hexdigest()[:16]
    return os.path.join(directory, f"agentspeak-{key}.lark-cache")


_lock = threading.Lock()
_builder = _Builder()
_lark: Lark | None = None


def _parser() -> Lark:
    global _lark
    if _lark is None:
        _lark = Lark(
            grammar_text(),
            parser="lalr",
            lexer="contextual",
            transformer=_builder,
            keep_all_tokens=True,
            start=["start", "term_only", "body_only", "plan_only"],
            cache=_cache_path(),
        )
    return _lark


# ---------------------------------------------------------------- errors

_DOT_NOTE = ("Jason reads a '.' followed by a letter or digit as part of an atom: "
             "put a space or a newline after the '.' that ends a component")
_TERMINAL_WORDS = {
    "ATOM": "an atom",
    "VAR": "a variable",
    "UNNAMEDVAR": "'_'",
    "NUMBER": "a number",
    "STRING": "a string",
    "DOT": "'.'",
    "$END": "end of input",
}
_TERM_STARTS = {"ATOM", "VAR", "NUMBER", "STRING", "UNNAMEDVAR"}
# tokens that only start a term, folded into "a term" / "a literal" when those are expected
_TERM_PUNCTUATION = {"(", "[", "{", "-", "+", "~", "::", "not"}
_LITERAL_PUNCTUATION = {"~", "::"}
_OPERATORS = {"&", "|", "*", "+", "-", "/", "<", "=", ">", "**", "<=", "==", ">=", "=..", "\\==",
              "div", "mod"}


class _NoLexer:
    """Stands in for lark's lexer thread when asking a parser state what it accepts."""

    _Token = Token


def _acceptable(exc: UnexpectedInput, fallback: set[str]) -> set[str]:
    """The terminals that could really come next (LALR lookaheads before reductions are wider)."""
    parser = getattr(exc, "interactive_parser", None)
    state = getattr(exc, "state", None)
    try:
        if parser is None and isinstance(state, ParserState):
            parser = InteractiveParser(None, state, _NoLexer())
        if parser is not None:
            return set(parser.accepts())
    except Exception:  # noqa: BLE001 - best effort: a worse message, never a crash
        return fallback
    return fallback


def _expected_words(expected: set[str], lark: Lark, stack: list) -> tuple[str, ...]:
    names = set(expected)
    by_name = {t.name: t for t in lark.terminals}

    def value(name: str) -> str | None:
        terminal = by_name.get(name)
        return terminal.pattern.value if terminal is not None and terminal.pattern.type == "str" \
            else None

    words: list[str] = []
    if _TERM_STARTS <= names:
        names = {n for n in names - _TERM_STARTS if value(n) not in _TERM_PUNCTUATION}
        words.append("a term")
    elif {"ATOM", "VAR"} <= names:
        names = {n for n in names - {"ATOM", "VAR", "UNNAMEDVAR"}
                 if value(n) not in _LITERAL_PUNCTUATION}
        words.append("a literal or variable")
    elif "ATOM" in names:
        names = {n for n in names - {"ATOM"} if value(n) not in _LITERAL_PUNCTUATION}
        words.append("an atom")
    if sum(1 for n in names if value(n) in _OPERATORS) >= 5:
        names = {n for n in names if value(n) not in _OPERATORS}
        words.append("an operator")
    rest = []
    for name in names:
        if name == "DOT":
            rest.append(f"'.' to end the {_component(stack)}")
        elif name in _TERMINAL_WORDS:
            rest.append(_TERMINAL_WORDS[name])
        elif value(name) is not None:
            rest.append(f"'{value(name)}'")
        else:
            rest.append(name.lower())
    return tuple(dict.fromkeys(words + sorted(rest, key=lambda w: (len(w), w))))


def _component(stack: list) -> str:
    for value in stack:
        if type(value) is Trigger:
            return "plan"
        if type(value) is Token and value.value == ":-":
            return "rule"
    return "belief"


def _describe(tok: Token) -> str:
    if tok.type == "$END":
        return "end of input"
    kinds = {"ATOM": "atom", "VAR": "variable", "UNNAMEDVAR": "variable", "NUMBER": "number",
             "STRING": "string"}
    kind = kinds.get(tok.type)
    if kind:
        return f"{kind} {tok.value}" if tok.type != "ATOM" else f"atom '{tok.value}'"
    return f"'{tok.value}'"


def _point(file: str, text: str, pos: int) -> Span:
    pos = max(0, min(pos, len(text)))
    line = text.count("\n", 0, pos) + 1
    column = pos - (text.rfind("\n", 0, pos) + 1) + 1
    return Span(file, pos, pos, line, column, line, column)


def _diagnose(exc: UnexpectedInput, file: str, text: str, lark: Lark) -> tuple[Diagnostic, int]:
    """The diagnostic for one lark error, and the text offset where it happened."""
    if isinstance(exc, UnexpectedCharacters):
        pos = exc.pos_in_stream
        ch = text[pos]
        notes: tuple[str, ...] = ()
        if ch == '"':
            message = "unterminated string (strings end on the same line)"
        elif text.startswith("/*", pos):
            message = "unterminated comment '/*'"
        elif ch == "." and pos + 1 < len(text) and (text[pos + 1].isalnum() or text[pos + 1] == "_"):
            message = "unexpected atom '" + re.match(r"\.[\w.]*", text[pos:]).group(0) + "'"  # type: ignore[union-attr]
            notes = (_DOT_NOTE,)
        else:
            message = f"unexpected character {ch!r}"
        stack = _stack(exc)
        expected = _expected_words(_acceptable(exc, set(exc.allowed or ())), lark, stack)
        return error(message, _point(file, text, pos), expected, notes), pos
    if isinstance(exc, UnexpectedToken):
        tok = exc.token
        stack = _stack(exc)
        expected = _expected_words(_acceptable(exc, set(exc.expected)), lark, stack)
        if tok.type == "$END":
            pos = len(text)
            return error("unexpected end of input", _point(file, text, pos), expected), pos
        pos = tok.start_pos
        span = Span(file, pos, tok.end_pos, tok.line, tok.column, tok.end_line, tok.end_column)
        notes: tuple[str, ...] = ()
        previous = _last_line(stack)
        if any(word.startswith("'.'") for word in expected) and previous and previous < tok.line:
            notes = (f"is a '.' missing at the end of line {previous}?",)
        if tok.type == "ATOM" and tok.value.startswith(".") and pos > 0 and \
                not text[pos - 1].isspace():
            notes = (*notes, _DOT_NOTE)
        if text.startswith("/*", pos):
            return error("unterminated comment '/*'", span, (), ("a comment ends with '*/'",)), pos
        return error(f"unexpected {_describe(tok)}", span, expected, notes), pos
    assert isinstance(exc, UnexpectedEOF)
    pos = len(text)
    return error("unexpected end of input", _point(file, text, pos)), pos


def _last_line(stack: list) -> int | None:
    """The line where the text parsed so far ends."""
    for value in reversed(stack):
        if type(value) is Token:
            return value.end_line
        span = getattr(value, "span", None)
        if span is not None:
            return span.end_line
    return None


def _stack(exc: UnexpectedInput) -> list:
    parser = getattr(exc, "interactive_parser", None)
    state = parser.parser_state if parser is not None else getattr(exc, "state", None)
    return list(getattr(state, "value_stack", ()))


# a `.` that ends a component (not the dots of `=..`), where parsing resumes after an error
_ITEM_END = re.compile(r"(?<![=.])\.(?=\s|\Z|//|/\*)")


def _blank(text: str, start: int, end: int) -> str:
    """``text`` with ``[start, end)`` replaced by spaces (newlines kept, so positions hold)."""
    hole = "".join("\n" if ch == "\n" else " " for ch in text[start:end])
    return text[:start] + hole + text[end:]


def _run(text: str, file: str, start: str) -> object:
    """Parse with lark; on errors, collect them (resynchronising at component ends) and raise."""
    lark = _parser()
    diagnostics: list[Diagnostic] = []
    work = text
    with _lock:
        _builder.file = file
        while True:
            _builder.text = work
            try:
                result = lark.parse(work, start=start)
            except UnexpectedInput as exc:
                diagnostic, pos = _diagnose(exc, file, work, lark)
                diagnostics.append(diagnostic)
                if start != "start" or len(diagnostics) >= _MAX_ERRORS:
                    break
                # drop the broken component: from the end of the previous one to the end of this one
                before = [m.end() for m in _ITEM_END.finditer(work, 0, pos)]
                begin = before[-1] if before else 0
                after = _ITEM_END.search(work, pos)
                if after is None:
                    break
                work = _blank(work, begin, after.end())
                continue
            except RecursionError:
                diagnostics.append(error("program nested too deeply", _point(file, text, 0)))
                break
            if not diagnostics:
                return result
            break
    raise DiagnosticError(diagnostics)


# ---------------------------------------------------------------- public API


def parse_program(text: str, file: str = "<string>") -> Program:
    """Parse an agent program (``.asl`` text); includes are not resolved."""
    items = _run(text, file, "start")
    return Program(tuple(items), file, text)  # type: ignore[arg-type]


def parse_file(path: str | os.PathLike[str], include_paths: Sequence[str | os.PathLike[str]] = ()
               ) -> Program:
    """Read and parse a UTF-8 ``.asl`` file, resolving ``{ include("f.asl") }`` recursively."""
    from apxform.syntax.includes import load_program

    return load_program(path, include_paths)


def parse_term(text: str, file: str = "<string>") -> ast.Term:
    """Parse one term (``p(X)[a]``, ``X + 1``, ``{ +!g <- a }``...)."""
    return _run(text, file, "term_only")  # type: ignore[return-value]


def parse_body(text: str, file: str = "<string>") -> Body:
    """Parse a plan body (``a; !g; ?b(X)``)."""
    return _run(text, file, "body_only")  # type: ignore[return-value]


def parse_plan(text: str, file: str = "<string>") -> Plan:
    """Parse one plan; the final ``.`` is optional."""
    return _run(text, file, "plan_only")  # type: ignore[return-value]
