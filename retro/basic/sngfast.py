"""BASCOM's single add and multiply with their cost, value and T-states in one pass.

sngcost.py charges an operation by recomputing the runtime's path from the operands
after the core's arithmetic (``mbf.sadd``) has given the value: FADD's cost walks the
aligned mantissas, the shift and NORMAL that make the sum anyway.  Here the same walk
also rounds the sum (FADD's ROUND), so one pass over the 24-bit mantissas gives both,
and POLY runs on (sign, exponent, mantissa) triples from one coefficient to the next
without a float between.  Only the common case is done here: both operands non-zero singles
and every exponent far inside the range (no fault, no flush to zero); anything else
returns ``None`` and the caller takes sngcost's two steps.  tests/test_sngfast.py
checks both against sngcost's forms on random singles.

The fitted constants are sngcost's; :func:`bind` takes them (sngcost._refresh calls it).
"""

from __future__ import annotations

from math import frexp, ldexp

_C: dict = {}


def bind(ns: dict) -> None:
    """Take the cost constants from sngcost's namespace ``ns`` (after each refit)."""
    global _A_PATH2, _A_SUB, _A_NORM, _A_SHIFTED, _A_ZBYTE, _ALIGN7, _LIKE, _UNLIKE
    global _M_BYTE, _M_BYTE2, _M_BYTE3, _M_BIT, _M_NORM, _M_ROUND, _M_NEG, _M_LEFTNEG
    _A_PATH2, _A_SUB, _A_NORM = ns["_A_PATH2"], ns["_A_SUB"], ns["_A_NORM"]
    # the path's glue by the swap, then by the result's sign (an index, not a key)
    _LIKE = tuple((_A_PATH2[False, w, False], _A_PATH2[False, w, True]) for w in (0, 1))
    _UNLIKE = tuple((_A_PATH2[True, w, False], _A_PATH2[True, w, True]) for w in (0, 1))
    _A_SHIFTED, _A_ZBYTE, _ALIGN7 = ns["_A_SHIFTED"], ns["_A_ZBYTE"], ns["_ALIGN7"]
    _M_BYTE, _M_BYTE2, _M_BYTE3, _M_BIT = ns["_M_BYTE"], ns["_M_BYTE2"], ns["_M_BYTE3"], \
        ns["_M_BIT"]
    _M_NORM, _M_ROUND, _M_NEG, _M_LEFTNEG = ns["_M_NORM"], ns["_M_ROUND"], ns["_M_NEG"], \
        ns["_M_LEFTNEG"]
    _C.clear()


_LO, _HI = -100, 100        # exponents (frexp's) where nothing can overflow or flush


def _fadd(rn, re_, rm, fn, fe, fm):
    """FADD of the register operand (sign, exponent, 24-bit mantissa) and the FAC's:
    (sign, exponent, mantissa, T-states less the subtract's), or None off the common
    path (a cancellation, NORMAL's byte-wise finish)."""
    unlike = rn != fn
    if fe < re_:
        path = (_UNLIKE if unlike else _LIKE)[1]
        rn, re_, rm, fn, fe, fm = fn, fe, fm, rn, re_, rm
    else:
        path = (_UNLIKE if unlike else _LIKE)[0]
    n = fe - re_
    if n >= 25:
        return fn, fe, fm, path[fn] + 18
    v = (rm << 8) >> n                          # c,d,e and the rounding byte b
    if not unlike:
        s = fm + (v >> 8)
        if s >> 24:
            t = 95 + 140 + 135
            b = ((s & 1) << 7) | (v & 0xFE) >> 1
            m = s >> 1
            e = fe + 1
        else:
            t = 95 + 135
            b = v & 0xFF
            m = s
            e = fe
        neg = fn
    else:
        w = (fm << 8) - v
        neg = fn
        if w < 0:
            t = 71 + 115 + 14 + 24
            w = -w
            neg = not neg
        elif w:
            t = 71 + 11 + 14 + 24
        else:
            return None                         # cancellation
        sh = 0
        while not w >> 24:
            t += 73
            w = (w << 8) & 0xFFFFFFFF
            sh -= 8
        k = 32 - w.bit_length()
        if k and not w & ((1 << (25 - k)) - 1):
            return None                         # NORMAL's byte-wise finish
        t += 76 * k + 10 + (_A_ZBYTE if sh == -8 else 0)
        sh -= k
        w = (w << k) & 0xFFFFFFFF
        t += 29 + 44 + 135 if sh else 29 + 135
        b = w & 0xFF
        m = w >> 8
        e = fe + sh
    if b & 0x80:                                # ROUND, by the bytes the carry runs over
        if m & 0xFF != 0xFF:
            t += 22
        elif m & 0xFF00 != 0xFF00:
            t += 32
        elif m & 0xFF0000 != 0xFF0000:
            t += 42
        else:
            t += 64
        m += 1
        if m >> 24:
            m = 0x800000
            e += 1
    if unlike:
        shift = fe - e
        if shift > 0:
            t += _A_NORM * shift + _A_SHIFTED
    return neg, e, m, t + path[neg] + _ALIGN7[n]


def add(reg: float, fac: float, sub: bool = False):
    """(``fac + reg``, sngcost._add_fast's T-states for it) in one pass (``reg``
    already negated for a subtract), or None off the common path."""
    if not reg or not fac:
        return None
    fr, re_ = frexp(reg)
    ff, fe = frexp(fac)
    if not (_LO < re_ < _HI and _LO < fe < _HI):
        return None
    rn = fr < 0
    fn = ff < 0
    rx = (-fr if rn else fr) * 16777216.0
    fx = (-ff if fn else ff) * 16777216.0
    rm, fm = int(rx), int(fx)
    if rm != rx or fm != fx:
        return None                             # not singles (24 bits)
    got = _fadd(rn, re_, rm, fn, fe, fm)
    if got is None:
        return None
    neg, e, m, t = got
    if not _LO < e < _HI:
        return None
    r = ldexp(m, e - 24)
    return (-r if neg else r), (t + _A_SUB if sub else t)


def _table(coeffs: tuple) -> tuple | None:
    """POLY's coefficients as (sign, exponent, mantissa), None if one is zero."""
    out = []
    for c in coeffs:
        if not c:
            return None
        f, e = frexp(c)
        out.append((f < 0, e, int(abs(f) * 16777216.0)))
    return tuple(out)


def poly(x: float, coeffs: tuple):
    """POLY (``acc = c + x*acc``, x in the registers) on the mantissas: (value,
    T-states of its multiplies and adds as sngcost charges them, before their LINE2s),
    or None off the common path."""
    if not x:
        return None
    got = _C.get(id(coeffs))
    if got is None or got[0] is not coeffs:
        got = _C[id(coeffs)] = (coeffs, _table(coeffs))
    tab = got[1]
    if tab is None:
        return None
    xf, xe = frexp(x)
    if not _LO < xe < _HI:
        return None
    xneg = xf < 0
    xx = (-xf if xneg else xf) * 16777216.0
    xm = int(xx)
    if xm != xx:
        return None                             # not a single (24 bits)
    an, ae, am = tab[0]
    t = 0
    for i in range(1, len(tab)):
        # the multiply, acc the left operand (its bytes looped over), x the right
        p = am * xm
        t += (_M_BYTE3 if am & 0xFF else _M_BYTE2) + _M_BIT * am.bit_count()
        if not am & 0xFF00:
            t -= _M_BYTE
        if p < 0x800000000000:
            t += _M_NORM
            pm = p >> 23
            pe = ae + xe - 1
            g = (p >> 22) & 1
        else:
            pm = p >> 24
            pe = ae + xe
            g = (p >> 23) & 1
        if g:
            t += _M_ROUND
            pm += 1
            if pm >> 24:
                pm = 0x800000
                pe += 1
        if an:
            t += _M_LEFTNEG
            if not xneg:
                t += _M_NEG
        elif xneg:
            t += _M_NEG
        if not _LO < pe < _HI:
            return None
        # the add, the coefficient in the registers: _fadd written out (a call and a
        # tuple less per step)
        cn, ce, cm = tab[i]
        pn = an != xneg
        unlike = cn != pn
        if pe < ce:
            path = (_UNLIKE if unlike else _LIKE)[1]
            rm, n, fn, fe, fm = pm, ce - pe, cn, ce, cm
        else:
            path = (_UNLIKE if unlike else _LIKE)[0]
            rm, n, fn, fe, fm = cm, pe - ce, pn, pe, pm
        if n >= 25:
            t += path[fn] + 18
            an, ae, am = fn, fe, fm
            continue
        v = (rm << 8) >> n
        if not unlike:
            s = fm + (v >> 8)
            if s >> 24:
                t += 95 + 140 + 135
                b = ((s & 1) << 7) | (v & 0xFE) >> 1
                m = s >> 1
                e = fe + 1
            else:
                t += 95 + 135
                b = v & 0xFF
                m = s
                e = fe
            neg = fn
        else:
            w = (fm << 8) - v
            neg = fn
            if w < 0:
                t += 71 + 115 + 14 + 24
                w = -w
                neg = not neg
            elif w:
                t += 71 + 11 + 14 + 24
            else:
                return None                     # cancellation
            sh = 0
            while not w >> 24:
                t += 73
                w = (w << 8) & 0xFFFFFFFF
                sh -= 8
            k = 32 - w.bit_length()
            if k and not w & ((1 << (25 - k)) - 1):
                return None                     # NORMAL's byte-wise finish
            t += 76 * k + 10 + (_A_ZBYTE if sh == -8 else 0)
            sh -= k
            w = (w << k) & 0xFFFFFFFF
            t += 29 + 44 + 135 if sh else 29 + 135
            b = w & 0xFF
            m = w >> 8
            e = fe + sh
        if b & 0x80:
            if m & 0xFF != 0xFF:
                t += 22
            elif m & 0xFF00 != 0xFF00:
                t += 32
            elif m & 0xFF0000 != 0xFF0000:
                t += 42
            else:
                t += 64
            m += 1
            if m >> 24:
                m = 0x800000
                e += 1
        if unlike and fe > e:
            t += _A_NORM * (fe - e) + _A_SHIFTED
        t += path[neg] + _ALIGN7[n]
        an, ae, am = neg, e, m
        if not _LO < ae < _HI:
            return None
    r = ldexp(am, ae - 24)
    return (-r if an else r), t

