"""BASCOM's real code size against codesize.py's model, line by line.

    RETRO_BINARIES=... python tools/bascom_size_diff.py [-a] [-q] A.bas ...

For each program: the real listing (``BASCOM P,P=P``) and L80's map, beside the model
of the same lines (``retro/basic/codesize.py``).  Prints each line whose real bytes
differ from the model's (with the listing's instructions for it; ``-a``: every line),
then the layout: the main module's start, its end, the library's bytes and the end,
real and model.  For a corpus case with a stored ``.bascom.out`` the runtime's
``at address`` is printed too, beside the model's for the same line (when retro's
run of it stops at the same line).  ``-q``: only one summary line per program.
Nothing of the binaries is kept (the listing goes to the console only).
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bascom_codesize_probe as probe  # noqa: E402
from bascom_codesize_probe import link_layout  # noqa: E402

from retro.basic import model as m  # noqa: E402
from retro.basic.codesize import Sizer, line_bytes  # noqa: E402
from retro.basic.compiler import compile_program  # noqa: E402
from retro.basic.parser import parse_program  # noqa: E402

_HEAD = re.compile(r"^ ([0-9A-F]{4}) ([0-9A-F]{4})\t?(.*)$")
_INS = re.compile(r"^\t\*\* ([0-9A-F]{4})'(.*)$")


def real_lines(listing: str) -> tuple[dict, dict, int]:
    """{line: bytes}, {line: [instructions]} and the main module's code bytes."""
    heads, ins, cur = [], {}, None
    for raw in listing.splitlines():
        if raw.endswith("Fatal Error(s)"):
            break
        h = _HEAD.match(raw)
        if h:
            mt = re.match(r"\s*(\d+)", h.group(3))
            cur = int(mt.group(1)) if mt else None
            heads.append((cur, int(h.group(1), 16)))
            continue
        i = _INS.match(raw)
        if i and cur is not None:
            ins.setdefault(cur, []).append(f"{i.group(1)} {i.group(2).strip()}")
    sizes, first = {}, True
    for (line, off), (_, nxt) in zip(heads, heads[1:]):
        size = nxt - off
        if first and size and line is not None:
            size -= 3                          # CALL $530
            first = False
        if line is not None:
            sizes[line] = size
    return sizes, ins, heads[-1][1]


_CACHE = Path("/tmp/retro-size-diff")       # the builds, outside the repository


def build(src: str, switches: str):
    """probe.build, kept in /tmp between runs (a build is seconds of emulated CP/M)."""
    import hashlib
    import json
    key = hashlib.sha256((switches + "\0" + src).encode("latin-1", "replace")).hexdigest()
    f = _CACHE / f"{key[:24]}.json"
    if f.exists():
        got = json.loads(f.read_text())
        return None if got is None else tuple(got)
    got = probe.build(src, switches)
    _CACHE.mkdir(exist_ok=True)
    f.write_text(json.dumps(got))
    return got


def retro_said(path: Path, switches: str) -> list:
    """The addresses retro's own run of the case prints."""
    import os
    import shutil
    import tempfile
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from conftest import run_basic
    cwd = os.getcwd()
    path = path.resolve()
    with tempfile.TemporaryDirectory() as tmp:
        disk = path.with_suffix(".disk")
        if disk.is_dir():
            for f in disk.iterdir():
                shutil.copyfile(f, Path(tmp) / f.name)
        inp = path.with_suffix(".in")
        os.chdir(tmp)
        try:
            _, out = run_basic(path, "bascom", inp if inp.exists()
                               else None, max_virtual_seconds=60.0, bascom_switches=switches)
        except Exception as exc:            # a diagnostic tool: say it and go on
            return [f"({exc.__class__.__name__})"]
        finally:
            os.chdir(cwd)
    return re.findall(r"at address ([0-9A-F]{4})", out)


def model_lines(program: m.Program, switches: frozenset) -> dict:
    sz = Sizer(switches)
    return {ln.number: line_bytes(sz, ln) for ln in program.lines}


def one(path: Path, every: bool, quiet: bool) -> None:
    src = path.read_text(encoding="latin-1")
    sw = path.with_suffix(".switches")
    switches = sw.read_text().strip().upper() if sw.exists() else ""
    got = build(src, switches)
    if got is None:
        print(f"{path.stem}: refused")
        return
    listing, link = got
    real, ins, _ = real_lines(listing)
    program = parse_program(src)
    comp = compile_program(program, "bascom", switches)
    lay = comp.layout
    model = model_lines(program, lay.get("switches", frozenset(
        p for p in switches.split("/") if p)))
    start, lib_end, end = link_layout(link)
    diffs = [(n, real.get(n, 0), model.get(n, 0)) for n in model
             if real.get(n, 0) != model.get(n, 0)]
    out = path.with_suffix(".bascom.out")
    said = re.findall(r"at address ([0-9A-F]{4})", out.read_text(encoding="latin-1")) \
        if out.exists() else []
    summary = (f"{path.stem}: start {start:04X}/{lay['start']:04X} "
               f"main_end {lib_end - (end - lib_end) if False else ''}"
               f"end {end:04X}/{lay['end']:04X} ({end - lay['end']:+d}) "
               f"lines off {len(diffs)} ({sum(r - mo for _, r, mo in diffs):+d} bytes)"
               + (f" said {','.join(said)} ours {','.join(retro_said(path, switches))}"
                  if said else ""))
    print(summary.replace("main_end ", ""))
    if quiet:
        return
    for n in model:
        r, mo = real.get(n, 0), model.get(n, 0)
        if r == mo and not every:
            continue
        text = next((ln for ln in src.splitlines() if ln.strip().startswith(str(n))), "")
        print(f"  {n}: real {r} model {mo} ({r - mo:+d})  {text.strip()[:70]}")
        for i in ins.get(n, []):
            print(f"        {i}")


if __name__ == "__main__":
    args = sys.argv[1:]
    every, quiet = "-a" in args, "-q" in args
    for p in [a for a in args if not a.startswith("-")]:
        one(Path(p), every, quiet)
