"""SQR SIN COS TAN ATN LOG and ``^`` as the BASCOM 5.30a runtime computes them in single
precision.

BASCOM's library (BASLIB) has its own math routines; only EXP is MBASIC's.  What each
routine does was learnt from the real runtime's behaviour: the order of its calls to the
single-precision add, multiply and divide and the values in the registers at each call
(traced in our 8080 emulator), then checked bit for bit against the results of the real
binaries over many arguments (``tests/data/bascom_math.csv``; ``docs/BASCOM_MATH.md`` says how).
The constants below are the values seen in the registers, as exact singles.

Every step is a rounded single operation of the core (``mbf.sadd`` etc.), in the runtime's
order; faults are handled as in :mod:`mathfn` (soft overflow goes on with the largest
number, the first fault is raised at the end with the final value).

* LOG: x = f * 2^n, f in [.5, 1); log2(x) = P(f) + n with P a degree-8 polynomial in f
  itself (Horner, large alternating coefficients: its rounding noise is why BASCOM's
  LOG is several units off MBASIC's); LOG = ln 2 * log2(x).
* ``^``: x^y = 2^(y * log2(x)), the same log2 and the same 2^z as EXP (so even
  whole exponents go through it: 400^2 is 160000.64).
* SQR: Newton's iteration y = (y + f/y) / 2 from y = 1 on the mantissa f in [.5, 2)
  (the exponent made even), until y no longer changes; then the exponent halved.
* SIN: t = x/(2 pi) - INT(x/(2 pi)); u = t - 1/4; v = u - 1/2 if u >= 0 else u;
  w = 1/4 - |v|, negated when u >= 0; SIN = w * S(w^2) with MBASIC's SINCON.  Unlike
  MBASIC every argument goes through the folding (SIN(1E-8) is 2 pi * 2^-129).
  COS(x) = SIN(x + pi/2); TAN = SIN/COS.
* ATN: |x| > 1 is inverted; above tan(pi/12) (as the runtime has it) the argument is
  moved by pi/6: (sqrt3 x - 1) / (x + sqrt3); ATN = s * A(s^2) (+ pi/6) (pi/2 - that).
"""

from __future__ import annotations

import math

from . import errors, mathfn, mbf
from .mathfn import _evaluate, _exp2, _poly, _polyx  # noqa: F401  (shared machinery)
from .sng import s_from_float

_h = float.fromhex

# log2(f) for f in [.5, 1), highest power first (seen in the registers during LOG)
_LOG2P = tuple(map(_h, (
    "-0x1.29ddb0p+1", "0x1.fb5552p+3", "-0x1.7f32fap+5", "0x1.51caf6p+6",
    "-0x1.80e314p+6", "0x1.292adcp+6", "-0x1.403d64p+5", "0x1.04f55ap+4",
    "-0x1.1b3a12p+2")))
_LN2 = mathfn._LN2
_QUARTER = 0.25
_HALF = 0.5
_PI2 = mathfn._PI2                       # pi/2
_PI6 = _h("0x1.0c1524p-1")               # pi/6
_SQRT3 = _h("0x1.bb67aep+0")
_ATN_SHIFT = _h("0x1.127146p-2")         # ATN moves arguments above this by pi/6
_ATNP = tuple(map(_h, ("-0x1.066ac4p-3", "0x1.9848a0p-3", "-0x1.5552f2p-2", "0x1p+0")))
_TINY_SIN = math.ldexp(mathfn._SINCON[-1], -129)   # what SIN gives when w is 0
_SQRT_STEPS = 64                         # a bound only: the iteration stops far earlier


def _log2(run, x: float) -> float:
    if x <= 0:
        raise errors.IllegalFunctionCall()
    f, n = math.frexp(x)
    return run.add(_poly(run, f, _LOG2P), float(n))


def _log(run, x: float) -> float:
    return run.mul(_LN2, _log2(run, x))


def slog(x: float) -> float:
    """LOG(x); x <= 0 raises IllegalFunctionCall."""
    return _evaluate(_log, x)


def _pow(run, x: float, y: float) -> float:
    if y == 0:
        return 1.0
    if x == 0:
        if y < 0:
            raise errors.DivisionByZero(value=mathfn._MAX)
        return 0.0
    negate = False
    if x < 0:
        if math.floor(y) != y:
            raise errors.IllegalFunctionCall()
        negate = bool(int(y) & 1)
        x = -x
    r = _exp2(run, run.mul(y, _log2(run, x)))
    return -r if negate and r else r


def spow(x: float, y: float) -> float:
    """x ^ y on singles: 2^(y * log2 |x|); a negative x needs a whole y."""
    return _evaluate(_pow, x, y)


def power(x, y) -> float:
    """``^`` for any operand types, both forced to single first (as in MBASIC)."""
    return spow(mathfn.frcsng(x), mathfn.frcsng(y))


def _sqr(run, x: float) -> float:
    if x < 0:
        raise errors.IllegalFunctionCall()
    if x == 0:
        return 0.0
    f, e = math.frexp(x)
    if e & 1:
        f, e = f * 2, e - 1
    y = 1.0
    for _ in range(_SQRT_STEPS):
        nxt = run.mul(_HALF, run.add(y, run.div(f, y)))
        if nxt == y:
            break
        y = nxt
    return math.ldexp(y, e // 2)


def ssqr(x: float) -> float:
    """SQR(x) by Newton's iteration; x < 0 raises IllegalFunctionCall."""
    return _evaluate(_sqr, x)


def _sin(run, x: float) -> float:
    if x == 0:
        return 0.0
    t = run.mul(mathfn._INV_2PI, x)
    t = run.sub(t, float(math.floor(t)))
    u = run.sub(t, _QUARTER)
    upper = u >= 0
    v = run.sub(u, _HALF) if upper else u
    w = run.sub(_QUARTER, abs(v))
    if w == 0:
        # |x| below about 3e-7: the folding cancels to zero, and the runtime's last
        # multiply (w times S(0) = 2 pi) takes that zero for 2^-129 (measured)
        return _TINY_SIN
    if upper:
        w = -w
    return _polyx(run, w, mathfn._SINCON)


def ssin(x: float) -> float:
    """SIN(x), x in radians."""
    return _evaluate(_sin, x)


def _cos(run, x: float) -> float:
    return _sin(run, run.add(_PI2, x))


def scos(x: float) -> float:
    """COS(x) = SIN(x + pi/2)."""
    return _evaluate(_cos, x)


def sdiv_bascom(a: float, b: float) -> float:
    """a / b as the BASCOM runtime divides: MBASIC's FDIV, except that a quotient
    FDIV flushes to 0 on its exponent check is kept when it is a single of exponent
    byte 2 or more (measured through MKS$: 1E-38/1 keeps 1E-38, 1E-38/2 is 0;
    TAN(1E-8) is SIN's 2^-126 value over COS, 9.23231E-39)."""
    q = mbf.sdiv(a, b)
    if q or not a:
        return q
    r = s_from_float(a / b)
    return r if abs(r) >= 2.0 ** -127 else 0.0


def _tan(run, x: float) -> float:
    s, c = _sin(run, x), _cos(run, x)
    q = run.div(s, c)
    return q if q or not s else sdiv_bascom(s, c)


def stan(x: float) -> float:
    """TAN(x) = SIN(x) / COS(x)."""
    return _evaluate(_tan, x)


def _atn(run, x: float) -> float:
    negative = x < 0
    x = abs(x)
    inverted = x > 1.0
    if inverted:
        x = run.div(1.0, x)
    shifted = x > _ATN_SHIFT
    if shifted:
        a = run.add(_SQRT3, x)
        b = run.add(-1.0, run.mul(x, _SQRT3))
        x = run.div(b, a)
    r = _polyx(run, x, _ATNP)
    if shifted:
        r = run.add(_PI6, r)
    if inverted:
        # r - pi/2 (an FADD of -pi/2), then the sign: not always -(pi/2 - r) bit for bit
        r = run.add(-_PI2, r)
        negative = not negative
    return -r if negative and r else r


def satn(x: float) -> float:
    """ATN(x) in radians."""
    return _evaluate(_atn, x)


sexp = mathfn.sexp                       # BASCOM's EXP is MBASIC's, bit for bit
