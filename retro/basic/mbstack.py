"""MBASIC 5.21's stack: how many bytes each construct takes, and where it runs out.

MBASIC keeps GOSUB and FOR entries and the formula evaluator's pending operators on
the 8080 stack, a block of 512 bytes above the string space (INIT: an eighth of the
free memory, at most 512; ``CLEAR ,,n`` sets it).  Whatever pushes an arbitrary amount
calls GETSTK with C, the 2-byte entries it needs, and GETSTK gives ``Out of memory``
unless SP - 2*C - 2*NUMLEV >= MEMSIZ (NUMLEV = 29, bimisc/bintrp of the reconstructed
5.21 source, avwohl/mbasic2025): GOSUB asks for 3 entries, FOR for 8, and the
formula evaluator (FRMEVL's LPOPER) for 1 at each level it enters: the start of a
formula, each operand after a pending operator, each parenthesis, each function's
argument, each subscript.  So a statement needs, to run, the deepest of its checks:
the bytes pushed above the statement's own stack plus 2*C plus 58.

The bytes, from the source's pushes and checked against the real 5.21 through the
oracle (``retro oracle --dialect mbasic``: GOSUB recursion with one statement a level
under ON ERROR, the depth and ERL at Out of memory, for 276 statements of 40 shapes,
each shape inside 4 to 8 parentheses so that the 6 bytes a parenthesis takes and the 5
of a GOSUB entry pin its need to the byte; tests/corpus/m8_stk*):

- a GOSUB entry 5 bytes (token, line number, text pointer), a FOR entry 19, an
  integer index's too (its limit and step are 2 bytes each, but the entry still
  takes the 4 of a single's step: measured, tests/corpus/m8_fordeep);
- ``ROOM``: 506 bytes are free to the checks at a statement with nothing stacked
  (the 512 less NEWSTT's dummy entry and the stack's bottom);
- a pending operator: its left operand's value (integer 2, single 4, double 8) and 8
  bytes (old precedence, RETAOP, type and operator, APPLOP); ``^`` 10 in all (a single
  and FPWRQ); AND, OR, XOR, EQV, IMP, MOD and ``\\`` 8 (an integer and DANDOR); a
  numeric relation 10 and the value (the relation's bits and DOCMP where RETAOP was);
  a string relation 10; a string ``+`` 4 (CAT evaluates its right operand by EVAL,
  not FRMEVL);
- a parenthesis 6 (EVAL's return, FRMPRN's, LPOPER's precedence), unary minus and NOT
  6 (DOMIN/NOTER call LPOPER), a one-argument function 10 (its number, PARCHK, FRMPRN),
  LEFT$/RIGHT$/MID$ 8 for the string and 12 for the first number after it (2 more
  for MID$'s length), a subscript 18 (2 more for each further one), a user function's
  argument 16 (12 more for each further one: the values kept), its body 10 (a guess,
  not measured apart);
- where a statement's formula starts: LET and FOR 10 (NEWSTT's return, the variable,
  its type, FRMEVL's return, the precedence), WHILE 10, ON 8, IF, PRINT and the rest 6.

Retro checks a statement's need once, before it runs (a PRINT's items each before
it is printed): a statement with several formulas that fails in a later one has
done the earlier ones' work in the real MBASIC, not in retro (an INPUT's or a
LET's target subscripts aside, this is only PRINT USING's items and ON's, FOR's
and MID$'s several formulas).
"""

from __future__ import annotations

from .lazymodel import model as m  # not at a run's start (lazymodel.py)

RESERVE = 58            # 2 * NUMLEV: GETSTK keeps this much below SP free
STACK_SIZE = 512        # INIT's default (an eighth of free memory, at most 512)
BOTTOM = 6              # of it, taken below the first statement's SP
GOSUB_ENTRY = 5
FOR_ENTRY = {"int": 19, "sng": 19}
GOSUB_NEED = 2 + 2 * 3 + RESERVE     # NEWSTT's return, then GETSTK with C=3
FOR_NEED = 2 * 8 + RESERVE           # the FOR's GETSTK with C=8, its text pointer popped
CHECK = 2                            # LPOPER's GETSTK: C=1
CLEAR_LEAST = RESERVE + 20           # CLEAR ,,n with n below this: Out of memory

VALUE = {"int": 2, "sng": 4, "dbl": 8}
# precedences as MBASIC's OPTAB has them: a child of lower precedence was in parentheses
PREC = {"^": 127, "*": 124, "/": 124, "\\": 123, "MOD": 122, "+": 121, "-": 121,
        "=": 100, "<>": 100, "<": 100, ">": 100, "<=": 100, ">=": 100,
        "AND": 70, "OR": 60, "XOR": 50, "EQV": 40, "IMP": 30}
NEG, NOT = 125, 90
RELATIONS = {"=", "<>", "<", ">", "<=", ">="}
LOGIC = {"AND", "OR", "XOR", "EQV", "IMP", "MOD", "\\"}
FUNNY = {"LEFT$", "RIGHT$", "MID$"}
# where a statement's first formula starts (bytes above the statement's SP)
START = {"let": 10, "while": 10, "on": 8, "other": 6}


class Sizer:
    """The stack a statement's formulas need, for one program's types."""

    def __init__(self, resolve, fn_type=None, bodies=None):
        self.resolve = resolve          # name -> (key, type), as the compiler resolves
        self.fn_type = fn_type or (lambda name: "sng")
        self.bodies = bodies or {}      # DEF FN name -> its body
        self.calling: set = set()

    # -- types, as FRMEVL's VALTYP has them after an operand
    def type(self, e) -> str:
        if isinstance(e, m.Num):
            return e.kind
        if isinstance(e, m.Str):
            return "str"
        if isinstance(e, (m.Var, m.Index)):
            try:
                return self.resolve(e.name)[1]
            except Exception:           # a name the compiler refuses: it says so
                return "sng"
        if isinstance(e, m.FnCall):
            return self.fn_type(e.name)
        if isinstance(e, m.Func):
            return "str" if e.name.endswith("$") and e.name not in ("VAL",) else "sng"
        if isinstance(e, m.Unary):
            return "int" if e.op == "NOT" else self.type(e.operand)
        if isinstance(e, m.Binary):
            if e.op in RELATIONS or e.op in LOGIC:
                return "int"
            a, b = self.type(e.left), self.type(e.right)
            if a == "str":
                return "str"
            t = "dbl" if "dbl" in (a, b) else "sng" if "sng" in (a, b) else "int"
            return "sng" if t == "int" and e.op in ("/", "^") else t
        return "sng"

    def pending(self, op: str, left) -> int:
        """Bytes a pending operator leaves on the stack while its right side runs."""
        if op == "^":
            return 10
        if op in LOGIC:
            return 8
        t = self.type(left)
        if t == "str":
            return 10 if op in RELATIONS else 4
        return (10 if op in RELATIONS else 8) + VALUE.get(t, 4)

    # -- the deepest check (bytes above the statement's SP, plus 2*C)
    def formula(self, e, d: int, k: int | None = None) -> int:
        """``e`` (inside ``k`` parentheses, as written if None) evaluated by a FRMEVL
        whose first check is at depth ``d``."""
        if (e.parens if k is None else k) or not isinstance(e, m.Binary):
            return max(d + CHECK, self.eval(e, d + 2, k))
        left = self.formula(e.left, d)
        if e.op == "+" and self.type(e.left) == "str":
            return max(left, self.eval(e.right, d + 4))   # CAT: EVAL, no FRMEVL
        return max(left, self.formula(e.right, d + self.pending(e.op, e.left)))

    def eval(self, e, s: int, k: int | None = None) -> int:
        """``e`` evaluated by EVAL called with its return address at depth ``s``."""
        k = e.parens if k is None else k
        if k:                                     # FRMPRN's return, LPOPER's precedence
            return self.formula(e, s + 4, k - 1)
        if isinstance(e, m.Binary):               # (not written so: salvage's trees)
            return self.formula(e, s + 4, 0)
        if isinstance(e, m.Unary):                # DOMIN, NOTER: LPOPER at their precedence
            return self.formula(e.operand, s + 4)
        if isinstance(e, m.Index):                # each subscript kept while the next runs
            return max((self.formula(x, s + 16 + 2 * i) for i, x in enumerate(e.subscripts)),
                       default=0)
        if isinstance(e, m.FnCall):               # each argument's value kept (8 + 4)
            deepest = max((self.formula(x, s + 14 + 12 * i) for i, x in enumerate(e.args)),
                          default=0)
            body = self.bodies.get(e.name)
            if body is not None and e.name not in self.calling:
                self.calling.add(e.name)          # (a body that calls itself: once)
                try:
                    deepest = max(deepest, self.formula(body, s + 8))
                finally:
                    self.calling.discard(e.name)
            return deepest
        if isinstance(e, m.Func):
            if not e.args:
                return 0
            if e.name in FUNNY:                   # the string's descriptor, then the count
                first = self.formula(e.args[0], s + 6)
                return max([first] + [self.formula(x, s + 10 + 2 * i)
                                      for i, x in enumerate(e.args[1:])])
            return max(self.formula(x, s + 8) for x in e.args)
        return 0                                  # a constant or a simple variable

    def need(self, exprs, start: int) -> int:
        """Free bytes a statement whose formulas ``exprs`` start at ``start`` needs."""
        deepest = max((self.formula(e, start) for e in exprs), default=0)
        return deepest + RESERVE if deepest else 0


def room(stack_size: int = STACK_SIZE) -> int:
    """Bytes free to the checks at a statement with nothing stacked."""
    return stack_size - BOTTOM


def used(stack) -> int:
    """Bytes the GOSUB and FOR entries on retro's stack list take in MBASIC's."""
    return sum(GOSUB_ENTRY if type(e) is int else FOR_ENTRY.get(e.type, 19) for e in stack)


def _exprs(x) -> list:
    """The formulas among a statement's items (PRINT's ('tab', e), lists)."""
    if isinstance(x, m.Expr):
        return [x]
    if isinstance(x, (list, tuple)):
        return [e for y in x for e in _exprs(y)]
    return []


def statement_need(sizer: Sizer, s) -> int:
    """Free bytes statement ``s`` needs for its formulas (0: none it checks)."""
    if isinstance(s, m.Let):
        subs = s.target.subscripts if isinstance(s.target, m.Index) else []
        return max(sizer.need([s.expr], START["let"]), sizer.need(subs, START["let"]))
    if isinstance(s, m.For):
        return max(sizer.need([s.start, s.end], START["let"]),
                   sizer.need(_exprs(s.step), START["let"] + 2))
    if isinstance(s, m.If):
        return sizer.need([s.cond], START["other"])
    if isinstance(s, m.Print):
        return sizer.need(_exprs([s.items, s.using, s.before]), START["other"])
    if isinstance(s, m.OnGoto):
        return sizer.need([s.expr], START["on"])
    if isinstance(s, m.While):
        return sizer.need([s.cond], START["while"])
    if isinstance(s, (m.Poke, m.Out, m.Randomize, m.ErrorStmt, m.Width, m.Wait,
                      m.MidAssign)):
        return sizer.need(_exprs([getattr(s, f) for f in s.__slots__]), START["other"])
    return 0


def quiet_levels(need: int, stack_size: int = STACK_SIZE) -> int:
    """Entries that cannot leave less than ``need`` free, however large (the check's
    fast path; CLEAR's stack size aside, room() is what counts)."""
    return max(0, (room(stack_size) - need) // max(FOR_ENTRY.values()))
