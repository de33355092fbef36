"""Numbers to text as MBASIC 5.21's FOUT prints them in free format (PRINT, STR$).

The routine (FOUT -> FOUFRV/FOUFRF -> FOUTNV -> FOUTCV), in short:

1. Scale the magnitude by repeated *10 / /10 *in the number's own precision* (each
   step rounded as MUL10/DIV10 or DMUL10/DDIV10 do) until it lies in
   [99999.95, 999999.5) for a single, [1e15-.5, 1e16-.5) for a double; doubles below
   65536 are first multiplied by 1D10 at a time.  ``a`` counts the powers of ten.
2. Add .5 (rounded FADD/DADD) and truncate: 6 or 16 digits.
3. Fixed notation when -7 <= a <= 0 (single) / -17 <= a <= 0 (double), otherwise
   E/D notation with exponent a+5 / a+15.  Trailing zeros and a bare point go.
4. Second look (the ANSI rule): a result in E notation with a negative exponent is
   redone in fixed notation when its digit count plus the exponent's magnitude is
   below 9 (single) / 18 (double) and the exponent is below 16.

The text starts with the sign position: a space for >= 0, "-" for negative; PRINT adds
the trailing space itself.
"""

from fractions import Fraction

from .dbl import FOUT_DL, FOUT_DU, TENTEN, TENTH, dadd, ddiv10, dmul, dmul10
from .errors import Overflow
from .sng import MAX_S, sadd, sdiv

_S_LO = 99999.9453125              # the FAC constant "99999.95"
_S_HI = 999999.5
_D_SMALL = 65536                   # exponent byte below 0o221
_MUL10_TOP = 2.0 ** 125            # exponent byte + 2 would pass 255
_TOP = 2.0 ** 127


def str_int(i: int) -> str:
    return ("-" if i < 0 else " ") + str(abs(i))


def mul10(x: float) -> float:
    """MUL10: (4x + x) rounded by FADD, then doubled; Overflow(+-max) past the top."""
    if not -_MUL10_TOP < x < _MUL10_TOP:
        raise Overflow(-MAX_S if x < 0 else MAX_S)
    y = sadd(x * 4.0, x) * 2.0
    if not -_TOP < y < _TOP:
        raise Overflow(-MAX_S if y < 0 else MAX_S)
    return y


def div10(x: float) -> float:
    return sdiv(x, 10.0)


def sng_digits(x: float):
    """Positive single -> (6-digit string, a) with x ~ digits * 10**a."""
    a = 0
    if x >= _S_HI:
        while x >= _S_HI:
            x = div10(x)
            a += 1
    else:
        while x < _S_LO:
            x = mul10(x)
            a -= 1
    return str(int(sadd(x, 0.5))), a


def dbl_digits(x: Fraction, tenth: bool = False):
    """Positive double -> (16-digit string, a) with x ~ digits * 10**a.

    ``tenth``: the BASCOM runtime's FOUT, which scales a large double down by
    multiplying it by the double 0.1 (DMULT) instead of DDIV10, as its FIN does:
    PRINT of 100 random doubles from 1E-27 to 1E+33 (CVD of their bytes) on the real
    BRUN 5.30 agree so (tests/corpus/bascom_print_dbl_bytes), 92 with DDIV10."""
    a = 0
    while x < _D_SMALL:
        x = dmul(x, TENTEN)
        a -= 10
    if x >= FOUT_DU:
        while x >= FOUT_DU:
            x = dmul(x, TENTH) if tenth else ddiv10(x)
            a += 1
    else:
        while x < FOUT_DL:
            x = dmul10(x)
            a -= 1
    y = dadd(x, Fraction(1, 2))
    return str(y.numerator // y.denominator), a


def _fixed(digits: str, b: int) -> str:
    """Digits with the point placed by FOUT's count ``b`` (b-2 integer digits)."""
    k = b - 2
    if k >= 0:
        s = digits[:k] + "." + digits[k:]
    else:
        s = "." + "0" * (-k) + digits
    s = s.rstrip("0")
    return s[:-1] if s.endswith(".") else s


def _floating(digits: str, exp: int, letter: str) -> str:
    s = (digits[0] + "." + digits[1:]).rstrip("0")
    if s.endswith("."):
        s = s[:-1]
    return "%s%s%s%02d" % (s, letter, "-" if exp < 0 else "+", abs(exp))


def _format(digits: str, a: int, ndig: int, letter: str) -> str:
    # ndig = 7 (single) or 17 (double), FOUFRF's "d"
    if a + ndig < 0 or a >= 1:
        exp = a + ndig - 2
        text = _floating(digits, exp, letter)
        if exp < 0:
            mant = text.split(letter)[0]
            count = sum(ch.isdigit() for ch in mant)
            limit = 9 if ndig == 7 else 18
            if -exp < 16 and count - exp < limit:
                return _fixed(digits, a + ndig + 1)
        return text
    return _fixed(digits, a + ndig + 1)


def str_sng(x: float) -> str:
    if not x:
        return " 0"
    sign = " "
    if x < 0:
        sign = "-"
        x = -x
    digits, a = sng_digits(x)
    return sign + _format(digits, a, 7, "E")


def str_dbl(d, tenth: bool = False) -> str:
    """A double's free-format text; ``tenth``: BASCOM's scaling (dbl_digits)."""
    if not d:
        return " 0"
    if not isinstance(d, Fraction):
        d = Fraction(d)
    sign = " "
    if d < 0:
        sign = "-"
        d = -d
    digits, a = dbl_digits(d, tenth)
    return sign + _format(digits, a, 17, "D")


def str_num(v) -> str:
    """Any numeric value by its Python type: int, float (single), Fraction (double)."""
    if isinstance(v, bool) or isinstance(v, int):
        return str_int(v)
    if isinstance(v, float):
        return str_sng(v)
    return str_dbl(v)


__all__ = ["str_int", "str_sng", "str_dbl", "str_num", "sng_digits", "dbl_digits",
           "mul10", "div10"]
