"""A BASCOM single expression as the compiler's code computes it, charged step by step.

BASCOM 5.30a does not compile an expression operation by operation as written.  Its
listings (``BASCOM P,P=P``; the call sequences are kept in
``retro/data/measured/bascom_plans.csv``) show what it emits:

* an operation on two variables (or constants) is one call, ``$FMUA X,Y`` (the A form);
  a computed value and a variable: the value, then ``$FMUC X`` (C: FAC op X) or, for a
  subtract or divide with the variable on the left, ``$BSUG X`` (G: X op FAC); two
  computed operands: the left one, ``$STMA t`` (kept in a temporary), the right one,
  ``$FMUE t`` (E: t op FAC);
* a product of several factors is taken apart: its computed factors first, in order
  (each further one after a ``$STMA``, multiplied by the kept one), then the variables
  (``Y*EXP(S*B)*COS(Y*B+P)`` is COS times EXP, then times Y);
* ``x + (y + z)`` is computed as ``(x + z) + y`` (and the like with subtracts);
* a subexpression of operations on variables that occurs twice in the statement (``S*B``
  and ``Y*B+P`` in TRIDENT2's 180, ``-S`` and ``T-B`` in 330) is computed once and kept
  (``$STMA``); later it is an operand from the temporary, a function's argument from it
  (``LXI H,$FT%+n``), or loaded (``$LTMA``).  Functions are called again each time;
* a negated variable is ``$UMFA X``.

:func:`plan` turns exprcost's tree of a single expression into those steps, and
:func:`run` charges them on the operands' values: each operation by value as
sngcost charges the measured line of its A form (``C=A*B`` ...), less the store, plus
the glue of its form (``rt.PLAN.*`` in ``retro/data/timing.csv``, measured with the
oracle: ``tools/probe_specs/issue19_plans.py``, ``bascom_expr_lines.csv``).  The line
``C = expr`` is then ``LET.sng`` plus the steps.
"""

from __future__ import annotations

from ..numbers import mbf
from . import sngcost, sngfn
from .timing import load

_P = load("bascom")
LET = _P["LET.sng"]
G = {k[len("rt.PLAN."):]: v for k, v in _P.costs.items() if k.startswith("rt.PLAN.")}
_CONST_SUB = _P["rt.EXPR.const.sub"]
_FN_LEAF = sngcost.LINE1 - LET          # a function of a variable: the measured C=F(A)

_ELIGIBLE = ("neg", "add", "sub", "mul", "div")


# ----------------------------------------------------------------------------- plan
def _norm(tree, leaves):
    """exprcost's tree with its leaves named by their text (for equality), ``radd`` an
    add, ``divk`` the divide by the variable then the multiply by the inverse."""
    kind = tree[0]
    if kind == "k":
        return ("k", float(tree[1]))
    if kind == "x":
        return ("x", leaves[tree[1]], tree[1])
    if kind == "neg":
        a = _norm(tree[1], leaves)
        return ("k", -a[1] if a[1] else 0.0) if a[0] == "k" else ("neg", a)
    if kind in ("abs",):
        return ("abs", _norm(tree[1], leaves))
    if kind == "fn":
        return ("fn", tree[1], _norm(tree[2], leaves))
    if kind == "divk":
        return ("mul", ("div", _norm(tree[1], leaves), _norm(tree[2], leaves)),
                ("k", float(tree[4])))
    if kind == "radd":
        kind = "add"
    return (kind, _norm(tree[1], leaves), _norm(tree[2], leaves))


def _key(n):
    """A node without the leaves' indexes (the same variable twice is one operand)."""
    if n[0] == "x":
        return ("x", n[1])
    return tuple(_key(t) if isinstance(t, tuple) else t for t in n)


def _eligible(n) -> bool:
    if n[0] in ("k", "x"):
        return True
    return n[0] in _ELIGIBLE and all(_eligible(t) for t in n[1:])


def _subtrees(n, out):
    if n[0] in ("k", "x"):
        return
    out.append(n)
    for t in n[1:]:
        if isinstance(t, tuple):
            _subtrees(t, out)


def _common(root) -> set:
    """The keys of the subexpressions BASCOM keeps: computed, of operations and
    variables only, met twice, largest first (a part met only inside the kept one's
    occurrences is not kept on its own)."""
    subs: list = []
    _subtrees(root, subs)
    cand = sorted({_key(s) for s in subs if _eligible(s)}, key=lambda k: -len(repr(k)))
    chosen: set = set()

    def count(n, key, inside_later: bool, seen: dict) -> int:
        k = _key(n) if n[0] not in ("k", "x") else None
        later = inside_later
        if k in chosen:
            seen[k] = seen.get(k, 0) + 1
            later = later or seen[k] > 1
        hit = int(k == key and not inside_later)
        for t in n[1:]:
            if isinstance(t, tuple) and t[0] not in ("k", "x"):
                hit += count(t, key, later, seen)
        return hit

    for key in cand:
        if count(root, key, False, {}) >= 2:
            chosen.add(key)
    return chosen


class _Gen:
    def __init__(self, common):
        self.common = common
        self.kept: dict = {}            # key -> temporary
        self.steps: list = []
        self.n = 0

    def temp(self) -> int:
        self.n += 1
        return self.n

    def simple(self, n):
        """The operand a call can name for ``n`` (a variable, a constant, a kept
        value), else None."""
        if n[0] == "x":
            return ("x", n[2])
        if n[0] == "k":
            return n
        t = self.kept.get(_key(n))
        return ("t", t) if t is not None else None

    def gen(self, n) -> None:
        """Steps that leave ``n`` in the FAC."""
        key = _key(n)
        if key in self.kept:
            self.steps.append(("LD", self.kept[key]))
            return
        self.body(n)
        if key in self.common:
            t = self.kept[key] = self.temp()
            self.steps.append(("ST", t))

    def body(self, n) -> None:
        kind, emit = n[0], self.steps.append
        if kind in ("x", "k"):
            raise _Unplanned
        if kind == "neg":
            s = self.simple(n[1])
            if s is not None and s[0] == "x":
                emit(("UM", s))
            else:
                self.gen(n[1])
                emit(("NEG",))
        elif kind == "fn":
            s = self.simple(n[2])
            if s is not None and s[0] != "k":
                emit(("FN", n[1], s))
            else:
                self.gen(n[2])
                emit(("FN", n[1], None))
        elif kind == "abs":
            if self.simple(n[1]) is not None:
                raise _Unplanned
            self.gen(n[1])
            emit(("ABS",))
        elif kind == "mul":
            self.product(n)
        elif kind == "pow":
            a, b = self.simple(n[1]), self.simple(n[2])
            if b is None or b[0] == "t" or (a is not None and a[0] == "t"):
                raise _Unplanned
            if a is not None:
                emit(("A", "pow", a, b))
            else:
                self.gen(n[1])
                emit(("C", "pow", b))
        else:
            if kind in ("add", "sub"):
                n = _rotate(n, self.common)
            elif (kind == "div" and n[1][0] == "mul" and _key(n[1]) not in self.common
                  and n[1][2][0] in ("x", "k") and n[2][0] not in ("x", "k")):
                # (x * y) / R, y a variable and R computed: (x / R) * y
                self.product(("mul", ("div", n[1][1], n[2]), n[1][2]))
                return
            self.binary(n[0], n[1], n[2])

    def binary(self, op, left, right) -> None:
        emit = self.steps.append
        a, b = self.simple(left), self.simple(right)
        if a is not None and b is not None:
            if a[0] != "t" and b[0] != "t":
                emit(("A", op, a, b))
            elif a[0] == "t" and b[0] != "t":
                emit(("LD", a[1]))
                emit(("C", op, b))
            elif op in ("add", "mul") or b[0] == "t":
                emit(("LD", b[1]))
                emit(("E", op, a[1]) if a[0] == "t" else
                     ("C", op, a) if op in ("add", "mul") else ("G", op, a))
            else:
                raise _Unplanned
        elif a is not None:
            self.gen(right)
            if a[0] == "t":
                emit(("E", op, a[1]))
            else:
                emit(("C", op, a) if op in ("add", "mul") else ("G", op, a))
        elif b is not None:
            self.gen(left)
            if b[0] == "t":
                if op not in ("add", "mul"):
                    raise _Unplanned
                emit(("E", op, b[1]))
            else:
                emit(("C", op, b))
        else:
            self.gen(left)
            b = self.simple(right)          # the left one may have kept it
            if b is not None and op in ("add", "mul"):
                emit(("E", op, b[1]))
                return
            t = self.keep()
            self.gen(right)
            emit(("E", op, t))

    def keep(self) -> int:
        """A temporary holding the FAC: the kept one it came from, else a new one."""
        last = self.steps[-1] if self.steps else None
        if last is not None and last[0] in ("ST", "LD"):
            return last[1]
        t = self.temp()
        self.steps.append(("ST", t))
        return t

    def product(self, n) -> None:
        emit = self.steps.append
        factors: list = []
        _factors(n, factors, self.common, self.kept)
        comp = [f for f in factors if self.simple(f) is None]
        simp = [f for f in factors if self.simple(f) is not None]
        if comp:
            self.gen(comp[0])
            for f in comp[1:]:
                t = self.keep()
                self.gen(f)
                emit(("E", "mul", t))
        else:
            ops = [self.simple(f) for f in simp]
            first = next((k for k, s in enumerate(ops) if s[0] == "t"), None)
            if first is None:
                emit(("A", "mul", ops[0], ops[1]))
                simp = simp[2:]
            else:
                emit(("LD", ops[first][1]))
                del simp[first]
        for f in simp:
            s = self.simple(f)
            emit(("E", "mul", s[1]) if s[0] == "t" else ("C", "mul", s))


def _factors(n, out, common, kept):
    """The factors of a product (not through a kept or a to-be-kept product)."""
    for t in n[1:]:
        if t[0] == "mul" and _key(t) not in common and _key(t) not in kept:
            _factors(t, out, common, kept)
        else:
            out.append(t)


def _rotate(n, common):
    """An additive chain as BASCOM orders it: ``x + (y + z)`` as ``(x + z) + y`` (and
    ``x - (y + z)`` as ``(x - z) - y``, ``x + (y - z)`` as ``(x - z) + y``, ``x - (y - z)``
    as ``(x + z) - y``), and ``(x + y) - R``, y a variable and R computed, as
    ``(x - R) + y`` (the computed one first, the variables after it); a kept operand
    stays whole."""
    while True:
        op, left, right = n
        if right[0] in ("add", "sub") and _key(right) not in common:
            rop, y, z = right
            inner = "sub" if (op == "add") != (rop == "add") else "add"
            n = (op, (inner, left, z), y)
        elif (left[0] in ("add", "sub") and _key(left) not in common
              and left[2][0] in ("x", "k") and right[0] not in ("x", "k")):
            lop, x, y = left
            n = (lop, (op, x, right), y)
        else:
            return n


class _Unplanned(Exception):
    pass


def plan(tree, leaves) -> tuple | None:
    """BASCOM's steps for exprcost's tree ``tree`` (over ``leaves``, their texts), or
    None for a shape not planned (exprcost's own charge stays)."""
    root = _norm(tree, leaves)
    if root[0] in ("k", "x"):
        return None
    g = _Gen(_common(root))
    try:
        g.gen(root)
    except _Unplanned:
        return None
    if g.steps and g.steps[-1][0] == "ST" and len(g.steps) > 1:
        g.steps.pop()
    return tuple(g.steps)


# ------------------------------------------------------------------------------ run
_VAL = {"add": mbf.sadd, "sub": mbf.ssub, "mul": mbf.smul, "div": mbf.sdiv}
_add, _mul, _div = sngcost._add_fast, sngcost._mul_fast, sngcost._div_fast


def op(op, fac, reg):
    """(value, T) of ``fac op reg`` charged as the measured line ``C = fac op reg``
    (fac the FAC's operand: the multiply's looped one, the add's accumulator) less the
    store."""
    if op == "pow":
        v, t = sngfn.fn_value_cost("POW", fac, reg)
        return v, t + _FN_LEAF
    if op == "div" and not reg:
        return 0.0, 0
    r = sngcost.soft_result(_VAL[op], fac, reg)
    if op == "add":
        return r, _add(reg, fac, False, r) - LET
    if op == "sub":
        return r, _add(-reg if reg else 0.0, fac, True, r) - LET
    if op == "mul":
        return r, _mul(fac, reg) - LET
    return r, _div(fac, reg, r) - LET


def _arg(s, args, temps):
    return args[s[1]] if s[0] == "x" else s[1] if s[0] == "k" else temps[s[1]]


def run(steps, args) -> tuple[float, int]:
    """(value, T-states) of the steps on the leaves' values ``args``: the line
    ``C = expr`` less ``LET.sng``."""
    fac, t, temps = 0.0, 0, {}
    for s in steps:
        kind = s[0]
        if kind == "A":
            a, b = _arg(s[2], args, temps), _arg(s[3], args, temps)
            fac, c = op(s[1], a, b)
            t += c + (_CONST_SUB if s[1] == "sub" and s[3][0] == "k" else 0)
        elif kind == "C":
            fac, c = op(s[1], fac, _arg(s[2], args, temps))
            t += c + G[f"C.{s[1]}"]
        elif kind == "G":
            m = _arg(s[2], args, temps)
            fac, c = op(s[1], m, fac)
            t += c + G[f"G.{s[1]}"]
        elif kind == "E":
            # the kept value goes to the FAC, the FAC's to the registers (measured:
            # the multiply loops over the kept one, the add has it as accumulator)
            fac, c = op(s[1], temps[s[2]], fac)
            t += c + G[f"E.{s[1]}"]
        elif kind == "ST":
            temps[s[1]] = fac
            t += G["ST"]
        elif kind == "LD":
            fac = temps[s[1]]
            t += G["LD"]
        elif kind == "UM":
            v = _arg(s[1], args, temps)
            fac = -v if v else 0.0
            t += G["UM"]
        elif kind == "NEG":
            fac = -fac if fac else 0.0
            t += G["NEG"]
        elif kind == "FN":
            x = fac if s[2] is None else _arg(s[2], args, temps)
            fac, c = sngfn.fn_value_cost(s[1], x)
            t += c + _FN_LEAF + (G["FN.fac"] if s[2] is None else
                                 G["FN.t"] if s[2][0] == "t" else 0)
        else:                                   # ABS of the FAC
            t += sngcost.abs_cost(fac)
            fac = abs(fac)
    return fac, t


def as_written(steps) -> bool:
    """Do the steps charge what exprcost's operation-by-operation charge does (one A
    form, or a function of a variable): then exprcost's own term stays."""
    return len(steps) == 1 and steps[0][0] in ("A", "FN")



def _operand(o) -> str:
    return f"_{o[1]}" if o[0] == "x" else repr(o[1]) if o[0] == "k" else f"t{o[1]}"


def function_source(name: str, steps, n: int) -> str:
    """The source of ``name(_0, ... _n-1)``: :func:`run`'s T-states for ``steps``, as
    straight-line code (the glue summed into one constant), memoised by the values."""
    params = ", ".join(f"_{k}" for k in range(n))
    key = "".join(f"_{k}, " for k in range(n))
    body, glue = [], 0
    for s in steps:
        kind = s[0]
        if kind == "A":
            body.append(f"f, c = PLOP_({s[1]!r}, {_operand(s[2])}, {_operand(s[3])})")
            body.append("t += c")
            glue += _CONST_SUB if s[1] == "sub" and s[3][0] == "k" else 0
        elif kind in ("C", "G", "E"):
            m = f"t{s[2]}" if kind == "E" else _operand(s[2])
            pair = "f, " + m if kind == "C" else m + ", f"
            body.append(f"f, c = PLOP_({s[1]!r}, {pair})")
            body.append("t += c")
            glue += G[f"{kind}.{s[1]}"]
        elif kind == "ST":
            body.append(f"t{s[1]} = f")
            glue += G["ST"]
        elif kind == "LD":
            body.append(f"f = t{s[1]}")
            glue += G["LD"]
        elif kind == "UM":
            a = _operand(s[1])
            body.append(f"f = -{a} if {a} else 0.0")
            glue += G["UM"]
        elif kind == "NEG":
            body.append("f = -f if f else 0.0")
            glue += G["NEG"]
        elif kind == "FN":
            x = "f" if s[2] is None else _operand(s[2])
            body.append(f"f, c = FNV_({s[1]!r}, {x})")
            body.append("t += c")
            glue += _FN_LEAF + (G["FN.fac"] if s[2] is None else
                                G["FN.t"] if s[2][0] == "t" else 0)
        else:
            body.append("t += ABSC_(f)")
            body.append("f = abs(f)")
    lines = [f"def {name}({params}):",
             f"    _k = ({key})",
             f"    _r = {name}M.get(_k)",
             "    if _r is not None:",
             "        return _r",
             f"    t = {glue}",
             *("    " + x for x in body),
             f"    if len({name}M) > 4096: {name}M.clear()",
             f"    {name}M[_k] = t",
             "    return t",
             f"{name}M = {{}}"]
    return "\n".join(lines) + "\n"
