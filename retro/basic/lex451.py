"""BASCOM's /4 switch: a line read with BASIC-80 4.51's lexical conventions.

BASCOM 5.30's manual: under ``/4`` spaces are not needed between words, a reserved
word is found wherever it starts (``FORI=1TO3`` is ``FOR I=1 TO 3``, so a name may not
hold one), and only a name's first two characters count (``ALPHA`` and ``ALBERT`` are
``AL``).  :func:`respell` rewrites a line so that the 5.21 cruncher of ``tokens.py``
reads it that way: each reserved word set apart by spaces, each name cut to two
characters and its type character.  Strings, REM and DATA text are kept as written.
"""

from __future__ import annotations

from .tokens import RESERVED, TYPE_CHARS


def _word_at(text: str, i: int) -> str | None:
    """The reserved word starting at text[i] (4.51: whatever follows it)."""
    for word in RESERVED.get(text[i].upper(), ()):
        if text[i:i + len(word)].upper() == word:
            return word
    return None


def respell(text: str) -> str:
    """``text`` (a line's statements) as 5.21's cruncher must see it to read it as
    4.51 did.

    >>> respell("FORI=1TO3:PRINTI;:NEXTI")
    'FOR I=1 TO 3:PRINT I;:NEXT I'
    >>> respell('ALPHA=1:ALBERT=2:PRINT ALPHA,"TOTAL"')
    'AL=1:AL=2:PRINT AL,"TOTAL"'
    """
    out: list[str] = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = text.find('"', i + 1)
            j = n if j < 0 else j + 1
            out.append(text[i:j])
            i = j
            continue
        if c == "'":
            out.append(text[i:])
            break
        if c == "&" and i + 1 < n and text[i + 1].upper() in "HO":
            j = i + 2
            while j < n and text[j].upper() in "0123456789ABCDEF":
                j += 1
            out.append(text[i:j])
            i = j
            continue
        if c.isdigit() or c == ".":
            j = i
            while j < n and (text[j].isdigit() or text[j] in ". "):
                j += 1
            if j < n and text[j].upper() in "ED" and (
                    j + 1 < n and (text[j + 1].isdigit() or text[j + 1] in "+-")):
                j += 2
                while j < n and text[j].isdigit():
                    j += 1
            out.append(text[i:j])
            i = j
            continue
        if c.isalpha():
            word = _word_at(text, i)
            if word is not None:
                if out and (out[-1][-1:].isalnum() or out[-1][-1:] in "." + TYPE_CHARS):
                    out.append(" ")
                out.append(word)
                i += len(word)
                if i < n and (text[i].isalnum() or text[i] == ".") and word != "FN":
                    out.append(" ")
                if word == "REM":
                    out.append(text[i:])
                    break
                if word == "DATA":
                    j = text.find(":", i)
                    j = n if j < 0 else j
                    out.append(text[i:j])
                    i = j
                continue
            j = i + 1
            while j < n and (text[j].isalnum() or text[j] == ".") and _word_at(text, j) is None:
                j += 1
            name = text[i:j][:2]
            if j < n and text[j] in TYPE_CHARS:
                name += text[j]
                j += 1
            out.append(name)
            i = j
            continue
        out.append(c)
        i += 1
    return "".join(out)
