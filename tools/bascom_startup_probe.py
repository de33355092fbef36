"""BRUN's start-up measured with the oracle on programs of varied code, variables, arrays,
strings and DATA: for each, the T-state of the first BASIC line's code after the CCP's
``P`` (the oracle's first line-trace row), P.COM's size, and L80's program start and end
(its ``[start end pages]``; the data area runs from 4000H to the start).

    RETRO_BINARIES=... python tools/bascom_startup_probe.py OUT.csv

Nothing of the binaries is stored, only those numbers.
"""

from __future__ import annotations

import csv
import re
import sys

from retro.oracle import run_real_full

_START = re.compile(r"\[([0-9A-F]{4})\s+([0-9A-F]{4})\s+(\d+)\]")


def programs() -> dict[str, str]:
    """name -> source: one thing varied at a time."""
    p = {"end": "10 END\n"}
    for n in (25, 100, 250):
        p[f"lines{n}"] = "".join(f"{10 + 10 * k} X=X+1\n" for k in range(n)) + \
            f"{10 + 10 * n} END\n"
    for n in (20, 80):
        p[f"vars{n}"] = "".join(f"{10 + 10 * k} V{k}=1\n" for k in range(n)) + \
            f"{10 + 10 * n} END\n"
    for n in (100, 3000):
        p[f"dim{n}"] = f"10 DIM A%({n})\n20 END\n"
    p["dimsng500"] = "10 DIM A(500)\n20 END\n"
    for n in (10, 40):
        p[f"str{n}"] = "".join(f'{10 + 10 * k} A$="{"ABCDEFGHIJ" * 5}"\n' for k in range(n)) + \
            f"{10 + 10 * n} END\n"
    for n in (10, 40):
        p[f"data{n}"] = "".join(f"{10 + 10 * k} DATA " + ",".join(str(100 + j) for j in range(12))
                                + "\n" for k in range(n)) + f"{10 + 10 * n} END\n"
    p["print60"] = "".join(f'{10 + 10 * k} PRINT "X";{k}\n' for k in range(60)) + "610 END\n"
    return p


def measure(name: str, source: str) -> dict:
    r = run_real_full(source, "bascom", (), trace=True)
    m = _START.search(r.build.link)
    return {"program": name, "com_bytes": len(r.build.com), "start": m.group(1),
            "end": m.group(2), "first_line_tstates": r.trace.lines[0][0]}


if __name__ == "__main__":
    rows = []
    for name, source in programs().items():
        rows.append(measure(name, source))
        print(rows[-1], file=sys.stderr, flush=True)
    with open(sys.argv[1], "w", newline="") as f:
        w = csv.DictWriter(f, list(rows[0]))
        w.writeheader()
        w.writerows(rows)
