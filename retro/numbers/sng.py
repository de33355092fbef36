"""Single-precision MBF arithmetic, bit for bit as MBASIC 5.21's FADD/FMULT/FDIV.

A single is a Python float holding an exact MBF single value: sign, 24-bit mantissa
``m`` (top bit set) and exponent byte ``e`` in 1..255, value ``m * 2**(e-152)``, i.e.
magnitudes 2**-128 .. (1-2**-24)*2**127.  Zero is 0.0 (exponent byte 0).

What MBASIC does (from the 8080 source, routines FADD, FMULT, FDIV, ROUND):

* The working mantissa is 24 bits plus an 8-bit extension byte.  ROUND adds one ulp
  when bit 7 of the extension is set, nothing else: "round half away from zero"
  looking at one guard bit only.
* FMULT keeps the top 32 bits of the 48-bit product (lower bits are shifted out and
  lost) and FDIV develops 24 quotient bits plus one more.  In both cases the guard
  bit is an exact bit of the true result, so the result is the exact product or
  quotient rounded half-up to 24 bits.
* FADD shifts the smaller operand right into the extension byte; bits falling out
  of it are lost.  Same signs: the guard bit is still exact, so the result is the
  exact sum rounded half-up.  Opposite signs: the truncated subtrahend makes the
  difference the exact one rounded *up* (in magnitude) at 2**-8 of the larger
  operand's ulp, and only that is then normalised and rounded.  Exponents more than
  24 apart: the larger operand is the result, untouched.
* FMULT/FDIV check the exponent sum/difference *before* multiplying, so a product
  whose mantissa would normalise back into range can still overflow, and a few
  quotients just above the smallest magnitude underflow to 0.  FDIV's overflow when
  the exponents differ by exactly 127 or 128 continues with +max whatever the signs
  (the routine reads the signs after unpacking has set both sign bits).

Fast path: when the Python float result (exact for *, and exact for +, / whenever the
true result fits in 24 bits) has at most 24 significant bits and lies well inside the
range (2**-126 <= |r| < 2**126, where none of the exponent quirks above can fire),
MBASIC's result is that exact value: rounding leaves an exact value alone, and for
FADD the truncated bits are zero whenever the exact difference fits in 24 bits (it is
a multiple of half the larger operand's ulp).  Next come float paths that apply the
rules above directly (``_rnd24`` rounds half away from zero; the float product is
exact, the float quotient is never close enough to a midpoint to fool it, FADD's
lost bits are cut off with ``fmod``), and last the bit-level emulation (``*_emul``),
used near the ends of the range.  The tests check every path against the emulation,
and the emulation against an exact-rational statement of the rules.
"""

from math import fmod, frexp, ldexp

from .errors import DivisionByZero, Overflow

MAX_S = ldexp(0xFFFFFF, 127 - 24)   # 1.70141E+38, what overflow continues with

_SPLIT = 536870913.0                # 2**29 + 1: Veltkamp split leaves 24 high bits
_SPLIT25 = 268435457.0              # 2**28 + 1: 25 high bits
_LO2 = 2.0 ** -252                  # (2**-126)**2
_HI2 = 2.0 ** 252                   # (2**126)**2
_TWO24 = 16777216.0


def _fits24(r: float) -> bool:
    """True when the float ``r`` has at most 24 significant bits."""
    c = r * _SPLIT
    return c - (c - r) == r


def _dec(x: float):
    """Nonzero single -> (negative, exponent byte, 24-bit mantissa)."""
    m, e = frexp(x)
    if m < 0:
        return True, e + 128, int(-m * _TWO24)
    return False, e + 128, int(m * _TWO24)


def _enc(neg: bool, e: int, m: int) -> float:
    v = ldexp(m, e - 152)
    return -v if neg else v


def _ovf(neg: bool):
    return Overflow(-MAX_S if neg else MAX_S)


def _rnd24(r: float) -> float:
    """Round a float (2**-900 < |r| < 2**900) half away from zero to 24 bits.

    The Veltkamp split gives ``hi``, a nearest 24-bit value.  It is the only one unless
    ``r`` is a tie, and a tie has exactly 25 significant bits (a second split, to 25
    bits, gives ``r`` back only then); on a tie the two neighbours are ``hi`` and
    ``2*r - hi`` (exact: both are 24-bit), and MBASIC wants the one farther from zero.
    """
    c = r * _SPLIT
    hi = c - (c - r)
    if hi == r:
        return r
    c = r * _SPLIT25
    if c - (c - r) != r:
        return hi
    return _tie(r, hi)


def _tie(r: float, hi: float) -> float:
    """``r`` is midway between ``hi`` and its other 24-bit neighbour: the one farther
    from zero."""
    h2 = r + r - hi
    return h2 if (h2 > hi) == (r > 0) else hi


def _round_pack(neg: bool, e: int, x: int) -> float:
    """ROUND: ``x`` is a normalised 32-bit mantissa+extension, ``e`` its exponent byte."""
    m = x >> 8
    if x & 0x80:
        m += 1
        if m >> 24:
            m = 0x800000
            e += 1
    if e > 255:
        raise _ovf(neg)
    return _enc(neg, e, m)


# ---------------------------------------------------------------------------
# bit-level emulation (the reference the fast paths are tested against)

def sadd_emul(a: float, b: float) -> float:
    if not a:
        return b
    if not b:
        return a
    na, ea, ma = _dec(a)
    nb, eb, mb = _dec(b)
    # FADD keeps the operand with the larger exponent in the FAC (ties: the second)
    if ea > eb:
        big, nf, ef, mf, nr, er, mr = a, na, ea, ma, nb, eb, mb
    else:
        big, nf, ef, mf, nr, er, mr = b, nb, eb, mb, na, ea, ma
    s = ef - er
    if s >= 25:
        return big
    acc = mf << 8
    sub = (mr << 8) >> s            # bits beyond the extension byte are lost
    e = ef
    neg = nf
    if nf == nr:
        x = acc + sub
        if x >> 32:
            x >>= 1
            e += 1
            if e > 255:
                raise _ovf(neg)
    else:
        x = acc - sub
        if x < 0:
            x = -x
            neg = not neg
        if not x:
            return 0.0
        k = 32 - x.bit_length()
        if k:
            x <<= k
            e -= k
            if e <= 0:
                return 0.0
    return _round_pack(neg, e, x)


def smul_emul(a: float, b: float) -> float:
    if not a or not b:
        return 0.0
    na, ea, ma = _dec(a)
    nb, eb, mb = _dec(b)
    neg = na != nb
    e = ea + eb - 128
    if e <= 0:
        return 0.0
    if e > 255:
        raise _ovf(neg)
    x = (ma * mb) >> 16
    if not x >> 31:
        x <<= 1
        e -= 1
        if not e:
            return 0.0
    return _round_pack(neg, e, x)


def sdiv_emul(a: float, b: float) -> float:
    if not b:
        raise DivisionByZero(-MAX_S if a < 0 else MAX_S)
    if not a:
        return 0.0
    na, ea, ma = _dec(a)
    nb, eb, mb = _dec(b)
    neg = na != nb
    d = ea - eb
    if d <= -127:
        return 0.0
    if d >= 129:
        raise _ovf(neg)
    if d >= 127:
        raise Overflow(MAX_S)       # FDIV's second exponent check: sign lost
    e = d + 129
    if ma >= mb:
        q = (ma << 24) // mb
    else:
        q = (ma << 25) // mb
        e -= 1
    return _round_pack(neg, e, q << 7)


# ---------------------------------------------------------------------------
# public operations

def sadd(a: float, b: float) -> float:
    """a + b as MBASIC's FADD computes it."""
    r = a + b
    c = r * _SPLIT
    hi = c - (c - r)
    rr = r * r
    if _LO2 <= rr < _HI2:
        if hi == r:
            return r
        if a and b:
            # the common inexact cases of _sadd_slow: same signs, or opposite signs with
            # the exponents at most 8 apart (_sadd_opposite's first test), round r
            x = a if a > 0 else -a
            y = b if b > 0 else -b
            if (a > 0) == (b > 0) or (x <= 256.0 * y and y <= 256.0 * x):
                c = r * _SPLIT25            # _rnd24(r), its split already made
                if c - (c - r) != r:
                    return hi
                return _tie(r, hi)
            return _sadd_opposite(a, b, r)
    return _sadd_slow(a, b, r)


def _sadd_slow(a, b, r):
    if not a:
        return b
    if not b:
        return a
    if not r:
        return 0.0
    rr = r * r
    if rr < _HI2:
        if (a > 0) == (b > 0):
            # same signs: exact sum rounded half-up; when the float sum is inexact
            # the exponents differ by > 28 and both give the larger operand
            return _rnd24(r)
        if rr >= _LO2:
            return _sadd_opposite(a, b, r)
    return sadd_emul(a, b)


def _sadd_opposite(a, b, r):
    """Opposite signs, result well inside the range: FADD in float arithmetic."""
    x = a if a > 0 else -a
    y = b if b > 0 else -b
    if x < y:
        a, b, x, y = b, a, y, x
    if y * 256.0 >= x:
        # exponents at most 8 apart: nothing leaves the extension byte, the float
        # difference is exact and ROUND rounds it half-up
        return _rnd24(r)
    g = ldexp(1.0, frexp(a)[1] - 32)  # weight of the extension byte's last bit
    if y < 128.0 * g:
        return a                    # exponents 25 or more apart
    # drop the bits SHIFTR pushes out of the extension byte, then the difference
    # (33 bits) is exact and gets normalised and rounded half-up
    return _rnd24(a + (b - fmod(b, g)))


def ssub(a: float, b: float) -> float:
    """a - b (FSUB negates the FAC and falls into FADD)."""
    return sadd(a, -b) if b else a


def smul(a: float, b: float) -> float:
    """a * b as MBASIC's FMULT computes it."""
    r = a * b
    if _LO2 <= r * r < _HI2:
        # the float product is exact (48 bits): _rnd24(r), written out
        c = r * _SPLIT
        hi = c - (c - r)
        if hi == r:
            return r
        c = r * _SPLIT25
        if c - (c - r) != r:
            return hi
        return _tie(r, hi)
    return smul_emul(a, b)


def sdiv(a: float, b: float) -> float:
    """a / b as MBASIC's FDIV computes it; b == 0 raises DivisionByZero(+-max)."""
    if b:
        r = a / b
        if _LO2 <= r * r < _HI2:
            c = r * _SPLIT
            if c - (c - r) == r:
                return r
            # the true quotient is never within 2**-48 (relative) of a 25-bit
            # midpoint unless it is one, so rounding the 53-bit quotient is exact
            return _rnd24(r)
    return sdiv_emul(a, b)


def sneg(x: float) -> float:
    return -x if x else 0.0


def s_from_float(f: float) -> float:
    """Round any finite float to a single the way MBASIC rounds a longer mantissa
    (CONSD: look at the next bit, round half away from zero).  Too small -> 0.0,
    too big -> Overflow(+-max)."""
    if f != f:
        raise ValueError("nan is not a number MBASIC can hold")
    if not f:
        return 0.0
    a = abs(f)
    if a >= 2.0 ** 127:
        raise _ovf(f < 0)
    if a < 2.0 ** -129:
        return 0.0
    r = _rnd24(f)
    a = abs(r)
    if a < 2.0 ** -128:
        return 0.0
    if a >= 2.0 ** 127:
        raise _ovf(r < 0)
    return r
