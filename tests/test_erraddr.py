"""BASCOM's ``at address``: the model of where the failing runtime CALL returns to
(retro/basic/erraddr.py), against addresses the real runtime printed (tests/corpus)."""

from retro.basic.erraddr import error_table
from retro.basic.parser import parse_program


def _table(source: str, start: int):
    return error_table(parse_program(source), start)


def test_the_divide_calls_return_address():
    # nc_int_div_zero: L80 put it at 4015H; CALL $IDVB at 002DH; real: 4045
    lines, errors = _table("10 A%=10:B%=0\n20 PRINT A%\\B%\n", 0x4015)
    assert errors[20]["/0"] == 0x4045
    assert lines[20] == 0x4015 + 0x23


def test_a_constant_that_cannot_fail_is_not_the_site():
    # err_log_zero: LOG(1) is computed, LOG(0) stops: real 403D (no variables: the
    # main module at 4011H, after the runtime's 17 bytes)
    _, errors = _table("10 PRINT LOG(1);LOG(0)\n20 PRINT \"AFTER\"\n", 0x4011)
    assert errors[10]["FC"] == 0x403D


def test_a_statements_own_error_is_at_its_end():
    # err_od-like: READ's CALL $REAA returns after the statement's code
    _, errors = _table("10 READ A\n20 PRINT A\n30 READ B\n40 DATA 5\n", 0x4013)
    assert errors[30]["OD"] > errors[10]["OD"]
