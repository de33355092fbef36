"""BASCOM 5.30a's single-precision runtime to the T-state, by value.

What the real runtime spends on a single multiply, add, subtract or divide, on SIN, COS,
ATN, EXP, SQR, LOG and ``^``, and on printing a single, depends on the operands.  This
module charges those costs from the values, along the runtime's paths:

* add/subtract: loopcost's path model of FADD (the alignment shift, the carry into a
  new exponent, NORMAL and ROUND on unlike signs), plus BASCOM's glue by the path
  taken (like or unlike signs, which operand is the larger, the sign of the result),
  a constant per bit that NORMAL shifts and one for subtract's negation;
* multiply: the runtime loops over the left operand's mantissa bytes (a zero byte is
  skipped whole) and adds the right one per bit set: a constant, one per non-zero byte,
  one per bit set in them, one when the product needs a normalising shift, one when it
  rounds up, and the signs;
* divide: a constant, the dividend's mantissa below the divisor's (one more quotient
  step), one per bit set in the quotient, the signs;
* the functions: the runtime's own sequence of single operations (retro.numbers.mathb,
  which reproduces the runtime's results bit for bit from the same sequence), each
  charged as above, plus the routine's own glue on the path it takes (the number of
  each operation: which branch of ATN, how many Newton steps of SQR, SIN's fold), plus
  its INT (a zero whole part is cheaper, and every bit of it shortens the shift);
* PRINT of a single: the scaling by ten (each MUL10 is an FADD of 4x and x), the digits
  (one loop per unit of each digit), and one console character each.

The constants (``rt.FMUL.*``, ``rt.FADD.*``, ``rt.FDIV.*``, ``rt.FN.*``, ``rt.INT.*``,
``rt.FOUT.*`` in ``retro/data/timing.csv``) are fitted, by least squares over the
path features below, to the lines measured with the oracle in
``retro/data/measured/bascom_sng_lines.csv`` (``python -m retro.tools.fit_sngcost``
refits them and says how close each sample comes).  Costs here are what the profile
charges for the operation itself: a measured line ``C=A*B`` is ``LET.sng`` plus two
``load.sng`` plus :func:`mul`.
"""

from __future__ import annotations

import math
from functools import lru_cache

from ..numbers import errors, fout, mathb, mathfn, mbf, sng
from . import sngfast
from .loopcost import _fadd, _mbf
from .timing import load

_P = load("bascom")
LINE2 = _P["LET.sng"] + 2 * _P["load.sng"]   # C=A op B less the operation
LINE1 = _P["LET.sng"] + _P["load.sng"]       # C=F(A) less the function


def _groups() -> dict[str, dict[str, int]]:
    """The ``rt.NAME.`` rows by prefix, in one pass over the profile (not one per table
    at import)."""
    out: dict[str, dict[str, int]] = {}
    for k, v in _P.costs.items():
        if k.startswith("rt."):
            dot = k.find(".", 3)
            if dot > 0:
                out.setdefault(k[:dot + 1], {})[k[dot + 1:]] = v
    return out


_GROUPS = _groups()


def _coef(prefix: str) -> dict[str, int]:
    """The ``prefix`` rows (``rt.NAME.``) of the profile, the prefix taken off."""
    return dict(_GROUPS.get(prefix, {}))


def _mant(b) -> int:
    return ((b[2] | 0x80) << 16) | (b[1] << 8) | b[0]


# --------------------------------------------------------------------------- features
def mul_features(fac: float, reg: float) -> dict[str, int]:
    """The path of ``fac * reg`` (``fac`` the left operand, whose bytes are looped)."""
    if not fac or not reg:
        return {"zero.left" if not fac else "zero.right": 1}
    a, b = mbf.sng_to_bytes(fac), mbf.sng_to_bytes(reg)
    lo, mo, ho = a[0], a[1], a[2] | 0x80
    p = _mant(a) * _mant(b)
    norm = p < (1 << 47)
    if norm:
        p <<= 1
    return {"base": 1, "byte": (lo != 0) + (mo != 0) + 1,
            "bit": bin(lo).count("1") + bin(mo).count("1") + bin(ho).count("1"),
            "norm": int(norm), "round": (p >> 23) & 1,
            "neg": int((fac < 0) != (reg < 0)), "leftneg": int(fac < 0)}


def add_features(reg: float, fac: float, sub: bool = False) -> dict[str, int]:
    """The path of ``fac + reg`` beyond loopcost's FADD model (``reg`` the right
    operand, already negated for a subtract)."""
    if not reg or not fac:
        return {"zero.left" if not fac else "zero.right": 1}
    r = mbf.sadd(reg, fac)
    if not r:
        return {"cancel": 1}
    rb, fb = _mbf(reg), _mbf(fac)
    unlike = (reg < 0) != (fac < 0)
    shift = max(rb[3], fb[3]) - _mbf(r)[3] if unlike else 0
    path = ("unlike" if unlike else "like") + (".swap" if fb[3] < rb[3] else "") + \
        (".neg" if r < 0 else "")
    return {path: 1, "sub": int(sub), "norm": max(shift, 0),
            "shifted": int(shift > 0), "zbyte": int(unlike and _one_zero_byte(reg, fac))}


def _one_zero_byte(reg: float, fac: float) -> bool:
    """Does FADD's NORMAL on unlike signs skip exactly one whole zero byte and finish
    bit by bit (not the byte-wise finish)?  As :func:`_add_fast` walks it."""
    fr, re_ = _frexp(reg)
    ff, fe = _frexp(fac)
    if fe < re_:
        fr, re_, ff, fe = ff, fe, fr, re_
    n = fe - re_
    if n >= 25:
        return False
    w = abs((int(abs(ff) * 16777216.0) << 8) - ((int(abs(fr) * 16777216.0) << 8) >> n))
    if not w or w >> 24 or w >> 16 == 0:
        return False
    w = (w << 8) & 0xFFFFFFFF
    k = 32 - w.bit_length()
    return not (k and not w & ((1 << (25 - k)) - 1))


def div_features(a: float, b: float) -> dict[str, int]:
    """The path of ``a / b``."""
    if not a:
        return {"zero": 1}
    q = mbf.sdiv(a, b)
    return {"base": 1, "below": int(_mant(mbf.sng_to_bytes(a)) < _mant(mbf.sng_to_bytes(b))),
            "bit": bin(_mant(mbf.sng_to_bytes(q))).count("1"), "neg": int((a < 0) != (b < 0))}


def _dot(coef: dict[str, int], feats: dict[str, int]) -> int:
    return sum(coef.get(k, 0) * v for k, v in feats.items())


_MUL, _ADD, _DIV = _coef("rt.FMUL."), _coef("rt.FADD."), _coef("rt.FDIV.")


def mul_line(fac: float, reg: float) -> int:
    """The measured line ``C=A*B`` for A = fac, B = reg."""
    return _dot(_MUL, mul_features(fac, reg))


def add_line(reg: float, fac: float, sub: bool = False) -> int:
    """The measured line ``C=A+B`` (``C=A-B`` with ``sub``: ``reg`` = -B) for A = fac."""
    f = add_features(reg, fac, sub)
    path = _fadd(_mbf(reg), _mbf(fac), False)[0] if "sub" in f else 0
    return path + _dot(_ADD, f)


def div_line(a: float, b: float) -> int:
    """The measured line ``C=A/B``."""
    return _dot(_DIV, div_features(a, b))


def mul(a: float, b: float) -> int:
    """``a * b`` as the profile charges it (``a`` the left operand, looped over)."""
    return _mul_fast(a, b) - LINE2


def add(a: float, b: float) -> int:
    """``a + b`` as the profile charges it (``a`` in the FAC)."""
    return _add_fast(b, a, False, soft_result(_sadd, a, b)) - LINE2


def sub(a: float, b: float) -> int:
    """``a - b`` as the profile charges it."""
    return _add_fast(-b if b else 0.0, a, True, soft_result(_ssub, a, b)) - LINE2


def div(a: float, b: float) -> int:
    """``a / b`` as the profile charges it (``b`` not zero)."""
    return _div_fast(a, b, soft_result(_sdiv, a, b)) - LINE2


def soft_result(op, a, b):
    """``op(a, b)``, or the value a soft fault (an overflow, a /0) leaves: what the
    runtime goes on with when it charges the operation."""
    try:
        return op(a, b)
    except errors.MathError as e:
        if e.fatal:
            raise
        return e.value if e.value is not None else 0.0


_sadd, _ssub, _smul, _sdiv = mbf.sadd, mbf.ssub, mbf.smul, mbf.sdiv
_fast_add, _fast_poly = sngfast.add, sngfast.poly
_LO2, _HI2, _SPLIT, _SPLIT25, _tie = sng._LO2, sng._HI2, sng._SPLIT, sng._SPLIT25, sng._tie


# --------------------------------------------------------------------------- functions
class _Costed:
    """A ``run`` for retro.numbers.mathb's routines: each operation charged as above
    (mathb passes the register operand first, the FAC second), counted by kind, and
    the first whole number subtracted (the routine's INT) kept; ``fault``: a soft fault
    happened (the value is then not what the raw function gives)."""

    __slots__ = ("t", "na", "ns", "nm", "nd", "whole", "fault")

    def __init__(self):
        self.t = self.na = self.ns = self.nm = self.nd = 0
        self.whole = None
        self.fault = False

    # each operation's soft_result written out: a call less per operation
    def add(self, a, b):
        self.na += 1
        got = _fast_add(a, b, False)
        if got is not None:
            self.t += got[1] - LINE2
            return got[0]
        try:
            r = _sadd(a, b)
        except errors.MathError as e:
            if e.fatal:
                raise
            self.fault = True
            r = e.value if e.value is not None else 0.0
        self.t += _add_fast(a, b, False, r) - LINE2
        return r

    def sub(self, a, b):
        self.ns += 1
        if self.whole is None and b == int(b):
            self.whole = b
        got = _fast_add(-b, a, True) if b else None
        if got is not None:
            self.t += got[1] - LINE2
            return got[0]
        try:
            r = _ssub(a, b)
        except errors.MathError as e:
            if e.fatal:
                raise
            self.fault = True
            r = e.value if e.value is not None else 0.0
        self.t += _add_fast(-b if b else 0.0, a, True, r) - LINE2
        return r

    def mul(self, a, b):
        self.nm += 1
        # _mul_fast(b, a) - LINE2, written out: b the left operand, looped over
        if not a or not b:
            self.t += (_M_ZERO_LEFT if not b else _M_ZERO_RIGHT) - LINE2
        else:
            ma = int(_frexp(b)[0] * 16777216.0)
            if ma < 0:
                ma = -ma
            p = int(_frexp(a)[0] * 16777216.0) * ma
            if p < 0:
                p = -p
            t = (_M_BYTE3 if ma & 0xFF else _M_BYTE2) + _M_BIT * ma.bit_count() - LINE2
            if not ma & 0xFF00:
                t -= _M_BYTE
            if p < 0x800000000000:
                t += _M_NORM
                if (p >> 22) & 1:
                    t += _M_ROUND
            elif (p >> 23) & 1:
                t += _M_ROUND
            if b < 0:
                t += _M_LEFTNEG
                if a > 0:
                    t += _M_NEG
            elif a < 0:
                t += _M_NEG
            self.t += t
        try:
            return _smul(a, b)
        except errors.MathError as e:
            if e.fatal:
                raise
            self.fault = True
            return e.value if e.value is not None else 0.0

    def div(self, a, b):
        self.nd += 1
        try:
            q = _sdiv(a, b)
        except errors.MathError as e:
            if e.fatal:
                raise
            self.fault = True
            q = e.value if e.value is not None else 0.0
        self.t += _div_fast(a, b, q) - LINE2
        return q

    def overflow(self, value):
        self.fault = True
        return value

    def _soft(self, e):
        if e.fatal:
            raise e
        self.fault = True
        return e.value if e.value is not None else 0.0

    def poly(self, x, coeffs):
        """POLY (mathfn._poly: ``acc = c + x*acc``) with each multiply and add charged
        as mul and add charge them, written out: a call less per operation, and the
        register operand x's part of the multiply's cost taken once."""
        n = len(coeffs) - 1
        self.nm += n
        self.na += n
        got = _fast_poly(x, coeffs)
        if got is not None:
            self.t += got[1] - 2 * n * LINE2
            return got[0]
        t = self.t - 2 * n * LINE2
        xm = int(abs(_frexp(x)[0]) * 16777216.0) if x else 0
        xneg, xpos = x < 0, x > 0
        acc = coeffs[0]
        for c in coeffs[1:]:
            # _mul_fast(acc, x): acc the left operand, looped over
            if not acc or not x:
                t += _M_ZERO_LEFT if not acc else _M_ZERO_RIGHT
            else:
                ma = int(abs(_frexp(acc)[0]) * 16777216.0)
                p = ma * xm
                t += (_M_BYTE3 if ma & 0xFF else _M_BYTE2) + _M_BIT * ma.bit_count()
                if not ma & 0xFF00:
                    t -= _M_BYTE
                if p < 0x800000000000:
                    t += _M_NORM
                    if (p >> 22) & 1:
                        t += _M_ROUND
                elif (p >> 23) & 1:
                    t += _M_ROUND
                if acc < 0:
                    t += _M_LEFTNEG
                    if xpos:
                        t += _M_NEG
                elif xneg:
                    t += _M_NEG
            r = x * acc                 # smul(x, acc): its first path written out
            if _LO2 <= r * r < _HI2:
                k = r * _SPLIT
                hi = k - (k - r)
                if hi != r:
                    k = r * _SPLIT25
                    r = hi if k - (k - r) != r else _tie(r, hi)
            else:
                try:
                    r = _smul(x, acc)
                except errors.MathError as e:
                    r = self._soft(e)
            try:
                acc = _sadd(c, r)
            except errors.MathError as e:
                acc = self._soft(e)
            t += _add_fast(c, r, False, acc)
        self.t = t
        return acc

    def path(self) -> str:
        na, ns, nm, nd = self.na, self.ns, self.nm, self.nd
        return ((f"a{na}" if na else "") + (f"s{ns}" if ns else "") +
                (f"m{nm}" if nm else "") + (f"d{nd}" if nd else ""))


ROUTINES = {"SIN": mathb._sin, "COS": mathb._cos, "TAN": mathb._tan, "ATN": mathb._atn,
            "SQR": mathb._sqr, "LOG": mathb._log, "EXP": mathfn._exp, "POW": mathb._pow}


def fn_path(name: str, *args: float) -> tuple[float, _Costed]:
    """Run the routine ``name`` on ``args`` with costed operations: (value, the run)."""
    run = _Costed()
    return ROUTINES[name](run, *args), run


def int_features(whole) -> dict[str, int]:
    if whole is None:
        return {}
    if not whole:
        return {"zero": 1}
    return {"neg": int(whole < 0), "bit": int(abs(whole)).bit_length()}


_FN = _coef("rt.FN.")
_INT = _coef("rt.INT.")
_GLUE: dict[str, dict[str, int]] = {}
for _k, _v in _FN.items():
    _name, _path = _k.split(".")
    _GLUE.setdefault(_name, {})[_path] = _v


def _glue(name: str, path: str) -> int:
    """The routine's glue on this path; an unmeasured path takes the measured one with
    the nearest number of operations."""
    table = _GLUE.get(name)
    if not table:
        return _P[f"fn.{name}"] - LINE1 if f"fn.{name}" in _P.costs else 0
    got = table.get(path)
    if got is not None:
        return got
    size = sum(int(x) for x in path[1::2] if x.isdigit()) if path else 0
    best = min(table, key=lambda p: abs(sum(int(x) for x in p[1::2] if x.isdigit()) - size))
    return table[best]


@lru_cache(maxsize=4096)
def fn_value_cost(name: str, *args: float) -> tuple[float, int]:
    """(the value, T-states of the function as the profile charges it: the line
    ``C=F(A)`` less ``LINE1``).  Memoised: a program meets the same arguments again
    (TRIDENT2's lines 180 and 190 make the same six calls)."""
    try:
        value, run = fn_path(name, *args)
    except errors.MathError as e:
        return (e.value if e.value is not None else 0.0), _glue(name, "")
    if not run.fault:
        if len(VALUES) >= 4096:
            VALUES.clear()
        VALUES[(name, *args)] = value
    key = (name, run.na, run.ns, run.nm, run.nd)
    glue = _GLUE_OF.get(key)
    if glue is None:
        glue = _GLUE_OF[key] = _glue(name, run.path())
    return value, glue + run.t + _int_cost(run.whole)


_GLUE_OF: dict = {}         # (name, the operations' counts) -> _glue (a few dozen paths)


def _int_cost(whole) -> int:
    """``_dot(_INT, int_features(whole))`` without the dict."""
    if whole is None:
        return 0
    if not whole:
        return _INT.get("zero", 0)
    return _INT.get("bit", 0) * int(abs(whole)).bit_length() + (
        _INT.get("neg", 0) if whole < 0 else 0)


# The compiled code charges a function (above) just before it computes it: the costed
# run's value, when no fault happened in it, is the raw function's (the same operations
# in the same order), so the raw function reads it instead of computing it again.
VALUES: dict = {}
_SHARED = {"SIN": "RSIN", "COS": "RCOS", "TAN": "RTAN", "ATN": "RATN", "SQR": "RSQR",
           "LOG": "RLOG", "EXP": "REXP", "POW": "RPOW"}


def _shared1(name: str, fn):
    get = VALUES.get

    def raw(x):
        v = get((name, x))
        return fn(x) if v is None else v
    raw.__name__ = fn.__name__
    return raw


def _shared2(name: str, fn):
    get = VALUES.get

    def raw(x, y):
        v = get((name, x, y))
        return fn(x, y) if v is None else v
    raw.__name__ = fn.__name__
    return raw


def shared_functions(ns: dict) -> dict:
    """The raw single functions of the compiled code's namespace ``ns`` (RSIN ...), each
    taking the value a costed run of the same argument left (else computing it), and
    BASCOM's EXP and ``^``, which are the raw ones."""
    out = {raw: (_shared2 if name == "POW" else _shared1)(name, ns[raw])
           for name, raw in _SHARED.items()}
    out.update(EXP=out["REXP"], POW=out["RPOW"])
    return out


# --------------------------------------------------------------------------- PRINT
def fout_features(x: float) -> dict[str, int]:
    """The path of printing the single ``x`` (its text with sign and trailing space)."""
    text = fout.str_sng(x)
    if not x:
        return {"zero": 1, "char": len(text) + 1}
    ax = abs(x)
    up = down = muls = 0
    if ax >= fout._S_HI:
        while ax >= fout._S_HI:
            q = fout.div10(ax)
            muls += _div_fast(ax, 10.0, q)          # div_line without its dict
            ax = q
            down += 1
    else:
        while ax < fout._S_LO:
            muls += _mul_fast(ax, 10.0)             # mul_line without its dict
            ax = fout.mul10(ax)
            up += 1
    digits = fout.sng_digits(abs(x))[0]
    return {"base": 1, "mul10": up, "div10": down, "ops": muls,
            "digit": sum(map(int, digits)), "char": len(text) + 1, "exp": int("E" in text),
            "neg": int(x < 0), "whole": int(float(x).is_integer())}


_FOUT = _coef("rt.FOUT.")


def print_number(x: float) -> int:
    """T-states of a PRINT item that is the single ``x``, its characters included."""
    f = fout_features(x)
    return f.pop("ops", 0) + _dot(_FOUT, f)


# --------------------------------------------------------------------------- INPUT
def fin_path(text: str, types: tuple = ("sng", "sng")) -> tuple[dict[str, int], int]:
    """The path of reading the typed line ``text`` (INPUT's values, comma separated) into
    targets of ``types``, as MBASIC's FIN reads a single: (the path's counts, the
    T-states of its single operations by value).  A whole number below 32768 is read in
    integer arithmetic (``idigit`` each) and converted when stored into a single ($CSNG,
    by value); otherwise each digit after the whole part is MUL10 (an FADD of 4x and x,
    then times 2) and an FADD of the digit, each place of the scaling down a division by
    ten and each one up a MUL10, by value; the counts carry the glue (``rt.FIN.*``)."""
    f = {"base": 1}
    dyn = 0
    for n, item in enumerate(text.split(",")):
        item = item.strip().upper()
        target = types[n] if n < len(types) else "sng"
        f["item"] = f.get("item", 0) + 1
        f["char"] = f.get("char", 0) + len(item)
        neg = item.startswith("-")
        if neg:
            f["neg"] = f.get("neg", 0) + 1
        mant, _, exp = item.lstrip("+-").partition("E")
        whole, dot, frac = mant.partition(".")
        try:
            e = int(exp) if exp else 0
            v = int(whole or "0")
            digits = [int(d) for d in frac]
        except ValueError:
            continue
        f["idigit"] = f.get("idigit", 0) + len(whole)
        if not dot and not exp and v < 32768:
            if target == "sng":
                dyn += csng(-v if neg else v) + LINE1
            continue
        f["single"] = f.get("single", 0) + 1
        x = float(v)
        for d in digits:
            f["fdigit"] = f.get("fdigit", 0) + 1
            x, c = _mul10(x)
            r = mbf.sadd(x, float(d))
            dyn += c + (_add_fast(float(d), x, False, r) if d and x else 0)
            x = r
        scale = e - len(frac)
        for _ in range(max(0, -scale)):
            f["down"] = f.get("down", 0) + 1
            q = soft_result(mbf.sdiv, x, 10.0)
            dyn += _div_fast(x, 10.0, q)
            x = q
        for _ in range(max(0, scale)):
            f["up"] = f.get("up", 0) + 1
            x, c = _mul10(x)
            dyn += c
    return f, dyn


def _mul10(x: float) -> tuple[float, int]:
    """MUL10: x times 4 (the exponent), plus x (an FADD, by value), times 2."""
    if not x:
        return 0.0, 0
    q = soft_result(mbf.smul, x, 4.0)
    t = soft_result(mbf.sadd, q, x)
    return soft_result(mbf.smul, t, 2.0), _add_fast(x, q, False, t)


_FIN = _coef("rt.FIN.")


_INSTR, _ININT, _STRCMP = _coef("rt.INSTR."), _coef("rt.ININT."), _coef("rt.STRCMP.")


@lru_cache(maxsize=1024)
def input_line(text: str, types: tuple = ("sng", "sng")) -> int:
    """T-states of an INPUT statement (the prompt, the line and its values) for the
    typed line ``text`` and the targets' ``types``: one string or one integer as
    measured (bascom_string_lines.csv), numbers by the reading's path (rt.FIN.*)."""
    if types == ("str",):
        # the variable's old string, released or not, is the compiled code's
        # (statements._input: rt.INSTR.oldempty)
        n = len(text)
        return _INSTR["base"] + (_INSTR["first"] + _INSTR["char"] * (n - 1) if n else 0)
    body = text.strip()
    if types == ("int",) and body.lstrip("-").isdigit():
        digits = len(body.lstrip("-"))
        return _ININT["base"] + _ININT["digit"] * digits + \
            _ININT["sign"] * (len(body) - digits)
    f, dyn = fin_path(text, types)
    return _dot(_FIN, f) + dyn


def string_compare(a: str, b: str) -> int:
    """``IF a$ = b$ THEN n`` (the whole line, ``b$`` the literal): the characters found
    equal, then how the compare ends: a character of ``a$`` below or above the literal's,
    ``a$`` ending first, both together, or the literal first; an empty ``a$`` at once."""
    if not a:
        return _STRCMP["empty"]
    k, m = 0, min(len(a), len(b))
    while k < m and a[k] == b[k]:
        k += 1
    if k < m:
        end = "less" if a[k] < b[k] else "greater"
    else:
        end = "short" if len(a) < len(b) else "equal" if len(a) == len(b) else "long"
    return _STRCMP[end] + _STRCMP["char"] * k


# --------------------------------------------------------------------------- fast forms
# The same costs as mul_line/add_line/div_line less LINE2, without the feature dicts
# (a function's cost runs a dozen of these per call); tests/test_sngcost.py checks them
# against the feature forms.
_frexp, _ldexp = math.frexp, math.ldexp


def _m24(x: float) -> tuple[int, int]:
    """|x|'s 24-bit mantissa (the hidden bit set) and MBF exponent byte; x != 0."""
    f, e = _frexp(x)
    return int(_ldexp(abs(f), 24)), e + 128


def _refresh() -> None:
    """Bind the fitted constants to module globals (the fast forms read them; the fit
    tool calls this after it changes the dicts)."""
    global _M_ZERO_LEFT, _M_ZERO_RIGHT, _M_BASE, _M_BYTE, _M_BIT, _M_NORM, _M_ROUND
    global _M_NEG, _M_LEFTNEG, _A_ZERO_LEFT, _A_ZERO_RIGHT, _A_CANCEL, _A_SUB, _A_NORM
    global _A_SHIFTED, _A_PATH, _A_PATH2, _D_ZERO, _D_BASE, _D_BIT, _D_BELOW, _D_NEG
    global _M_BYTE2, _M_BYTE3, _A_ZBYTE
    m, a, d = (lambda k: _MUL.get(k, 0)), (lambda k: _ADD.get(k, 0)), (lambda k: _DIV.get(k, 0))
    _M_ZERO_LEFT, _M_ZERO_RIGHT, _M_BASE, _M_BYTE, _M_BIT = (
        m("zero.left"), m("zero.right"), m("base"), m("byte"), m("bit"))
    _M_NORM, _M_ROUND, _M_NEG, _M_LEFTNEG = m("norm"), m("round"), m("neg"), m("leftneg")
    _A_ZERO_LEFT, _A_ZERO_RIGHT, _A_CANCEL = a("zero.left"), a("zero.right"), a("cancel")
    _A_SUB, _A_NORM, _A_SHIFTED, _A_ZBYTE = a("sub"), a("norm"), a("shifted"), a("zbyte")
    _A_PATH = {(u, w, n): a(("unlike" if u else "like") + (".swap" if w else "") +
                            (".neg" if n else ""))
               for u in (False, True) for w in (False, True) for n in (False, True)}
    _A_PATH2 = {k: v + (294 if k[1] else 55) for k, v in _A_PATH.items()}   # the swap or not
    _D_ZERO, _D_BASE, _D_BIT, _D_BELOW, _D_NEG = (
        d("zero"), d("base"), d("bit"), d("below"), d("neg"))
    _M_BYTE2, _M_BYTE3 = _M_BASE + 2 * _M_BYTE, _M_BASE + 3 * _M_BYTE
    sngfast.bind(globals())


# the alignment before FADD's add (UNPACK, SHIFTR, MOV ORA LXI JP) by the shift n
_ALIGN = tuple(169 + 56 + 49 * (n >> 3) + 80 * (n & 7) + 29 for n in range(25))
_ALIGN7 = tuple(7 + x for x in _ALIGN)            # and the 7 before it


def _add_fast(reg: float, fac: float, sub: bool, r: float) -> int:
    """``fac + reg`` (``reg`` negated already for a subtract) whose result is ``r``:
    loopcost._fadd's T-states for BASCOM (no fast shift; ``r`` in the registers, ``f``
    in the FAC after the swap) and the glue, written out on the 24-bit mantissas (a
    function's cost runs a dozen of these): NORMAL's bit loop in one step unless the
    low bytes run out on the way."""
    if not reg or not fac:
        return _A_ZERO_LEFT if not fac else _A_ZERO_RIGHT
    if not r:
        return _A_CANCEL
    fr, re_ = _frexp(reg)
    ff, fe = _frexp(fac)
    unlike = (reg < 0) != (fac < 0)
    if fe < re_:
        # the swap: 14 + 27 + 14 (_A_PATH2 holds it)
        t = _A_PATH2[unlike, True, r < 0]
        fr, re_, ff, fe = ff, fe, fr, re_
    else:
        t = _A_PATH2[unlike, False, r < 0]
    if sub:
        t += _A_SUB
    n = fe - re_
    if n >= 25:
        t += 18
    else:
        t += _ALIGN7[n]
        v = int(fr * 16777216.0)
        if v < 0:
            v = -v
        v = (v << 8) >> n                               # c,d,e and the rounding byte b
        fm = int(ff * 16777216.0)
        if fm < 0:
            fm = -fm
        if not unlike:
            s = fm + (v >> 8)
            if s >> 24:
                t += 95 + 140 + 135
                b = ((s & 1) << 7) | (v & 0xFE) >> 1
                m = s >> 1
            else:
                t += 95 + 135
                b = v & 0xFF
                m = s
        else:
            w = (fm << 8) - v
            # and NORMAL's 24: whole zero bytes first (w is not zero: the result is not)
            if w < 0:
                t += 71 + 115 + 14 + 24
                w = -w
            else:
                t += 71 + 11 + 14 + 24
            sh = 0
            while not w >> 24:
                t += 73
                w = (w << 8) & 0xFFFFFFFF
                sh -= 8
                if sh == -32:                   # (only for operands not singles)
                    shift = fe - _frexp(r)[1]
                    return t + 3 + (_A_NORM * shift + _A_SHIFTED if shift > 0 else 0)
            k = 32 - w.bit_length()                     # bits to shift
            if k and not w & ((1 << (25 - k)) - 1):
                # the low bytes run out on the way: the byte-wise finish
                small = False
                while not w & 0x80000000:
                    t += 33
                    if not w & 0xFFFFFF:
                        j = 8 - (w >> 24).bit_length()
                        t += 5 + 19 * (j + 1) + 24
                        sh -= j
                        w = ((w >> 24) << j) << 24
                        small = True
                        break
                    t += 43
                    sh -= 1
                    w = (w << 1) & 0xFFFFFFFF
                if not small:
                    t += 10
            else:
                t += 76 * k + 10 + _A_ZBYTE * (sh == -8)
                sh -= k
                w = (w << k) & 0xFFFFFFFF
            t += 29 + 44 + 135 if sh else 29 + 135
            b = w & 0xFF
            m = w >> 8
            shift = fe - _frexp(r)[1]
            if shift > 0:
                t += _A_NORM * shift + _A_SHIFTED
        if b & 0x80:
            if m & 0xFF != 0xFF:
                t += 22
            elif m & 0xFF00 != 0xFF00:
                t += 32
            elif m & 0xFF0000 != 0xFF0000:
                t += 42
            else:
                t += 64
        return t
    if unlike:
        shift = fe - _frexp(r)[1]
        if shift > 0:
            t += _A_NORM * shift + _A_SHIFTED
    return t


def _mul_fast(fac: float, reg: float) -> int:
    if not fac or not reg:
        return _M_ZERO_LEFT if not fac else _M_ZERO_RIGHT
    ma = int(abs(_frexp(fac)[0]) * 16777216.0)
    p = ma * int(abs(_frexp(reg)[0]) * 16777216.0)
    t = _M_BYTE3 if ma & 0xFF else _M_BYTE2
    if not ma & 0xFF00:
        t -= _M_BYTE
    t += _M_BIT * ma.bit_count()
    if p < 0x800000000000:
        t += _M_NORM
        if (p >> 22) & 1:
            t += _M_ROUND
    elif (p >> 23) & 1:
        t += _M_ROUND
    if fac < 0:
        t += _M_LEFTNEG
        if reg > 0:
            t += _M_NEG
    elif reg < 0:
        t += _M_NEG
    return t


def _div_fast(a: float, b: float, q: float) -> int:
    if not a or not q:
        return _D_ZERO
    t = _D_BASE + _D_BIT * int(abs(_frexp(q)[0]) * 16777216.0).bit_count()
    if abs(_frexp(a)[0]) < abs(_frexp(b)[0]):
        t += _D_BELOW
    if (a < 0) != (b < 0):
        t += _D_NEG
    return t


_refresh()


# --------------------------------------------------------------------------- ABS
_ABS = _coef("rt.ABS.")


def abs_cost(x: float) -> int:
    """ABS of a single (``$ABS`` on the FAC): a sign test, and the negation below zero
    (measured: bascom_expr_lines.csv, ``C = ABS(M-1)`` against ``C = M-1``)."""
    return _ABS["pos"] if x >= 0 else _ABS["neg"]


# --------------------------------------------------------------------------- CSNG
_CSNG = _coef("rt.CSNG.")


def csng(i: int) -> int:
    """Integer to single ($CSNG) as the profile charges it (the line ``A=Z%`` less
    ``LINE1``): NORMAL's shifts, a whole byte at once while the high byte is zero."""
    if not i:
        return _CSNG["zero"] - LINE1
    b = abs(i).bit_length()
    t = _CSNG["hi"] + _CSNG["bit"] * (15 - b) if b > 8 else _CSNG["lo"] + _CSNG["bit"] * (8 - b)
    return t + (_CSNG["pos"] if i > 0 else 0) - LINE1


# --------------------------------------------------------------------------- CINT
_CINT = _coef("rt.CINT.")
LINE_INT = _P["LET.int"] + _P["load.sng"]      # Z%=A less the conversion


def cint(x: float) -> int:
    """Single to integer, rounding ($CINT), as the profile charges it (the line
    ``Z%=A`` less ``LINE_INT``): loopcost's FADD of .5 and shift, and the glue by the
    result's sign."""
    from .loopcost import _cint_bascom
    r = mbf.cint_s(x) if -32768.5 < x < 32767.5 else 0
    key = "zero" if r == 0 else "pos" if r > 0 else "m1" if r == -1 else "neg"
    return _cint_bascom(x) + _CINT[key] - LINE_INT
