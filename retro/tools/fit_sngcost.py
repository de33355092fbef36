"""Fit retro/basic/sngcost.py's constants to the oracle's measured lines, and say how close
each sample comes.

    python -m retro.tools.fit_sngcost [--write]

Reads ``retro/data/measured/bascom_sng_lines.csv`` (how it was taken is in its header),
fits each routine's constants by least squares over sngcost's path features (multiply,
add/subtract, divide; then the functions' glue per path and their INT, with the fitted
operations; then PRINT of a single; then INPUT's reading of a typed line from
``bascom_input_lines.csv``), rounds them to whole T-states, prints the largest
error of each family, and with ``--write`` replaces the ``rt.FMUL.*``, ``rt.FADD.*``,
``rt.FDIV.*``, ``rt.FN.*``, ``rt.INT.*``, ``rt.FOUT.*`` and ``rt.FIN.*`` rows of
``retro/data/timing.csv``.  A fit, so the check that matters is the held-out one in
tests/test_sngcost.py (TRIDENT2 against the real program's trace).
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from ..basic import sngcost as sc
from ..basic import sngfn as sfn
from ..basic import sngio as sio
from ..numbers.fin import parse_constant

DATA = Path(__file__).resolve().parents[1] / "data"
MEASURED = DATA / "measured" / "bascom_sng_lines.csv"
PRINT_LINE = 2225      # bascom_float_lines.csv: PRINT "" (the statement and its newline)


def _print_a_line() -> int:
    """What the compiled PRINT A charges besides sngio.print_number: PRINT, PRINT.num
    and A's load (exprcost.charge_print_item)."""
    from ..basic.timing import load
    p = load("bascom")
    return p["PRINT"] + p["PRINT.num"] + p["load.sng"]


def samples(path: Path = MEASURED):
    """(statement, {name: value}, tstates) of every measured row."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    out = []
    for r in rows:
        values = {}
        for part in r["setup"].split(":"):
            k, v = part.split("=")
            values[k] = float(parse_constant(v)[0]) if not k.endswith("%") else int(v)
        out.append((r["statement"], values, int(r["tstates"])))
    return out


def _lstsq(feats: list[dict], y: list[float]) -> dict[str, int]:
    names = sorted({k for f in feats for k in f})
    x = np.array([[f.get(k, 0) for k in names] for f in feats], float)
    c, *_ = np.linalg.lstsq(x, np.array(y, float), rcond=None)
    return {k: int(round(v)) for k, v in zip(names, c)}


def _report(label, pairs):
    worst = max(pairs, key=lambda p: abs(p[0] - p[1]) / p[1])
    print(f"{label}: {len(pairs)} samples, worst {100 * (worst[0] - worst[1]) / worst[1]:+.2f} % "
          f"({worst[0]} T modelled, {worst[1]} T measured)")


def _forget():
    sc._refresh()
    sfn.fn_value_cost.cache_clear()


def fit(rows):
    out = {}
    mul = [(v["A"], v["B"], t) for s, v, t in rows if s == "C=A*B"]
    out["rt.FMUL."] = _lstsq([sc.mul_features(a, b) for a, b, _ in mul], [t for *_, t in mul])
    _forget()
    sc._MUL.clear()
    sc._MUL.update(out["rt.FMUL."])
    _forget()
    _report("C=A*B", [(sc.mul_line(a, b), t) for a, b, t in mul])

    add = [(-v["B"] if s == "C=A-B" else v["B"], v["A"], s == "C=A-B", t)
           for s, v, t in rows if s in ("C=A+B", "C=A-B")]
    feats = [sc.add_features(r, f, s) for r, f, s, _ in add]
    path = [sc._fadd(sc._mbf(r), sc._mbf(f), False)[0] if "sub" in ft else 0
            for (r, f, _, _), ft in zip(add, feats)]
    out["rt.FADD."] = _lstsq(feats, [t - p for (*_, t), p in zip(add, path)])
    _forget()
    sc._ADD.clear()
    sc._ADD.update(out["rt.FADD."])
    _forget()
    _report("C=A+B, C=A-B", [(sc.add_line(r, f, s), t) for r, f, s, t in add])

    div = [(v["A"], v["B"], t) for s, v, t in rows if s == "C=A/B"]
    out["rt.FDIV."] = _lstsq([sc.div_features(a, b) for a, b, _ in div], [t for *_, t in div])
    _forget()
    sc._DIV.clear()
    sc._DIV.update(out["rt.FDIV."])
    _forget()
    _report("C=A/B", [(sc.div_line(a, b), t) for a, b, t in div])

    fns = []
    for s, v, t in rows:
        if s == "C=A^B":
            fns.append(("POW", (v["A"], v["B"]), t))
        elif s.startswith("C=") and s[2:5] in sfn.ROUTINES and s.endswith("(A)"):
            fns.append((s[2:5], (v["A"],), t))
    feats, y = [], []
    for name, args, t in fns:
        _, run = sfn.fn_path(name, *args)
        f = {f"FN.{name}.{run.path()}": 1}
        f.update({f"INT.{k}": n for k, n in sfn.int_features(run.whole).items()})
        feats.append(f)
        y.append(t - sc.LINE1 - run.t)
    got = _lstsq(feats, y)
    out["rt.FN."] = {k[3:]: v for k, v in got.items() if k.startswith("FN.")}
    out["rt.INT."] = {k[4:]: v for k, v in got.items() if k.startswith("INT.")}
    _forget()
    sfn._INT.clear()
    sfn._INT.update(out["rt.INT."])
    sfn._GLUE.clear()
    for k, v in out["rt.FN."].items():
        name, p = k.split(".")
        sfn._GLUE.setdefault(name, {})[p] = v
    sfn._GLUE_OF.clear()             # its memo of the glue by path
    for name in sorted({n for n, _, _ in fns}):
        _report(f"{name}", [(sfn.fn_value_cost(n, *a)[1] + sc.LINE1, t)
                            for n, a, t in fns if n == name])

    prints = [(v["A"], t) for s, v, t in rows if s == "PRINT A"] + print_samples()
    feats = [sio.fout_features(x) for x, _ in prints]
    out["rt.FOUT."] = _lstsq(feats, [t - _print_a_line() - f.pop("ops", 0)
                                     for f, (_, t) in zip(feats, prints)])
    sio._FOUT.clear()
    sio._FOUT.update(out["rt.FOUT."])
    _report("PRINT A", [(sio.print_number(x) + _print_a_line(), t) for x, t in prints])

    out["rt.FIN."] = fit_fin()
    return out


def print_samples() -> list[tuple[float, int]]:
    """(x, tstates of PRINT x) from bascom_print_lines.csv: PRINT A as it is, PRINT
    "...";I less its string item (PRINT.str, PRINT.num.afterstr: 1036 T, measured there)
    and the literal's characters (PRINT.char each)."""
    out = []
    with open(MEASURED.parent / "bascom_print_lines.csv", newline="") as f:
        for r in csv.DictReader(x for x in f if not x.startswith("#")):
            x = float(parse_constant(r["setup"].split("=")[1])[0])
            lit = r["statement"].split('"')[1] if '"' in r["statement"] else None
            out.append((x, int(r["tstates"]) - (0 if lit is None else 1036 + 530 * len(lit))))
    return out


def fit_fout(rows) -> dict[str, int]:
    """rt.FOUT.* alone (``--fout-only``), as fit() fits it."""
    prints = [(v["A"], t) for s, v, t in rows if s == "PRINT A"] + print_samples()
    feats = [sio.fout_features(x) for x, _ in prints]
    line = _print_a_line()
    coef = _lstsq(feats, [t - line - f.pop("ops", 0) for f, (_, t) in zip(feats, prints)])
    sio._FOUT.clear()
    sio._FOUT.update(coef)
    _report("PRINT A", [(sio.print_number(x) + line, t) for x, t in prints])
    return coef


def fit_fin_double() -> dict[str, int]:
    """rt.FINDBL.*: the double path of INPUT's reading (sngio.fin_path: a number of
    more than seven digits), by least squares over bascom_fin_dbl_lines.csv with the
    rt.FIN.* rows as they are; prints how close each comes."""
    with open(MEASURED.parent / "bascom_fin_dbl_lines.csv", newline="") as f:
        rows = [(r["typed"], int(r["tstates"]))
                for r in csv.DictReader(x for x in f if not x.startswith("#"))]
    single = {k: v for k, v in sio._FIN.items() if k in _coef_names("rt.FIN.")}
    paths = [sio.fin_path(s, ("sng",)) for s, _ in rows]
    feats = [{k: n for k, n in f.items() if k not in single} for f, _ in paths]
    y = [t - dyn - sum(single[k] * n for k, n in f.items() if k in single)
         for (f, dyn), (_, t) in zip(paths, rows)]
    coef = _lstsq(feats, y)
    sio._FIN.update(coef)
    sio.input_line.cache_clear()
    _report("INPUT F (double)", [(sio.input_line(s, ("sng",)), t) for s, t in rows])
    return coef


def _coef_names(prefix: str) -> set[str]:
    from ..basic.timing import load
    return {k[len(prefix):] for k in load("bascom").costs if k.startswith(prefix)}


def fin_samples() -> list[tuple[str, tuple, int]]:
    """(typed line, the targets' types, tstates) of every measured INPUT of singles:
    bascom_input_lines.csv (INPUT D,X), bascom_input1_lines.csv (INPUT F) and
    bascom_fin_lines.csv (both, a grid of typed numbers)."""
    out = []
    for name, statement in (("bascom_input_lines.csv", "INPUT D,X"),
                            ("bascom_input1_lines.csv", "INPUT F"),
                            ("bascom_fin_lines.csv", None)):
        with open(MEASURED.parent / name, newline="") as f:
            for r in csv.DictReader(line for line in f if not line.startswith("#")):
                st = r.get("statement") or statement
                out.append((r["typed"], ("sng",) if st == "INPUT F" else ("sng", "sng"),
                            int(r["tstates"])))
    return out


def fit_fin() -> dict[str, int]:
    """INPUT of singles: the reading's single operations by value, the glue fitted
    (the numbers read in double precision left out)."""
    rows = [r for r in fin_samples() if not sio.fin_in_double(r[0])]
    paths = [sio.fin_path(s, ty) for s, ty, _ in rows]
    coef = _lstsq([f for f, _ in paths], [t - d for (_, d), (*_, t) in zip(paths, rows)])
    sio._FIN.clear()
    sio._FIN.update(coef)
    sio.input_line.cache_clear()
    _report("INPUT of singles", [(sio.input_line(s, ty), t) for s, ty, t in rows])
    return coef


def write(out: dict, path: Path = DATA / "timing.csv") -> None:
    src = ("fitted: python -m retro.tools.fit_sngcost, least squares over "
           "retro/data/measured/{}")
    head = ("# BASCOM single precision by value (retro/basic/sngcost.py): path-feature "
            "constants, fitted")
    old = path.read_text().splitlines()
    if list(out) == ["rt.FIN."]:         # --fin-only: the rows replaced where they stand
        at = next(k for k, ln in enumerate(old) if ln.startswith("bascom-5.30a,rt.FIN."))
        keep = [ln for ln in old if not ln.startswith("bascom-5.30a,rt.FIN.")]
        new = _rows(out, src)
        path.write_text("\n".join(keep[:at] + new + keep[at:]) + "\n")
        return
    lines = [ln for ln in old
             if ln != head and not any(ln.startswith(f"bascom-5.30a,{p}") for p in out)]
    lines.append(head)
    lines += _rows(out, src)
    path.write_text("\n".join(lines) + "\n")


def _rows(out: dict, src: str) -> list[str]:
    lines = []
    for prefix, coef in out.items():
        for k, v in sorted(coef.items()):
            data = ("bascom_fin_lines.csv, bascom_input_lines.csv and "
                    "bascom_input1_lines.csv (sngio.fin_path)" if prefix == "rt.FIN."
                    else "bascom_sng_lines.csv")
            lines.append(f'bascom-5.30a,{prefix}{k},{v},"{src.format(data)}"')
    return lines


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m retro.tools.fit_sngcost")
    p.add_argument("--write", action="store_true", help="write the rows into timing.csv")
    p.add_argument("--fin-only", action="store_true",
                   help="fit (and write) only INPUT's reading, the rt.FIN rows")
    p.add_argument("--fout-only", action="store_true",
                   help="fit and print only PRINT of a single, the rt.FOUT rows (not "
                        "written)")
    p.add_argument("--fin-double", action="store_true",
                   help="fit and print only the double path of INPUT's reading, the "
                        "rt.FINDBL rows (not written)")
    args = p.parse_args(argv)
    if args.fin_double:
        print("rt.FINDBL.", fit_fin_double())
        return 0
    if args.fout_only:
        print("rt.FOUT.", fit_fout(samples()))
        return 0
    out = {"rt.FIN.": fit_fin()} if args.fin_only else fit(samples())
    for prefix, coef in out.items():
        print(prefix, coef)
    if args.write:
        write(out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
