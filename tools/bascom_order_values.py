"""BASCOM's values of random expressions, bit for bit: the real binaries against retro.

Random expressions (tools/bascom_order_probe.random_expr, without integer operands'
arithmetic faults: each is tried first in Python floats on every operand set, and left
out if a division comes near zero, a SQR is of a negative number, or a value gets
large) are compiled as one BASCOM program that READs operand sets from DATA and prints
each result's bytes (``CVI`` of the halves of ``MKS$``, of the quarters of ``MKD$``).
The same program runs on the real BASCOM 5.30a + BRUN (retro.oracle.run_real, one
run) and in retro twice: with BASCOM's own order (exprs.BASCOM_ORDER, bascomorder.py)
and with the earlier rules (BASCOM_ORDER off).  It prints how many results agree::

    RETRO_BINARIES=/work/bin83 python tools/bascom_order_values.py --n 150 --sets 4

``--save FILE`` keeps the program, the real output and the counts (as measured data).
"""

from __future__ import annotations

import argparse
import math
import os
import random
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bascom_order_probe as probe  # noqa: E402

VARS = ("A", "B", "C", "D", "A%", "B%", "A#")


def _py(e, env):
    """``e`` (a model tree) in Python floats; raises ValueError where BASCOM could
    fault or where a result gets near a fault."""
    from retro.basic import model as m
    if isinstance(e, m.Num):
        return float(e.value)
    if isinstance(e, m.Var):
        return env[e.name]
    if isinstance(e, m.Unary):
        return -_py(e.operand, env)
    if isinstance(e, m.Func):
        x = _py(e.args[0], env)
        if e.name == "SQR":
            if x < 0:
                raise ValueError
            return math.sqrt(x)
        if e.name == "EXP":
            if x > 80:
                raise ValueError
            return math.exp(x)
        return {"SIN": math.sin, "ABS": abs, "INT": math.floor}[e.name](x)
    a, b = _py(e.left, env), _py(e.right, env)
    if e.op == "/":
        if abs(b) < 1e-3:
            raise ValueError
        r = a / b
    else:
        r = {"+": a + b, "-": a - b, "*": a * b}[e.op]
    if abs(r) > 1e15:
        raise ValueError
    return r


def operand_sets(r: random.Random, n: int):
    out = []
    for _ in range(n):
        s = {v: round(r.uniform(-20, 20), r.choice((1, 3, 5))) for v in ("A", "B", "C", "D")}
        s.update({"A%": r.randint(-30, 30), "B%": r.randint(1, 40),
                  "A#": round(r.uniform(-20, 20), 9)})
        out.append(s)
    return out


def program(exprs, sets) -> str:
    lines = ["10 FOR S=1 TO %d" % len(sets), "20 READ A,B,C,D,A%,B%,A#"]
    n = 30
    for e, t in exprs:
        if t == "dbl":
            lines.append(f"{n} Y#={e}:GOSUB 9100")
        else:
            lines.append(f"{n} X={e}:GOSUB 9000")
        n += 1
    lines.append(f"{n} NEXT S")
    lines.append(f"{n + 1} END")
    for i, s in enumerate(sets):
        lines.append(f"{8000 + i} DATA " + ",".join(repr(s[v]) for v in VARS))
    lines.append("9000 PRINT CVI(MID$(MKS$(X),1,2));CVI(MID$(MKS$(X),3,2)):RETURN")
    lines.append("9100 PRINT CVI(MID$(MKD$(Y#),1,2));CVI(MID$(MKD$(Y#),3,2));"
                 "CVI(MID$(MKD$(Y#),5,2));CVI(MID$(MKD$(Y#),7,2)):RETURN")
    return "\n".join(lines) + "\n"


def pick(r: random.Random, n: int, sets, dbl_share: float = 0.15):
    from retro.basic.parser import parse_statements
    out, seen = [], set()
    while len(out) < n:
        dbl = r.random() < dbl_share
        e = probe.random_expr(r, 0, dbl)
        if len(e) > 60 or e in seen or probe._top_op(e) is None:
            continue
        seen.add(e)
        tree = parse_statements("X=" + e)[0].expr
        try:
            for s in sets:
                _py(tree, s)
        except (ValueError, OverflowError, ZeroDivisionError):
            continue
        out.append((e, "dbl" if "#" in e else "sng"))
    return out


def run_retro(src: str, ordered: bool) -> str:
    """The program's output from retro's BASCOM, with or without bascomorder."""
    from retro.basic import exprs
    from retro.session import RunSpec, Session
    saved, cache = exprs.BASCOM_ORDER, os.environ.get("RETRO_CACHE_DIR")
    exprs.BASCOM_ORDER = ordered
    os.environ["RETRO_CACHE_DIR"] = "off"   # the cache does not know the switch
    try:
        res = Session(RunSpec(src, "bascom", plant="none",
                              max_virtual_seconds=36000.0)).run()
    finally:
        exprs.BASCOM_ORDER = saved
        if cache is None:
            del os.environ["RETRO_CACHE_DIR"]
        else:
            os.environ["RETRO_CACHE_DIR"] = cache
    return res.stdout


def compare(exprs_, real: str, mine: str, nsets: int):
    """(agree, total, [(expr, set, real, retro)]) line by line of the outputs."""
    r = [x.split() for x in real.strip().splitlines()]
    s = [x.split() for x in mine.strip().splitlines()]
    bad, ok, total = [], 0, 0
    for i in range(min(len(r), len(s), nsets * len(exprs_))):
        total += 1
        if r[i] == s[i]:
            ok += 1
        else:
            bad.append((exprs_[i % len(exprs_)][0], i // len(exprs_), r[i], s[i]))
    return ok, total, bad


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=150)
    ap.add_argument("--sets", type=int, default=4)
    ap.add_argument("--seed", type=int, default=66)
    ap.add_argument("--save", type=Path)
    ap.add_argument("--real", type=Path, help="the real output stored by --save")
    a = ap.parse_args(argv)
    r = random.Random(a.seed)
    sets = operand_sets(r, a.sets)
    exprs_ = pick(r, a.n, sets)
    src = program(exprs_, sets)
    if a.real:
        real = a.real.read_text()
    else:
        from retro.oracle import run_real
        real, kind, _ = run_real(src, "bascom")
        if kind != "end":
            print(f"the real program ended with {kind}:\n{real[-500:]}")
    lines = []
    for label, ordered in (("bascomorder", True), ("earlier rules", False)):
        ok, total, bad = compare(exprs_, real, run_retro(src, ordered), a.sets)
        lines.append(f"{label}: {ok} of {total} results agree with the real bits "
                     f"({len({b[0] for b in bad})} expressions differ somewhere)")
        if ordered:
            for e, k, x, y in bad[:40]:
                print(f"  {e}  set {k}: real {x} retro {y}")
    print("\n".join(lines))
    if a.save:
        a.save.with_suffix(".bas").write_text(src)
        a.save.with_suffix(".real.out").write_text(real)
        a.save.with_suffix(".txt").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
