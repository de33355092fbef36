"""MBASIC's LIST: a program's lines as the interpreter shows them again.

MBASIC keeps a line crunched (keywords as tokens, constants in binary) and LIST spells it
out again.  Measured with the real MBASIC 5.21 (tests/corpus/m6_cmd_list*):

* keywords and variable names come out in capitals, ``?`` as ``PRINT``; strings, the text
  of a ``REM``, a ``'`` remark and a ``DATA`` statement as typed, and so are the spaces;
* a constant is printed again from its value, as PRINT prints it but without the sign's
  place, with the letter that keeps its type: ``1e3`` lists ``1000!``, ``2.50`` ``2.5``,
  ``007`` ``7``, ``3%`` ``3``, ``1d2`` ``100#``, ``123456789`` (a double) ``123456789#``,
  ``1.23E-05`` ``.0000123``, ``65535`` ``65535!``; ``&h1f`` lists ``&H1F``;
* a line number after GOTO and the like as typed.
"""

from __future__ import annotations

from ..numbers import fout
from .tokens import _NUMBER, TokenizeError, go_word, split_line_number, tokenize


def _number(text: str, tok) -> str:
    value, kind = tok.value[0], tok.value[1]
    if text[tok.col] == "&":
        if text[tok.col + 1:tok.col + 2].upper() == "H":
            return f"&H{value & 0xFFFF:X}"
        return f"&O{value & 0xFFFF:o}"
    if kind == "int":
        return str(value)
    if kind == "sng":
        s = fout.str_sng(value).lstrip(" ")
        return s if ("." in s or "E" in s) else s + "!"
    s = fout.str_dbl(value).lstrip(" ")
    return s if "D" in s else s + "#"


def _end(text: str, tok) -> int:
    """Where the token's text ends in the statement text."""
    kind, col = tok.type, tok.col
    if kind == "STRING":
        j = text.find('"', col + 1)
        return len(text) if j < 0 else j + 1
    if kind in ("REM", "DATA"):
        return len(text) if kind == "REM" else col + 4 + len(tok.value)
    if kind == "NUMBER":
        return tok.col_end or col + _NUMBER.match(text, col).end() - col
    if kind == "LINENUM":
        j = col
        while j < len(text) and text[j].isdigit():
            j += 1
        return j
    go = go_word(text, col)
    if go:
        return col + go[1]
    return col + (1 if tok.value == "?" else max(1, len(str(tok.value))))


def listed(text: str) -> str:
    """One line's statement text (no line number) as LIST shows it."""
    try:
        toks = tokenize(text)
    except (TokenizeError, ValueError, ArithmeticError):
        return text
    out: list[str] = []
    pos = 0
    for k, tok in enumerate(toks):
        if tok.type == "REM" and k and toks[k - 1].type == "COLON" \
                and toks[k - 1].col == tok.col:
            out.append(text[pos:])           # a ' remark: as typed
            pos = len(text)
            break
        if tok.type == "COLON" and text[tok.col] == "'":
            continue                          # the ' itself comes with its REM
        out.append(text[pos:tok.col])
        end = _end(text, tok)
        if tok.type == "NUMBER":
            out.append(_number(text, tok))
        elif tok.type == "PRINT" and tok.value == "?":
            out.append("PRINT")
        elif tok.type in ("REM", "DATA"):
            word = tok.type
            out.append(word + text[tok.col + len(word):end])
        elif tok.type in ("STRING", "LINENUM"):
            out.append(text[tok.col:end])
        else:
            out.append(text[tok.col:end].upper())
        pos = end
    out.append(text[pos:])
    return "".join(out)


def listing(source: str, lo: int, hi: int) -> list[str]:
    """The lines ``lo``-``hi`` of a program's text, as LIST shows them (a line typed
    again replaces the earlier one)."""
    lines: dict[int, str] = {}
    for raw in source.split("\x1a", 1)[0].splitlines():
        number, text = split_line_number(raw)
        if number is not None:
            lines[number] = text.rstrip("\r")
    return [f"{n} {listed(lines[n])}" for n in sorted(lines) if lo <= n <= hi]
