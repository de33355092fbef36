"""MBASIC's zeros keep the FAC's other bytes: single-precision results that are 0.

MBASIC marks a single as zero by its exponent byte alone.  The routine ZERO stores 0
there and leaves the three mantissa bytes of the FAC as they were, and MKS$, a variable
or a field gets all four bytes.  What the FAC held depends on the routine (FADD, FMULT,
FDIV in the 5.21 math package; measured through MKS$, tests/corpus/lm_zero_bytes and the
math_*_bytes, tiny_quotients, nu_math_cos_sng_bits cases):

* FADD (``a + b``: ``a`` in the registers, ``b`` in the FAC).  A zero ``a``: the result
  is ``b`` as it is; a zero ``b``: ``a``.  Two numbers that cancel, or a sum that
  underflows: the FAC holds the operand with the larger exponent (``b`` on a tie),
  unpacked: its mantissa with the hidden bit set in the top byte.
* FSUB negates the FAC first, and NEG flips the sign bit of the top mantissa byte even
  of a zero: ``-X`` of a clean zero is 0,0,128,0.
* FMULT.  A zero ``b`` (the FAC): ``b`` as it is; a zero ``a``: the FAC still holds ``b``
  packed.  A product that underflows: ``b`` packed when the exponent sum already does,
  else (found when normalising) ``b`` unpacked.
* FDIV.  A zero ``a``: ``b`` packed; an underflow: as FMULT, with the exponent
  difference (which MBASIC forms one low, then raises by two).

A single zero with such bytes is a ``SZero``: a float equal to 0.0 (every comparison,
PRINT and conversion sees 0) that also carries ``low``, the three bytes.  Only MBASIC's
arithmetic makes them; BASCOM's compiled code leaves clean zeros (measured: the same
programs' .bascom.out).

A double made from such a single keeps them too: CONDS (FRCDBL) clears the four low
bytes of the double FAC and leaves the single's three where they were, exponent 0
included, so MKD$ shows them as bytes 4-6 (measured: MBASIC's LOG(1#), computed in
single precision, is 0,0,0,0,0,0,128,0 in tests/corpus/math_dbl_bytes, as MKS$(LOG(1))
is 0,0,128,0).  That double is a ``DZero``; double arithmetic's own zeros stay clean.
"""

from fractions import Fraction
from math import frexp

from .sng import sadd as _sadd
from .sng import sdiv as _sdiv
from .sng import smul as _smul
from .sng import ssub as _ssub


class SZero(float):
    """A single 0 whose other three bytes are ``low`` (byte 0 | byte 1 << 8 | byte 2 << 16)."""

    __slots__ = ("low",)


class DZero(Fraction):
    """A double 0 whose other seven bytes are ``low`` (byte 0 | byte 1 << 8 | ...)."""

    __slots__ = ("low",)


def dzero_of(x: float):
    """CONDS of a single zero: its three bytes become the double's bytes 4-6."""
    low = x.low if type(x) is SZero else 0
    if not low:
        return Fraction(0)
    z = DZero(0)
    z.low = low << 32
    return z


def szero(low: int) -> float:
    """The zero with these bytes (a plain 0.0 when they are all zero)."""
    if not low:
        return 0.0
    z = SZero(0.0)
    z.low = low & 0xFFFFFF
    return z


def low_bytes(x: float) -> int:
    """The three mantissa bytes of a single as MBASIC stores it (sign in bit 23)."""
    if not x:
        return x.low if type(x) is SZero else 0
    m, _e = frexp(x)
    mant = int(abs(m) * 16777216.0)
    return (mant & 0x7FFFFF) | (0x800000 if m < 0 else 0)


def _unpacked(x: float) -> int:
    m, _e = frexp(x)
    return int(abs(m) * 16777216.0) | 0x800000


def _ebyte(x: float) -> int:
    return frexp(x)[1] + 128


def int_zero(x: float, r: float) -> float:
    """INT or FIX's result ``r`` of the single ``x``: a zero (0 < |x| < 1) keeps QINT's
    UNPACK, which set the hidden bit of the FAC's top mantissa byte; the two below it are
    0 (measured: INT(.5) 0,0,80H; INT(.3) and FIX(-.3) 0,0,99H; FIX(.001) 0,0,83H in
    tests/corpus/lm_zero_bytes_more and m6_zprobe)."""
    if r or not x:
        return r
    return szero(_unpacked(x) & 0xFF0000)


def neg(x: float) -> float:
    """NEG: the sign bit flips, also a zero's."""
    if x:
        return -x
    return szero(low_bytes(x) ^ 0x800000)


def _cancelled(a: float, b: float) -> float:
    # two nonzero operands whose sum is 0: the larger exponent's operand, unpacked
    return szero(_unpacked(a if _ebyte(a) > _ebyte(b) else b))


def sadd(a: float, b: float) -> float:
    r = _sadd(a, b)
    if r:
        return r
    if not a:
        return b
    return _cancelled(a, b)


def ssub(a: float, b: float) -> float:
    r = _ssub(a, b)
    if r:
        return r
    if not a:
        return neg(b)
    return _cancelled(a, b)


def smul(a: float, b: float) -> float:
    r = _smul(a, b)
    if r:
        return r
    if not b:
        return b
    if not a:
        return szero(low_bytes(b))
    early = _ebyte(a) + _ebyte(b) - 128 <= 0        # the exponent sum underflows already
    return szero(low_bytes(b) if early else _unpacked(b))


def sdiv(a: float, b: float) -> float:
    r = _sdiv(a, b)                                 # a zero b: Division by zero
    if r:
        return r
    if not a:
        return szero(low_bytes(b))
    early = _ebyte(a) - _ebyte(b) + 127 <= 0
    return szero(low_bytes(b) if early else _unpacked(b))
