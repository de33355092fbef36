"""CHAIN: the run goes on in another program, as each dialect does it.

Measured with the oracle (``retro oracle`` with ``NAME.disk/``: the real MBASIC and
BRUN, the other program on the same disk; ``tests/corpus/chain_*``):

* MBASIC loads ``NAME.BAS`` (an ASCII listing here) and runs it from its first line,
  or from ``line`` (a missing one: ``Undefined line number``, with no line).  Only the
  variables the chaining program names in its COMMON statements go on, by name, or
  every one with ALL; arrays go on DIMmed (a DIM of one again is a Duplicate
  Definition).  It closes the files, forgets DEF FN and the DEF types, and READ starts
  again.  CHAIN MERGE keeps the program, drops the lines of DELETE a-b, and puts the
  new lines into it; its files stay open, its DEF FN and types stay.
* BASCOM's runtime loads the compiled ``NAME.COM``; retro runs it from its source
  ``NAME.BAS`` (compiled with the same switches), as it runs every program, so the
  source alone is enough here (the real runtime would say File not found).
  COMMON goes by position: the variables of the two programs' COMMON statements, in
  text order, as one block of bytes (an integer 2, a single 4, a double 8); blocks of
  different sizes print ``COMMON mismatch`` and end the run.  The files stay open.

RUN "file" (m7_runfile*) loads the program as CHAIN does and runs it with nothing
carried over and the files closed, in both dialects (BASCOM's runtime loads NAME.COM;
a missing one is File not found / File Not Found).  RUN "file",R, which keeps the files
open, is MBASIC's only (BASCOM: SN); what it keeps is not modelled.

Not measured: what CHAIN costs in T-states (the new program's BRUN start-up is
charged, MBASIC's loading is not), RND's sequence after it (it goes on here).
"""

from __future__ import annotations

import re
import types

from ..numbers.values import SIZE, from_bytes, to_bytes
from .errors import BasicError, ChainRequest, CommonMismatch, NotModelled  # noqa: F401
from .names import BUDGET, CLOCK, TAG_TYPE

_VAR = r"^[va][isdt]_"        # a scalar's or an array's global (names.py)
# bytes in BASCOM's COMMON block: a variable's (values.SIZE; a string descriptor's 3 is
# assumed, not 4: measured)
_SIZE = {tag: SIZE[t] for tag, t in TAG_TYPE.items()}
_TYPE = TAG_TYPE


def request(run, name: str, line, all_: bool, merge: bool, delete, fresh=False) -> None:
    """CHAIN_: find the program (File not found when it is not there) and raise.
    ``fresh``: RUN "file" (``"keep"``: RUN "file",R; ``"merge"``: MERGE "file")."""
    bascom = run.dialect == "bascom"
    if fresh == "keep":
        raise NotModelled("RUN \"file\",R: which open files MBASIC keeps, and how, is "
                          "not modelled (measured: the next PRINT # is Bad file mode, "
                          "m7_runfile2)")
    up = name.strip().upper()
    if "." not in up:
        up += ".COM" if bascom else ".BAS"
    path = run.files.path(up)
    if bascom:
        # the compiled NAME.COM is made of NAME.BAS: retro compiles that (a disk with
        # the source alone runs here, where the real runtime says File not found)
        source = run.files.path(up.rsplit(".", 1)[0] + ".BAS")
        if not path.exists() and not source.exists():
            raise BasicError("FF")
        if not source.exists():
            raise NotModelled(f"CHAIN to {up}: retro runs a compiled program from its "
                              f"source, and {source.name} is not beside it")
        path = source
    elif not path.exists():
        raise BasicError("FF")
    if fresh == "merge":
        raise NotModelled(f"MERGE \"{name}\" in a program: MBASIC merges {path.name}'s lines "
                          "and goes back to its command level; retro ends the run here (a "
                          "missing file is File not found, as measured: m8_merge)")
    data = path.read_bytes()
    if data[:1] == b"\xff":
        raise NotModelled(f"CHAIN to {path.name}: a program MBASIC saved tokenized; "
                          "retro reads ASCII listings (SAVE ...,A)")
    text = data.split(b"\x1a", 1)[0].decode("latin-1").replace("\r\n", "\n")
    req = ChainRequest(text, path.name, line, all_, merge, delete)
    req.fresh = bool(fresh)
    raise req


def merged(old: str, new: str, delete) -> str:
    """MERGE: the old program's lines, less DELETE's, with the new lines put in."""
    lines = _numbered(old)
    if delete is not None:
        lo, hi = delete
        lines = {n: t for n, t in lines.items() if not lo <= n <= hi}
    lines.update(_numbered(new))
    return "".join(lines[n] + "\n" for n in sorted(lines))


def _numbered(text: str) -> dict[int, str]:
    found = {}
    for raw in text.split("\n"):
        m = re.match(r"\s*(\d+)", raw)
        if m:
            found[int(m.group(1))] = raw.rstrip("\r")
    return found


def carried(run, req: ChainRequest) -> dict:
    """MBASIC: the globals that go on, by name."""
    ns = run.ns
    if req.restart or req.fresh:
        return {}                       # RUN: nothing goes on
    if req.all:
        return {k: v for k, v in ns.items() if re.match(_VAR, k)}
    keep = {("a" if is_array else "v") + key for key, is_array in ns.get("COMMON_", ())}
    return {k: ns[k] for k in keep if k in ns}


def by_position(old_ns: dict, new_common: tuple) -> dict:
    """BASCOM: the new program's COMMON globals from the old one's block of bytes."""
    old_common = old_ns.get("COMMON_", ())
    scalars_old = [k for k, a in old_common if not a]
    scalars_new = [k for k, a in new_common if not a]
    arrays_old = [k for k, a in old_common if a]
    arrays_new = [k for k, a in new_common if a]
    if (sum(_SIZE[k[0]] for k in scalars_old) != sum(_SIZE[k[0]] for k in scalars_new)
            or [k[0] for k in arrays_old] != [k[0] for k in arrays_new]):
        raise CommonMismatch()
    out = {}
    if [k[0] for k in scalars_old] == [k[0] for k in scalars_new]:
        for a, b in zip(scalars_old, scalars_new):
            out["v" + b] = old_ns["v" + a]
    else:
        if "t" in {k[0] for k in scalars_old + scalars_new}:
            raise NotModelled("COMMON: strings at other places in the two blocks")
        block = b"".join(to_bytes(old_ns["v" + k], _TYPE[k[0]]) for k in scalars_old)
        at = 0
        for k in scalars_new:
            n = _SIZE[k[0]]
            out["v" + k] = from_bytes(block[at:at + n], _TYPE[k[0]])
            at += n
    for a, b in zip(arrays_old, arrays_new):
        arr = old_ns["a" + a]
        arr.name, arr.common = b, True
        out["a" + b] = arr
    return out


def compile_chained(run, text: str, name: str, entry: int | None):
    """The new program, compiled as the run's was (``entry``: CHAIN's line)."""
    from . import CompileError, LinkError, ParseError, compile_program, parse_program

    switches = "".join("/" + s for s in sorted(run.compiled.switches))
    try:
        program = parse_program(text, name, bascom=run.dialect == "bascom")
        return compile_program(program, run.dialect, switches, entry=entry)
    except (CompileError, LinkError, ParseError, ValueError) as exc:
        raise NotModelled(f"CHAIN to {name}: it does not compile ({exc})") from None


def functions(old_ns: dict, new_ns: dict, compiled) -> None:
    """MERGE keeps the DEF FNs that have run: each in the new program's namespace."""
    for fn in compiled.functions.values():
        old = old_ns.get(fn.pyname)
        if isinstance(old, types.FunctionType):
            new_ns[fn.pyname] = types.FunctionType(old.__code__, new_ns, old.__name__,
                                                   old.__defaults__, old.__closure__)


def go_on(run, req) -> None:
    """Go on in the program CHAIN named: ``run`` made again for it, with what the
    dialect carries over (the module docstring)."""
    text = merged(run.source_text or "", req.text, req.delete) \
        if req.merge else req.text
    # RUN: the same program, its lines already compiled (RUN's line is a jump target)
    compiled = run.compiled if req.restart else compile_chained(run, text, req.name,
                                                                req.line)
    old_ns, files, clock, budget = run.ns, run.files, run.ns[CLOCK], run.ns[BUDGET]
    if req.restart or req.fresh:      # RUN: the manual's "closes all open files"
        values = {}
        files.close_all()
        files = None
    elif run.dialect == "bascom":
        values = by_position(old_ns, compiled.constants.get("COMMON_", ()))
    else:
        values = carried(run, req)
        if not req.merge:
            files.close_all()         # measured: MBASIC's CHAIN closes them
            files = None
    keep = (run.rnd, run.harness, run.line_starts)
    run.__init__(compiled, run.dialect, run.con, run.machine, budget,
                 drive=run.files.folder, files=files)
    run.rnd, run.harness = keep[0], keep[1]
    run.line_starts[:0] = keep[2]
    run.source_text = text
    run.ns[CLOCK] += clock
    run.ns.update(values)
    if req.merge:
        functions(old_ns, run.ns, compiled)
    if req.line is not None:
        start = compiled.line_labels.get(req.line)
        if start is None:
            raise BasicError("UL")
        run.start = start
