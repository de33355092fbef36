"""Measure the real BASCOM 5.30a runtime's double-precision + - * / at the byte level.

Makes ``tests/data/bascom_double_chain.csv``, ``..._ext.csv`` and ``..._math.csv``
(see their header lines): a BASIC program reads each record's operands from DATA as
MBF bytes (hex, memory order) with ``CVD``, runs a fixed sequence of statements on them
and prints ``MKD$`` of every result in hex; the program is compiled and run by the real
BASCOM + L80 + BRUN through ``retro.oracle.run_real`` (needs ``RETRO_BINARIES``).

The sequence ``A+B, X/Y, A-B, X/Y, A*B, X/Y, A/B, X/Y`` measures each operation and,
with the ``X/Y`` after it, what it leaves in the runtime's extension byte (the divide
rounds on it).  The ``ext`` set fixes X and Y and sets the byte to 0..255 with ``V+W``
before ``X/Y``.  The ``math`` set (``tests/data/bascom_double_math.csv``) measures LOG,
SQR, EXP, SIN, COS, TAN and ATN of double arguments, the ``pow`` set
(``..._pow.csv``) X^Y, the ``effects`` set (``..._effects.csv``) which other
statements change the extension byte.

    RETRO_BINARIES=/work/bin83 python tools/bascom_double_probe.py [chain|ext|math|pow|effects]
"""

from __future__ import annotations

import random
import re
import sys
from fractions import Fraction
from pathlib import Path

from retro.numbers import dbl
from retro.oracle import run_real

REPO = Path(__file__).resolve().parents[1]
CHAIN = ["Z=A+B", "Z=X/Y", "Z=A-B", "Z=X/Y", "Z=A*B", "Z=X/Y", "Z=A/B", "Z=X/Y"]
EXT = ["Z=V+W", "Z=X/Y"]
MATH = ["Z=LOG(X)", "Z=SQR(X)", "Z=EXP(Y)", "Z=SIN(Y)", "Z=COS(Y)", "Z=TAN(Y)", "Z=ATN(Y)",
        "Z=ATN(X)"]


def hexd(d: Fraction) -> str:
    return dbl.dbl_to_bytes(d).hex().upper()


def program(records, names, stmts) -> str:
    """The probe program: each record's operands from DATA, each statement's result."""
    lines = ["10 DEFINT I-N: DEFDBL A-H,O-Z: WIDTH 255", '20 H$="0123456789ABCDEF"',
             '30 READ A$: IF A$="*" THEN END']
    for i, v in enumerate(names):
        lines.append(f"{31 + i} {'READ A$: ' if i else ''}S$=A$: GOSUB 500: {v}=CVD(B$)")
    for i, s in enumerate(stmts):
        lines.append(f"{50 + i} {s}: GOSUB 600")
    lines.append(f"{50 + len(stmts)} PRINT: GOTO 30")
    lines.append('500 B$="": FOR I=1 TO 15 STEP 2: B$=B$+CHR$((INSTR(H$,MID$(S$,I,1))-1)'
                 '*16+INSTR(H$,MID$(S$,I+1,1))-1): NEXT: RETURN')
    lines.append('600 R$=MKD$(Z): FOR I=1 TO 8: PRINT RIGHT$("0"+HEX$(ASC(MID$(R$,I,1))),2)'
                 ';: NEXT: PRINT " ";: RETURN')
    for n, rec in enumerate(records):
        lines.append(f"{1000 + n} DATA {','.join(rec)}")
    lines.append(f"{1000 + len(records)} DATA *")
    return "\n".join(lines) + "\n"


def measure(records, names, stmts):
    """Run the probe on the real BASCOM; rows of operands followed by results."""
    text, kind, _ = run_real(program(records, names, stmts), "bascom", [],
                             max_tstates=100_000_000_000)
    if kind != "end":
        raise RuntimeError(f"the probe ended with {kind}: {text[-300:]}")
    words = [w for w in text.split() if re.fullmatch(r"[0-9A-F]{16}", w)]  # not PRINT's
    n = len(stmts)
    if len(words) != n * len(records):
        raise RuntimeError("unexpected probe output")
    return [list(r) + words[i * n:(i + 1) * n] for i, r in enumerate(records)]


def _num(rng, neg, e, m=None):
    if m is None:
        m = rng.getrandbits(55) | 1 << 55
    return dbl._denc(neg, e, m)


def chain_records(rng, n_random=150):
    """Operand pairs that probe the rounding: random ones, then targeted kinds."""
    recs = []

    def xy():
        return (_num(rng, rng.random() < 0.3, 129 + rng.randint(-6, 6)),
                _num(rng, rng.random() < 0.3, 129 + rng.randint(-6, 6)))

    def add(a, b):
        x, y = xy()
        recs.append(tuple(hexd(v) for v in (x, y, a, b)))

    for _ in range(n_random):                       # random, exponents -8..8 apart
        add(_num(rng, rng.random() < 0.4, 129 + rng.randint(-8, 8)),
            _num(rng, rng.random() < 0.4, 129 + rng.randint(-8, 8)))
    for s in (0, 1, 2, 8, 54, 55, 56, 57, 58):       # shift edges, both sign cases
        for neg in (False, True):
            e = 129 + rng.randint(-3, 3)
            add(_num(rng, False, e), _num(rng, neg, e - s))
    for _ in range(20):                             # cancellation: normalise by many bits
        e = 129 + rng.randint(-3, 3)
        a = _num(rng, False, e)
        _, _, m = dbl._ddec(a)
        d = rng.choice((1, 2, 3, 255, 256, 1 << 20, 1 << 40)) * rng.choice((1, -1))
        add(a, -dbl._denc(False, e, max(1 << 55, min(m + d, (1 << 56) - 1))))
    for _ in range(20):                             # the smaller operand ends in 80H, 7FH, 81H
        e = 129 + rng.randint(-3, 3)
        s = rng.randint(1, 8)
        low = rng.choice((0x80, 0x7F, 0x81, 0x40, 0xC0))
        m = ((rng.getrandbits(55) | 1 << 55) >> s << s) | low >> (8 - s)
        add(_num(rng, False, e), _num(rng, rng.random() < 0.5, e - s, m))
    return recs


def ext_records(rng):
    """X, Y fixed; V + W leaves the extension byte j = 0..255 (W's shift is 55)."""
    x = _num(rng, False, 129)
    y = _num(rng, False, 129)
    return [tuple(hexd(v) for v in (x, y, Fraction(1), Fraction(256 + j, 2 ** 63)))
            for j in range(256)]


def math_records(rng):
    """X > 0: 1 + k/128 (k = 0..127), then log-uniform over 2^-24..2^24; Y uniform in
    -40..40 (EXP stays in range)."""
    xs = [1 + Fraction(k, 128) for k in range(128)]
    xs += [_num(rng, False, 129 + rng.randint(-24, 24)) for _ in range(100)]
    recs = []
    for x in xs:
        y = dbl.dbl_from_bytes(dbl.dbl_to_bytes(Fraction(rng.uniform(-40, 40))))
        recs.append((hexd(x), hexd(y)))
    return recs


def pow_records(rng):
    """X^Y: X log-uniform over 2^-8..2^8 with Y uniform in -8..8, whole Y 0..12, and
    negative X with whole Y."""
    recs = []
    for k in range(120):
        x = _num(rng, False, 129 + rng.randint(-8, 8))
        if k < 80:
            y = dbl.dbl_from_bytes(dbl.dbl_to_bytes(Fraction(rng.uniform(-8, 8))))
        else:
            y = Fraction(rng.randint(0, 12))
            if k >= 110:
                x = -x
        recs.append((hexd(x), hexd(y)))
    return recs


# statements between an add that sets the extension byte and the divide that shows it
EFFECTS = ["PRINT A", "S$=STR$(A)", "Z=INT(A)", "Z=FIX(A)", "I%=CINT(A)", "I%=A",
           "S!=CSNG(A)", "Z=CDBL(T!)", "Z=-A", "Z=ABS(A)", "Z=A", "Q=-(A>X)",
           "T!=T!+U!", "PRINT T!", "S$=STR$(T!)", "Z=I%", "Z=T!", "Z=A*0", "Z=A+0",
           'Z=VAL("2")']


def effect_records(rng, n=30):
    """V + W leaves a random byte j (as in ``ext``); A random; X, Y random."""
    recs = []
    for _ in range(n):
        x, y = _num(rng, False, 129), _num(rng, False, 129)
        w = Fraction(256 + rng.randrange(256), 2 ** 63)
        recs.append(tuple(hexd(v) for v in (x, y, Fraction(1), w,
                                              _num(rng, False, 129 + rng.randint(-3, 3)))))
    return recs


def _write(path: Path, head: list[str], cols: list[str], rows) -> None:
    with open(path, "w") as f:
        for line in head:
            f.write(f"# {line}\n")
        f.write(",".join(cols) + "\n")
        for r in rows:
            f.write(",".join(r) + "\n")


def main(argv) -> int:
    which = argv[1:] or ["chain", "ext", "math", "pow", "effects"]
    made = "made by tools/bascom_double_probe.py on the real BASCOM 5.30a + L80 + BRUN"
    if "chain" in which:
        rows = measure(chain_records(random.Random(18)), ["X", "Y", "A", "B"], CHAIN)
        _write(REPO / "tests/data/bascom_double_chain.csv",
               [made + " (seed 18).",
                "Per record, in this order: Z=A+B, Z=X/Y, Z=A-B, Z=X/Y, Z=A*B, Z=X/Y, "
                "Z=A/B, Z=X/Y;",
                "each column is MKD$(Z) after that statement, hex bytes in memory order."],
               ["x", "y", "a", "b", "add", "div1", "sub", "div2", "mul", "div3", "div", "div4"],
               rows)
    if "ext" in which:
        rows = measure(ext_records(random.Random(19)), ["X", "Y", "V", "W"], EXT)
        _write(REPO / "tests/data/bascom_double_ext.csv",
               [made + " (seed 19).",
                "Per record: Z=V+W (V = 1, W = (256+j)*2^-63 leaves j in the extension "
                "byte), then Z=X/Y;",
                "columns are MKD$(Z) after each, hex bytes in memory order."],
               ["x", "y", "v", "w", "add", "div"], rows)
    if "math" in which:
        rows = measure(math_records(random.Random(20)), ["X", "Y"], MATH)
        _write(REPO / "tests/data/bascom_double_math.csv",
               [made + " (seed 20).",
                "Per record, in this order: " + ", ".join(MATH) + ";",
                "columns are MKD$(Z) after each, hex bytes in memory order."],
               ["x", "y", "log", "sqr", "exp", "sin", "cos", "tan", "atn", "atnx"], rows)
    if "pow" in which:
        rows = measure(pow_records(random.Random(21)), ["X", "Y"], ["Z=X^Y"])
        _write(REPO / "tests/data/bascom_double_pow.csv",
               [made + " (seed 21).", "Per record: Z=X^Y; MKD$(Z), hex bytes in memory order."],
               ["x", "y", "pow"], rows)
    if "effects" in which:
        recs = effect_records(random.Random(22))
        rows = []
        for k in range(0, len(EFFECTS), 4):
            group = EFFECTS[k:k + 4]
            stmts = ["T!=1.2345: U!=3.4567: I%=7"]
            for op in group:
                stmts += ["Z=V+W", op, "Z=X/Y"]
            for r in measure(recs, ["X", "Y", "V", "W", "A"], stmts):
                for i, op in enumerate(group):
                    rows.append([op] + r[:5] + [r[5 + 1 + 3 * i], r[5 + 3 + 3 * i]])
        _write(REPO / "tests/data/bascom_double_effects.csv",
               [made + " (seed 22).",
                "Per op, each record: T!=1.2345: U!=3.4567: I%=7 once, then Z=V+W (leaves "
                "j in the extension byte, as in bascom_double_ext.csv),",
                "the op, Z=X/Y; add and div are MKD$(Z) after the add and after the divide. "
                "Four ops to a program, in the order listed."],
               ["op", "x", "y", "v", "w", "a", "add", "div"], rows)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
