"""The compiled-program cache: a program compiled once is not parsed again.

``load(text, dialect, switches)`` gives the ``CompiledProgram`` of this exact source,
dialect and BASCOM switches, with its Python code object, if an earlier run stored it
(``store``); else None.  On a hit neither Lark nor the parser and compiler are even
imported, which is most of ``retro run``'s start-up.

The key is the source text, the dialect, the switches and a fingerprint of the code
that compiles and runs it (size and mtime of every file of retro/basic, retro/numbers
and retro/data), so an edited retro never reads a stale entry.  The file is named by a
64-bit checksum of the key (zlib's, cheap to import) and holds the key itself, which a
load compares in full: a checksum collision is only a miss.  An entry is one
``marshal`` blob of plain values (importing ``pickle`` alone cost 8.5 M instructions of
the start-up; a program whose fields marshal cannot hold is simply not kept).  The
entries live in the user's cache directory, never inside the package:
``$RETRO_CACHE_DIR``, else ``$XDG_CACHE_HOME/retro``, else ``~/.cache/retro``;
``RETRO_CACHE_DIR=off`` turns the cache off.  A missing, unwritable or corrupt cache
is simply a miss: the program is compiled as without it.
"""

from __future__ import annotations

import marshal
import os
import zlib
from functools import cache
from pathlib import Path

from ..usercache import directory, stamp

FORMAT = b"retro-compiled-2"


@cache
def _fingerprint() -> str:
    parts = [FORMAT.decode()]
    for sub in ("basic", "numbers", "data"):
        parts += stamp(sub, lambda name: name.endswith((".py", ".lark", ".csv")))
    return ";".join(parts)


def _key(text: str, dialect: str, switches: str) -> tuple:
    return (_fingerprint(), dialect, switches, text)


def _path(key: tuple) -> Path | None:
    d = directory()
    if d is None:
        return None
    raw = "\0".join(key).encode("utf-8", "surrogatepass")
    return d / f"{zlib.crc32(raw):08x}{zlib.adler32(raw):08x}.marshal"


def _state(compiled) -> dict:
    """``compiled``'s fields as values marshal holds (its code aside)."""
    from fractions import Fraction

    state = {f: getattr(compiled, f) for f in compiled._fields if f != "code"}
    state["functions"] = {k: tuple(getattr(fn, f) for f in fn._fields)
                          for k, fn in compiled.functions.items()}
    state["constants"] = {k: ("F", v.numerator, v.denominator) if isinstance(v, Fraction)
                          else ("v", v) for k, v in compiled.constants.items()}
    return state


def _compiled(state: dict):
    from .program import CompiledProgram, UserFunction

    state["functions"] = {k: UserFunction(*v) for k, v in state["functions"].items()}
    consts = state["constants"]
    if any(v[0] == "F" for v in consts.values()):
        from fractions import Fraction
        state["constants"] = {k: Fraction(v[1], v[2]) if v[0] == "F" else v[1]
                              for k, v in consts.items()}
    else:
        state["constants"] = {k: v[1] for k, v in consts.items()}
    return CompiledProgram(**state)


def load(text: str, dialect: str, switches: str = ""):
    """The cached ``CompiledProgram`` (its ``code`` set), or None."""
    try:
        key = _key(text, dialect, switches)
        path = _path(key)
        if path is None:
            return None
        with open(path, "rb") as f:
            stored, state, code = marshal.loads(f.read())
        if stored != key:
            return None
        compiled = _compiled(state)
        compiled.code = marshal.loads(code)
        return compiled
    except Exception:          # noqa: BLE001 -- any unreadable entry is only a miss
        return None


def store(text: str, dialect: str, switches: str, compiled) -> None:
    """Keep ``compiled`` (and its code object) for the next run of the same source."""
    try:
        key = _key(text, dialect, switches)
        path = _path(key)
        if path is None:
            return
        if compiled.code is None:
            compiled.code = compile(compiled.source, "<basic>", "exec")
        blob = marshal.dumps((key, _state(compiled), marshal.dumps(compiled.code)))
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_bytes(blob)
        os.replace(tmp, path)              # atomic: a concurrent reader sees all or nothing
    except Exception:          # noqa: BLE001 -- a cache that cannot be written is no cache
        return
