"""Measure the order in which BASCOM 5.30a evaluates arithmetic expressions.

Random expressions (variables A-D single, A% B% integer, A# double, constants, + - * /,
unary minus, parentheses, SIN SQR EXP ABS INT) are compiled as ``X=expr`` lines by the
real BASCOM with a listing (``retro.real.compile_bascom(src, listing=True)``, which
runs ``BASCOM P,P=P`` on retro's CP/M), many lines in one compile.  Each line's code,
as the listing prints it (``CALL $FMUA``, ``DW A!``, ``DB 81`` ...), is stored in
``retro/data/measured/bascom_order_calls.csv``: the expression, the target's type and
the instructions joined by `` | `` (the final store left out).  Nothing of the binaries
is stored: the listing is the compiler's output for our program.

    RETRO_BINARIES=/work/bin83 python tools/bascom_order_probe.py --n 600 --seed 6

The expressions come from :func:`random_expr` with ``random.Random(seed)``; the test
(``tests/test_bascom_order.py``) holds out the rows whose index is odd.
"""

from __future__ import annotations

import argparse
import csv
import random
import re
import sys
from pathlib import Path

OUT = Path(__file__).resolve().parents[1] / "retro" / "data" / "measured" / \
    "bascom_order_calls.csv"
HEADER = """\
# BASCOM 5.30a: the code its compiler emits for random single (and some double)
# expressions, from its listing (BASCOM P,P=P on retro's CP/M through
# retro.real.compile_bascom(source, listing=True)), made by tools/bascom_order_probe.py
# (--n {n} --seed {seed} --batch {batch}): the line is X=expr (X# when target is dbl),
# code is the line's instructions in order, the final $FASO/$FASP store left out.
# <const> is a constant of the compiler's (its value is not in the listing).
"""

SNG_VARS = ("A", "B", "C", "D")
CONSTS = ("2", "3", "7", "20", "2.5", ".1", "1", "10")
FUNCS = ("SIN", "SQR", "EXP", "ABS", "INT")


def random_expr(r: random.Random, depth: int = 0, dbl: bool = False) -> str:
    """A random arithmetic expression's text (fully random shape, BASIC syntax)."""
    roll = r.random()
    if depth >= 3 or (depth > 0 and roll < 0.3):
        leaf = r.random()
        if leaf < 0.62:
            return r.choice(SNG_VARS)
        if leaf < 0.82:
            return r.choice(CONSTS)
        if leaf < 0.92:
            return r.choice(("A%", "B%"))
        return "A#" if dbl else r.choice(SNG_VARS)
    if roll < 0.08:
        return "-" + _operand(r, depth + 1, dbl, "u")
    if roll < 0.16:
        return f"{r.choice(FUNCS)}({random_expr(r, depth + 1, dbl)})"
    op = r.choice("+-*/" if r.random() < 0.5 else "**/+-/")
    return f"{_operand(r, depth + 1, dbl, 'l' + op)}{op}{_operand(r, depth + 1, dbl, 'r' + op)}"


_PREC = {"+": 1, "-": 1, "*": 2, "/": 2}


def _operand(r, depth, dbl, where):
    e = random_expr(r, depth, dbl)
    top = _top_op(e)
    if top is None:
        return e
    if where == "u":
        return f"({e})" if top else e
    side, op = where[0], where[1]
    if _PREC[top] < _PREC[op] or (side == "r" and _PREC[top] == _PREC[op]) \
            or (side == "r" and r.random() < 0.1):
        return f"({e})"
    if r.random() < 0.15:
        return f"({e})"         # a redundant parenthesis now and then
    return e


def _top_op(e: str):
    """The lowest-precedence binary operator at depth 0 of ``e`` (None: a leaf)."""
    depth, best = 0, None
    for i, ch in enumerate(e):
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        elif depth == 0 and ch in "+-*/" and i > 0:
            if best is None or _PREC[ch] <= _PREC[best]:
                best = ch
    return best


_LINE = re.compile(r"^ ([0-9A-F]{4}) ([0-9A-F]{4})\t(\d+)")


def listing_code(listing: str) -> dict[int, list[str]]:
    """Each BASIC line's instructions from a BASCOM listing: ``'CALL $FMUA'``,
    ``'DW A!'`` ... (labels and addresses dropped)."""
    out: dict[int, list[str]] = {}
    cur = None
    for line in listing.splitlines():
        m = _LINE.match(line)
        if m:
            cur = int(m.group(3))
            continue
        if line.startswith("\t** ") and cur is not None:
            parts = line.split("\t")[2:]
            text = " ".join(p.strip() for p in parts if p.strip())
            if text:
                out.setdefault(cur, []).append(text)
        elif not line.strip():
            cur = None
    return out


def measure(exprs, batch: int = 150):
    """(expr, type, code) rows for ``exprs`` (text, 'sng'|'dbl'), compiled in batches."""
    from retro import real
    rows = []
    for at in range(0, len(exprs), batch):
        part = exprs[at:at + batch]
        src = "10 A=1.5:B=2.5:C=3.5:D=4.5:A%=3:B%=5:A#=2\n"
        for i, (e, t) in enumerate(part):
            src += f"{20 + 10 * i} X{'#' if t == 'dbl' else ''}={e}\n"
        src += "9999 END\n"
        build = real.compile_bascom(src, listing=True)
        if build.refused:
            raise SystemExit(f"BASCOM refused a batch:\n{build.report}")
        code = listing_code(build.listing)
        for i, (e, t) in enumerate(part):
            ins = code.get(20 + 10 * i, [])
            while ins and ins[-1].startswith("DW X"):
                ins = ins[:-2]          # the store and its operand
            rows.append((e, t, " | ".join(ins)))
        print(f"{at + len(part)}/{len(exprs)}", file=sys.stderr, flush=True)
    return rows


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=600)
    ap.add_argument("--seed", type=int, default=6)
    ap.add_argument("--batch", type=int, default=150)
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--compare", type=Path, help="only compare a stored file's rows "
                    "with retro.basic.bascomorder and print the ones that differ")
    a = ap.parse_args(argv)
    if a.compare:
        ok, bad = compare(read_rows(a.compare))
        for e, real, mine in bad:
            print(f"{e}\n   real  {real}\n   model {mine}")
        print(f"{ok} of {ok + len(bad)} call sequences agree")
        return
    r = random.Random(a.seed)
    exprs, seen = [], set()
    while len(exprs) < a.n:
        dbl = r.random() < 0.12
        e = random_expr(r, 0, dbl)
        if len(e) > 60 or e in seen or _top_op(e) is None and "(" not in e:
            continue
        seen.add(e)
        exprs.append((e, "dbl" if "#" in e else "sng"))
    rows = measure(exprs, a.batch)
    with open(a.out, "w", newline="") as f:
        f.write(HEADER.format(n=a.n, seed=a.seed, batch=a.batch))
        w = csv.writer(f)
        w.writerow(("expr", "type", "code"))
        w.writerows(rows)
    print(f"wrote {len(rows)} rows to {a.out}")


# ------------------------------------------------------------- the code as a tree
_OPS = {"FAD": "+", "BSU": "-", "FMU": "*", "DVD": "/"}
_FUNCS = {"SIN", "COS", "SQR", "EXP", "ABS", "INT", "LOG", "ATN", "TAN"}


class Unparsed(ValueError):
    """An instruction the reader of the listing does not know."""


def _dw(tok: str):
    """A DW/LXI operand: a variable ('A', 'A%', 'A#') or a constant of the compiler."""
    tok = tok.split(None, 1)[1].split(",")[-1]
    if tok == "<const>":
        return ("k",)
    if tok[-1] in "!%#":
        return ("v", tok[:-1] + ("" if tok[-1] == "!" else tok[-1]))
    raise Unparsed(tok)


def code_tree(code: str):
    """The tree BASCOM's code for one line computes, from the listing's instructions
    (``'CALL $FMUA | DW A! | DW C! | CALL $DVDC | DW B!'`` -> ``('/', ('*', A, C),
    B)``): ``('+'|'-'|'*'|'/', l, r)``, ``('neg', x)``, ``('fn', NAME, x)``, leaves
    ``('v', name)`` and ``('k',)``; an integer computed in HL and then floated is
    ``('int',)``; conversions between single and double are left out."""
    ins = [s.strip() for s in code.split("|") if s.strip()]
    fac, temps, hl, i = None, {}, None, 0
    int_run = False

    def arg(kind):
        nonlocal i
        if i >= len(ins) or not ins[i].startswith(kind + " "):
            raise Unparsed(f"expected {kind} at {i}: {code}")
        i += 1
        return ins[i - 1]

    while i < len(ins):
        s = ins[i]
        i += 1
        if s.startswith("LXI H,") and not re.fullmatch(r"LXI H,[0-9A-F]{4}", s):
            what = s[6:]
            hl = ("fac",) if what in ("$AC%", "$DAC%") else ("t", what) if what.startswith("$FT%") \
                else _dw("x " + what)
            continue
        if s.startswith("LHLD "):
            hl = _dw(s)
            int_run = hl[1].endswith("%")
            continue
        if not s.startswith("CALL $"):
            int_run = True              # integer code in HL (DAD, XCHG, MOV ...)
            hl = ("int",)
            continue
        name = s[6:].strip()
        name = {"ABD": "ABS"}.get(name, name)       # ABS of a double
        base, form = name[:3], name[3:]
        if name in ("CISA", "CISB", "CIDA"):
            fac = hl if hl is not None and hl[0] == "v" and not int_run else ("int",)
            int_run, hl = False, None
        elif name == "CDPA":
            fac = hl if hl[0] != "fac" else fac
        elif name in ("CSPB", "CDPB", "CSPA"):
            pass
        elif name in ("FASA", "FASB"):
            arg("DW")
            fac = _dw(arg("DW"))
        elif name in ("FSLA", "FSLB"):
            fac = ("*", _dw(arg("DW")), ("k",))
            arg("DB")
        elif name in ("FSLC", "FSLD"):
            fac = ("*", fac, ("k",))
            arg("DB")
        elif (name.startswith("I") and name not in _FUNCS) or name in ("RET", "ABI"):
            int_run, hl = True, ("int",)        # integer arithmetic in HL
            if i < len(ins) and ins[i].startswith("DB "):
                i += 1
            continue
        elif base in _OPS and len(form) == 1:
            op = _OPS[base]
            if form in "AB":
                a = _dw(arg("DW"))
                b = _dw(arg("DW"))
                fac = (op, a, b)
            elif form in "CD":
                fac = (op, fac, _dw(arg("DW")))
            elif form in "GH":
                fac = (op, _dw(arg("DW")), fac)
            elif form in "EF":
                t = int(arg("DB").split()[1], 16)
                fac = (op, temps[t], fac)
            else:
                raise Unparsed(name)
        elif name in ("STMA", "STMB"):
            temps[int(arg("DB").split()[1], 16)] = fac
        elif name in ("LTMA", "LTMB"):
            fac = temps[int(arg("DB").split()[1], 16)]
        elif name in ("UMFA", "UMFB"):
            fac = ("neg", _dw(arg("DW")))
        elif name in ("UMFC", "UMFD"):
            fac = ("neg", fac)
        elif name.rstrip("D") in _FUNCS or name in _FUNCS:
            x = hl
            if x is None or x[0] == "fac":
                x = fac
            elif x[0] == "t":
                x = temps[int(x[1].split("+")[1], 16) + 0x80] if "+" in x[1] else fac
            fac = ("fn", name, x)
        else:
            raise Unparsed(name)
        hl = None
    return fac


def canon(t) -> str:
    """A tree's text with the operands of each + and * in a fixed order (MBF's add and
    multiply are commutative operation by operation)."""
    if t[0] == "v":
        return "I" if t[1].endswith("%") else t[1]
    if t[0] == "k":
        return "k"
    if t[0] == "int":
        return "I"
    if t[0] == "neg":
        return f"-({canon(t[1])})"
    if t[0] == "fn":
        return f"{t[1]}({canon(t[2])})"
    a, b = canon(t[1]), canon(t[2])
    if t[0] in "+*" and b < a:
        a, b = b, a
    return f"({a}{t[0]}{b})"


def canon_model(e) -> str:
    """:func:`canon`'s text for a model tree (retro.basic.bascomorder's result),
    conversions left out, an integer operand ``I``."""
    from retro.basic import bascomorder as bo
    from retro.basic import model as m
    typer = bo._Typer(bo.leaf_type)

    def c(e):
        if isinstance(e, m.Num):
            return "k"
        if typer(e) == "int":
            return "I"
        if isinstance(e, m.Var):
            return e.name
        if isinstance(e, m.Unary):
            return f"-({c(e.operand)})"
        if isinstance(e, m.Func):
            if e.name in ("CSNG", "CDBL"):
                return c(e.args[0])
            return f"{e.name}({c(e.args[0])})"
        a, b = c(e.left), c(e.right)
        if e.op in "+*" and b < a:
            a, b = b, a
        return f"({a}{e.op}{b})"
    return c(e)


def read_rows(path: Path = OUT):
    """(expr, type, code) rows of a file this tool wrote."""
    with open(path, newline="") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return [tuple(r) for r in rows[1:]]


def compare(rows):
    """(agree, [(expr, real, model) that differ]): each row's code as a tree against
    retro.basic.bascomorder.order of its expression."""
    from retro.basic import bascomorder as bo
    from retro.basic.parser import parse_statements
    ok, bad = 0, []
    for e, _t, code in rows:
        real = canon(code_tree(code))
        mine = canon_model(bo.order(parse_statements("X=" + e)[0].expr))
        if real == mine:
            ok += 1
        else:
            bad.append((e, real, mine))
    return ok, bad


if __name__ == "__main__":
    main()
