"""MBASIC 5.21's memory as FRE(0) counts it: program text, variables, arrays, strings.

Measured with the real MBASIC under the ground truth's 62K CP/M (tests/corpus/fre_*):
the free bytes of an empty program are 29763; each program line takes 5 bytes (link,
line number, end mark) plus its crunched text; a simple variable takes 4 bytes (type,
two name characters, count of the others) plus the other characters of its name plus
its value (integer 2, single 4, double 8, string descriptor 3); an array 7 bytes plus
2 per dimension plus its elements (and its name's other characters); a string made
while the program runs takes its length in string space (one that points into the
program text, a literal, takes none).  GOSUB and FOR entries live on the stack and
leave FRE alone.

The crunched text follows the cruncher (``tokens``): a reserved word is one byte, two
for the functions MBASIC codes behind 0FFH; ``'`` is three (``:REM'``) and ELSE two
(``:ELSE``); a line number after GOTO & co is three; a constant 0 to 9 one byte, 10 to
255 two, other integers three, a single five, a double nine, &H/&O three; every other
character (spaces kept) one.
"""

from __future__ import annotations

from ..numbers import fin
from ..numbers.errors import Overflow

EMPTY_FREE = 29763               # FRE(0) with no program (MBASIC's "Bytes free")
# CLEAR ,top[,stack]: the top of BASIC's memory and the stack's bytes MBASIC starts with
# (derived from FRE(0) after CLEAR ,40000 and CLEAR 100,38000,200: 15311 and 312 bytes
# fewer; tests/corpus/m6_clearargs)
MBASIC_TOP = 55311
MBASIC_STACK = 512
VALUE_BYTES = {"int": 2, "sng": 4, "dbl": 8, "str": 3}
# the functions the cruncher codes as 0FFH and a second byte
TWO_BYTE = frozenset("""LEFT$ RIGHT$ MID$ SGN INT ABS SQR RND SIN LOG EXP COS TAN ATN FRE
INP POS LEN STR$ VAL ASC CHR$ PEEK SPACE$ OCT$ HEX$ LPOS CINT CSNG CDBL FIX CVI CVS CVD
EOF LOC LOF MKI$ MKS$ MKD$""".split())


def _number_bytes(value, kind: str) -> int:
    if kind == "int":
        return 1 if 0 <= value <= 9 else (2 if 0 <= value <= 255 else 3)
    return 5 if kind == "sng" else 9


def crunched_bytes(text: str) -> int:
    """Bytes of one line's statement text once crunched (without link, number, end)."""
    # the cruncher's tables only where a program is compiled (a cached one is not)
    from .tokens import _NUMBER, LINE_NUMBER_KEYWORDS, _end_of_data, _match_keyword, go_word
    n = 0
    i, end = 0, len(text)
    line_numbers = False
    while i < end:
        c = text[i]
        if c == '"':
            j = text.find('"', i + 1)
            j = end if j < 0 else j + 1
            n += j - i
            i = j
            line_numbers = False
            continue
        if c == "'":
            return n + 3 + (end - i - 1)
        if c.isalpha():
            word = _match_keyword(text, i)
            if word is None:
                j = i + 1
                while j < end and (text[j].isalnum() or text[j] == "."):
                    j += 1
                if j < end and text[j] in "%!#$":
                    j += 1
                n += j - i
                i = j
                line_numbers = False
                continue
            go = go_word(text, i)
            length = go[1] if go else len(word)
            if word == "REM":
                return n + 1 + (end - i - length)
            # ELSE gets a hidden ':' before it, WHILE a '+' token after it (the 5.21
            # cruncher; measured: one byte of FRE per WHILE, tests/corpus/m6_wfprobe*)
            n += 2 if word in TWO_BYTE or word in ("ELSE", "WHILE") else 1
            i += length
            if word == "DATA":
                j = _end_of_data(text, i)
                n += j - i
                i = j
            line_numbers = word in LINE_NUMBER_KEYWORDS
            continue
        if c.isdigit() or c == "." or c == "&":
            if line_numbers and c.isdigit():
                while i < end and text[i].isdigit():
                    i += 1
                n += 3
                continue
            try:
                value, kind, j = fin.parse_constant(text, i)
            except fin.BadOctal:                 # &O8: the load stops there
                value, kind = 0, "int"
                j = i + _NUMBER.match(text, i).end() - i
            except Overflow as exc:
                if not hasattr(exc, "result"):   # a % constant out of range: its bytes
                    value, kind = 32767, "int"    # are never made (the load stops)
                    j = i + _NUMBER.match(text, i).end() - i
                else:
                    value, kind, j = exc.result
            except ValueError:
                n, i = n + 1, i + 1
                continue
            n += 3 if c == "&" else _number_bytes(value, kind)
            i = max(j, i + 1)
            line_numbers = False
            continue
        n += 1
        i += 1
        if c not in ", ":
            line_numbers = False
    return n


# where MBASIC's variables start, less the program text's bytes (measured: VARPTR of
# the first variable made is 4 on, tests/corpus/a8_vp_kinds, a8_deffn_vp, a8_autodim_vp)
MBASIC_VARTAB = 25036


def program_bytes(lines) -> int:
    """Bytes the program's text takes (``lines``: of model.Line)."""
    return sum(5 + crunched_bytes(ln.text) for ln in lines)


def name_extra(key: str) -> int:
    """Characters of a variable's name past the first two (key: 's_LONGNAME')."""
    return max(len(key[2:].replace("_dot_", ".")) - 2, 0)


def scalar_bytes(key: str, type_: str) -> int:
    return 4 + name_extra(key) + VALUE_BYTES[type_]


def array_bytes(key: str, type_: str, bounds: tuple[int, ...]) -> int:
    size = 1
    for b in bounds:
        size *= b + 1
    return 7 + name_extra(key) + 2 * len(bounds) + size * VALUE_BYTES[type_]
