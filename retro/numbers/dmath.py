"""Math functions of a double argument in double precision: the exact value rounded.

BASCOM 5.30's runtime works SQR, LOG, EXP, SIN, COS, TAN and ATN of a double argument
in double precision (MBASIC 5.21 always in single): ``SQR(2#)`` prints
1.414213562373095 there.  The routines as the runtime computes them, bit for bit, are in
``dmathb`` (retro's BASCOM dialect uses those); these give the exact value rounded to
the nearest MBF double (56-bit mantissa), a reference for tests.
"""

from __future__ import annotations

from decimal import Decimal, localcontext
from fractions import Fraction

from .errors import IllegalFunctionCall, Overflow

_DIGITS = 40                     # working precision: well past the 17 digits of a double
MAX_D = Fraction((1 << 56) - 1, 1 << 56) * 2 ** 127


def _round(q: Fraction) -> Fraction:
    """``q`` rounded to the nearest MBF double (half away from zero)."""
    if not q:
        return Fraction(0)
    neg = q < 0
    a = -q if neg else q
    e = a.numerator.bit_length() - a.denominator.bit_length()
    if Fraction(2) ** e > a:
        e -= 1
    # a = m * 2^(e-55) with 2^55 <= m < 2^56
    scaled = a / Fraction(2) ** (e - 55)
    m = int(scaled)
    if scaled - m >= Fraction(1, 2):
        m += 1
    r = Fraction(m) * Fraction(2) ** (e - 55)
    if r > MAX_D:
        raise Overflow(-MAX_D if neg else MAX_D)
    if r < Fraction(1, 2) ** 129:
        return Fraction(0)
    return -r if neg else r


def _dec(x: Fraction) -> Decimal:
    return Decimal(x.numerator) / Decimal(x.denominator)


def _frac(d: Decimal) -> Fraction:
    return Fraction(d)


def _pi() -> Decimal:
    # Machin: pi = 16 atan(1/5) - 4 atan(1/239)
    return 16 * _atan_small(Decimal(1) / 5) - 4 * _atan_small(Decimal(1) / 239)


def _atan_small(x: Decimal) -> Decimal:
    total, term, n, x2 = Decimal(0), x, 1, x * x
    while term:
        total += term / n if (n // 2) % 2 == 0 else -term / n
        term *= x2
        n += 2
        if abs(term) < Decimal(10) ** (-_DIGITS - 5):
            break
    return total


def dsqr(x: Fraction) -> Fraction:
    if x < 0:
        raise IllegalFunctionCall()
    with localcontext() as ctx:
        ctx.prec = _DIGITS
        return _round(_frac(_dec(x).sqrt()))


def dlog(x: Fraction) -> Fraction:
    if x <= 0:
        raise IllegalFunctionCall()
    with localcontext() as ctx:
        ctx.prec = _DIGITS
        return _round(_frac(_dec(x).ln()))


def dexp(x: Fraction) -> Fraction:
    with localcontext() as ctx:
        ctx.prec = _DIGITS
        if x > 89:
            raise Overflow(MAX_D)
        if x < -90:
            return Fraction(0)
        return _round(_frac(_dec(x).exp()))


def _sin_cos(x: Fraction) -> tuple[Decimal, Decimal]:
    with localcontext() as ctx:
        ctx.prec = _DIGITS + 10
        d = _dec(x)
        two_pi = 2 * _pi()
        d = d - two_pi * (d / two_pi).to_integral_value(rounding="ROUND_FLOOR")
        s, c, term, n = Decimal(0), Decimal(0), Decimal(1), 0
        while True:                      # Taylor: term = d^n / n!
            if n % 4 == 0:
                c += term
            elif n % 4 == 1:
                s += term
            elif n % 4 == 2:
                c -= term
            else:
                s -= term
            n += 1
            term = term * d / n
            if abs(term) < Decimal(10) ** (-_DIGITS - 5):
                break
        return s, c


def dsin(x: Fraction) -> Fraction:
    s, _c = _sin_cos(x)
    return _round(_frac(s))


def dcos(x: Fraction) -> Fraction:
    _s, c = _sin_cos(x)
    return _round(_frac(c))


def dtan(x: Fraction) -> Fraction:
    s, c = _sin_cos(x)
    if not c:
        raise Overflow(MAX_D)
    with localcontext() as ctx:
        ctx.prec = _DIGITS
        return _round(_frac(s / c))


def datn(x: Fraction) -> Fraction:
    with localcontext() as ctx:
        ctx.prec = _DIGITS + 10
        d = _dec(x)
        neg = d < 0
        d = abs(d)
        invert = d > 1
        if invert:
            d = 1 / d
        # halve the argument twice: atan(d) = 2 atan(d / (1 + sqrt(1 + d^2)))
        k = 0
        while d > Decimal("0.1"):
            d = d / (1 + (1 + d * d).sqrt())
            k += 1
        r = _atan_small(d) * (2 ** k)
        if invert:
            r = _pi() / 2 - r
        return _round(_frac(-r if neg else r))


def dpow(x: Fraction, y: Fraction) -> Fraction:
    """x ^ y in double precision (BASCOM, a double operand)."""
    if y == int(y) and abs(y) <= 64:
        if not x and y < 0:
            raise Overflow(MAX_D)
        return _round(Fraction(x) ** int(y))
    if x < 0:
        raise IllegalFunctionCall()
    if not x:
        if y < 0:
            raise Overflow(MAX_D)
        return Fraction(0)
    with localcontext() as ctx:
        ctx.prec = _DIGITS
        t = _dec(Fraction(y)) * _dec(Fraction(x)).ln()
        if t > 89:
            raise Overflow(MAX_D)
        return _round(_frac(t.exp()))


FUNCTIONS = {"SQR": dsqr, "LOG": dlog, "EXP": dexp, "SIN": dsin, "COS": dcos,
             "TAN": dtan, "ATN": datn}
