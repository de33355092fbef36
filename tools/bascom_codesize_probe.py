"""BASCOM's code size and L80's layout, measured: for each program, ``BASCOM P,P=P``
(the listing: each line's code offset, the main module's code and data bytes) and L80
with its load map (``L80 P,P/N`` then ``BASLIB/S``, ``/M``, ``/E``: where the main
module, each library module and the runtime's tail went, and the program's end).

    RETRO_BINARIES=... python tools/bascom_codesize_probe.py LAYOUT.csv LINES.csv A.bas ...

LAYOUT.csv: program, source, switches, data (start - 4000H), start, main_end (start +
the listing's code bytes), lib_end (where $MEMRY, the tail, starts), end.  LINES.csv:
program, line, bytes (the code of each line as the listing offsets give it; the first
line with code less its CALL $530).  A program's ``NAME.switches`` beside it gives its
switches.  Only these numbers are kept, nothing of the binaries.
"""

from __future__ import annotations

import csv
import re
import sys
import tempfile
from pathlib import Path

from retro.machine.cpm import Session, text_for_cpm
from retro.real import (
    NEEDED,
    _asm_text,
    _step,
    binaries_folder,
    called_routines,
    fatal_errors,
    stage,
)

_HEAD = re.compile(r"^ ([0-9A-F]{4}) ([0-9A-F]{4})\t?(.*)$")
_SYM = re.compile(r"(?<![-\w$.])([A-Z$][A-Z$.0-9]*)\s+([0-9A-F]{4})\s")
_END = re.compile(r"\[([0-9A-F]{4})\s+([0-9A-F]{4})")


def listing_lines(text: str) -> tuple[list[tuple[int | None, int]], int, int]:
    """[(line, bytes)], the main module's code bytes and data bytes, from P.PRN."""
    heads = []
    for raw in text.splitlines():
        if raw.endswith("Fatal Error(s)"):
            break
        h = _HEAD.match(raw)
        if h:
            m = re.match(r"\s*(\d+)", h.group(3))
            heads.append((int(m.group(1)) if m else None, int(h.group(1), 16),
                          int(h.group(2), 16)))
    rows, first = [], True
    for (line, off, _), (_, nxt, _) in zip(heads, heads[1:]):
        size = nxt - off
        if first and size and line is not None:
            size -= 3                          # the program's CALL $530
            first = False
        rows.append((line, size))
    return rows, heads[-1][1], heads[-1][2]


def link_layout(text: str) -> tuple[int, int, int]:
    """L80's start, the tail's start ($MEMRY) and the end, from its map."""
    text = text.split("BASLIB/S")[-1]
    syms = {n: int(a, 16) for n, a in _SYM.findall(text)}
    m = _END.search(text)
    return int(m.group(1), 16), syms["$MEMRY"], int(m.group(2), 16)


def build(source: str, switches: str) -> tuple[str, str] | None:
    """(listing, L80's console with the map), or None when BASCOM refused it."""
    mods = called_routines(source)
    files = NEEDED["bascom"] + (NEEDED["routines"] if mods else ())
    with tempfile.TemporaryDirectory(prefix="retro-probe-") as tmp:
        d = Path(tmp)
        stage(d, files, binaries_folder(files))
        (d / "P.BAS").write_bytes(text_for_cpm(source))
        s = Session(d, ["BASLIB/S", "/M", "/E"])
        if fatal_errors(_step(s, f"BASCOM P,P=P{switches}")):
            return None
        listing = (d / "P.PRN").read_text(encoding="latin-1")
        for mod in mods:
            (d / f"{mod}.MAC").write_bytes(text_for_cpm(_asm_text(mod)))
            _step(s, f"M80 ={mod}/L")
        return listing, _step(s, "L80 " + ",".join(["P", *mods, "P/N"]))


def measure(path: Path) -> tuple[dict, list] | None:
    sw = path.with_suffix(".switches")
    switches = sw.read_text().strip().upper() if sw.exists() else ""
    got = build(path.read_text(encoding="latin-1"), switches)
    if got is None:
        return None
    lines, code, data = listing_lines(got[0])
    start, lib_end, end = link_layout(got[1])
    return ({"program": path.stem, "source": str(path), "switches": switches, "data": data,
             "start": start, "main_end": start + code, "lib_end": lib_end, "end": end},
            [(path.stem, n, b) for n, b in lines if n is not None])


if __name__ == "__main__":
    layout_csv, lines_csv, *paths = sys.argv[1:]
    layouts, lines = [], []
    for p in paths:
        got = measure(Path(p))
        print(p, "refused" if got is None else got[0], file=sys.stderr, flush=True)
        if got:
            layouts.append(got[0])
            lines.extend(got[1])
    with open(layout_csv, "w", newline="") as f:
        w = csv.DictWriter(f, list(layouts[0]))
        w.writeheader()
        w.writerows(layouts)
    with open(lines_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["program", "line", "bytes"])
        w.writerows(lines)
