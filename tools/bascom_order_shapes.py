"""More random expressions for BASCOM's evaluation order, of the shapes the first
600 (tools/bascom_order_probe.py) left open: integer operands and integer constants in
sums, constants spread into sums and products, unary minus, double chains with single
and integer terms, functions.

    RETRO_BINARIES=/work/bin83 python tools/bascom_order_shapes.py --n 400 --seed 8 \\
        --out retro/data/measured/bascom_order_shapes.csv

writes rows as bascom_order_probe does (expression, type, the listing's code);
``--compare FILE`` prints the rows retro.basic.bascomorder gets wrong, as there.
``--values`` instead runs such expressions on the real BASCOM 5.30a and in retro and
counts the results whose MKS$/MKD$ bytes agree (as tools/bascom_order_values.py)::

    RETRO_BINARIES=/work/bin83 python tools/bascom_order_shapes.py --values --n 200 \
        --seed 10 --sets 4 --save tests/data/bascom_order_shapes_values
"""

from __future__ import annotations

import argparse
import csv
import random
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bascom_order_probe as probe  # noqa: E402

SNG = ("A", "B", "C", "D")
INTS = ("A%", "B%", "I%")
DBLS = ("A#", "B#")
ICONST = ("1", "2", "3", "7", "10", "20", "100")
FCONST = (".5", "2.5", ".1", "1E3", "9.81", "3.14159")
FUNCS = ("SIN", "SQR", "EXP", "ABS", "INT", "ATN", "COS")


def shape_expr(r: random.Random, depth: int = 0, dbl: bool = False) -> str:
    """A random expression weighted to integer terms and constants in sums."""
    roll = r.random()
    if depth >= 3 or (depth > 0 and roll < 0.35):
        leaf = r.random()
        if leaf < 0.40:
            return r.choice(SNG)
        if leaf < 0.58:
            return r.choice(ICONST)
        if leaf < 0.70:
            return r.choice(FCONST)
        if leaf < 0.88:
            return r.choice(INTS)
        return r.choice(DBLS) if dbl else r.choice(SNG)
    if roll < 0.10:
        return "-" + _wrap(shape_expr(r, depth + 1, dbl))
    if roll < 0.18:
        return f"{r.choice(FUNCS)}({shape_expr(r, depth + 1, dbl)})"
    op = r.choice("++--*/" if r.random() < 0.65 else "**/+-")
    left = shape_expr(r, depth + 1, dbl)
    right = shape_expr(r, depth + 1, dbl)
    return f"{_side(left, op, 'l', r)}{op}{_side(right, op, 'r', r)}"


def _wrap(e: str) -> str:
    return f"({e})" if probe._top_op(e) is not None else e


def _side(e, op, side, r):
    top = probe._top_op(e)
    if top is None:
        return e
    p = probe._PREC
    if p[top] < p[op] or (side == "r" and p[top] == p[op]) or r.random() < 0.1:
        return f"({e})"
    return e


def draw(n: int, seed: int):
    r = random.Random(seed)
    out, seen = [], set()
    while len(out) < n:
        dbl = r.random() < 0.3
        e = shape_expr(r, 0, dbl)
        if len(e) > 60 or e in seen or probe._top_op(e) is None:
            continue
        if e.startswith("-") and "(" not in e:
            continue
        if not any(c in e for c in "ABCD.E#" if True) or all(
                v not in e.replace("A%", "").replace("B%", "").replace("I%", "")
                for v in "ABCD.#E"):
            continue            # an integer expression: not a float chain
        seen.add(e)
        if _faults(e):
            continue
        out.append((e, "dbl" if "#" in e else "sng"))
    return out


def _faults(e: str) -> bool:
    """Does folding ``e``'s constants fault (the compiler's /0 or OV)?"""
    from retro.basic import bascomorder
    from retro.basic import model as m
    from retro.basic.parser import parse_statements
    from retro.numbers.errors import MathError
    tree = parse_statements("X=" + e)[0].expr
    try:
        bascomorder.order(tree)
    except MathError:
        return True

    def zero_divisor(x) -> bool:
        if isinstance(x, m.Binary):
            if x.op == "/" and bascomorder._constants_only(x.right):
                try:
                    if float(eval(bascomorder.unparse(x.right))) == 0:
                        return True
                except ZeroDivisionError:
                    return True
            return zero_divisor(x.left) or zero_divisor(x.right)
        if isinstance(x, m.Unary):
            return zero_divisor(x.operand)
        if isinstance(x, m.Func):
            return any(zero_divisor(a) for a in x.args)
        return False
    return zero_divisor(tree)


VARS = ("A", "B", "C", "D", "A%", "B%", "I%", "A#", "B#")


def _operand_sets(r: random.Random, n: int):
    out = []
    for _ in range(n):
        s = {v: round(r.uniform(-20, 20), r.choice((1, 3, 5))) for v in SNG}
        s.update({"A%": r.randint(-30, 30), "B%": r.randint(1, 40), "I%": r.randint(-9, 9),
                  "A#": round(r.uniform(-20, 20), 9), "B#": round(r.uniform(-5, 5), 12)})
        out.append(s)
    return out


def value_program(n: int, seed: int, nsets: int):
    """(expressions, program) for :func:`values`: ``n`` expressions of :func:`draw`
    that stay clear of faults on ``nsets`` random operand sets, and the program that
    prints their MKS$/MKD$ bytes as integers."""
    from retro.basic.parser import parse_statements
    r = random.Random(seed)
    sets = _operand_sets(r, nsets)
    exprs_ = []
    for e, t in draw(8 * n, seed + 1000):
        tree = parse_statements("X=" + e)[0].expr
        try:
            for st in sets:
                _py(tree, st)
        except (ValueError, OverflowError, ZeroDivisionError):
            continue
        exprs_.append((e, t))
        if len(exprs_) == n:
            break
    lines = ["10 FOR S=1 TO %d" % len(sets), "20 READ " + ",".join(VARS)]
    no = 30
    for e, t in exprs_:
        lines.append(f"{no} {'Y#' if t == 'dbl' else 'X'}={e}:GOSUB "
                     f"{9100 if t == 'dbl' else 9000}")
        no += 1
    lines += [f"{no} NEXT S", f"{no + 1} END"]
    for i, st in enumerate(sets):
        lines.append(f"{8000 + i} DATA " + ",".join(repr(st[v]) for v in VARS))
    lines.append("9000 PRINT CVI(MID$(MKS$(X),1,2));CVI(MID$(MKS$(X),3,2)):RETURN")
    lines.append("9100 PRINT CVI(MID$(MKD$(Y#),1,2));CVI(MID$(MKD$(Y#),3,2));"
                 "CVI(MID$(MKD$(Y#),5,2));CVI(MID$(MKD$(Y#),7,2)):RETURN")
    return exprs_, "\n".join(lines) + "\n"


def values(n: int, seed: int, nsets: int, save: Path | None) -> None:
    """Real MKS$/MKD$ bytes of ``n`` random expressions on ``nsets`` operand sets
    against retro's."""
    import bascom_order_values as bv

    from retro.oracle import run_real
    exprs_, src = value_program(n, seed, nsets)
    real, kind, _ = run_real(src, "bascom")
    if kind != "end":
        print(f"the real program ended with {kind}:\n{real[-500:]}")
    ok, total, bad = bv.compare(exprs_, real, bv.run_retro(src, True), nsets)
    for e, kk, x, y in bad[:40]:
        print(f"  {e}  set {kk}: real {x} retro {y}")
    msg = (f"{ok} of {total} results agree with the real bits "
           f"({len({b[0] for b in bad})} of {len(exprs_)} expressions differ somewhere)")
    print(msg)
    if save:
        save.with_suffix(".bas").write_text(src)
        save.with_suffix(".bascom.out").write_text(real)


def _py(e, env):
    """``e`` in Python floats (bascom_order_values._py, with ATN and COS); ValueError
    where BASCOM could fault or come near it."""
    import math

    import bascom_order_values as bv

    from retro.basic import model as m
    if isinstance(e, m.Func) and e.name in ("ATN", "COS"):
        return {"ATN": math.atan, "COS": math.cos}[e.name](_py(e.args[0], env))
    if isinstance(e, m.Binary):
        a, b = _py(e.left, env), _py(e.right, env)
        if e.op == "/":
            if abs(b) < 1e-3:
                raise ValueError
            res = a / b
        else:
            res = {"+": a + b, "-": a - b, "*": a * b}[e.op]
        if abs(res) > 1e15:
            raise ValueError
        return res
    if isinstance(e, m.Unary):
        return -_py(e.operand, env)
    if isinstance(e, m.Func):
        x = _py(e.args[0], env)
        return bv._py(m.Func(e.name, [m.Num(x, "sng")]), env)
    return bv._py(e, env)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=400)
    ap.add_argument("--seed", type=int, default=8)
    ap.add_argument("--batch", type=int, default=150)
    ap.add_argument("--out", type=Path)
    ap.add_argument("--compare", type=Path)
    ap.add_argument("--values", action="store_true")
    ap.add_argument("--sets", type=int, default=4)
    ap.add_argument("--save", type=Path)
    a = ap.parse_args(argv)
    if a.values:
        values(a.n, a.seed, a.sets, a.save)
        return
    if a.compare:
        ok, bad = probe.compare(probe.read_rows(a.compare))
        for e, real, mine in bad:
            print(f"{e}\n   real  {real}\n   model {mine}")
        print(f"{ok} of {ok + len(bad)} call sequences agree")
        return
    rows = measure(draw(a.n, a.seed), a.batch)
    with open(a.out, "w", newline="") as f:
        f.write(probe.HEADER.format(n=a.n, seed=a.seed, batch=a.batch).replace(
            "tools/bascom_order_probe.py", "tools/bascom_order_shapes.py"))
        w = csv.writer(f)
        w.writerow(("expr", "type", "code"))
        w.writerows(rows)
    print(f"wrote {len(rows)} rows to {a.out}")


def measure(exprs, batch):
    """As probe.measure, with I% and B# set too."""
    from retro import real
    rows = []
    for at in range(0, len(exprs), batch):
        part = exprs[at:at + batch]
        src = "10 A=1.5:B=2.5:C=3.5:D=4.5:A%=3:B%=5:I%=7:A#=2:B#=3\n"
        for i, (e, t) in enumerate(part):
            src += f"{20 + 10 * i} X{'#' if t == 'dbl' else ''}={e}\n"
        src += "9999 END\n"
        build = real.compile_bascom(src, listing=True)
        if build.refused:
            raise SystemExit(f"BASCOM refused a batch:\n{build.report}")
        code = probe.listing_code(build.listing)
        for i, (e, t) in enumerate(part):
            ins = code.get(20 + 10 * i, [])
            while ins and ins[-1].startswith("DW X"):
                ins = ins[:-2]
            rows.append((e, t, " | ".join(ins)))
        print(f"{at + len(part)}/{len(exprs)}", file=sys.stderr, flush=True)
    return rows


if __name__ == "__main__":
    main()
