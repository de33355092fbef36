"""BASCOM's IF lines to the T-state (retro/basic/bascomcost.py) against the oracle's
measurements (retro/data/measured/), and TEACH's motion loop against the real program."""

import csv
import re

import pytest
from conftest import REPO

from retro.basic import bascomcost as bc
from retro.linetrace import _common, passes, read_lines

MEASURED = REPO / "retro" / "data" / "measured"


def _rows():
    with open(MEASURED / "bascom_if_shapes.csv") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def _model(setup: str, statement: str) -> int:
    from retro.basic.timing import load
    p = load("bascom")
    if re.fullmatch(r"[IX]=-?[\d.]+", statement):     # a single = a constant: $FASA
        return p["LET.sng"] + p["load.sng"]
    if re.fullmatch(r"E%=-?\d+", statement):         # LXI H / SHLD
        return p["LET.int"] + p["load.const"]
    name, value = setup.split("=")
    v = float(value)
    if statement == "Z%=A%(I)":
        return 79 + bc.cina(v)             # LXI/DAD H/LXI/DAD/MOV/INX/MOV/XCHG/SHLD
    if statement == "Z%=ABS(E%)":
        return 32 + bc.abi(int(v))         # LHLD, SHLD
    m = re.fullmatch(r"IF X(=|<>)(-?[\d.]+) THEN \d+", statement)
    return bc.sng_compare_jump(v, float(m.group(2)), m.group(1) == "<>")


@pytest.mark.parametrize("row", _rows(), ids=lambda r: f"{r['line']}:{r['setup']}:"
                         f"{r['statement']}")
def test_every_measured_sample_within_one_percent(row):
    measured = int(row["tstates"])
    assert abs(_model(row["setup"], row["statement"]) - measured) <= 0.01 * measured


def _retro_teach(tmp_path):
    from retro.cli import main
    answers = tmp_path / "teach.in"
    answers.write_text("YES\nNO\n1\n")
    out = tmp_path / "teach.lines.csv"
    main(["run", str(REPO / "basic_src" / "TEACH.BAS"), "--plant", "none",
          "--adc", "1=7.8125", "--adc", "2=7.8125", "--adc", "3=7.8125",
          "--input", str(answers), "--max-virtual-seconds", "0.3", "--line-trace", str(out)])
    return read_lines(out)


def test_teach_motion_loop_pass_within_half_a_percent_of_the_real_program(tmp_path):
    """Each pass of 2510-2540 (three ADC08 reads, integer IFs, ABS, elements indexed by
    the single I, three AXIS calls): the real program's 14,677 T, pass by pass."""
    real = read_lines(MEASURED / "TEACH.motion.bascom.lines.csv")
    ours, real = _common(_retro_teach(tmp_path), real)
    theirs = passes(real, 2510)
    mine = passes(ours, 2510)[:len(theirs)]
    assert len(theirs) == 12 and len(mine) == 12
    # every pass, the first too (it also nulls axis two: IT = IT + 1 and the element
    # conversions outside the IFs; 18,559 T against 18,564)
    for a, b in zip(mine, theirs):
        assert abs(a - b) <= 0.005 * b, (mine, theirs)
    # the same lines in the same order through all twelve passes
    start = [k for k, (_, n) in enumerate(real) if n == 2510][0]
    first = [k for k, (_, n) in enumerate(ours) if n == 2510][0]
    assert [n for _, n in ours[first:first + len(real) - start]] == [n for _, n in
                                                                       real[start:]]


def test_retro_charges_the_measured_costs_line_by_line(tmp_path):
    """The measured lines through retro run --line-trace: each line's time is the
    oracle's: constant moves and IF X=c / IF X<>c (retro charges A%(I) and ABS this way
    inside IF conditions only, as TEACH's motion loop checks)."""
    from retro.cli import main
    rows = _rows()
    text = {int(r["line"]): r["statement"] for r in rows}
    source = "100 DIM A%(40)\n" + "".join(f"{n} {s}\n" for n, s in sorted(text.items()))
    prog = tmp_path / "m.bas"
    prog.write_text(source + "9999 END\n")
    out = tmp_path / "m.csv"
    assert main(["run", str(prog), "--plant", "none", "--line-trace", str(out)]) == 0
    trace = read_lines(out)
    got = {n: b - a for (a, n), (b, _) in zip(trace, trace[1:])}
    for r in rows:
        if r["statement"].startswith(("IF", "I=", "X=", "E%=")):
            assert got[int(r["line"])] == int(r["tstates"]), r


@pytest.mark.parametrize("statement", ["C#=A#+B#", "C#=A#*B#", "C#=A#/B#"])
def test_double_arithmetic_lines_as_measured(tmp_path, statement):
    """The measured double-precision lines (single samples) through --line-trace."""
    from retro.cli import main
    with open(MEASURED / "bascom_float_lines.csv") as f:
        rows = {r["statement"]: int(r["tstates"])
                for r in csv.DictReader(line for line in f if not line.startswith("#"))}
    prog = tmp_path / "d.bas"
    prog.write_text(f"10 A#=3.14159265#:B#=1.234567\n20 {statement}\n30 END\n")
    out = tmp_path / "d.csv"
    assert main(["run", str(prog), "--plant", "none", "--line-trace", str(out)]) == 0
    (_, _), (a, _), (b, _) = read_lines(out)
    assert abs((b - a) - rows[statement]) <= 0.01 * rows[statement]
