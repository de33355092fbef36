"""BASCOM 5.30a's double-precision divide to the T-state, by value.

BASLIB divides doubles as MBASIC's DDIV does (the reconstructed 5.21 source's ``ddiv``
loop, read for the algorithm): a restoring division, one quotient bit per step.  Each
step subtracts the divisor's seven mantissa bytes from the dividend; when that fails
(the bit is 0) it adds them back, a second pass over the seven bytes.  So a divide
costs a constant, plus one add-back per zero bit of the quotient, plus one more step
(and the exponent's correction) when the dividend's mantissa is below the divisor's and
the first subtraction fails before any quotient bit is set.

Measured with the oracle, the line ``C# = A#/B#`` is, on all 141 samples of
``retro/data/measured/bascom_ddiv_lines.csv`` and ``bascom_expr_lines.csv``'s ddiv,
exactly ``66,877 + 382 * zeros + 1,547 * first - 11 * negative`` T, where ``zeros``
counts the zero bits among the 57 quotient bits the loop makes (the 56 BASCOM keeps,
truncated, and the one below them, which it computes and drops), ``first`` is 1 when
the first subtraction fails, and ``negative`` when the quotient is negative (the
measured negatives are negative dividends over positive divisors).  The constants are
``rt.DDIV.*`` in ``retro/data/timing.csv``; ``op.dbl.div`` is the divide with no zero
bit, and :func:`extra` is the rest, which the run adds as each divide happens
(:func:`timed`).
"""

from __future__ import annotations

from fractions import Fraction

from ..numbers.dbl import _ddec
from .names import CLOCK
from .timing import load

_P = load("bascom")
_ZERO, _FIRST, _NEG = _P["rt.DDIV.zero"], _P["rt.DDIV.first"], _P["rt.DDIV.neg"]


def features(a: Fraction, b: Fraction) -> tuple[int, int, int]:
    """(zero quotient bits of the 57 the loop makes, first subtraction failed, negative
    quotient) of ``a / b``, both nonzero."""
    na, _, ma = _ddec(a)
    nb, _, mb = _ddec(b)
    first = ma < mb
    q = (ma << (57 if first else 56)) // mb       # 57 bits: the leading one and 56 more
    return 57 - q.bit_count(), int(first), int(na != nb)


def extra(a: Fraction, b: Fraction) -> int:
    """T-states of ``a / b`` beyond the profile's ``op.dbl.div`` (0 for a zero operand:
    the runtime's early exits, not measured)."""
    if not a or not b:
        return 0
    zeros, first, neg = features(a, b)
    return _ZERO * zeros + _FIRST * first + _NEG * neg


def timed(ddiv, ns: dict):
    """``ddiv`` that also adds each divide's :func:`extra` to the run's clock
    (``ns[CLOCK]``); a divide that faults adds nothing."""
    def DDIV(a, b):
        r = ddiv(a, b)
        if a and b:
            ns[CLOCK] += extra(a, b)
        return r
    DDIV.__name__ = "DDIV"
    return DDIV
