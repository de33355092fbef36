"""Where BASCOM 5.30a puts each variable in the data area, read from real builds.

    RETRO_BINARIES=... python tools/bascom_data_probe.py A.bas ...   # compile each
    python tools/bascom_data_probe.py --cache                        # the oracle's cache
    python tools/bascom_data_probe.py --cache --save tests/data/bascom_data_layout.json

For each program: its real listing (``BASCOM P,P=P``) names every variable an
instruction refers to (``DW X!``, ``LXI H,A%+0004``, ``SHLD T:01``); the linked program's
bytes at that instruction hold the variable's absolute address.  Printed: each data
symbol with its address (hex and decimal, as VARPTR gives it) and the line where the
listing first names it, beside retro's model (``retro/basic/datalayout.py``), and
whether they agree.  ``--cache`` reads the builds with a listing that
``retro.real.compile_bascom`` keeps in its cache (no binary is run).  ``--save FILE``
writes each program's text and its measured symbols (what tests/test_datalayout.py
checks the model against; programs under 2,000 characters, or 8,000 with
temporaries), programs of a CHAIN's COMMON left out.  Nothing of the
binaries is kept: the listing and the bytes stay in memory.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

from retro.real import _cache_dir

_HEAD = re.compile(r"^ ([0-9A-F]{4}) ([0-9A-F]{4})\t?(.*)$")
_INS = re.compile(r"^\t\*\* ([0-9A-F]{4})'(?:\s*\w+:)*\s*(\w+)\s+([^\s;]*)")
_SYM = re.compile(r"^(?:[HDB],)?([A-Z$][A-Z0-9.$]*[!%#$]|T:\d\d|\d+F[!%#]|\$\w+%)(\+[0-9A-F]{4})?$")
_WIDTH = {"DW": 0, "LXI": 1, "LHLD": 1, "SHLD": 1, "LDA": 1, "STA": 1}


def source_of(listing: str) -> str:
    """The program's text, from the listing's line heads."""
    out = []
    for raw in listing.splitlines():
        if raw.endswith("Fatal Error(s)"):
            break
        h = _HEAD.match(raw)
        if h and re.match(r"\s*\d+", h.group(3)):
            out.append(h.group(3))
    return "\n".join(out) + "\n"


def symbols(listing: str, com: bytes, start: int) -> dict:
    """{(symbol, address): first line} of every data symbol the listing names (an
    element's ``+offset`` taken off: the array's base).

    The COM's first bytes move the image (from ``src`` in memory, COM offset
    ``src - 100H``) up to ``start``: LXI H,start; LXI B,len; LXI D,src."""
    src = com[7] | com[8] << 8
    dest = com[1] | com[2] << 8
    if dest != start:
        raise ValueError(f"the COM moves its image to {dest:04X}, not {start:04X}")
    found: dict = {}
    line = None
    for raw in listing.splitlines():
        if raw.endswith("Fatal Error(s)"):
            break
        h = _HEAD.match(raw)
        if h:
            mt = re.match(r"\s*(\d+)", h.group(3))
            line = int(mt.group(1)) if mt else line
            continue
        i = _INS.match(raw)
        if not i or i.group(2) not in _WIDTH:
            continue
        sm = _SYM.match(i.group(3))
        if not sm:
            continue
        at = int(i.group(1), 16) + _WIDTH[i.group(2)] + start - dest + src - 0x100
        word = com[at] | com[at + 1] << 8
        addr = word - (int(sm.group(2)[1:], 16) if sm.group(2) else 0)
        name = sm.group(1)
        # a scalar and an array of one name share it: each address, its first line
        found.setdefault((name, addr), line)
    return found


def cached_builds():
    """(name, listing, com, start) of every cached build with a listing."""
    from retro.real import _START, _read
    root = _cache_dir()
    for d in sorted(root.iterdir()) if root and root.is_dir() else ():
        prn, com, link = d / "P.PRN", d / "P.COM", d / "link.txt"
        if prn.is_file() and com.is_file() and link.is_file():
            m = _START.search(link.read_text(encoding="latin-1"))
            if m:
                yield d.name, _read(prn), com.read_bytes(), int(m.group(1), 16)


def model_of(program):
    """retro's layout of a parsed program, with codesize's count of temporaries."""
    from retro.basic.codesize import main_bytes
    from retro.basic.datalayout import bascom_data
    _, sz = main_bytes(program)
    return bascom_data(program, sz.fac_temps, sz.int_temps)


def compare(name, listing, com, start, verbose=True) -> tuple[int, int]:
    """Print the real symbols beside the model's; (agreeing, compared).  The runtime's
    own ($AC%, below 4000H) are left out."""
    from retro.basic.parser import parse_program
    real = {k: v for k, v in symbols(listing, com, start).items() if k[1] >= 0x4000}
    try:
        model = model_of(parse_program(source_of(listing))).by_symbol()
    except Exception as e:      # noqa: BLE001  a program the model cannot read
        print(f"{name}: model failed: {type(e).__name__}: {e}")
        return 0, 0
    good = 0
    lines = []
    for (sym, addr), line in sorted(real.items(), key=lambda kv: kv[0][1]):
        got = model.get(sym, set())
        ok = addr in got
        good += ok
        lines.append(f"  {sym:10} {addr:04X} {addr:5d}  line {line}  model "
                     f"{' '.join(format(a, '04X') for a in sorted(got)) or '-'}"
                     f"{'' if ok else '  DIFF'}")
    print(f"{name}: {good}/{len(real)}")
    if verbose and good < len(real):
        print(source_of(listing) if len(listing) < 4000 else "")
        print("\n".join(lines))
    return good, len(real)


def main(argv: list[str]) -> int:
    verbose = "-q" not in argv
    argv = [a for a in argv if a != "-q"]
    save = None
    if "--save" in argv:
        k = argv.index("--save")
        save = argv[k + 1]
        del argv[k:k + 2]
    total = [0, 0]
    if argv[:1] == ["--cache"]:
        builds = cached_builds()
    else:
        from retro.real import _START, compile_bascom
        builds = []
        for a in argv:
            b = compile_bascom(Path(a).read_text(encoding="latin-1"), listing=True)
            m = _START.search(b.link or "")
            if b.listing and b.com and m:
                builds.append((a, b.listing, b.com, int(m.group(1), 16)))
    saved = {}
    for name, listing, com, start in builds:
        if save:
            src = source_of(listing)
            syms = sorted((k, a) for (k, a) in symbols(listing, com, start) if a >= 0x4000)
            # kept small (the test parses each): short programs, and longer ones
            # with temporaries
            temps = any(k.startswith(("T:", "$FT")) for k, _ in syms)
            if syms and "COMMON" not in src.upper() and (
                    len(src) < 2000 or temps and len(src) < 8000):
                saved[src] = syms
            continue
        g, n = compare(name, listing, com, start, verbose)
        total[0] += g
        total[1] += n
    if save:
        import json
        Path(save).write_text(json.dumps([{"source": k, "symbols": v}
                                          for k, v in sorted(saved.items())], indent=0) + "\n")
        print(f"{len(saved)} programs written to {save}")
        return 0
    print(f"all: {total[0]}/{total[1]} symbols at the model's address")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
