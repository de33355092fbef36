"""Cycle-exact T-state cost of FOR setup and NEXT, per dialect and index type.

Model
-----
A NEXT costs ``glue + arithmetic(values) + compare(values)``; a FOR costs ``glue +
conversions(values) + compare(start, limit)``.  The value-dependent terms follow the
8080 code paths of the MBASIC 5.21 math package (f4.mac, NEXT in bimisc.mac), counted
here with Intel datasheet T-states (my own counting of the listing; nothing is copied):

* single NEXT: FADD of step and index, then a compare with the limit.  FADD's cost is
  the swap when the operand in the registers is the larger (PUSHF/MOVFR, 239 T), the
  alignment shift (SHIFTR: 49 T per whole byte, then 80 T per bit; MBASIC also has a
  29 T/bit fast path when the three low bytes are zero, "small integers in for loops"),
  the carry into a new exponent (SHRADD, 140 T), subtraction + NORMAL for unlike signs,
  ROUND.  MBASIC calls FADDS with the index in the registers (so I >= 2 swaps) and
  compares with FCOMP, which stops at the first differing byte of exponent, HO, MO, LO
  (22 T per byte reached) and takes 9 T more for a "greater" result.
* BASCOM's runtime has the same FADD but *without* the fast path (the data demand it:
  +80 per binary exponent, not +29), adds with the step in the registers (no swap:
  this is what reproduces costs.csv min/median/max) and compares with a byte loop that
  costs 44 T per byte reached (exponent-differ is 44 T cheaper than HO-differ, equal
  operands 174 T dearer than exponent-differ).
* integer NEXT: BASCOM inline code, 129 T whatever the values.  MBASIC IADD + ICOMP
  (HO differ / LO compare / equal paths).
* integer FOR with a single limit converts it: MBASIC FRCINT = FADDH (limit + .5 via
  FADD) + QINT (SHIFTR by 98H-exponent).  BASCOM: FADDH with its FADD, then a 16-bit
  right shift by 90H-exponent whose per-bit costs (33 T while the value fits one byte,
  52 T for two, 24 T to skip a byte) are FITTED to the four exponent steps of the data.

Fitted constants (the compiled / interpreter glue that the math package does not show)
-------------------------------------------------------------------------------------
``_K[dialect, type] = (for_glue, next_continue_glue, next_exit_glue)``: the continue
glue is the per-iteration slope of looptotal.csv; the exit and FOR glue are chosen so
the L=600 costs.csv rows come out (NEXT exit, FOR setup).  With them the model gives the
costs.csv continuing min/median/max exactly (a check, not a fit).  ``_BCMP_BYTE`` = 44,
``_BCMP_EQUAL`` = 174 and the BASCOM CINT shift costs are fitted as said above.
``LOOPTOTAL_LAYOUT`` and ``FIRST_RUN`` describe the looptotal.csv harness program (MBASIC
only), not FOR/NEXT: see there.
"""

from __future__ import annotations

from ..hardware import data_rows
from ..numbers.mbf import cint_s, sng_from_bytes, sng_to_bytes

__all__ = ["for_setup_cost", "next_cost", "next_cost_sng_step1", "next_cost_int_step1",
           "sng_step1_counter", "LOOPTOTAL_LAYOUT", "FIRST_RUN"]

# --------------------------------------------------------------------------- bytes

def _mbf(x: float) -> tuple:
    """Exact MBF single -> (lo, mo, ho+sign, exponent) as in memory (``mbf``'s packing)."""
    return tuple(sng_to_bytes(x))


_from_mbf = sng_from_bytes          # (lo, mo, ho+sign, exponent) -> the single


# --------------------------------------------------------------------------- 8080 paths
# Costs exclude the CALL into the routine; sub-routine bodies include their RET.  FADD's
# steps are data (retro/data/fadd_8080.csv, each with its instructions).
FADD = {r["step"]: int(r["tstates"]) for r in data_rows("fadd_8080.csv")}
_MOVFR = FADD["movfr"]
_SWAP = FADD["swap"]
_UNPACK = FADD["unpack"]
_SIGN = {1: 70, -1: 61, 0: 28}   # SIGN body: positive / negative / zero FAC


def _shiftr(n: int, c: int, d: int, e: int, fast: bool):
    """SHIFTR of c,d,e right by n into the rounding byte b -> (T, c, d, e, b)."""
    f = FADD
    t, b = f["shiftr.entry"], 0                  # MVI B,0
    while n >= 8:                                # SUI/JC + MOV B,E/E,D/D,C MVI C,0 JMP
        t += f["shiftr.byte"]
        b, e, d, c = e, d, c, 0
        n -= 8
    t += f["shiftr.bits"]                        # SUI JC ADI MOV L,A
    left = n
    if fast:
        t += f["shiftr.fast.test"]               # MOV A,D ORA E ORA B JNZ
        if not (d or e or b):
            t += f["shiftr.fast.take"]
            while True:
                if not left:
                    return t + f["shiftr.fast.done"], c, d, e, b   # DCR L, RZ taken
                left -= 1
                cy, c = c & 1, c >> 1
                t += f["shiftr.fast.bit"]        # DCR RZ RAR MOV JNC
                if cy:                           # a one fell out: JMP SHFTC, go on slowly
                    d, e, b = 0x80 | (d >> 1), ((d & 1) << 7) | (e >> 1), \
                        ((e & 1) << 7) | (b >> 1)
                    t += f["shiftr.fast.out"]
                    break
    t += f["shiftr.bit"] * left + f["shiftr.end"]   # per bit, XRA DCR RZ to finish
    v = ((c << 24) | (d << 16) | (e << 8) | b) >> left
    return t, v >> 24, (v >> 16) & 0xFF, (v >> 8) & 0xFF, v & 0xFF


def _fadd(arg, fac, fast: bool):
    """FADD: FAC := arg (registers) + FAC -> (T, result bytes)."""
    f = FADD
    t = f["reg.test"]                            # MOV A,B ORA A RZ
    if not arg[3]:
        return t + f["reg.zero"], fac
    t += f["fac.test"]                           # LDA FAC ORA A JZ
    if not fac[3]:
        return t + _MOVFR, arg
    t += f["compare"]                            # SUB B JNC
    if fac[3] < arg[3]:
        t += _SWAP
        arg, fac = fac, arg
    n = fac[3] - arg[3]
    t += f["range"]                              # CPI 25
    if n >= 25:
        return t + f["far"], fac
    t += f["call.shiftr"] + _UNPACK              # RNC PUSH CALL UNPACK MOV POP CALL SHIFTR
    exp = fac[3]
    neg = bool(fac[2] & 0x80)
    ts, c, d, e, b = _shiftr(n, arg[2] | 0x80, arg[1], arg[0], fast)
    t += ts + f["signs"]                         # MOV ORA LXI JP
    big = ((fac[2] | 0x80) << 16) | (fac[1] << 8) | fac[0]
    if (arg[2] ^ fac[2]) & 0x80 == 0:            # like signs: FADDA
        t += f["like.add"]
        s = big + ((c << 16) | (d << 8) | e)
        if s >> 24:                              # carry: bump exponent, SHRADD one
            t += f["like.carry"]
            exp += 1
            b = ((s & 1) << 7) | (b >> 1)
            s >>= 1
        c, d, e = s >> 16, (s >> 8) & 0xFF, s & 0xFF
    else:                                        # FADD3 then NORMAL
        t += f["unlike.sub"]
        r = (big << 8) - ((c << 24) | (d << 16) | (e << 8) | b)
        if r < 0:
            t += f["unlike.negr"]                # CC NEGR taken
            r, neg = -r, not neg
        else:
            t += f["unlike.pos"]
        t, exp, r = _normal(t + f["normal.entry"], exp, r & 0xFFFFFFFF)
        if r is None:
            return t, (0, 0, 0, 0)
        c, d, e, b = r >> 24, (r >> 16) & 0xFF, (r >> 8) & 0xFF, r & 0xFF
    t += f["round"]                              # ROUND + MOVFR, no round-up
    if b & 0x80:                                 # CM ROUNDA taken
        t += f["round.up"]
        m = ((c << 16) | (d << 8) | e) + 1
        t += (f["round.carry1"] if e != 0xFF else f["round.carry2"] if d != 0xFF else
              f["round.carry3"] if c != 0xFF else f["round.carry4"])
        if m >> 24:
            m, exp = 0x800000, exp + 1
        c, d, e = m >> 16, (m >> 8) & 0xFF, m & 0xFF
    return t, (e, d, (c & 0x7F) | (0x80 if neg else 0), exp)


def _normal(t: int, exp: int, r: int):
    """NORMAL on the 32-bit c,d,e,b -> (T, exponent, r or None for zero)."""
    f = FADD
    sh = 0
    while True:                                  # NORM1: whole zero bytes first
        t += f["normal.byte.test"]
        if r >> 24:
            break
        t += f["normal.byte"]
        r = (r << 8) & 0xFFFFFFFF
        sh -= 8
        if sh == -32:
            return t + f["normal.zero"], 0, None
    while not r & 0x80000000:                    # NORM3 JP NORM2
        t += f["normal.bit.test"]
        if not r & 0xFFFFFF:                     # small int: only c is set
            c = r >> 24
            k = 8 - c.bit_length()
            t += (f["normal.small"] + f["normal.small.bit"] * (k + 1) +
                  f["normal.small.end"])
            sh -= k
            r = ((c << k) << 24) | (r & 0xFFFFFF)
            break
        t += f["normal.bit"]
        sh -= 1
        r = (r << 1) & 0xFFFFFFFF
    else:
        t += f["normal.end"]
    t += f["normal.done"]                        # NORM3A
    if sh:
        t += f["normal.exp"]
        exp += sh
        if exp <= 0:
            return t + f["normal.zero"], 0, None
    return t, exp, r


def _fcomp(arg, fac):
    """MBASIC FCOMP of arg (registers) with FAC -> (T, -1 FAC<arg / 0 / 1 FAC>arg)."""
    def fcomps(a, t):                            # CMA RAL SBB A RNZ [INR A RET]
        return (t + 23, -1) if not a & 0x80 else (t + 32, 1)
    t = 19
    if not arg[3]:                               # JZ SIGN: the answer is FAC's sign
        s = 0 if not fac[3] else (-1 if fac[2] & 0x80 else 1)
        return t + _SIGN[s], s
    t += 38                                      # LXI PUSH CALL SIGN
    if not fac[3]:
        return fcomps(arg[2], t + _SIGN[0] + 16)
    t += _SIGN[-1 if fac[2] & 0x80 else 1] + 32
    if (arg[2] ^ fac[2]) & 0x80:                 # RM: signs differ
        return fcomps(arg[2], t + 11)
    t += 22 + 17
    for x, y in ((arg[3], fac[3]), (arg[2], fac[2]), (arg[1], fac[1]), (arg[0], fac[0])):
        if x != y:                               # RNZ, FCOMPD RAR XRA C RET
            return fcomps(((x < y) << 7) ^ arg[2], t + 29)
        t += 22
    return t + 13, 0                             # RNZ, POP POP RET


_BCMP_BYTE = 44      # FITTED: BASCOM compare, per byte reached (exp, HO, MO, LO)


_BCMP_EQUAL = 174    # FITTED: equal operands (4 bytes gone through), see _bcomp


def _bcomp(arg, fac):
    """BASCOM runtime compare, relative to 'exponents differ' -> (T, result).
    Equal operands cost 174 T (= 4*44 - 2): looptotal.csv only ties the FOR's equal case
    to the NEXT's (count 1 against the rest); with 174 the looptotal and costs.csv
    harnesses agree with no offset (as they do exactly for integer loops), and SQBODE's
    period spread (70 T = 28 T of NEXT I values + the 3-against-3 equal compare) needs it.
    Different signs or a zero are charged as exponent-differ (not measured)."""
    for k, (x, y) in enumerate(((arg[3], fac[3]), (arg[2], fac[2]),
                                (arg[1], fac[1]), (arg[0], fac[0]))):
        if x != y:
            if k == 0 or (arg[2] ^ fac[2]) & 0x80:
                return 0, _sign_cmp(arg, fac)
            return _BCMP_BYTE * k, _sign_cmp(arg, fac)
    return _BCMP_EQUAL, 0


def _sign_cmp(arg, fac) -> int:
    a, f = _from_mbf(arg), _from_mbf(fac)
    return (f > a) - (f < a)


def _icomp(final: int, v: int):
    """MBASIC ICOMP of (DE)=final with (HL)=value -> (T, -1 value<final / 0 / 1)."""
    final &= 0xFFFF
    v &= 0xFFFF
    t = 24                                       # MOV A,D XRA H MOV A,H JM
    if (final ^ v) & 0x8000:                     # ICOMPS: the sign of HL decides
        return (t + 19, -1) if v & 0x8000 else (t + 28, 1)
    if (final ^ v) & 0xFF00:                     # CMP D JNZ SIGNJ: JMP SIGNS
        t += 24
        res = -1 if (v >> 8) < (final >> 8) else 1
    else:
        t += 23                                  # CMP D JNZ MOV A,L SUB E
        if (final & 0xFF) == (v & 0xFF):
            return t + 11, 0
        t += 15                                  # RZ JMP SIGNS
        res = -1 if (v & 0xFF) < (final & 0xFF) else 1
    return t + (15 if res < 0 else 24), res


_HALF = _mbf(0.5)


def _frcint_mbasic(x: float) -> int:
    """Value-dependent part of FRCINT: FADDH (FADD .5, fast SHIFTR), QINT's SHIFTR."""
    t, r = _fadd(_HALF, _mbf(x), True)
    if r[3] and r[3] < 0x98:
        t += _shiftr(0x98 - r[3], r[2] | 0x80, r[1], r[0], True)[0]
    return t + (28 if x + 0.5 < 0 else 0)        # FRCI3A complements a negative


_Q1, _Q2, _QBYTE = 33, 52, 24   # FITTED: BASCOM 16-bit shift, per bit (1 / 2 bytes), skip


def _cint_bascom(x: float) -> int:
    """Value-dependent part of BASCOM's CINT: FADDH with its FADD, then a 16-bit shift."""
    t, r = _fadd(_HALF, _mbf(x), False)
    k = min(max(r[3] - 0x80, 0), 16) if r[3] else 0
    return t + (_QBYTE + _Q1 * (8 - k) if k <= 8 else _Q2 * (16 - k))


# --------------------------------------------------------------------------- glue
# (FOR glue, NEXT continuing glue, NEXT exit glue), fitted as described above.
_K = {
    ("mbasic", "sng"): (13263, 2873, 2871),
    ("mbasic", "int"): (12680, 2649, 2647),
    ("bascom", "sng"): (1419, 1931, 1924),
    ("bascom", "int"): (1655, 129, 129),
}

# The looptotal.csv program differs from the costs.csv one (empty loop body, its own
# variable table), so in MBASIC a whole loop there costs this much more, once (fitted):
# FOR's NXTSCN scans the body text for the matching NEXT and PTRGET searches the
# variable table linearly, both depend on the program's layout.  BASCOM: none.
LOOPTOTAL_LAYOUT = {("mbasic", "sng"): -2918, ("mbasic", "int"): -2768,
                    ("bascom", "sng"): 0, ("bascom", "int"): 0}
# ... and its first loop (count 1) costs this much more again in MBASIC only: most
# likely PTRGET creating the loop variable on its first use (BASCOM allocates at
# compile time).  Not a FOR/NEXT cost.
FIRST_RUN = {("mbasic", "sng"): 1375, ("mbasic", "int"): 1225,
             ("bascom", "sng"): 0, ("bascom", "int"): 0}


def _sgn(x) -> int:
    return (x > 0) - (x < 0)


def _as_int(v) -> int:
    return v if isinstance(v, int) else cint_s(float(v))


def _check(dialect: str, type_: str):
    if (dialect, type_) not in _K:
        raise ValueError(f"no FOR/NEXT cost for {dialect!r} {type_!r}")


# --------------------------------------------------------------------------- API

def next_cost(dialect: str, type_: str, before, step, limit) -> int:
    """T-states of one NEXT whose index is ``before`` (before the step is added).
    Continues or exits as the real NEXT does: exit when sign(new - limit) == sign(step).
    Single values are exact MBF singles (Python floats); integers are Python ints."""
    _check(dialect, type_)
    _, kc, kx = _K[dialect, type_]
    if type_ == "int":
        if dialect == "bascom":
            return 129
        new = before + step
        t, res = _icomp(limit, new)
        return t + (kx if res == _sgn(step) else kc)
    if dialect == "mbasic":
        t, new = _fadd(_mbf(before), _mbf(step), True)
        tc, res = _fcomp(_mbf(limit), new)
    else:
        t, new = _fadd(_mbf(step), _mbf(before), False)
        tc, res = _bcomp(_mbf(limit), new)
    return t + tc + (kx if res == _sgn(step) else kc)


def for_setup_cost(dialect: str, type_: str, start, limit, step=1) -> int:
    """T-states of ``FOR I = start TO limit [STEP step]`` up to its first body statement
    (as measured: start a literal integer, limit a single variable, no STEP clause).
    An integer loop converts a float (single) limit with CINT, charged by value; an int
    limit is charged as if it were that float.  A zero-trip FOR is charged like one that
    enters (the skip to after NEXT is not measured)."""
    _check(dialect, type_)
    kf = _K[dialect, type_][0]
    if type_ == "int":
        lim = float(limit)
        if dialect == "bascom":
            return kf + _cint_bascom(lim)
        return kf + _frcint_mbasic(lim) + _icomp(cint_s(lim), _as_int(start))[0]
    if dialect == "mbasic":
        return kf + _fcomp(_mbf(limit), _mbf(float(start)))[0]
    return kf + _bcomp(_mbf(limit), _mbf(float(start)))[0]


# --------------------------------------------------------------------------- fast forms
# STEP 1 with integer-valued singles (delay loops): the FADD path depends only on the
# shift count n = exponent(index) - 81H and on the carry into a new exponent, the
# compare only on which byte first differs and the sign.  Both parts are tabulated at
# the first such NEXT (not at import: start-up) from the exact path functions above;
# next_cost checks them in the tests.
_TWO23 = 1 << 23


def _tables(dialect: str):
    fast = dialect == "mbasic"
    one = _mbf(1.0)
    add = []
    for n in range(23):                          # [no carry, carry] for each shift count
        pair = []
        for v in (1 << n, (2 << n) - 1):        # n = 0: both 1, which carries
            a, b = (_mbf(float(v)), one) if fast else (one, _mbf(float(v)))
            pair.append(_fadd(a, b, fast)[0])
        add.append(tuple(pair))
    cmp_ = {}
    comp = _fcomp if fast else _bcomp
    for lim, v in ((100, 3), (100, 300), (100, 90), (100, 110), (602, 601), (602, 603),
                   (65601, 65600), (65600, 65601)):
        t, res = comp(_mbf(float(lim)), _mbf(float(v)))
        cmp_[_where(v, lim), res] = t
    cmp_[4, 0] = comp(_mbf(5.0), _mbf(5.0))[0]
    return add, cmp_



def _where(new: int, lim: int) -> int:
    """First differing MBF byte of two positive integers < 2**24: 0 exp .. 3 lo, 4 equal."""
    bl = new.bit_length()
    if bl != lim.bit_length():
        return 0
    x = (new ^ lim) << (24 - bl)
    return 1 if x >> 16 else 2 if x >> 8 else 3 if x else 4


_FAST: dict = {}       # dialect -> _tables(dialect), made at the first STEP 1 NEXT


def _step1(dialect: str, before: float, limit: float) -> int:
    if not (1.0 <= before < _TWO23 and before.is_integer()
            and 1.0 <= limit < 16777216.0 and limit.is_integer()):
        return next_cost(dialect, "sng", before, 1.0, limit)
    fast = _FAST.get(dialect)
    if fast is None:
        fast = _FAST[dialect] = _tables(dialect)
    add, cmp_ = fast
    b, lim = int(before), int(limit)
    new = b + 1
    res = (new > lim) - (new < lim)
    _, kc, kx = _K[dialect, "sng"]
    return add[b.bit_length() - 1][not new & b] + cmp_[_where(new, lim), res] + \
        (kx if res == 1 else kc)


# A delay loop repeats the same (index, limit) pairs, so a memo answers most NEXTs with
# one dict lookup.  Bounded: cleared when it grows past _MEMO_MAX.
_MEMO_MAX = 1 << 16
_memo = {"mbasic": {}, "bascom": {}}
_imemo = {"mbasic": {}, "bascom": {}}


def next_cost_sng_step1(dialect: str, before: float, limit: float) -> int:
    """next_cost(dialect, 'sng', before, 1.0, limit), tabulated and memoised."""
    memo = _memo[dialect]
    key = (before, limit)
    t = memo.get(key)
    if t is None:
        if len(memo) >= _MEMO_MAX:
            memo.clear()
        t = memo[key] = _step1(dialect, before, limit)
    return t


def next_cost_int_step1(dialect: str, before: int, limit: int) -> int:
    """next_cost(dialect, 'int', before, 1, limit), memoised (BASCOM: always 129)."""
    if dialect == "bascom":
        return 129
    memo = _imemo[dialect]
    key = (before, limit)
    t = memo.get(key)
    if t is None:
        if len(memo) >= _MEMO_MAX:
            memo.clear()
        t = memo[key] = next_cost(dialect, "int", before, 1, limit)
    return t


def _run_end(b: int, lim: int) -> int:
    """The last index value from ``b`` on for which a STEP 1 NEXT costs what it costs
    at ``b``: the cost depends only on the band of b, the carry into a new power of
    two, the first MBF byte in which b+1 and the limit differ, and their order."""
    new = b + 1
    bl = b.bit_length()
    if new >> bl:                                 # b = 2^bl - 1: the carry, one value
        return b
    hi = (1 << bl) - 2                            # the band without its carry point
    if new >= lim:                                # equal, or the exit: one value each
        return b
    hi = min(hi, lim - 2)
    lbl = lim.bit_length()
    if bl != lbl:                                 # exponents differ all through the band
        return hi
    for k in (bl - 8, bl - 16):                   # where b+1 agrees with lim in a byte
        if k <= 0:
            break
        boundary = (lim >> k) << k
        if new < boundary:
            return min(hi, boundary - 2)
    return hi


def sng_step1_counter(dialect: str):
    """A bound ``cost(before, limit)`` for compiled code.

    A delay loop runs through long stretches of index values that all cost the same;
    each limit keeps the stretch it is in (``_run_end``), so a NEXT costs one dict
    lookup and two compares, whatever the loop's length.
    """
    runs: dict = {}
    get = runs.get

    def cost(before: float, limit: float) -> int:
        r = get(limit)
        if r is not None and r[0] <= before <= r[1]:
            return r[2]
        t = next_cost_sng_step1(dialect, before, limit)
        b = int(before)
        if b == before and 1 <= b < _TWO23 and limit.is_integer() and 1 <= limit < 16777216:
            if len(runs) > 64:
                runs.clear()
            runs[limit] = (before, float(_run_end(b, int(limit))), t)
        return t
    return cost
