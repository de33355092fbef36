"""BRUN's start-up (retro/basic/startup.py) against the oracle's measurements
(retro/data/measured/bascom_startup.csv): the formula in code and data bytes gives every
measured program's first line to the T-state, and retro starts the four listings and
the programs of 10 END's code size there."""

import pytest
from conftest import REPO

from retro.basic import startup


def test_every_measured_program_to_the_t_state():
    rows = startup.measured()
    assert len(rows) >= 20
    for r in rows:
        assert startup.first_line(int(r["code_bytes"]), int(r["data_bytes"])) == \
            int(r["first_line_tstates"]), r["program"]


def _first_line_of(source: str) -> int:
    from retro.basic import compile_program, parse_program
    return compile_program(parse_program(source)).startup


@pytest.mark.parametrize("name", ["TEACH", "TRIDENT2", "CONTROL", "SQBODE"])
def test_the_listings_start_where_the_real_ones_do(name):
    row = {r["program"]: r for r in startup.measured()}[name]
    source = (REPO / "basic_src" / f"{name}.BAS").read_text()
    assert _first_line_of(source) == int(row["first_line_tstates"])


@pytest.mark.parametrize("source,name", [("10 END\n", "S1"), ("10 DIM A%(1000)\n20 END\n", "S2"),
                                         ("10 DIM A%(3000)\n20 END\n", "dim3000"),
                                         ("10 DIM A(500)\n20 END\n", "dimsng500")])
def test_programs_of_ten_ends_code_start_where_the_real_ones_do(source, name):
    row = {r["program"]: r for r in startup.measured()}[name]
    assert _first_line_of(source) == int(row["first_line_tstates"])


def test_every_generated_program_starts_where_the_real_one_did():
    """The 16 programs of tools/bascom_startup_probe.py (and S1-S3 of the CSV's header),
    none of them used to make codesize.py's model: code and data from the model."""
    import sys
    sys.path.insert(0, str(REPO / "tools"))
    from bascom_startup_probe import programs
    sources = programs()
    sources["S1"] = sources.pop("end")
    sources["S2"] = "10 DIM A%(1000)\n20 END\n"
    sources["S3"] = "".join(f"{10 + 10 * i} X{i % 20}=X{i % 20}+1\n" for i in range(399))
    sources["S3"] += "4000 END\n"
    rows = {r["program"]: r for r in startup.measured()}
    for name, source in sources.items():
        assert _first_line_of(source) == int(rows[name]["first_line_tstates"]), name
    assert len(sources) == 16
