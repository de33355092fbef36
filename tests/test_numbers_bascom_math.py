"""BASCOM 5.30a's own single-precision math (retro.numbers.mathb) against the real runtime.

``tests/data/bascom_math.csv`` holds results the real BASCOM + BASLIB printed as MKS$
bytes (its header says how they were made).  The first tests need no binaries; the last
re-measures a few rows on the real binaries and skips, naming RETRO_BINARIES, without them.
"""

import csv
import os
from pathlib import Path

import pytest
from conftest import REPO

from retro.numbers import errors, mathb, mathfn, mbf

DATA = REPO / "tests" / "data" / "bascom_math.csv"
_TENTH = mbf.sdiv(1.0, 10.0)           # BASCOM compiles Y/10 as Y * (1/10)
_SIXTEENTH = 1.0 / 16

EXPRS = {
    "LOG(X)": lambda x, y: mathb.slog(x),
    "SQR(X)": lambda x, y: mathb.ssqr(x),
    "SQR(ABS(X))": lambda x, y: mathb.ssqr(abs(x)),
    "EXP(X/16)": lambda x, y: mathb.sexp(mbf.smul(x, _SIXTEENTH)),
    "EXP(Y)": lambda x, y: mathb.sexp(y),
    "X^.5": lambda x, y: mathb.spow(x, 0.5),
    "X^2": lambda x, y: mathb.spow(x, 2.0),
    "X^3": lambda x, y: mathb.spow(x, 3.0),
    "X^Y": lambda x, y: mathb.spow(x, y),
    "X^(Y/10)": lambda x, y: mathb.spow(x, mbf.smul(y, _TENTH)),
    "SIN(X)": lambda x, y: mathb.ssin(x),
    "SIN(Y)": lambda x, y: mathb.ssin(y),
    "COS(X)": lambda x, y: mathb.scos(x),
    "COS(Y)": lambda x, y: mathb.scos(y),
    "TAN(X)": lambda x, y: mathb.stan(x),
    "TAN(Y)": lambda x, y: mathb.stan(y),
    "ATN(X)": lambda x, y: mathb.satn(x),
    "ATN(Y)": lambda x, y: mathb.satn(y),
}


def _rows():
    with open(DATA) as f:
        lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(lines))


ROWS = _rows()


def _value(h: str) -> float:
    return mbf.sng_from_bytes(bytes.fromhex(h))


def _retro(row) -> str:
    try:
        r = EXPRS[row["expr"]](_value(row["x"]), _value(row["y"]))
    except errors.MathError as e:
        if e.value is None:
            return type(e).__name__
        r = e.value
    return mbf.sng_to_bytes(r).hex().upper()


def _known_difference(row) -> bool:
    # TAN of |x| below about 3e-7: SIN gives 2 pi * 2^-129 and the real divide by COS
    # keeps that, where retro's FDIV (MBASIC's exponent check) underflows it to zero
    return row["expr"].startswith("TAN") and abs(_value(row["x"])) < 3e-7


def test_data_covers_every_function():
    assert len(ROWS) > 4000
    assert {r["expr"] for r in ROWS} == set(EXPRS)


def test_retro_matches_every_measured_result():
    bad = [(r["expr"], r["x"], r["y"], r["result"], _retro(r))
           for r in ROWS if not _known_difference(r) and _retro(r) != r["result"]]
    assert not bad, f"{len(bad)} of {len(ROWS)} differ, e.g. {bad[:5]}"


def test_tan_of_tiny_arguments():
    # SIN's 2^-126 value over COS: BASCOM's divide keeps the quotient MBASIC's FDIV
    # flushes (mathb.sdiv_bascom)
    rows = [r for r in ROWS if _known_difference(r)]
    assert rows and all(_retro(r) == r["result"] for r in rows)


def test_issue_examples():
    """The numbers issue 18 reports, scaled by 2^24 where it gave them that way."""
    assert mathb.slog(7.5) != mathfn.slog(7.5)
    assert round(mathb.spow(50.0, 0.5) * 2**20) == round(7.0710735 * 2**20)
    assert mathb.spow(400.0, 0.5) == 20 + 20 * 2**-20     # 20.0000191
    # MKS$ bytes the real BASCOM gave for 400^2, 400^.5, 50^.5, LOG(50)
    got = [mbf.sng_to_bytes(v).hex().upper() for v in (
        mathb.spow(400.0, 2.0), mathb.spow(400.0, 0.5), mathb.spow(50.0, 0.5),
        mathb.slog(50.0))]
    assert got == ["27401C92", "0A002085", "3C466283", "9C5E7A82"]
    with pytest.raises(errors.IllegalFunctionCall):
        mathb.spow(-8.0, mbf.sdiv(1.0, 3.0))
    assert mathb.spow(-8.0, 3.0) == -512.0


def test_dialects_pick_their_routines():
    from retro.basic.ops import Arith
    bascom = Arith(lambda e: None, "bascom").namespace()
    mbasic = Arith(lambda e: None, "mbasic").namespace()
    assert bascom["RLOG"] is mathb.slog and bascom["RPOW"] is mathb.spow
    # MBASIC's run through the FAC (its zeros keep the FAC's other bytes, 4a4a1df):
    # the interpreter's routines, the same values as mathfn's
    assert mbasic["RLOG"] is mathfn.FAC_FUNCTIONS["LOG"]
    assert mbasic["RPOW"] is mathfn.FAC_FUNCTIONS["POW"]
    for x in (0.5, 7.5, 50.0, 1e6):
        assert mbasic["RLOG"](x) == mathfn.slog(x) and mbasic["RPOW"](x, 2.5) == mathfn.spow(x, 2.5)
    assert mbasic["RLOG"](50.0) != bascom["RLOG"](50.0)      # the dialects differ (issue)


BINARIES = os.environ.get("RETRO_BINARIES")
_NEEDED = ("BASCOM.COM", "BASLIB.REL", "BRUN.COM", "L80.COM")


@pytest.mark.skipif(not BINARIES or not all((Path(BINARIES) / f).is_file() for f in _NEEDED),
                    reason="RETRO_BINARIES is not set to a folder with the real BASCOM, "
                           "BASLIB, BRUN and L80")
def test_real_bascom_still_gives_the_stored_bytes():
    from retro.oracle import run_real
    picks = [r for r in ROWS if r["y"] == "00000000"][::97][:8]
    lines = ["10 DEFINT I-N"]
    for n, r in enumerate(picks):
        xs = "+".join(f"CHR$({b})" for b in bytes.fromhex(r["x"]))
        lines.append(f"{20 + n} X=CVS({xs}): Y=0: R={r['expr']}: R$=MKS$(R): GOSUB 900")
    lines.append("800 END")
    lines.append('900 FOR I=1 TO 4: PRINT RIGHT$("0"+HEX$(ASC(MID$(R$,I,1))),2);: NEXT: '
                 "PRINT: RETURN")
    text, kind, _ = run_real("\n".join(lines) + "\n", "bascom", [])
    assert kind == "end", text
    assert text.split() == [r["result"] for r in picks]
    assert [_retro(r) for r in picks] == [r["result"] for r in picks]


def _double_rows(dialect):
    with open(REPO / "tests" / "data" / "double_ops.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return [r for r in rows if r["dialect"] == dialect]


def _double_mismatches(dialect, ops):
    from retro.numbers import dbl
    bad = []
    for r in _double_rows(dialect):
        x, y = (dbl.dbl_from_bytes(bytes.fromhex(r[k])) for k in ("x", "y"))
        for op in ops:
            got = dbl.dbl_to_bytes(getattr(dbl, "d" + op)(x, y)).hex().upper()
            if got != r[op]:
                bad.append((op, r["x"], r["y"], r[op], got))
    return bad


def test_mbasic_double_ops_match_the_real_interpreter():
    assert len(_double_rows("mbasic")) == 60
    assert not _double_mismatches("mbasic", ("mul", "add", "div", "sub"))


def test_bascom_double_multiply_is_mbasics():
    assert not _double_mismatches("bascom", ("mul",))


def test_bascom_double_add_sub_div():
    """BASCOM's own double + - / (retro.numbers.dblb, tests/test_numbers_bascom_double.py):
    the pairs in order through one Doubles, as the measuring program ran them."""
    from retro.numbers import dbl, dblb
    d = dblb.Doubles()
    for r in _double_rows("bascom"):
        x, y = (dbl.dbl_from_bytes(bytes.fromhex(r[k])) for k in ("x", "y"))
        got = [dbl.dbl_to_bytes(f(x, y)).hex().upper() for f in (d.dmul, d.dadd, d.ddiv,
                                                                 d.dsub)]
        assert got == [r["mul"], r["add"], r["div"], r["sub"]]
