"""Mutated listings and random token streams: retro answers with BASIC errors only.

Whatever the text, parsing gives a program or a ParseError, compiling gives compiled
code or a CompileError, and running ends in one of the documented ways -- never a
Python exception, never an internal error.
"""

import io
import os
import string
import tempfile
from pathlib import Path

from conftest import REPO
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from retro.basic import (
    CompileError,
    Console,
    LinkError,
    ParseError,
    Run,
    compile_program,
    parse_program,
)
from retro.basic.tokens import RESERVED

# More examples for a long local run: RETRO_FUZZ_EXAMPLES=2000 pytest tests/test_fuzz.py
SCALE = int(os.environ.get("RETRO_FUZZ_EXAMPLES", "100"))
LISTINGS = [(REPO / "basic_src" / f"{n}.BAS").read_text()
            for n in ("CONTROL", "TEACH", "SQBODE", "TRIDENT2")]
# tests/corpus: a program for each statement, function and error of the manual
CORPUS = [p.read_text(encoding="latin-1")
          for p in sorted((REPO / "tests" / "corpus").glob("*.bas"))]
# the disk files a mutated program opens, kills and renames live here
DRIVE = Path(tempfile.mkdtemp(prefix="retro-fuzz-"))
# every statement, function and operator of the BASIC-80 5.21 reference manual, as a
# user writes them (test_words_cover_the_manual checks the list)
MANUAL = """AUTO CLEAR CONT DELETE EDIT FILES LIST LLIST LOAD MERGE NEW NULL RENUM RESET RUN
SAVE SYSTEM TRON TROFF WIDTH KILL NAME CALL CHAIN COMMON CLOSE DATA DEF DEFINT DEFSNG
DEFDBL DEFSTR DIM END ERASE ERROR FIELD FOR NEXT TO STEP GET GOSUB RETURN GOTO IF THEN
ELSE INPUT LET LINE LPRINT USING LSET RSET MID$ ON OPEN OPTION BASE OUT POKE PRINT PUT
RANDOMIZE READ REM RESTORE RESUME STOP SWAP WAIT WHILE WEND WRITE ABS ASC ATN CDBL CHR$
CINT COS CSNG CVI CVS CVD EOF ERL ERR EXP FIX FRE HEX$ INKEY$ INP INPUT$ INSTR INT
LEFT$ LEN LOC LOF LOG LPOS MKI$ MKS$ MKD$ OCT$ PEEK POS RIGHT$ RND SGN SIN SPACE$ SPC(
SQR STR$ STRING$ TAB( TAN USR VAL VARPTR AND OR NOT XOR EQV IMP MOD""".split()
# the statements of more than one word, with their usual operands
PHRASES = ["DEF FN", "DEF FNA(X)=", "DEF USR", "DEF USR0=", "LINE INPUT", "LINE INPUT #1,",
           "ON ERROR GOTO", "ON ERROR GOTO 0", "RESUME NEXT", "RESUME 0", "ERROR 5",
           "OPTION BASE 1", "PRINT USING", "PRINT #1,", "PRINT #1, USING", "INPUT #1,",
           "WRITE #1,", "LPRINT USING", "OPEN \"O\",1,\"F\"", "OPEN \"R\",#1,\"F\",32",
           "FIELD #1,10 AS", "GET #1,", "PUT #1,", "CLOSE #1", "MID$(A$,2)=", "INPUT$(1)",
           "ON I GOTO", "ON I GOSUB", "FOR I=1 TO", "NEXT I", "WHILE", "WEND", "CLEAR ,,",
           "WIDTH 20", "WAIT 1,2", "OUT 1,2", "POKE", "CALL X", "SWAP A,B", "ERASE A",
           "RANDOMIZE 1", "RESTORE 10", "KILL \"F\"", "NAME \"F\" AS \"G\"", "MERGE \"F\"",
           "CLEAR ,,50"]
WORDS = sorted({w for ws in RESERVED.values() for w in ws} | set(MANUAL)) + PHRASES + list(
    "+-*/^\\=<>(),;:#\"'?") + [
    "A", "B%", "C$", "D#", "I", "10", "1.5", "1E3", "32767", "40000", ".5", "&H1F", " "]


def test_words_cover_the_manual():
    """The generators know every word of the manual, and the words the cruncher knows."""
    reserved = {w for ws in RESERVED.values() for w in ws}
    assert set(MANUAL) <= set(WORDS) and reserved <= set(WORDS)
    assert {p.split()[0].split("(")[0] for p in PHRASES} <= set(WORDS) | {"MID$", "INPUT$"}


def _run(text: str, dialect: str) -> None:
    try:
        program = parse_program(text)
    except ParseError:
        return
    try:
        compiled = compile_program(program, dialect,
                                   "/E/X" if "ERROR" in text or "RESUME" in text else "")
    except (CompileError, LinkError):
        return
    lines = iter(["1", "2,3", "YES", "0"] * 3)
    console = Console(out=io.StringIO(), lines=lines, echo=True)
    outcome = Run(compiled, dialect, console, max_tstates=2_000_000, drive=DRIVE).run()
    assert outcome.how != "internal", outcome.message


def _mutate(text: str, data) -> str:
    lines = text.splitlines()
    for _ in range(data.draw(st.integers(1, 4))):
        i = data.draw(st.integers(0, len(lines) - 1))
        line = lines[i]
        op = data.draw(st.sampled_from(["delete", "insert", "swap", "drop"]))
        j = data.draw(st.integers(0, max(len(line) - 1, 0)))
        if op == "delete" and line:
            line = line[:j] + line[j + 1:]
        elif op == "insert":
            line = line[:j] + data.draw(st.sampled_from(WORDS)) + line[j:]
        elif op == "swap" and len(line) > 1:
            k = data.draw(st.integers(0, len(line) - 1))
            chars = list(line)
            chars[j], chars[k] = chars[k], chars[j]
            line = "".join(chars)
        elif op == "drop":
            line = ""
        lines[i] = line
    return "\n".join(lines) + "\n"


@settings(max_examples=SCALE // 2, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data(), st.sampled_from(range(len(LISTINGS))), st.sampled_from(["bascom", "mbasic"]))
def test_mutated_listings(data, which, dialect):
    _run(_mutate(LISTINGS[which], data), dialect)


@settings(max_examples=SCALE, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data(), st.sampled_from(range(len(CORPUS))), st.sampled_from(["bascom", "mbasic"]))
def test_mutated_corpus_programs(data, which, dialect):
    _run(_mutate(CORPUS[which], data), dialect)


@settings(max_examples=SCALE + SCALE // 2, deadline=None)
@given(st.lists(st.lists(st.sampled_from(WORDS), max_size=12), min_size=1, max_size=6),
       st.sampled_from(["bascom", "mbasic"]))
def test_random_token_streams(lines, dialect):
    text = "".join(f"{10 * (i + 1)} {' '.join(toks)}\n" for i, toks in enumerate(lines))
    _run(text, dialect)


@settings(max_examples=SCALE, deadline=None)
@given(st.text(alphabet=string.printable, max_size=80), st.sampled_from(["bascom", "mbasic"]))
def test_random_text_lines(text, dialect):
    _run("10 " + text.replace("\n", " ").replace("\r", " ") + "\n", dialect)
