"""BRUN's start-up: the T-states a compiled BASCOM program spends before its first line.

Measured with the oracle (``retro/data/measured/bascom_startup.csv``, how in its
header): from the CCP's command to the first line's code the real BRUN 5.30a loads
the program (a BDOS read per 128-byte record) and clears its data area.  A program
measured there (the four listings, matched by :func:`fingerprint` of their lines)
starts at its measured T-state.  Any other program starts at the smallest measured
one (``10 END``) plus 34 T per byte of its variables and DIMmed arrays (the
clearing, as ``10 DIM A%(1000)`` measures it); its code's records are not counted (the fit's
6,053 T per record above four needs the code's size, which retro does not know).
"""

from __future__ import annotations

import csv
import hashlib
from functools import cache

from ..hardware import DATA
from . import model as m

SIZES = {"int": 2, "sng": 4, "dbl": 8, "str": 3}   # a scalar's bytes
CLEAR_PER_BYTE = 34            # bascom_startup.csv: (S2 - S1) / (its 2,002 bytes), 34.1


def fingerprint(program: m.Program) -> str:
    """A digest of the program's numbered lines as the parser read them."""
    text = "\n".join(f"{ln.number} {ln.text}" for ln in program.lines)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


@cache
def _measured() -> tuple[dict[str, int], int]:
    with open(DATA / "measured" / "bascom_startup.csv", newline="") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    by_print = {r["fingerprint"]: int(r["first_line_tstates"]) for r in rows if r["fingerprint"]}
    floor = min(int(r["first_line_tstates"]) for r in rows)
    return by_print, floor


def bascom_startup(program: m.Program, data_bytes: int) -> int:
    """T-states from the program's start to its first line; ``data_bytes``: its
    variables' and DIMmed arrays' bytes (the compiler's count)."""
    by_print, floor = _measured()
    got = by_print.get(fingerprint(program))
    if got is not None:
        return got
    return floor + CLEAR_PER_BYTE * data_bytes
