"""MBASIC 5.21's single-precision multiply and divide to the T-state, by value.

The interpreter evaluates ``A*B`` as the left operand pushed, the right one in the FAC,
then FMULT: it walks the FAC's three mantissa bytes from the lowest (a zero byte only
shifts the product eight places), and for each bit of a byte adds the other operand into
the product when the bit is set, then shifts the product right one, keeping a sticky bit
when a one passes through the low byte's bit 4 (the algorithm as the reconstructed 5.21
source has it, read for the algorithm); NORMAL then shifts once if the product is
below one half.  FDIV divides the pushed left operand by the FAC one quotient bit at a
time, as BASCOM's does (the counts of ``sngcost.div_features``: one step more when the
dividend's mantissa is below the divisor's, the quotient's bits).

Measured with the oracle (``retro/data/measured/mbasic_sng_lines.csv``: the operands of
bascom_sng_lines.csv under MBASIC, 79 multiplies and 64 divides; the first line of each
program, which makes C, left out), the operation's T-states beyond the rest of the line
as the profile charges it are a constant per path and per count (``rt.MFMUL.*``,
``rt.MFDIV.*`` in ``retro/data/timing.csv``, least squares, integers): every multiply
within 63 T, every divide within 111 T.  ``op.sng.mul`` and ``op.sng.div`` are the
constant; :func:`timed` adds the rest as each operation runs.
"""

from __future__ import annotations

from functools import lru_cache
from math import frexp as _frexp
from math import ldexp as _ldexp

from ..numbers.errors import MathError
from ..numbers.mbf import sdiv as _sdiv
from .names import CLOCK
from .timing import load

_P = load("mbasic")
_MUL = {k[len("rt.MFMUL."):]: v for k, v in _P.costs.items() if k.startswith("rt.MFMUL.")}
_DIV = {k[len("rt.MFDIV."):]: v for k, v in _P.costs.items() if k.startswith("rt.MFDIV.")}


def mul_features(left: float, right: float) -> dict[str, int]:
    """The path of FMULT for ``left * right`` (``right`` in the FAC, its bytes walked).

    A byte's eight shift-and-add steps leave the product's high bytes at ``(acc +
    byte * left) >> 8`` and shift the sum's low eight bits out into the low byte, one
    a step (the bit shifted out at step i is bit i-1 of that sum); the sticky bit starts
    at the first step whose low byte has a one in bit 4 (the old low byte's bits 5-7 at
    steps 1-3, the sum's bits 0-4 at steps 4-8) and holds to the byte's end, since it
    sets bit 5, which the next shift moves into bit 4."""
    if not left or not right:
        return {"zero": 1}
    add = _m24(left)
    m = _m24(right)
    acc = low = 0                       # the product's three high bytes and its low one
    nbytes = bits = sticky = 0
    for byte in (m & 0xFF, (m >> 8) & 0xFF, m >> 16):
        if not byte:
            low, acc = acc & 0xFF, acc >> 8
            continue
        nbytes += 1
        bits += _BITS[byte]
        total = acc + byte * add
        old = (low >> 5) & 7            # steps 1-3 see the old low byte's bits 5-7
        new = total & 0x1F              # steps 4-8 the sum's bits 0-4
        first = ((old & -old).bit_length() if old else
                 3 + (new & -new).bit_length() if new else 0)
        if first:
            sticky += 9 - first
        acc, low = total >> 8, (total & 0xFF) | (0x20 if first else 0)
    return {"base": 1, "byte": nbytes, "bit": bits, "sticky": sticky,
            "neg": int((left < 0) != (right < 0)), "norm": int(not acc & 0x800000)}


def _m24(x: float) -> int:
    """|x|'s 24-bit mantissa, the hidden bit set (x a non-zero single)."""
    return int(_ldexp(abs(_frexp(x)[0]), 24))


_BITS = [bin(v).count("1") for v in range(256)]


def div_features(a: float, b: float) -> dict[str, int]:
    """The path of FDIV for ``a / b`` (``b`` not zero): sngcost.div_features's counts
    from the mantissas directly (a quotient out of range raises MathError)."""
    if not a:
        return {"zero": 1}
    q = _sdiv(a, b)
    return {"base": 1, "below": int(_m24(a) < _m24(b)), "bit": _m24(q).bit_count(),
            "neg": int((a < 0) != (b < 0))}


@lru_cache(maxsize=1 << 14)
def extra(op: str, a: float, b: float) -> int:
    """T-states of the single ``a * b`` or ``a / b`` (``op``: mul, div) beyond the
    profile's ``op.sng.mul`` / ``op.sng.div``; 0 for a divide by zero or a quotient out
    of range (the routines' early exits, not measured).  Memoised: a program meets the
    same operands again and again."""
    if op == "mul":
        coef, f = _MUL, mul_features(a, b)
    else:
        if not b:
            return 0
        try:
            f = div_features(a, b)
        except MathError:
            return 0
        coef = _DIV
    return sum(coef[k] * v for k, v in f.items() if v) - coef["base"]


def timed(fn, op: str, ns: dict):
    """``fn`` (the run's SMUL or SDIV) that also adds each operation's :func:`extra`
    to the run's clock; one that faults adds nothing."""
    def timed_op(a, b):
        r = fn(a, b)
        ns[CLOCK] += extra(op, a, b)
        return r
    timed_op.__name__ = fn.__name__
    return timed_op
