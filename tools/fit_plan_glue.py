"""Fit the glue of BASCOM's call forms (``rt.PLAN.*`` in retro/data/timing.csv) to the
measured lines, and say how close each group comes.

    PYTHONPATH=. python tools/fit_plan_glue.py [--write]

The lines are those of ``retro/data/measured/bascom_plan_lines.csv`` (the call forms one
at a time and together) and the terms of TRIDENT2's 180 and 330 and the adds with one
computed operand from ``bascom_expr_lines.csv`` (t180, t330, swap, half, addorder,
suborder).  TRIDENT2's own lines (``TRIDENT2.shapes.bascom.csv``) are not fitted: they
are the check.  Each line is run by ``retro run --line-trace`` with the glue at 0; what
the glue adds is linear in the steps of each form the line's plan has
(retro/basic/bascomplan.py), so the glue is the least-squares solution of the
residuals on those counts, rounded to whole T-states.  (Which operand is in the FAC for each
form was chosen the same way: the kept value of ``$FMUE`` / ``$FADE`` / ``$BSUE`` goes
to the FAC, the FAC's value to the registers; other choices left the plain lines up to
9 % off.)
"""

from __future__ import annotations

import csv
import itertools
import re
import sys
import tempfile
from collections import Counter
from pathlib import Path

import numpy as np

from retro.basic import bascomplan
from retro.basic.compiler import compile_program
from retro.basic.parser import parse_program
from retro.linetrace import read_lines

REPO = Path(__file__).resolve().parents[1]
MEASURED = REPO / "retro" / "data" / "measured"
EXPR_GROUPS = {"t180", "t330", "swap", "half", "addorder", "suborder"}
FLAGS: tuple = ()


def rows():
    out = []
    for name, keep in (("bascom_plan_lines.csv", None), ("bascom_expr_lines.csv", EXPR_GROUPS)):
        with open(MEASURED / name, newline="") as f:
            for r in csv.DictReader(x for x in f if not x.startswith("#")):
                if keep is None or r["group"] in keep:
                    out.append(r)
    return out


def _has_fn(statement: str) -> bool:
    return bool(re.search(r"(SIN|COS|EXP|ATN|SQR|LOG|TAN)\(", statement))


def form(step) -> str | None:
    k = step[0]
    if k in ("C", "G", "E"):
        return f"{k}.{step[1]}"
    if k in ("ST", "LD", "UM", "NEG"):
        return k
    if k == "FN" and step[2] is None:
        return "FN.fac"
    if k == "FN" and step[2][0] == "t":
        return "FN.t"
    return None


def counts(statement: str) -> Counter:
    """The forms' counts in the plan of ``statement`` (``C = expr``)."""
    got: dict = {}
    orig = bascomplan.plan

    def spy(tree, leaves):
        s = orig(tree, leaves)
        if s is not None and not bascomplan.as_written(s):
            got[repr(tree)] = s         # the compiler plans an expression more than once
        return s
    bascomplan.plan = spy
    try:
        compile_program(parse_program(f"10 {statement}\n"), "bascom")
    finally:
        bascomplan.plan = orig
    return Counter(f for s in got.values() for f in map(form, s) if f)


def run_lines(rs) -> list[int]:
    from retro.basic import exprcost
    from retro.cli import main
    exprcost._MEMO.clear()
    lines, n = [], 100
    for r in rs:
        lines += [f"{n} {r['setup']}", f"{n + 1} {r['statement']}"]
        n += 10
    tmp = Path(tempfile.mkdtemp())
    (tmp / "p.bas").write_text("\n".join(lines + [f"{n} END"]) + "\n")
    main(["run", str(tmp / "p.bas"), "--plant", "none", "--line-trace", str(tmp / "p.csv")])
    trace = read_lines(tmp / "p.csv")
    after = {}
    for (t, ln), (t2, _) in zip(trace, trace[1:]):
        after.setdefault(ln, t2 - t)
    return [after[101 + 10 * k] for k in range(len(rs))]


def fit(write: bool = False):
    rs = rows()
    keys = sorted({k for r in rs for k in counts(r["statement"])})
    cnt = {r["statement"]: counts(r["statement"]) for r in rs}
    a = np.array([[cnt[r["statement"]][k] for k in keys] for r in rs], float)
    measured = np.array([int(r["tstates"]) for r in rs], float)
    best = None
    for flags in itertools.product((0, 1), repeat=len(FLAGS)):
        for k in list(bascomplan.G):
            bascomplan.G[k] = 0
        bascomplan.G.update(dict(zip(FLAGS, flags)))
        base = np.array(run_lines(rs), float)
        # the glue from the lines without a function (their operations are modelled
        # to a few T-states), then the functions' argument forms on the rest
        plain = np.array([not _has_fn(r["statement"]) and bool(cnt[r["statement"]])
                          for r in rs])
        fn_cols = np.array([k.startswith("FN.") for k in keys])
        g = np.zeros(len(keys))
        sol, *_ = np.linalg.lstsq(a[plain][:, ~fn_cols], (measured - base)[plain], rcond=None)
        g[~fn_cols] = np.round(sol)
        rest = measured - base - a @ g
        sol, *_ = np.linalg.lstsq(a[~plain][:, fn_cols], rest[~plain], rcond=None)
        g[fn_cols] = np.round(sol)
        model = base + a @ g
        worst = float(np.max(np.abs(model - measured)[plain] / measured[plain]))
        rms = float(np.sqrt(np.mean(((model - measured)[plain] / measured[plain]) ** 2)))
        print(dict(zip(FLAGS, flags)), f"worst {100 * worst:.2f} % rms {100 * rms:.3f} %",
              file=sys.stderr)
        if best is None or worst < best[0]:
            best = (worst, flags, dict(zip(keys, g.astype(int).tolist())), model)
    worst, flags, g, model = best
    print("flags", dict(zip(FLAGS, flags)), "glue", g)
    by = {}
    for r, t in zip(rs, model):
        m = int(r["tstates"])
        by.setdefault((r["group"], r["statement"]), []).append((t - m) / m * 100)
        if abs(t - m) > .01 * m:
            print("  off:", r["group"], r["setup"], int(t), m, file=sys.stderr)
    for (grp, st), d in by.items():
        print(f"{grp:9s} {st:48s} {len(d):2d} {min(d):+.2f} .. {max(d):+.2f} %")
    if write:
        _write(dict(zip(FLAGS, flags)) | g)
    return g


def _write(values: dict) -> None:
    path = REPO / "retro" / "data" / "timing.csv"
    text = path.read_text()
    for k, v in values.items():
        text, n = re.subn(rf"^(bascom-5\.30a,rt\.PLAN\.{re.escape(k)},)-?\d+,",
                          rf"\g<1>{int(v)},", text, flags=re.M)
        assert n == 1, k
    path.write_text(text)


if __name__ == "__main__":
    fit("--write" in sys.argv)
