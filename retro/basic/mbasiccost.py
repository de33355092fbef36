"""MBASIC 5.21's single-precision multiply and divide to the T-state, by value.

The interpreter evaluates ``A*B`` as the left operand pushed, the right one in the FAC,
then FMULT: it walks the FAC's three mantissa bytes from the lowest (a zero byte only
shifts the product eight places), and for each bit of a byte adds the other operand into
the product when the bit is set, then shifts the product right one, keeping a sticky bit
when a one passes through the low byte's bit 4 (the algorithm as the reconstructed 5.21
source has it, read for the algorithm); NORMAL then shifts once if the product is
below one half.  FDIV divides the pushed left operand by the FAC one quotient bit at a
time, as BASCOM's does (``sngcost.div_features``: one step more when the dividend's
mantissa is below the divisor's, the quotient's bits).

Measured with the oracle (``retro/data/measured/mbasic_sng_lines.csv``: the operands of
bascom_sng_lines.csv under MBASIC, 79 multiplies and 64 divides; the first line of each
program, which makes C, left out), the operation's T-states beyond the rest of the line
as the profile charges it are a constant per path and per count (``rt.MFMUL.*``,
``rt.MFDIV.*`` in ``retro/data/timing.csv``, least squares, integers): every multiply
within 63 T, every divide within 111 T.  ``op.sng.mul`` and ``op.sng.div`` are the
constant; :func:`timed` adds the rest as each operation runs.
"""

from __future__ import annotations

from ..numbers import mbf
from ..numbers.errors import MathError
from .names import CLOCK
from .sngcost import div_features
from .timing import load

_P = load("mbasic")
_MUL = {k[len("rt.MFMUL."):]: v for k, v in _P.costs.items() if k.startswith("rt.MFMUL.")}
_DIV = {k[len("rt.MFDIV."):]: v for k, v in _P.costs.items() if k.startswith("rt.MFDIV.")}


def _mantissa(x: float) -> tuple[int, int, int]:
    b = mbf.sng_to_bytes(x)
    return b[0], b[1], b[2] | 0x80


def mul_features(left: float, right: float) -> dict[str, int]:
    """The path of FMULT for ``left * right`` (``right`` in the FAC, its bytes walked)."""
    if not left or not right:
        return {"zero": 1}
    f = {"base": 1, "byte": 0, "bit": 0, "sticky": 0,
         "neg": int((left < 0) != (right < 0))}
    lo, mo, ho = _mantissa(left)
    add = lo | mo << 8 | ho << 16
    acc = low = 0                       # the product's three high bytes and its low one
    for byte in _mantissa(right):
        if not byte:
            low, acc = acc & 0xFF, acc >> 8
            continue
        f["byte"] += 1
        for _ in range(8):
            carry = 0
            if byte & 1:
                f["bit"] += 1
                acc += add
                carry, acc = acc >> 24, acc & 0xFFFFFF
            byte >>= 1
            low = ((acc & 1) << 7) | (low >> 1)
            acc = (carry << 23) | (acc >> 1)
            if low & 0x10:
                f["sticky"] += 1
                low |= 0x20
    f["norm"] = int(not acc & 0x800000)
    return f


def extra(op: str, a: float, b: float) -> int:
    """T-states of the single ``a * b`` or ``a / b`` (``op``) beyond the profile's
    ``op.sng.mul`` / ``op.sng.div``; 0 for a divide by zero or a result out of range
    (the routines' early exits, not measured)."""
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
