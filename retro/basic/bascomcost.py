"""BASCOM 5.30a's IF conditions to the T-state: the 8080 code BASCOM compiles for them
and the value-dependent runtime routines they call.

BASCOM compiles integer compares inline (its listing, ``BASCOM P,P=P``), so their cost
is a sum of Intel 8080 datasheet T-states, with a branch that depends on the operands'
signs.  It calls the runtime for the rest; those costs were measured with the oracle
(``retro/data/measured/bascom_if_shapes.csv``, how it was taken in its header) and the
constants live in ``retro/data/timing.csv`` (rows ``rt.*``):

* ``$CINA``, single to integer (an array indexed by a single-precision ``I``): a
  constant for 0, else ``rt.CINA`` plus ``rt.CINA.bit`` per bit of the integer part
  above the first (the runtime shifts the mantissa once per bit);
* ``$ABI``, ABS of an integer: ``rt.ABI`` for a value >= 0, ``rt.ABI.neg`` below;
* ``$EQJA`` / ``$NEJA``, ``IF X = c THEN line`` / ``IF X <> c THEN line`` with a single
  ``X``: the whole line, by where the compare decides (zero, sign, exponent, the
  mantissa, or all four bytes equal);
* ``IF X < c GOTO line`` (TRIDENT2's 340 and 350): the same by path, X a single variable
  or a single expression (its cost as exprcost charges it, then the compare).

The shapes modelled are those of the four listings' IF lines; :func:`charge_if` says
False for any other, and the profile's per-construct costs are used.
"""

from __future__ import annotations

import math

from .lazymodel import model as m
from .names import CLOCK
from .timing import load

_P = load("bascom")
CINA_ZERO, CINA_ONE, CINA_BIT = _P["rt.CINA.zero"], _P["rt.CINA"], _P["rt.CINA.bit"]
ABI_POS, ABI_NEG = _P["rt.ABI"], _P["rt.ABI.neg"]
EQJ = {k: _P[f"rt.EQJA.{k}"] for k in ("eq0", "eq", "x0", "c0", "c0neg", "sign", "explt",
                                        "expgt", "mant")}
NEJ_TAKEN, NEJ_NOT = _P["rt.NEJA.ne"], _P["rt.NEJA.eq"]
EQJ["mant.gt"] = _P["rt.EQJA.mant.gt"]
IFEL_HL, LETEL_K, IFEL_EQ0 = _P["rt.IFEL.hl"], _P["rt.LETEL.k"], _P["rt.IFEL.eq0"]
LTJ = {k[len("rt.LTJA."):]: v for k, v in _P.costs.items() if k.startswith("rt.LTJA.")}

# 8080 datasheet T-states of the instructions BASCOM compiles
LHLD, SHLD, LXI, MOV, MOVM, INX, DAD, RAL, XRA, SUB, JMP, XCHG = (16, 16, 10, 5, 7, 5, 10,
                                                                   4, 4, 4, 10, 4)


def cina(v: float) -> int:
    """$CINA (CALL and RET included): single ``v`` to integer."""
    if v == 0:
        return CINA_ZERO
    e = math.frexp(abs(v))[1] - 1                      # max(0, e) without the builtin's call
    return CINA_ONE + CINA_BIT * (e if e > 0 else 0)


class _CinaByValue(dict):
    """``cina`` of each value seen, kept (it is a function of the value alone): the run's
    ``CINA_`` is this dict's ``__getitem__``, a lookup without a Python call (TEACH
    converts its index I 35,821 times, to 18 values).  At most 4,096 values are kept."""

    __slots__ = ()

    def __missing__(self, v):
        k = cina(v)
        if len(self) < 4096:
            self[v] = k
        return k


def cina_by_value():
    """A run's ``CINA_``: ``cina``, its values kept (``_CinaByValue``)."""
    return _CinaByValue().__getitem__


class _JumpByValue(dict):
    """``sng_compare_jump(x, c, ne)`` of each ``x`` seen for one ``c`` and ``ne`` (a
    function of the value alone), at most 4,096 kept."""

    __slots__ = ("c", "ne")

    def __missing__(self, x):
        k = sng_compare_jump(x, self.c, self.ne)
        if len(self) < 4096:
            self[x] = k
        return k


class _Jumps(dict):
    """A run's ``SCJM_``: ``SCJM_[c, ne]`` is the ``__getitem__`` of that pair's
    ``_JumpByValue``, so each ``IF X = c`` costs two lookups, not a Python call (TEACH
    makes 34,257)."""

    def __missing__(self, key):
        d = _JumpByValue()
        d.c, d.ne = key
        get = self[key] = d.__getitem__
        return get


def jumps_by_value() -> dict:
    return _Jumps()


def abi(v: int) -> int:
    """$ABI (CALL and RET included): ABS of the integer ``v``."""
    return ABI_POS if v >= 0 else ABI_NEG


def sng_compare_jump(x: float, c: float, ne: bool) -> int:
    """The whole line ``IF X = c THEN n`` ($EQJA; ``ne``: ``<>``, $NEJA) for X = x.

    Measured: zero on either side, x below 0 against c above, exponents below, above
    or equal (first mantissa byte differing), and equality.  Both below zero, x above 0
    against c below, and a compare decided in a lower mantissa byte are not measured:
    they take the cost of the measured path of the same kind."""
    if x == c:
        k = EQJ["eq0"] if x == 0 else EQJ["eq"]
    elif x == 0:
        k = EQJ["x0"]
    elif c == 0:
        k = EQJ["c0"] if x > 0 else EQJ["c0neg"]
    elif (x < 0) != (c < 0):
        k = EQJ["sign"]
    else:
        ex, ec = math.frexp(abs(x))[1], math.frexp(abs(c))[1]
        k = EQJ["explt"] if ex < ec else EQJ["expgt"] if ex > ec else \
            EQJ["mant.gt"] if abs(x) > abs(c) else EQJ["mant"]
    if ne:
        k += NEJ_NOT if x == c else NEJ_TAKEN
    return k


def _byte_decided(x: float, c: float) -> int:
    """The mantissa byte (1 high, 2 middle, 3 low) in which x and c first differ, for
    like signs and exponents; 0 when they are equal."""
    mx, mc = (int(abs(math.frexp(v)[0]) * 16777216.0) for v in (x, c))
    for k, shift in ((1, 16), (2, 8), (3, 0)):
        if (mx >> shift) & 0xFF != (mc >> shift) & 0xFF:
            return k
    return 0


def sng_less_jump(x: float, c: float) -> int:
    """The whole line ``IF X < c GOTO n`` (the runtime's compare and jump) for a single
    X = x: by where the compare decides (rt.LTJA.*, measured in
    retro/data/measured/bascom_compare_lines.csv): X zero, the signs, the exponents
    (X below or above c), the mantissa byte that first differs (and which way), or
    equality.  A path not measured takes the measured one of the same kind."""
    if x == c:
        return LTJ["eq.neg"] if x < 0 else LTJ["eq"]
    if x == 0:
        return LTJ["x0"] if c > 0 else LTJ.get("x0.neg", LTJ["x0"])
    if c == 0 or (x < 0) != (c < 0):
        return LTJ["sign"] if x < 0 else LTJ.get("sign.pos", LTJ["sign"])
    ex, ec = math.frexp(abs(x))[1], math.frexp(abs(c))[1]
    less = x < c
    if ex != ec:
        key = "explt" if less else "expgt"
    else:
        key = ("ho", "mo", "lo")[_byte_decided(x, c) - 1] + (".lt" if less else ".gt")
    if x < 0:
        key += ".neg"
    got = LTJ.get(key)
    if got is None:
        got = LTJ.get(key.removesuffix(".neg"))
    if got is None:                 # a lower byte: the byte above it plus a byte's step
        base = key.split(".")[0]
        up = {"lo": "mo", "mo": "ho"}.get(base)
        got = LTJ.get(f"{up}.{'lt' if less else 'gt'}", LTJ["ho.gt"]) + LTJ["byte"]
    return got


def _const(e):
    """The value of a numeric literal (BASCOM folds a unary minus), else None."""
    if isinstance(e, m.Num) and not e.overflow and isinstance(e.value, (int, float)):
        return e.value
    if isinstance(e, m.Unary) and e.op == "-" and _const(e.operand) is not None:
        return -_const(e.operand)
    return None


def _sng_side(c, e) -> bool:
    """A single variable, or a single expression exprcost charges by value."""
    if isinstance(e, m.Var):
        return c.resolve(e.name)[1] == "sng"
    from .exprcost import _type
    return isinstance(e, (m.Binary, m.Func, m.Unary)) and _type(c, e) == "sng"


def _int_var(c, e) -> bool:
    return isinstance(e, m.Var) and c.resolve(e.name)[1] == "int"


def _element(c, e):
    """An integer array element indexed by one single-precision variable: (T-states
    besides $CINA, the subscript's Python text), else None.  LXI H,I! / CALL $CINA /
    DAD H / LXI D,A% / DAD D / MOV E,M / INX H / MOV D,M: the element in DE."""
    if not (isinstance(e, m.Index) and c.resolve(e.name)[1] == "int"
            and len(e.subscripts) == 1 and isinstance(e.subscripts[0], m.Var)
            and c.resolve(e.subscripts[0].name)[1] == "sng"):
        return None
    return LXI + DAD + LXI + DAD + MOVM + INX + MOVM, c.exprs.compile(e.subscripts[0]).code


def _converted(c, sub: str) -> bool:
    """Whether this line has converted the subscript ``sub`` already ($CINA once a
    line: the THEN of TEACH's 2030 reuses the element found for the IF); marks it."""
    seen = c.cina_line
    if seen[0] != c.current_line:
        seen[0], seen[1] = c.current_line, set()
    was = sub in seen[1]
    seen[1].add(sub)
    return was


def _in_hl(c, e):
    """An integer value in HL: (static T, [Python texts of dynamic T], value text)."""
    if _int_var(c, e):
        return LHLD, [], c.exprs.as_type(e, "int")
    el = _element(c, e)
    if el is not None:
        # A%(I) in HL for a compare (the IF of TEACH's 2030-2050), the element's address
        # kept for a THEN that stores to it: rt.IFEL.hl besides $CINA
        sub = el[1]
        return (IFEL_HL, [] if _converted(c, sub) else [f"CINA_({sub})"],
                c.exprs.as_type(e, "int"))
    if (isinstance(e, m.Func) and e.name == "ABS" and len(e.args) == 1
            and isinstance(e.args[0], m.Binary) and e.args[0].op == "-"
            and _int_var(c, e.args[0].left) and _element(c, e.args[0].right)):
        # element in DE, LHLD E%, MOV A,L / SUB E / MOV L,A / MOV A,H / SBB D / MOV H,A,
        # CALL $ABI: the value is never below zero (but for -32768)
        static, sub = _element(c, e.args[0].right)
        diff = c.exprs.as_type(e.args[0], "int")
        return (static + LHLD + 4 * MOV + 2 * SUB + ABI_POS,
                [f"CINA_({sub})", f"({ABI_NEG - ABI_POS} if {diff} < 0 else 0)"],
                c.exprs.as_type(e, "int"))
    return None


# IF B%(I) < 0 AND C%(I) > 0 THEN n (TEACH's 2059), the code BASCOM compiles after
# LXI H,I! / CALL $CINA: DAD H / PUSH H / LXI D,B% / DAD D / MOV E,M / INX H / MOV D,M /
# PUSH D / POP H / DAD H / SBB A / MOV H,A / MOV L,A / SHLD T / POP H / LXI D,C% / DAD D /
# MOV E,M / INX H / MOV D,M / XCHG / MOV A,H / ADD A / JC / CMC / SBB A / MOV H,A /
# MOV L,A / PUSH H / LHLD T / XCHG / POP H / MOV A,H / ANA D / MOV H,A / MOV A,L / ANA E /
# MOV L,A / MOV A,H / ORA L / JNZ; ORA L / SUI 1 before the CMC when C%(I) >= 0
AND_SIGNS = (LXI + DAD + 11 + LXI + DAD + MOVM + INX + MOVM + 11 + 10 + DAD + 4 + 2 * MOV
             + SHLD + 10 + LXI + DAD + MOVM + INX + MOVM + XCHG + MOV + 4 + JMP + 4 + 4
             + 2 * MOV + 11 + LHLD + XCHG + 10 + MOV + 4 + 2 * MOV + 4 + 2 * MOV + 4 + JMP)
AND_SIGNS_NC = 4 + 7


def _and_signs(c, cond):
    """``X%(I) < 0 AND Y%(I) > 0`` with one single subscript I: the subscript's text and
    Y%(I)'s, else None."""
    lt, gt = cond.left, cond.right
    if not (isinstance(lt, m.Binary) and isinstance(gt, m.Binary) and lt.op == "<"
            and gt.op == ">" and type(_const(lt.right)) is int and _const(lt.right) == 0
            and type(_const(gt.right)) is int and _const(gt.right) == 0):
        return None
    a, b = _element(c, lt.left), _element(c, gt.left)
    if a is None or b is None or a[1] != b[1]:
        return None
    return a[1], c.exprs.as_type(gt.left, "int")


def _modelled(c, s: m.If, expr_cost=None):
    cond = s.cond
    if not isinstance(cond, m.Binary):
        return None
    if cond.op == "AND" and isinstance(s.then, int) and s.orelse is None:
        got = _and_signs(c, cond)
        if got is None:
            return None
        sub, second = got
        return AND_SIGNS, [f"CINA_({sub})", f"({AND_SIGNS_NC} if {second} >= 0 else 0)"]
    k = _const(cond.right)
    if (cond.op in ("=", "<>") and isinstance(cond.left, m.Var) and k is not None
            and c.resolve(cond.left.name)[1] == "sng" and isinstance(s.then, int)
            and s.orelse is None):
        x = c.exprs.compile(cond.left).code
        # SCJM_[c, ne](x) is SCJ_(x, c, ne), kept by value (jumps_by_value)
        return 0, [f"SCJM_[{float(k)!r}, {cond.op == '<>'}]({x})"]
    if (cond.op == "<" and k is not None and isinstance(s.then, int) and s.orelse is None
            and _sng_side(c, cond.left)):
        if isinstance(cond.left, m.Var):
            x = c.exprs.compile(cond.left).code
            return 0, [f"SCL_({x}, {float(k)!r})"]
        # IF ABS(M-1) < .001: the expression as a line computes it, then the compare on
        # the value in the FAC (no load; rt.LTJA.fac less than a variable's line)
        from .exprcost import terms
        if expr_cost is None:
            return None
        removed, dyn = terms(c, cond.left)
        if not dyn:
            return None
        x = c.exprs.compile(cond.left).code
        return (expr_cost(c, cond.left)[0] - removed + LTJ["fac"],
                dyn + [f"SCL_({x}, {float(k)!r})"])
    if cond.op not in ("<", ">"):
        return None
    if type(k) is int:
        # LHLD / LXI D,-k(-1) / MOV A,H / RAL / JC (JNC for k < 0): decided by the sign
        # when it differs from k's; else DAD D / DAD H / JC
        left = _in_hl(c, cond.left)
        if left is None:
            return None
        static, dyn, value = left
        static += LXI + MOV + RAL + JMP + JMP
        if isinstance(cond.left, m.Func):          # ABS: never below zero
            static += 0 if k < 0 else DAD + DAD
        else:
            dyn = dyn + [f"({2 * DAD} if ({value} >= 0) == {k >= 0} else 0)"]
        return static, dyn
    el = _element(c, cond.right)
    if _int_var(c, cond.left) and el is not None:
        # element in DE; LHLD / MOV A,D / XRA H / MOV A,D / JM; same signs: MOV A,E /
        # SUB L / MOV A,D / SBB H; RAL / JC
        static, sub = el
        a, b = c.exprs.as_type(cond.left, "int"), c.exprs.as_type(cond.right, "int")
        return (static + LHLD + MOV + XRA + MOV + JMP + RAL + JMP,
                [f"CINA_({sub})", f"({2 * MOV + 2 * SUB} if ({a} < 0) == ({b} < 0) else 0)"])
    return None


def charge_let(c, s: m.Let, type_: str) -> bool:
    """``X = constant``: with a single X BASCOM keeps the constant in memory and moves
    it as it moves a variable (``$FASA``: 313 T, as ``A = B``); with an integer X it is
    LXI H / SHLD, a minus folded into the constant (26 T; bascom_if_shapes.csv's
    ``I=k`` and ``E%=k`` lines; an integer element with constant subscripts too).  True
    when charged."""
    if c.dialect != "bascom":
        return False
    if _add_constant(c, s, type_):
        return True
    k = _const(s.expr)
    if k is None:
        return False
    if isinstance(s.target, m.Index):
        # A%(1) = 91: the element's address is a constant too, LXI H / SHLD as for
        # E% = k (the real TEACH's saved routine, lines 600-818: 26 T each)
        if not (type_ == "int" and type(k) is int
                and all(type(_const(x)) is int for x in s.target.subscripts)):
            return False
    elif not isinstance(s.target, m.Var):
        return False
    if type_ == "sng":
        c.em.cost(_P["LET.sng"] + _P["load.sng"])
    elif type_ == "int" and type(k) is int:
        c.em.cost(_P["LET.int"] + _P["load.const"])
    else:
        return False
    return True


def _add_constant(c, s: m.Let, type_: str) -> bool:
    """``E% = E% - 255`` (TEACH's 3110-3315): LHLD / LXI D,-k / DAD D / SHLD, 52 T;
    ``A%(I) = A%(I) - 255`` after this line's IF found A%(I) (2030-2050): the kept
    address, rt.LETEL.k.  True when charged."""
    e = s.expr
    if not (type_ == "int" and isinstance(e, m.Binary) and e.op in ("+", "-")
            and type(_const(e.right)) is int and e.left == s.target):
        return False
    if _int_var(c, s.target):
        c.em.cost(LHLD + LXI + DAD + SHLD)
        return True
    el = _element(c, s.target)
    if el is None or el[1] not in c.cina_line[1] or c.cina_line[0] != c.current_line:
        return False
    c.em.cost(LETEL_K)
    return True


DBL_FROM_SNG, DBL_TO_SNG = _P["rt.DBL.fromsng"], _P["rt.DBL.tosng"]
DBL_FROM_SNG_HELD = _P["rt.DBL.fromsng.held"]


def _double_parts(c, e) -> tuple[int, int, int]:
    """(single operands of double operations, double constants, single right operands
    converted while a computed left one is held) in ``e``."""
    from .exprcost import _type
    if isinstance(e, m.Num):
        return 0, int(e.kind == "dbl"), 0
    if isinstance(e, m.Unary):
        return _double_parts(c, e.operand)
    if isinstance(e, m.Func):
        got = [_double_parts(c, a) for a in e.args]
        return tuple(sum(x) for x in zip(*got)) if got else (0, 0, 0)
    if not isinstance(e, m.Binary):
        return 0, 0, 0
    a, b = _double_parts(c, e.left), _double_parts(c, e.right)
    conv = held = 0
    if e.op in ("+", "-", "*", "/") and _type(c, e) == "dbl":
        conv = sum(_type(c, x) == "sng" for x in (e.left, e.right))
        held = int(_type(c, e.right) == "sng" and not isinstance(e.left, (m.Var, m.Num)))
    return a[0] + b[0] + conv, a[1] + b[1], a[2] + b[2] + held


def _charge_doubles(c, s: m.Let, type_: str) -> None:
    """A LET with a double expression (TRIDENT2's 150 and 320): each single operand of a
    double operation converted, a double constant loaded as a double variable is, and a
    single target's rounding of the double (rt.DBL.*, bascom_expr_lines.csv)."""
    from .exprcost import _type
    if _type(c, s.expr) != "dbl" and type_ != "dbl":
        return
    conv, consts, held = _double_parts(c, s.expr)
    t = conv * DBL_FROM_SNG + consts * (_P["load.dbl"] - _P["load.const"]) + \
        held * DBL_FROM_SNG_HELD
    if type_ == "sng" and _type(c, s.expr) == "dbl":
        t += DBL_TO_SNG
    if t:
        c.em.cost(t)


def charge_conversion(c, s: m.Let, type_: str) -> None:
    """``Z% = A`` with a single ``A``: $CINT by A's value (sngcost.cint); ``A = Z%``:
    $CSNG by Z%'s (sngcost.csng); the profile charged the load and the store (the
    static loads differ from the measured lines' by what csng/cint take off)."""
    if c.dialect != "bascom":
        return
    _charge_doubles(c, s, type_)
    if not isinstance(s.expr, m.Var):
        return
    source = c.resolve(s.expr.name)[1]
    if type_ == "int" and source == "sng":
        c.em.emit(f"{CLOCK} += CINT_({c.exprs.compile(s.expr).code})")
    elif type_ == "sng" and source == "int":
        # the line A=Z% is LINE1 + csng; the profile charged LET.sng + load.int
        c.em.cost(_P["load.sng"] - _P["load.int"])
        c.em.emit(f"{CLOCK} += CSNG_({c.exprs.compile(s.expr).code})")


def charge_if_eq0(c, s: m.If) -> None:
    """``IF E%(I) = 0`` (or ``<>``) charged by the profile: the compare with zero costs
    rt.IFEL.eq0 less than with another constant."""
    cond = s.cond
    if (c.dialect == "bascom" and isinstance(cond, m.Binary) and cond.op in ("=", "<>")
            and type(_const(cond.right)) is int and _const(cond.right) == 0
            and _element(c, cond.left) is not None):
        c.em.cost(IFEL_EQ0)


def charge_if(c, s: m.If, expr_cost=None) -> bool:
    """Charge a modelled BASCOM IF line's condition (True), or do nothing (False).
    ``expr_cost``: statements.expr_cost (the profile's cost of an expression), for a
    compare whose left side is an expression."""
    if c.dialect != "bascom":
        return False
    got = _modelled(c, s, expr_cost)
    if got is None:
        return False
    static, dyn = got
    c.em.cost(static)
    if dyn:
        c.em.emit(f"{CLOCK} += " + " + ".join(dyn))
    return True


FOR_EXIT, FOR_ZERO, FOR_SIGN = _P["rt.FOR.exit"], _P["rt.FOR.zero"], _P["rt.FOR.sign"]


def for_entry(start: float, limit: float) -> int:
    """``FOR J = start TO limit`` (STEP 1) beyond what loopcost charges: when the loop
    is not entered, the jump past NEXT, and the compare deciding on a zero limit or on
    the signs (loopcost charges it as the exponents differing)."""
    if limit >= start:
        return 0
    return FOR_EXIT + (FOR_ZERO if limit == 0 else FOR_SIGN if (limit < 0) != (start < 0)
                       else 0)


def charge_for(c, s: m.For, type_: str) -> None:
    """BASCOM's FOR beyond loopcost's (measured with a single variable limit): a
    constant limit is not moved (``FOR.constlimit``); an integer limit of a single
    index is converted ($CSNG by its value, sngcost.csng)."""
    if c.dialect != "bascom" or type_ != "sng":
        return
    if s.step is None and isinstance(s.start, m.Num) and isinstance(s.end, (m.Var, m.Index)):
        # a FOR that does not enter: its compare decides on a zero or the sign
        c.em.emit(f"{CLOCK} += FORX_({float(s.start.value)!r}, "
                  f"{c.exprs.as_type(s.end, 'sng')})")
    if isinstance(s.end, m.Num):
        c.em.cost(_P["FOR.constlimit"])
    elif isinstance(s.end, m.Var) and c.resolve(s.end.name)[1] == "int":
        c.em.emit(f"{CLOCK} += CSNG_({c.exprs.as_type(s.end, 'int')})")
    elif _element(c, s.end) is not None:
        # FOR J = 1 TO F%(I): the element's code and $CINA by I (its static cost, as
        # expr_cost charged it, taken back), then $CSNG by the element's value
        static, sub = _element(c, s.end)
        c.em.cost(static - (_P["load.int"] + _P["index.int"] + _P["load.sng"] + _P["op.conv"])
                  + _P["rt.FOR.element"])
        c.em.emit(f"{CLOCK} += CINA_({sub}) + CSNG_({c.exprs.as_type(s.end, 'int')})")
