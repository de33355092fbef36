"""A costed single expression evaluated once (retro/basic/exprsite.py) gives the clock,
the output and the line trace the two evaluations gave (exprcost's ``SC_.site`` and the
value code), on TRIDENT2 and on programs that take each way back to the two."""

import random

import pytest

from retro.basic import exprcost, exprsite, sngcost
from retro.session import RunSpec, Session, SessionError


def _run(text: str, typed: list[str]) -> tuple:
    sngcost.fn_value_cost.cache_clear()          # no memo carried from the other way
    sngcost.VALUES.clear()
    exprcost._MEMO.clear()
    try:
        r = Session(RunSpec(text, inputs=typed, echo=True, plant="none", line_trace=True,
                            stamps=True, max_virtual_seconds=1e4)).run()
    except SessionError as e:           # BASCOM refused it (a constant's overflow)
        return ("refused", str(e))
    return r.stdout, r.tstates, r.outcome.how, r.line_starts, r.stamps


def _both(monkeypatch, text: str, typed: list[str] = ()) -> tuple:
    monkeypatch.setenv("RETRO_CACHE_DIR", "off")       # each way compiled afresh
    once = _run(text, list(typed))
    with monkeypatch.context() as mp:
        mp.setattr(exprsite, "one_pass", lambda *a: False)
        twice = _run(text, list(typed))
    return once, twice


def _source(text: str) -> str:
    from retro.basic import compile_program, parse_program
    return compile_program(parse_program(text)).source


def _trident2() -> str:
    from conftest import REPO
    return (REPO / "basic_src" / "TRIDENT2.BAS").read_text()


def test_every_costed_expression_of_trident2_is_evaluated_once():
    src = _source(_trident2())
    # 3 of the 13 (117, 130, 155: one call each); the other 10 are charged as BASCOM's
    # code computes them (bascomplan.py, a PLn_ function each, its value left to the
    # value code: BASCOM re-orders them)
    assert src.count("_sv, _st = SQ") == 3
    assert src.count("T += PL") == 10
    # what is left of the two evaluations is only the way back, after a fault
    for line in src.splitlines():
        if ("SC_.site('SC_.t(" in line or 'SC_.site("SC_.t(' in line) and "SCL_(" not in line:
            assert line.startswith("        T += ")


def test_trident2_clock_and_output_as_with_two_evaluations(monkeypatch):
    once, twice = _both(monkeypatch, _trident2(), ["1,100", ".5,64", "2.2,121", "3,400"])
    assert once[1] > 4 * 7_000_000 and once[0].count("AND T2") == 4
    assert once == twice


# each takes a way back: an overflow (soft: the message, then the largest single), a
# quotient BASCOM keeps where FDIV flushes it to 0, ABS of 0, SIN(0), a divide by zero,
# x - k folded into x + (-k), a constant on the left, the same operand twice
_CASES = [
    "10 A = 1E38: B = 10\n20 C = A*B+1\n30 PRINT C\n40 C = -A*B-A*B\n50 PRINT C\n",
    "10 A = 1E-38: B = 2: D = 1\n20 C = A/D+A/B\n30 PRINT C; A/D\n",
    "10 A = 1: B = 1\n20 C = ABS(A-B)*3+ABS(B-2)\n30 IF ABS(A-B) < .5 THEN PRINT C\n",
    "10 A = 0\n20 C = SIN(A)*2+COS(A)-ATN(A)\n30 PRINT C; SIN(A)*A\n",
    "10 A = 3: B = 0\n20 C = A/B+1\n30 PRINT C\n",
    "10 A = 2.5\n20 C = A-1\n30 D = 2*A+3-A*A\n40 E = (A-3)/5+A/4\n50 PRINT C; D; E\n",
    "10 A = 1.7: B = -.3\n20 C = A*B+A*B-SIN(A*B)*EXP(A*B)\n30 PRINT C\n",
    "10 A = -2: B = 3\n20 C = A^B+ABS(A)^.5\n30 PRINT C\n40 C = A^.5\n50 PRINT C\n",
    "10 A = 100\n20 C = EXP(A)*2\n30 PRINT C\n",
    "10 A = -4\n20 C = SQR(A)+1\n30 PRINT C\n",
    "10 A = 0\n20 C = LOG(A)*2\n30 PRINT C\n",
]


@pytest.mark.parametrize("text", _CASES, ids=range(len(_CASES)))
def test_the_ways_back_keep_the_clock(monkeypatch, text):
    once, twice = _both(monkeypatch, text + "90 END\n")
    assert once == twice


def _expr(r: random.Random, depth: int) -> str:
    k = r.random()
    if depth <= 0 or k < 0.25:
        return r.choice("ABCD") if r.random() < 0.75 else r.choice(
            ["0", "1", "2", ".5", "10", "-1", "3.14159", "1E-20", "1E30", ".25"])
    if k < 0.7:
        op = r.choice("+-*/^" if r.random() < 0.1 else "+-*/")
        right = _expr(r, depth - 1)
        if op == "/" and r.random() < 0.7:
            right = f"(ABS({right})+1)"
        return f"({_expr(r, depth - 1)}{op}{right})"
    if k < 0.8:
        return f"-{_expr(r, depth - 1)}"
    return f"{r.choice(['SIN', 'COS', 'ATN', 'ABS', 'TAN'])}({_expr(r, depth - 1)})"


def test_random_single_expressions_keep_the_clock(monkeypatch):
    r = random.Random(19)
    for _ in range(12):
        lines = ["10 A = 1.5: B = -2.25: C = .1: D = 3", "20 FOR I% = 1 TO 3"]
        lines += [f"{30 + 10 * k} {r.choice('ABCD')} = {_expr(r, 4)}" for k in range(4)]
        lines += [f"70 IF {_expr(r, 2)} < {_expr(r, 2)} THEN A = {_expr(r, 2)}",
                  "80 NEXT I%", "90 PRINT A; B; C; D", "100 END"]
        text = "\n".join(lines) + "\n"
        once, twice = _both(monkeypatch, text)
        assert once == twice, text
