"""BRUN's start-up before a compiled program's first line (retro/basic/startup.py)
against the oracle's measurements (retro/data/measured/bascom_startup.csv)."""

import csv

import pytest
from conftest import REPO

from retro.linetrace import read_lines

MEASURED = {r["program"]: int(r["first_line_tstates"]) for r in csv.DictReader(
    line for line in open(REPO / "retro" / "data" / "measured" / "bascom_startup.csv")
    if not line.startswith("#"))}


def _first_line(tmp_path, program) -> int:
    from retro.cli import main
    out = tmp_path / "t.csv"
    (tmp_path / "in").write_text("1\n" * 8)
    main(["run", str(program), "--plant", "none", "--input", str(tmp_path / "in"),
          "--max-virtual-seconds", "0.2", "--line-trace", str(out)])
    return read_lines(out)[0][0]


@pytest.mark.parametrize("name", ["CONTROL", "SQBODE", "TEACH", "TRIDENT2"])
def test_each_listing_starts_where_the_real_program_does(tmp_path, name):
    assert _first_line(tmp_path, REPO / "basic_src" / f"{name}.BAS") == MEASURED[name]


@pytest.mark.parametrize("name,source", [("S1", "10 END\n"),
                                         ("S2", "10 DIM A%(1000)\n20 END\n")])
def test_other_programs_start_by_their_data(tmp_path, name, source):
    """A program not measured: the smallest start-up plus the clearing of its data,
    within 1 % of the measured S1 and S2 (S3, 399 lines, is not: its code's records
    are not counted)."""
    prog = tmp_path / "p.bas"
    prog.write_text(source)
    got = _first_line(tmp_path, prog)
    assert abs(got - MEASURED[name]) <= 0.01 * MEASURED[name]
