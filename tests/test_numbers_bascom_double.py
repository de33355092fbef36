"""BASCOM 5.30a's double-precision + - * / (retro.numbers.dblb) against the real runtime.

The CSVs in ``tests/data`` hold MKD$ bytes the real BASCOM + BASLIB printed (their
headers and ``tools/bascom_double_probe.py`` say how).  Each file's records are replayed
in order through one :class:`~retro.numbers.dblb.Doubles`, since the divide rounds on
the extension byte the previous add or multiply left.  The last test re-measures a few
records on the real binaries and skips, naming RETRO_BINARIES, without them.
"""

import csv
import os
from fractions import Fraction
from pathlib import Path

import pytest
from conftest import REPO, run_basic

from retro.numbers import dbl, dblb, dmath, dmathb, errors, mbf

DATA = REPO / "tests" / "data"
CHAIN = ["add", "div1", "sub", "div2", "mul", "div3", "div", "div4"]


def _rows(name):
    with open(DATA / name) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def _d(h: str) -> Fraction:
    return dbl.dbl_from_bytes(bytes.fromhex(h))


def _h(d: Fraction) -> str:
    return dbl.dbl_to_bytes(d).hex().upper()


def _chain(d: dblb.Doubles, r: dict) -> list[str]:
    x, y, a, b = (_d(r[k]) for k in "xyab")
    return [_h(v()) for v in (lambda: d.dadd(a, b), lambda: d.ddiv(x, y),
                              lambda: d.dsub(a, b), lambda: d.ddiv(x, y),
                              lambda: d.dmul(a, b), lambda: d.ddiv(x, y),
                              lambda: d.ddiv(a, b), lambda: d.ddiv(x, y))]


def test_chain_of_operations_bit_for_bit():
    rows = _rows("bascom_double_chain.csv")
    assert len(rows) >= 200
    d = dblb.Doubles()
    bad = [(r["a"], r["b"], got, [r[k] for k in CHAIN])
           for r in rows if (got := _chain(d, r)) != [r[k] for k in CHAIN]]
    assert not bad


def test_divide_rounds_on_the_byte_the_add_left():
    rows = _rows("bascom_double_ext.csv")
    assert len(rows) == 256
    d = dblb.Doubles()
    ups = []
    for r in rows:
        x, y, v, w = (_d(r[k]) for k in ("x", "y", "v", "w"))
        assert _h(d.dadd(v, w)) == r["add"]
        assert d.ext == int(w * 2 ** 63) - 256
        assert _h(d.ddiv(x, y)) == r["div"]
        ups.append(r["div"] != _h(dblb.Doubles(0).ddiv(x, y)))
    assert ups == [j >= 128 for j in range(256)]      # the real runtime's bit 7


def test_the_first_helpers_pairs_now_agree():
    """tests/data/double_ops.csv (an earlier session's data: X*Y, X+Y, X/Y, X-Y)."""
    rows = [r for r in _rows("double_ops.csv") if r["dialect"] == "bascom"]
    assert len(rows) == 60
    d = dblb.Doubles()
    for r in rows:
        x, y = _d(r["x"]), _d(r["y"])
        got = [_h(d.dmul(x, y)), _h(d.dadd(x, y)), _h(d.ddiv(x, y)), _h(d.dsub(x, y))]
        assert got == [r["mul"], r["add"], r["div"], r["sub"]]


def test_how_bascom_differs_from_mbasic():
    two, three = Fraction(2), Fraction(3)
    assert _h(dbl.ddiv(two, three)) == "ABAAAAAAAAAA2A80"            # MBASIC: 57th bit
    assert _h(dblb.Doubles(0).ddiv(two, three)) == "AAAAAAAAAAAA2A80"     # truncated
    assert _h(dblb.Doubles(0x80).ddiv(two, three)) == "ABAAAAAAAAAA2A80"  # stale 80H
    # 1 - (2^-56 + 2^-63): the shifted-out byte 81H is kept, not subtracted, and rounds
    a, b = Fraction(1), Fraction(1, 2 ** 56) + Fraction(1, 2 ** 63)
    assert dbl.dsub(a, b) == 1
    d = dblb.Doubles()
    assert d.dsub(a, b) == 1 + Fraction(1, 2 ** 55) and d.ext == 0x81


def test_dialects_pick_their_doubles():
    from retro.basic.ops import Arith
    bascom = Arith(lambda e: None, "bascom").namespace()
    mbasic = Arith(lambda e: None, "mbasic").namespace()
    assert mbasic["RDDIV"] is mbf.ddiv and mbasic["RDADD"] is mbf.dadd
    owner = bascom["RDDIV"].__self__
    assert isinstance(owner, dblb.Doubles) and bascom["RDADD"].__self__ is owner


MATH = [("log", "LOG", "x"), ("sqr", "SQR", "x"), ("exp", "EXP", "y"), ("sin", "SIN", "y"),
        ("cos", "COS", "y"), ("tan", "TAN", "y"), ("atn", "ATN", "y"), ("atnx", "ATN", "x")]


def _math(d: dblb.Doubles, name: str, v: Fraction) -> Fraction:
    fn = dmathb.FUNCTIONS.get(name)
    return fn(d, v) if fn else dmath.FUNCTIONS[name](v)


def test_double_math_functions_bit_for_bit():
    """SQR LOG EXP SIN COS TAN ATN as derived (dmathb), one Doubles through all."""
    rows = _rows("bascom_double_math.csv")
    assert len(rows) == 228
    d = dblb.Doubles()
    bad = [(col, r[arg], r[col], got) for r in rows for col, name, arg in MATH
           if (got := _h(_math(d, name, _d(r[arg])))) != r[col]]
    assert not bad
    # and BASLIB's SQR is the exactly rounded root at every one of them
    assert all(_h(dmath.dsqr(_d(r["x"]))) == r["sqr"] for r in rows)


def test_double_power_bit_for_bit():
    """X^Y with doubles: EXP(LOG(X)*Y), whole Y too."""
    rows = _rows("bascom_double_pow.csv")
    assert len(rows) == 120
    d = dblb.Doubles()
    bad = [(r["x"], r["y"], r["pow"], got) for r in rows
           if (got := _h(dmathb.dpow(d, _d(r["x"]), _d(r["y"])))) != r["pow"]]
    assert not bad


def test_double_math_errors():
    d = dblb.Doubles()
    with pytest.raises(errors.IllegalFunctionCall):
        dmathb.dlog(d, Fraction(0))
    with pytest.raises(errors.IllegalFunctionCall):
        dmathb.dpow(d, Fraction(-8), Fraction(1, 3))
    assert dmathb.dpow(d, Fraction(-2), Fraction(0)) == 1
    assert dmathb.dpow(d, Fraction(0), Fraction(5, 2)) == 0


def test_what_else_changes_the_byte():
    """PRINT/STR$/INT/FIX/CINT of a double, as retro's BASCOM built-ins model them;
    the other statements measured leave the byte (bascom_double_effects.csv)."""
    from retro.basic import ops
    from retro.basic.names import builtin
    rows = _rows("bascom_double_effects.csv")
    assert len({r["op"] for r in rows}) == 20 and len(rows) == 600
    d = dblb.Doubles()
    eff = ops.bascom_double_effects(d)
    single = 1.2345
    calls = {"PRINT A": ("FMT", "a"), "S$=STR$(A)": (builtin("STR$"), "a"),
             "Z=INT(A)": (builtin("INT"), "a"), "Z=FIX(A)": (builtin("FIX"), "a"),
             "I%=CINT(A)": ("TO_I", "a"), "I%=A": ("TO_I", "a"),
             "PRINT T!": ("FMT", single), "S$=STR$(T!)": (builtin("STR$"), single)}
    bad = []
    for r in rows:
        assert _h(d.dadd(_d(r["v"]), _d(r["w"]))) == r["add"]
        name, arg = calls.get(r["op"], (None, None))
        if name:
            eff[name](_d(r["a"]) if arg == "a" else arg)
        if _h(d.ddiv(_d(r["x"]), _d(r["y"]))) != r["div"]:
            bad.append(r["op"])
    assert not bad


def _probe():
    sys_path = str(REPO / "tools")
    import sys
    if sys_path not in sys.path:
        sys.path.insert(0, sys_path)
    import bascom_double_probe as probe
    return probe


def _probe_program(rows) -> str:
    probe = _probe()
    recs = [tuple(r[k] for k in "xyab") for r in rows]
    return probe.program(recs, ["X", "Y", "A", "B"], probe.CHAIN)


def test_retro_bascom_prints_the_real_bytes(tmp_path):
    rows = _rows("bascom_double_chain.csv")[:40]
    prog = tmp_path / "P.BAS"
    prog.write_text(_probe_program(rows))
    status, out = run_basic(prog, "bascom")
    assert status == 0
    assert [line.split() for line in out.split("\n") if line.strip()] == \
        [[r[k] for k in CHAIN] for r in rows]


def test_retro_bascom_prints_the_real_math_bytes(tmp_path):
    rows = _rows("bascom_double_math.csv")[::12]
    probe = _probe()
    prog = tmp_path / "P.BAS"
    prog.write_text(probe.program([(r["x"], r["y"]) for r in rows], ["X", "Y"], probe.MATH))
    status, out = run_basic(prog, "bascom")
    assert status == 0
    assert [line.split() for line in out.split("\n") if line.strip()] == \
        [[r[col] for col, _, _ in MATH] for r in rows]


BINARIES = os.environ.get("RETRO_BINARIES")
_NEEDED = ("BASCOM.COM", "BASLIB.REL", "BRUN.COM", "L80.COM")


@pytest.mark.skipif(not BINARIES or not all((Path(BINARIES) / f).is_file() for f in _NEEDED),
                    reason="RETRO_BINARIES is not set to a folder with the real BASCOM, "
                           "BASLIB, BRUN and L80")
def test_real_bascom_still_gives_the_stored_bytes():
    from retro.oracle import run_real
    rows = _rows("bascom_double_chain.csv")[:6]
    text, kind, _ = run_real(_probe_program(rows), "bascom", [])
    assert kind == "end", text
    assert [line.split() for line in text.split("\n") if line.strip()] == \
        [[r[k] for k in CHAIN] for r in rows]
