"""BASCOM 5.30a's single functions to the T-state, by value: SIN, COS, TAN, ATN, SQR,
LOG, EXP and ``^``.

Each function is the runtime's own sequence of single operations (retro.numbers.mathb,
which reproduces the runtime's results bit for bit from the same sequence), each
operation charged by value as sngcost.py charges it, plus the routine's own glue on the
path it takes (the number of each operation: which branch of ATN, how many Newton
steps of SQR, SIN's fold, ``rt.FN.*``), plus its INT (a zero whole part is cheaper,
and every bit of it shortens the shift: ``rt.INT.*``).  The constants are fitted with
sngcost's (``python -m retro.tools.fit_sngcost``).
"""

from __future__ import annotations

from functools import lru_cache

from ..numbers import errors, mathb, mathfn, mbf
from . import sngfast
from .sngcost import _P, LINE1, LINE2, _add_fast, _coef, _div_fast, _mul_fast

_sadd, _ssub, _smul, _sdiv = mbf.sadd, mbf.ssub, mbf.smul, mbf.sdiv
_fast_add, _fast_poly = sngfast.add, sngfast.poly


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
        self.t += _mul_fast(b, a) - LINE2       # b the left operand, looped over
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
        as mul and add charge them: value and cost in one pass on the mantissas
        (sngfast.poly), else operation by operation."""
        n = len(coeffs) - 1
        self.nm += n
        self.na += n
        got = _fast_poly(x, coeffs)
        if got is not None:
            self.t += got[1] - 2 * n * LINE2
            return got[0]
        t = self.t - 2 * n * LINE2
        acc = coeffs[0]
        for c in coeffs[1:]:
            t += _mul_fast(acc, x)      # acc the left operand, looped over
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
