"""BASCOM's data area (retro/basic/datalayout.py) against real builds.

tests/data/bascom_data_layout.json holds programs and, for each, every data symbol
its real listing names with the address the linked program holds for it
(tools/bascom_data_probe.py --save: measured, not written by hand).  The model must
put each at that address, but for the few listed here, with why.
"""

import json
from pathlib import Path

import pytest

from retro.basic.codesize import main_bytes
from retro.basic.datalayout import bascom_data
from retro.basic.parser import parse_program
from retro.cli import main as cli_main

DATA = Path(__file__).resolve().parent / "data" / "bascom_data_layout.json"
PROGRAMS = json.loads(DATA.read_text())

# (first line, symbol) -> why, for the programs where the model is off (none now: the
# X=C-(D-B) of 10 P=10000:... is named in bascomplan's order, (C+B)-D)
OFF: dict = {}


def _model(src: str):
    program = parse_program(src)
    _, sz = main_bytes(program)
    return bascom_data(program, sz.fac_temps, sz.int_temps).by_symbol()


def test_every_measured_symbol_where_bascom_put_it():
    wrong = []
    total = 0
    for p in PROGRAMS:
        model = _model(p["source"])
        first = p["source"].splitlines()[0]
        for sym, addr in p["symbols"]:
            total += 1
            ok = addr in model.get(sym, ())
            known = (first, sym) in OFF
            if ok == known:
                wrong.append((first, sym, f"{addr:04X}", sorted(model.get(sym, ()))))
    assert total > 500
    assert not wrong, wrong


@pytest.mark.parametrize("src, out", [
    # VARPTR is the address in the data area: X at 4007H (16391), I% after it
    ("10 X=1:I%=2\n20 PRINT VARPTR(X);VARPTR(I%)\n", " 16391  16395 \n"),
    # a POKE into a variable's bytes changes it, PEEK reads it as it is now
    ("10 I%=258:A=VARPTR(I%)\n20 POKE A,7:PRINT I%;PEEK(A+1)\n", " 263  1 \n"),
    # an element past the end of an unchecked array is the variable after it
    ("10 DIM A(5)\n20 I=3\n30 A(6)=7:PRINT I\n", " 7 \n"),
    ("10 DIM A%(2)\n20 B%=5\n30 PRINT A%(3):A%(3)=9:PRINT B%\n", " 5 \n 9 \n"),
])
def test_the_run_sees_the_data_area(src, out, tmp_path, capsys):
    f = tmp_path / "p.bas"
    f.write_text(src)
    assert cli_main(["run", str(f), "--dialect", "bascom"]) == 0
    assert capsys.readouterr().out == out + "\n"
