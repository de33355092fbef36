"""BRUN's start-up: the T-states a compiled BASCOM program spends before its first line.

Measured with the oracle (``retro/data/measured/bascom_startup.csv``, how in its
header) on 20 programs of varied code, scalars, arrays, strings and DATA: from the CCP's
command to the first line's code the real BRUN 5.30a takes

    48,718 + 48 T per byte of code above 366 + 34 T per byte of data above 17
    + 19 T per 256 of those data bytes

(``10 END`` has 366 bytes of code and 17 of data; the code is L80's program end less
its start, the data its start less 4000H), every row to the T-state.  Both sizes come
from ``retro/basic/codesize.py``'s model of what BASCOM and L80 make of the program
(the data area, the main module, the library modules, the runtime's tail), which
gives every program here, the four listings among them, to the byte
(tests/test_startup.py).
"""

from __future__ import annotations

import csv
from functools import cache

from ..hardware import DATA
from . import model as m

# bascom_startup.csv: S1 (`10 END`), and the slopes that give every row exactly
BASE, BASE_CODE, BASE_DATA = 48_718, 366, 17
CODE_PER_BYTE = 48             # lines25/100/250, str10/40, data10/40, print60, S3
CLEAR_PER_BYTE = 34            # dim100, vars20: the data area cleared byte by byte
CLEAR_PER_PAGE = 19            # dim3000, S2, dimsng500, vars80, TEACH: per 256 bytes


def first_line(code_bytes: int, data_bytes: int) -> int:
    """T-states to the first line for a program of ``code_bytes`` of code and
    ``data_bytes`` of data area, as L80 lays them out (the runtime's 17 included)."""
    data = data_bytes - BASE_DATA
    return (BASE + CODE_PER_BYTE * (code_bytes - BASE_CODE) + CLEAR_PER_BYTE * data
            + CLEAR_PER_PAGE * (data >> 8))


@cache
def measured() -> list[dict]:
    """The rows of bascom_startup.csv."""
    with open(DATA / "measured" / "bascom_startup.csv", newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def bascom_startup(program: m.Program, layout: dict) -> int:
    """T-states from the program's start to its first line; ``layout``: where the
    linked program lies (:func:`retro.basic.codesize.layout`)."""
    return first_line(layout["code"], layout["data"])
