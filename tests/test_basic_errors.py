"""Bad programs get the dialect's own BASIC error, never a Python traceback."""

import textwrap

import pytest
from conftest import run_basic

CASES = [
    # (name, program, MBASIC stdout, BASCOM: stdout or compile-time code).  The BASCOM
    # runtime's texts and layout (a CR LF before, one after and the end's) are what the
    # real runtime prints: tests/corpus (err_*, onerr_*) holds its outputs.  The
    # addresses are the real runtime's (retro oracle), but RETURN's: the real program
    # does not stop there (README), 4032 is the model's (retro/basic/erraddr.py).
    ("syntax", '10 PRINT "A"\n20 X = = 3\n30 PRINT "B"\n',
     "A\nSyntax error in 20\n", ("SN", 20)),
    ("syntax_char", '10 PRINT "A"\n20 PRINT @\n', "A\nSyntax error in 20\n", ("SN", 20)),
    ("div_zero_int", "10 A% = 0\n20 PRINT 5 \\ A%\n", "Division by zero in 20\n",
     "\nDivision By Zero at address 403A\n\n"),
    ("subscript", "10 DIM A(3)\n20 A(4) = 1\n30 PRINT \"AFTER\"\n",
     "Subscript out of range in 20\n", "AFTER\n\n"),
    ("undefined_line", '10 PRINT "A"\n20 GOTO 100\n', "A\nUndefined line number in 20\n",
     ("UL", 100)),
    # BASCOM without /D: the RET goes back into CP/M, the run ends quietly (measured
    # on retro's CP/M with the oracle: tests/corpus/m7_retwithout and four probes of the kind)
    ("return_without_gosub", '10 PRINT "A"\n20 RETURN\n', "A\nRETURN without GOSUB in 20\n",
     "A\n"),
    ("next_without_for", '10 PRINT "A"\n20 NEXT I\n', "A\nNEXT without FOR in 20\n",
     ("FN", 20)),
    ("type_mismatch", '10 PRINT "A"\n20 A$ = 5\n', "A\nType mismatch in 20\n", ("TM", 20)),
    ("out_of_data", "10 READ A\n20 PRINT A\n30 READ B\n40 DATA 5\n",
     " 5 \nOut of DATA in 30\n", " 5 \n\nOut of Data at address 4045\n\n"),
    ("illegal_function", '10 PRINT LOG(0)\n', "Illegal function call in 10\n",
     "\nIllegal Function Call at address 4031\n\n"),
    ("undefined_fn", '10 PRINT FNA(1)\n', "Undefined user function in 10\n", ("UF", 10)),
    ("string_too_long", '10 A$ = STRING$(200, "X")\n20 A$ = A$ + A$\n',
     "String too long in 20\n", "\nIllegal Function Call at address 4043\n\n"),
]


@pytest.mark.parametrize("name,program,mbasic,bascom", CASES, ids=[c[0] for c in CASES])
def test_mbasic_message(tmp_path, name, program, mbasic, bascom):
    path = tmp_path / f"{name}.bas"
    path.write_text(program)
    status, out = run_basic(path, "mbasic")
    assert out == mbasic
    assert status == 1


@pytest.mark.parametrize("name,program,mbasic,bascom", CASES, ids=[c[0] for c in CASES])
def test_bascom_message(tmp_path, capsys, name, program, mbasic, bascom):
    path = tmp_path / f"{name}.bas"
    path.write_text(program)
    status, out = run_basic(path, "bascom")
    err = capsys.readouterr().err
    if isinstance(bascom, tuple):
        code, line = bascom
        assert status == 1 and out == ""
        if code == "UL":        # BASCOM lists undefined lines at the end, by target
            assert f"Line {line:05d} is undefined" in err
        else:
            assert f"^ {code}" in err and f"{line} " in err
    else:
        assert out == bascom
        assert status == (0 if name in ("subscript", "return_without_gosub") else 1)
    assert "Traceback" not in err


def test_unknown_call_names_the_routine(tmp_path, capsys):
    # the real L80 links FROBNICATE as an undefined global at 0000H and the program
    # warm-boots there (tests/corpus/call_zero): retro ends so, status 4, and says why
    path = tmp_path / "call.bas"
    path.write_text("10 PRINT 1\n20 CALL FROBNICATE(A%)\n30 PRINT 2\n")
    status, out = run_basic(path, "bascom")
    err = capsys.readouterr().err
    assert status == 4 and out == " 1 \n"
    assert "FROBNICATE" in err and "line 20" in err and "warm boot" in err


def test_soft_faults_continue_in_mbasic(tmp_path):
    path = tmp_path / "soft.bas"
    path.write_text(textwrap.dedent("""\
        10 A = 1 / 0 : PRINT A
        20 B = 1E30 * 1E30 : PRINT B
        30 PRINT "GO ON"
        """))
    status, out = run_basic(path, "mbasic")
    assert out == ("Division by zero\n 1.70141E+38 \nOverflow\n 1.70141E+38 \nGO ON\n")
    assert status == 0


def test_bascom_integer_arithmetic_wraps_mbasic_overflows(tmp_path):
    path = tmp_path / "wrap.bas"
    path.write_text("10 A% = 32767\n20 B% = A% + 1\n30 PRINT B%\n")
    assert run_basic(path, "bascom") == (0, "-32768 \n\n")
    status, out = run_basic(path, "mbasic")
    assert (status, out) == (1, "Overflow in 20\n")


def test_a_line_without_a_number_is_the_dialects_error(tmp_path, capsys):
    # measured (tests/corpus/l8_ll_direct): MBASIC's load stops with Direct statement
    # in file and nothing runs; BASCOM lists the line, with no number, as SN
    path = tmp_path / "direct.bas"
    path.write_text('10 PRINT "A"\nPRINT "B"\n')
    assert run_basic(path, "mbasic") == (1, "Direct statement in file\n")
    status, out = run_basic(path, "bascom")
    assert (status, out) == (1, "") and "^ SN" in capsys.readouterr().err


def test_chain_runs_the_other_program(tmp_path, monkeypatch, capsys):
    # CHAIN to a missing file is the dialect's File not found (tests/corpus/nu_chain);
    # to one that exists the run goes on there (tests/corpus/chain_*, measured)
    monkeypatch.chdir(tmp_path)
    (tmp_path / "B.BAS").write_text('10 PRINT "B"\n')
    path = tmp_path / "a.bas"
    path.write_text('10 PRINT "A"\n20 CHAIN "B"\n30 PRINT "C"\n')
    assert run_basic(path, "mbasic") == (0, "A\nB\n")


@pytest.mark.parametrize("dialect,what", [("mbasic", "tokenized"), ("bascom", "no source")])
def test_chain_retro_cannot_follow_is_said_not_modelled(tmp_path, monkeypatch, capsys,
                                                        dialect, what):
    # a program MBASIC saved tokenized, or a .COM without the source retro compiles it
    # from: one retro: line naming the line, status 5
    monkeypatch.chdir(tmp_path)
    if what == "tokenized":
        (tmp_path / "B.BAS").write_bytes(b"\xff\x00\x01")
    else:
        (tmp_path / "B.COM").write_bytes(b"\xc9")
    path = tmp_path / "a.bas"
    path.write_text('10 PRINT "A"\n20 CHAIN "B"\n30 PRINT "C"\n')
    status, out = run_basic(path, dialect)
    err = capsys.readouterr().err
    assert status == 5 and out.startswith("A")
    assert "CHAIN to B" in err and "line 20" in err and "Traceback" not in err
    assert "internal" not in err


def test_mbasic_wend_with_a_for_left_open(tmp_path):
    # the real MBASIC 5.21 (through the oracle): its WEND finds the WHILE only on top of
    # the stack, so a FOR begun inside the loop and not closed is WEND without WHILE
    # (the compiled BASCOM program loops for ever on this one, so it is no corpus case)
    path = tmp_path / "wend_for.bas"
    path.write_text('10 PRINT "S"\n20 WHILE 1: FOR I=1 TO 2: PRINT I: WEND\n30 NEXT\n')
    status, out = run_basic(path, "mbasic")
    assert out == "S\n 1 \nWEND without WHILE in 20\n"
    assert status == 1


def test_mbasic_expression_wants_stack_room_after_a_for(tmp_path):
    """A GOSUB recursion with a FOR per level: the real MBASIC 5.21 says Out of memory
    in the IF after the FOR that just fitted (measured with the oracle; the BASCOM run
    of the same program, 19,000 levels deep, is too slow for a corpus case)."""
    path = tmp_path / "fornest.bas"
    path.write_text(textwrap.dedent("""\
        10 REM FOR NESTED BY RECURSION
        20 D=0
        30 GOSUB 100
        40 END
        100 D=D+1
        110 FOR I=1 TO 2
        120 IF D MOD 500=0 THEN PRINT D;
        130 GOSUB 100
        140 NEXT I
        150 RETURN
        """))
    assert run_basic(path, "mbasic") == (1, "Out of memory in 120\n")
