"""BASCOM 5.30a's PRINT and INPUT of singles to the T-state, by value.

PRINT of a single: the scaling by ten (each MUL10 is an FADD of 4x and x), the digits
(one loop per unit of each digit), and one console character each (``rt.FOUT.*``).
INPUT: the typed line's reading, as MBASIC's FIN reads a single (``rt.FIN.*``), and one
string or one integer as measured (``rt.INSTR.*``, ``rt.ININT.*``); a string compare by
its characters (``rt.STRCMP.*``).  Fitted with sngcost's constants
(``python -m retro.tools.fit_sngcost``).
"""

from __future__ import annotations

from functools import lru_cache

from ..numbers import fout, mbf
from .sngcost import LINE1, _add_fast, _coef, _div_fast, _dot, _mul_fast, csng, soft_result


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
