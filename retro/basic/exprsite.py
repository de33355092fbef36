"""A BASCOM single expression charged by value, evaluated once for its value and its cost.

exprcost.py charges a modelled single expression by a second evaluation, ``T +=
SC_.site(...)``, which runs the expression again on (value, T) pairs.  When the
statement's own value code holds the same expression (the same operations on the same
operands in the same order, as text), this module replaces the two by one: a function
``SQn_`` made with the program computes each operation once, with the raw arithmetic
the value code uses, and adds each operation's cost from the operands it already has.
It gives (value, T-states); the value stands for that text in the value code.

Whatever could make the two differ sends the statement back to the two evaluations
(the exception ``FB_``, or any arithmetic fault, caught where the code is emitted):

* a fault in an operation (the cost side goes on with the fault's value, the value
  side redoes the statement softly);
* a quotient BASCOM keeps where MBASIC's FDIV (the cost side's) flushes it to 0;
* a function whose costed run's value is not the raw function's (a fault inside it);
* ABS of a zero (ABS(-0.0) is -0.0 in the value code, 0.0 on the cost side).
"""

from __future__ import annotations

import re

from .names import CLOCK

# the raw names the value code uses (statements.guarded), by the cost tree's operation
_RAW = {"add": "RSADD", "sub": "RSSUB", "mul": "RSMUL", "div": "RSDIV", "pow": "RPOW",
        "radd": "RSADD"}
_IDENT = re.compile(r"[A-Za-z0-9_]")
_FLUSH = re.compile(rf"^\s*{CLOCK} \+= \d+$")


def value_text(tree, leaves: list[str]) -> str:
    """The raw value code (as exprs.py writes it, R-prefixed as statements.guarded makes
    it) of the operations of ``tree`` as the cost side does them."""
    kind = tree[0]
    if kind == "k":
        return repr(tree[1])
    if kind == "x":
        return leaves[tree[1]]
    if kind == "neg":
        if tree[1][0] == "k":                   # -k: the compiler's constant
            return repr(-tree[1][1] if tree[1][1] else 0.0)
        return f"SNEG({value_text(tree[1], leaves)})"
    if kind == "abs":
        return f"F_ABS({value_text(tree[1], leaves)})"
    if kind == "fn":
        return f"R{tree[1]}({value_text(tree[2], leaves)})"
    if kind == "divk":                          # D/(2*W) as written
        return f"RSDIV({value_text(tree[1], leaves)}, {value_text(tree[3], leaves)})"
    a, b = (value_text(t, leaves) for t in tree[1:])
    if kind == "sub" and tree[2][0] == "k" and tree[2][1] and tree[1][0] != "k":
        # BASCOM folds x - k into x + (-k) (exprs._linear); FSUB is FADD of -k
        return f"RSADD({a}, {-tree[2][1]!r})"
    return f"{_RAW[kind]}({a}, {b})"


class _Gen:
    """The straight-line body of ``SQn_``: each distinct operation once, its cost named
    and added at every place it occurs."""

    def __init__(self, leaves: list[str]):
        self.params: dict[str, str] = {}        # leaf text -> parameter
        self.leaves = leaves
        self.lines: list[str] = []
        self.done: dict = {}                    # subtree -> (value name, its cost names)
        self.n = 0

    def new(self) -> str:
        self.n += 1
        return f"v{self.n}"

    def walk(self, tree) -> tuple[str, list[str], int]:
        """(the value's Python name or literal, cost names, operations less LINE2)."""
        key = self.canon(tree)
        got = self.done.get(key)
        if got is not None:
            return got
        kind = tree[0]
        if kind == "k":
            out = (repr(tree[1]), [], 0)
        elif kind == "x":
            text = self.leaves[tree[1]]
            if text not in self.params:
                self.params[text] = f"_{len(self.params)}"
            out = (self.params[text], [], 0)
        elif kind == "neg":
            if tree[1][0] == "k":
                out = (repr(-tree[1][1] if tree[1][1] else 0.0), [], 0)
            else:
                a, costs, n = self.walk(tree[1])
                v = self.new()
                self.lines.append(f"{v} = SNEG({a})")
                out = (v, costs, n)
        elif kind == "abs":
            a, costs, n = self.walk(tree[1])
            v = self.new()
            self.lines.append(f"if not {a}: raise FB_")
            self.lines.append(f"{v} = F_ABS({a})")
            self.lines.append(f"c{v} = ABSC_({a})")
            out = (v, costs + [f"c{v}"], n)
        elif kind == "divk":
            # a / (2**k * b) as written; charged as a / b, then the quotient times 2**-k
            (a, ca, na), (b, cb, nb) = self.walk(tree[1]), self.walk(tree[2])
            r, cr, nr = self.walk(tree[3])      # its value only: its cost is not BASCOM's
            v = self.new()
            self.lines.append(f"{v} = RSDIV({a}, {r})")
            self.lines.append(f"if not {v} and {a}: raise FB_")
            self.lines.append(f"{v}q = RSDIV({a}, {b})")
            self.lines.append(f"if not {v}q and {a}: raise FB_")
            self.lines.append(f"c{v} = DIVC_({a}, {b}, {v}q) + MULC_({v}q, {tree[4]!r})")
            out = (v, ca + cb + [f"c{v}"], na + nb + 2)
        elif kind == "fn":
            a, costs, n = self.walk(tree[2])
            v = self.new()
            self.lines.append(f"{v}, c{v} = FNB_({tree[1]!r}, R{tree[1]}, {a})")
            out = (v, costs + [f"c{v}"], n)
        else:
            (a, ca, na), (b, cb, nb) = self.walk(tree[1]), self.walk(tree[2])
            v = self.new()
            costs, n = ca + cb, na + nb
            if kind == "pow":
                self.lines.append(f"{v}, c{v} = FNB2_('POW', RPOW, {a}, {b})")
            elif kind == "add":
                self.lines.append(f"{v} = RSADD({a}, {b})")
                self.lines.append(f"c{v} = ADDC_({b}, {a}, False, {v})")
            elif kind == "radd":                # b in the FAC (exprcost._pair)
                self.lines.append(f"{v} = RSADD({a}, {b})")
                self.lines.append(f"c{v} = ADDC_({a}, {b}, False, {v})")
            elif kind == "sub":
                self.lines.append(f"{v} = RSSUB({a}, {b})")
                neg = repr(-float(b) if float(b) else 0.0) if tree[2][0] == "k" else \
                    f"(-{b} if {b} else 0.0)"
                self.lines.append(f"c{v} = ADDC_({neg}, {a}, True, {v})")
            elif kind == "mul":
                self.lines.append(f"{v} = RSMUL({a}, {b})")
                self.lines.append(f"c{v} = MULC_({a}, {b})")
            else:
                self.lines.append(f"{v} = RSDIV({a}, {b})")
                # BASCOM keeps some quotients FDIV flushes (mathb.sdiv_bascom)
                self.lines.append(f"if not {v} and {a}: raise FB_")
                self.lines.append(f"c{v} = DIVC_({a}, {b}, {v})")
            out = (v, costs + [f"c{v}"], n + (kind != "pow"))
        self.done[key] = out
        return out

    def canon(self, tree):
        """``tree`` with its leaves named by their texts (the same variable twice is one
        operand)."""
        if tree[0] == "x":
            return ("x", self.leaves[tree[1]])
        return tuple(self.canon(t) if isinstance(t, tuple) else t for t in tree)


def function_source(name: str, tree, leaves: list[str]) -> tuple[str, list[str]]:
    """(the source of ``name``, the leaves' texts it takes, in order): ``name(...)``
    gives (value, T-states) as ``SC_.site`` charges ``tree`` on those leaves, or raises
    ``MathError`` (``FB_`` among them) when the two evaluations must be kept."""
    g = _Gen(leaves)
    v, costs, n = g.walk(tree)
    params = list(g.params.values())
    total = " + ".join(costs) or "0"
    if n:
        total += f" - {n} * L2_"
    key = f"({''.join(x + ', ' for x in params)})"
    body = [f"def {name}({', '.join(params)}):",
            f"    _k = {key}",
            f"    _r = {name}M.get(_k)",
            "    if _r is not None:",
            "        return _r",
            *("    " + x for x in g.lines),
            f"    _r = {name}M[_k] = ({v}, {total})",
            f"    if len({name}M) > 4096: {name}M.clear(); {name}M[_k] = _r",
            "    return _r",
            f"{name}M = {{}}"]
    return "\n".join(body) + "\n", list(g.params)


def one_pass(c, raw: str, soft: str, temp: str) -> bool:
    """Emit ``temp = `` the value of ``raw`` (its soft form ``soft``) with its by-value
    cost in one evaluation, when the cost term charge() emitted last is an expression
    of it (True); else leave both alone (False)."""
    em = c.em
    site, em.site = em.site, None
    if site is None or c.dialect != "bascom":
        return False
    block, index, indent, term = site
    if block is not em.current or indent != em.indent or index >= len(block) or \
            block[index][0].strip() != f"{CLOCK} += {term}":
        return False
    if not all(_FLUSH.match(text) for text, _ in block[index + 1:]):
        return False            # something between them may look at the clock
    tree, leaves = c.site_trees[term]
    text = value_text(tree, leaves)
    at = [i for i in _find(raw, text) if i == 0 or not _IDENT.match(raw[i - 1])]
    if not at:
        return False
    whole = raw
    for i in reversed(at):
        raw = raw[:i] + "_sv" + raw[i + len(text):]
    name = f"SQ{len(c.site_sources)}_"
    source, args = function_source(name, tree, leaves)
    c.site_sources.append(source)
    del block[index]
    call = f"{name}({''.join(a + ', ' for a in args)})"
    em.emit(f"try:\n    _sv, _st = {call}\nexcept MathError:\n    {CLOCK} += {term}\n"
            f"    try:\n        {temp} = {whole}\n    except MathError:\n"
            f"        {temp} = {soft}\nelse:\n    {CLOCK} += _st")
    if raw == "_sv":
        em.emit(f"    {temp} = _sv")
    else:
        em.emit(f"    try:\n        {temp} = {raw}\n    except MathError:\n"
                f"        {temp} = {soft}")
    return True


def _find(s: str, sub: str) -> list[int]:
    out, i = [], s.find(sub)
    while i >= 0:
        out.append(i)
        i = s.find(sub, i + len(sub))
    return out
