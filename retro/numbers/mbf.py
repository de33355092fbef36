"""MBF numbers as MBASIC 5.21 computes them: arithmetic, conversions, integer ops, bytes.

Types (see the package docstring): integer = int, single = float holding an exact MBF
single, double = ``fractions.Fraction`` holding an exact MBF double (56-bit mantissa).

Single-precision arithmetic lives in ``sng``, double-precision in ``dbl``; this module is
the public face and adds the integer operators, CINT/INT/FIX, SGN and memory bytes.
"""

from fractions import Fraction
from math import floor, frexp, ldexp, trunc

from .dbl import (  # noqa: F401
    _HALF_D,
    D_ZERO,
    MAX_D,
    d2s,
    dadd,
    dbl_from_bytes,
    dbl_to_bytes,
    ddiv,
    dmul,
    dneg,
    dsub,
    i2d,
    s2d,
)
from .errors import DivisionByZero, Overflow
from .fac import SZero, szero
from .sng import MAX_S, s_from_float, sadd, sdiv, smul, sneg, ssub  # noqa: F401

__all__ = [
    "MAX_S", "MAX_D", "sadd", "ssub", "smul", "sdiv", "sneg", "dadd", "dsub", "dmul",
    "ddiv", "dneg", "i2s", "i2d", "s2d", "d2s", "s_from_float", "cint_s", "cint_d",
    "int_s", "int_d", "fix_s", "fix_d", "sgn", "iadd", "isub", "imul", "idiv", "imod",
    "iadd_wrap", "isub_wrap", "imul_wrap", "sng_to_bytes", "sng_from_bytes",
    "dbl_to_bytes", "dbl_from_bytes", "D_ZERO",
]


# ---------------------------------------------------------------------------
# conversions

def i2s(i: int) -> float:
    """Integer -> single (CONSI: always exact)."""
    return float(i)


def _cint_tail(y: float) -> int:
    # FRCINT after adding .5: truncate |y|; a negative y gives the one's complement,
    # so halves go away from zero (and y == 0, from -.5, gives -1)
    a = -y if y < 0 else y
    if a >= 32768.0:
        raise Overflow(None)
    n = int(a)
    return n if y > 0 else ~n


def cint_s(x: float) -> int:
    """CINT / assignment to an integer variable: single + .5 (rounded FADD), then truncate."""
    if -32768.0 <= x < 32768.0:
        n = int(x)
        if n == x:                  # a whole x (a loop's I): x + .5 is exact, and the
            return n                # truncation gives x back (halves go away from zero)
    return _cint_tail(sadd(x, 0.5))


def cint_d(d: Fraction) -> int:
    """CINT of a double: add .5 in double, round to single (CONSD), then as cint_s."""
    y = dadd(d, _HALF_D)
    if abs(y) >= 32768:
        raise Overflow(None)
    return _cint_tail(d2s(y))


def int_s(x: float) -> float:
    """INT: largest integer <= x, as a single.  (MBASIC's INT hands back an *integer*
    when the result fits in -32768..32767; the value is the same.)"""
    if -8388608.0 < x < 8388608.0:
        return float(floor(x))
    return x                        # no fraction bits left


def int_d(d: Fraction) -> Fraction:
    return Fraction(floor(d))


def fix_s(x: float) -> float:
    """FIX: truncate toward zero."""
    if -8388608.0 < x < 8388608.0:
        return float(trunc(x))
    return x


def fix_d(d: Fraction) -> Fraction:
    return Fraction(trunc(d))


def sgn(x) -> int:
    """SGN for any numeric type: -1, 0 or 1 (an integer)."""
    return (x > 0) - (x < 0)


# ---------------------------------------------------------------------------
# integer operators (interpreter semantics: overflow promotes to single)

def iadd(a: int, b: int):
    r = a + b
    if -32768 <= r <= 32767:
        return r
    return float(r)                 # both floated and added: exact in 24 bits


def isub(a: int, b: int):
    r = a - b
    if -32768 <= r <= 32767:
        return r
    return float(r)


def imul(a: int, b: int):
    r = a * b
    if -32768 <= r <= 32767:
        return r
    return smul(float(a), float(b))  # IMULT redoes it with FMULT (rounds to 24 bits)


def idiv(a: int, b: int):
    """Integer division ``\\``: truncates toward zero; -32768\\-1 gives the single 32768."""
    if not b:
        raise DivisionByZero(None)
    q = abs(a) // abs(b)
    if (a < 0) != (b < 0):
        q = -q
    if q > 32767:
        return float(q)
    return q


def imod(a: int, b: int) -> int:
    """MOD: remainder with the sign of the dividend."""
    if not b:
        raise DivisionByZero(None)
    r = abs(a) % abs(b)
    return -r if a < 0 else r


def _wrap(r: int) -> int:
    return ((r + 32768) & 0xFFFF) - 32768


def iadd_wrap(a: int, b: int) -> int:
    """BASCOM compiled code: 16-bit add that wraps silently."""
    return _wrap(a + b)


def isub_wrap(a: int, b: int) -> int:
    return _wrap(a - b)


def imul_wrap(a: int, b: int) -> int:
    return _wrap(a * b)


# ---------------------------------------------------------------------------
# memory layout: mantissa low byte first, sign in bit 7 of the high mantissa byte
# (where the hidden 1 would be), exponent byte last, bias 128

def sng_to_bytes(x: float) -> bytes:
    if not x:
        # a zero of MBASIC's keeps its other bytes (retro.numbers.fac)
        low = x.low if type(x) is SZero else 0
        return bytes((low & 0xFF, (low >> 8) & 0xFF, low >> 16, 0))
    m, e = frexp(x)
    neg = m < 0
    mant = int(abs(m) * 16777216.0)
    hi = (mant >> 16) & 0x7F
    if neg:
        hi |= 0x80
    return bytes((mant & 0xFF, (mant >> 8) & 0xFF, hi, e + 128))


def sng_from_bytes(b) -> float:
    e = b[3]
    if not e:
        return szero(b[0] | (b[1] << 8) | (b[2] << 16))
    mant = b[0] | (b[1] << 8) | ((b[2] | 0x80) << 16)
    v = ldexp(mant, e - 152)
    return -v if b[2] & 0x80 else v
