"""BASCOM 5.30a's math functions of a double argument, as its runtime computes them.

Each routine is a sequence of the runtime's own double operations (``dblb.Doubles``,
sharing its extension byte, which the divides round on), in the order and with the
constants seen when the real runtime ran (``docs/BASCOM_MATH.md`` says how); results
are checked against ``tests/data/bascom_double_math.csv`` and ``..._pow.csv``.
"""

from __future__ import annotations

from fractions import Fraction
from math import floor

from .dbl import MAX_D, _ddec, _denc, dbl_from_bytes
from .dblb import Doubles
from .errors import DivisionByZero, IllegalFunctionCall


def _k(hexbytes: str) -> Fraction:
    """A constant of the runtime, as MBF double bytes in memory order."""
    return dbl_from_bytes(bytes.fromhex(hexbytes))


_ONE = _k("0000000000000081")
_HALF = Fraction(1, 2)
_QUARTER = Fraction(1, 4)
_MINUS_TWO = _k("0000000000008082")
_SQRT2 = _k("60DEF933F3043581")           # 1.4142135623730949
_LN2 = _k("7BCFD1F717723180")             # 0.69314718055994529
_LN2_HALF = _k("7ACFD1F71772317F")        # 0.34657359027997264
# 2·atanh series, tweaked: 0.16948212488 .. 2.0000000000000027, highest power first
_LOG_P = tuple(_k(h) for h in (
    "F8F976DEB88C2D7E", "4D9ECEBFD975397E", "35BB41606B92637E", "3266C60E1E49127F",
    "FBEB28D7CCCC4C7F", "A309A7AAAAAA2A80", "2F00000000000082"))


def dlog(d: Doubles, x: Fraction) -> Fraction:
    """LOG: x = f·2^n, f in [0.5, 1); t = (f√2 − 1)/(f√2 + 1), computed as
    1 + (−2)/(f√2 + 1); ln(f√2) = t·P(t²); LOG = n·ln2 + (ln(f√2) − ln2/2)."""
    if x <= 0:
        raise IllegalFunctionCall()
    _, e, m = _ddec(x)
    f = _denc(False, 128, m)
    a = d.dadd(d.dmul(f, _SQRT2), _ONE)
    t = d.dadd(d.ddiv(_MINUS_TWO, a), _ONE)
    u = d.dmul(t, t)
    p = _LOG_P[0]
    for c in _LOG_P[1:]:
        p = d.dadd(d.dmul(p, u), c)
    r = d.dadd(d.dmul(p, t), -_LN2_HALF)
    return d.dadd(d.dmul(Fraction(e - 128), _LN2), r)



_LOG2E = _k("F1175C293BAA3881")           # 1.4426950408889634
_EXP_P = tuple(_k(h) for h in ("AABD70AB422E3D7B", "DB609F98D49D2185", "D24D737F043D3D8B"))
_EXP_Q = tuple(_k(h) for h in ("4395E87A282F6988", "31653A7CB181088D"))


def dexp(d: Doubles, x: Fraction) -> Fraction:
    """EXP: z = x·log2(e) = n + w (n = INT(z)); h = w/2, g = h²;
    P = h·((p0·g + p1)·g + p2), Q = (1·g + q1)·g + q2; 2^h = 1 + 2P/(Q − P);
    EXP = (2^h)² · 2^n."""
    z = d.dmul(x, _LOG2E)
    n = floor(z)
    if n > 126:
        # the power of two past the exponent's range: Illegal function call, not
        # Overflow (measured: EXP(88.5#) to EXP(250#) are ERR 5, EXP(88#) ERR 6 as its
        # last multiply overflows; tests/corpus/b6_dexp_range)
        raise IllegalFunctionCall()
    if n < -130:
        return Fraction(0)
    w = d.dadd(-Fraction(n), z)
    h = d.dmul(w, _HALF)
    g = d.dmul(h, h)
    p = _EXP_P[0]
    for c in _EXP_P[1:]:
        p = d.dadd(d.dmul(p, g), c)
    p = d.dmul(p, h)
    q = d.dadd(d.dmul(_ONE, g), _EXP_Q[0])
    q = d.dadd(d.dmul(q, g), _EXP_Q[1])
    r = d.ddiv(2 * p, d.dsub(q, p))        # 2P: an exponent step, the byte stays
    s = d.dadd(_ONE, r)
    return d.dmul(d.dmul(s, s), Fraction(2) ** n)


_INV_2PI = _k("15444E6E83F9227E")         # 0.15915494309189535
_HALF_PI = _k("C26821A2DA0F4981")         # 1.5707963267948966
_SIN_P = tuple(_k(h) for h in (
    "F2CCBF4AC38D4E7D", "6BA62C86BBBCB780", "E2D9AC4EAF797482", "0EB88EEEA683F184",
    "5A868C421A3C2886", "14AA137366699987", "6F53AD3BE3352387", "91F22D31E75DA586",
    "C26821A2DA0F4983"))                  # 0.10085632869593161 .. 2π, highest first


def dsin(d: Doubles, x: Fraction) -> Fraction:
    """SIN: t = x/(2π) − INT; u = t − 1/4; v = u − 1/2 if u >= 0 else u;
    w = 1/4 − |v|, negated when u >= 0; SIN = w·P(w²)."""
    t = d.dmul(x, _INV_2PI)
    n = floor(t)
    if n:
        t = d.dadd(t, -Fraction(n))
    u = d.dadd(t, -_QUARTER)
    if u >= 0:
        w = -d.dadd(-abs(d.dadd(u, -_HALF)), _QUARTER)
    else:
        w = d.dadd(-abs(u), _QUARTER)
    w2 = d.dmul(w, w)
    p = _SIN_P[0]
    for c in _SIN_P[1:]:
        p = d.dadd(d.dmul(p, w2), c)
    return d.dmul(p, w)


def dcos(d: Doubles, x: Fraction) -> Fraction:
    """COS(x) = SIN(x + π/2)."""
    return dsin(d, d.dadd(x, _HALF_PI))



def dtan(d: Doubles, x: Fraction) -> Fraction:
    """TAN: COS(x) first, then SIN(x), then SIN/COS (rounding on the byte SIN left)."""
    c = dcos(d, x)
    return d.ddiv(dsin(d, x), c)


_SQRT3 = _k("5465C242D7B35D81")           # 1.7320508075688772
_PI_6 = _k("2E9B6BC1910A0680")            # 0.52359877559829893
_TAN_15 = Fraction(2679491924311227, 10 ** 16)   # 2 − √3; the runtime's own value not seen
_ATN_P = tuple(_k(h) for h in (
    "18E6C0E4C7D1357C", "0B0108089BC6847D", "26C56C2E02461D7D", "986B0A9DB92BBA7D",
    "012B9527278E637D", "6A9CDD722449927E", "A8EB94CCCCCC4C7E", "8397AAAAAAAAAA7F",
    "FFFFFFFFFFFF7F80"))                  # 0.04439 .. −1/3, then 1 − 2^-56; highest first


def datn(d: Doubles, x: Fraction) -> Fraction:
    """ATN: sign set aside; x > 1 → 1/x (answer π/2 − r); x above tan 15° →
    s = (√3·x − 1)/(x + √3) (answer r + π/6); r = s·A(s²)."""
    neg = x < 0
    if neg:
        x = -x
    invert = x >= 1
    if invert:
        x = d.ddiv(_ONE, x)
    shift = x > _TAN_15
    if shift:
        a = d.dadd(x, _SQRT3)
        x = d.ddiv(d.dadd(d.dmul(x, _SQRT3), -_ONE), a)
    s2 = d.dmul(x, x)
    p = _ATN_P[0]
    for c in _ATN_P[1:]:
        p = d.dadd(d.dmul(p, s2), c)
    r = d.dmul(p, x)
    if shift:
        r = d.dadd(r, _PI_6)
    if invert:
        r = -d.dadd(-_HALF_PI, r)
    return -r if neg else r


def dpow(d: Doubles, x: Fraction, y: Fraction) -> Fraction:
    """x ^ y with a double operand: EXP(LOG(x)·y), whole exponents too; y = 0 gives 1,
    0^y is 0 (y > 0) or Division By Zero; a negative x needs a whole y (odd y negates),
    as the runtime's single-precision ``^`` (the double's special cases not measured)."""
    if not y:
        return _ONE
    if not x:
        if y < 0:
            raise DivisionByZero(MAX_D)
        return Fraction(0)
    negate = False
    if x < 0:
        if y.denominator != 1:
            raise IllegalFunctionCall()
        negate = bool(y.numerator & 1)
        x = -x
    r = dexp(d, d.dmul(dlog(d, x), y))
    return -r if negate else r


def _top4(d: Fraction) -> tuple:
    """A double's exponent and top 32 mantissa bits (its four high bytes)."""
    if not d:
        return (0, 0)
    _, e, m = _ddec(d)
    return (e, m >> 24)


def dsqr(d: Doubles, x: Fraction) -> Fraction:
    """SQR: x = f·2^(2k), f in [0.5, 2); Newton y ← (f/y + y)·(1/2) from y = f until the
    new y's exponent and top four mantissa bytes are the old one's; SQR = y·2^k.
    (Every measured result is the exactly rounded root; the steps matter for the
    extension byte: the last is the halving, which leaves 0.)"""
    if x < 0:
        raise IllegalFunctionCall()
    if not x:
        return x
    _, e, m = _ddec(x)
    ef = 129 if e & 1 else 128
    f = _denc(False, ef, m)
    y = f
    for _ in range(12):                 # 6 steps reach 56 bits from f; a guard only
        new = d.dmul(d.dadd(d.ddiv(f, y), y), _HALF)
        done = _top4(new) == _top4(y)
        y = new
        if done:
            break
    _, ey, my = _ddec(y)
    return _denc(False, ey + (e - ef) // 2, my)


FUNCTIONS = {"SQR": dsqr, "LOG": dlog, "EXP": dexp, "SIN": dsin, "COS": dcos, "TAN": dtan,
             "ATN": datn}
"""The derived routines, by BASIC name; each takes the run's Doubles first."""
