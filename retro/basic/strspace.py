"""MBASIC 5.21's string space: where strings made while the program runs live.

Learnt from MBASIC's string routines (GETSPA, FRETMP, GARBA2 and LET, as the
reconstructed source shows them) and checked with FRE against the real interpreter
(tests/corpus/fre_*, string_space_*, mem_str_*):

* String space grows down from the top of memory into the free bytes; FRE(0) is what
  lies between it and the arrays.  Every string function (``+``, LEFT$, MID$, CHR$,
  STR$, HEX$, STRING$, MKS$ ...) takes its result's length there at once, before it
  lets go of its operands.
* Letting go of an operand (a "temporary") gives its bytes back only when it is the
  lowest string in the space (the last one made).  So ``PRINT LEFT$(A$,3)`` leaves
  nothing behind, but the operands of ``+`` and of LEFT$ always stay as garbage.
* LET keeps a temporary where it is; it copies a string that another variable holds
  (``B$=A$``) and one typed at an INPUT, never a literal of the program (or DATA).  A
  variable's old string stays as garbage.
* When a string does not fit, a garbage collection keeps only the strings variables
  and live temporaries hold; if it still does not fit: ``Out of string space``.
  ``FRE("")`` collects too.

Strings here are Python ``str`` values; what is tracked is only the byte count and
the temporaries still in flight (the entries of ``temps``: [string, length, state]).
"""

from __future__ import annotations

from .errors import BasicError

LIVE, KEPT, FREED = 0, 1, 2


class StringSpace:
    """The bytes MBASIC's string space holds (live strings and garbage)."""

    __slots__ = ("used", "temps", "room", "live", "literals")

    def __init__(self, room, live, literals):
        self.used = 0                 # bytes from the bottom of string space to the top
        self.temps: list[list] = []   # strings made, newest last
        self.room = room              # () -> free bytes (FRE(0)) as things stand
        self.live = live              # () -> bytes the variables' strings hold
        self.literals = literals      # strings of the program text: no string space

    # -- made and let go
    def new(self, s: str) -> str:
        """A string function's result ``s`` takes its bytes (GETSPA)."""
        n = len(s)
        if n:
            if n > self.room():
                self.collect()
                if n > self.room():
                    raise BasicError("OS")
            self.used += n
            self.temps.append([s, n, LIVE])
        return s

    def free(self, s: str, below: bool = False) -> str:
        """A temporary ``s`` is let go (FRETMP): its bytes come back if it is lowest.
        ``below``: the lowest string is the result just made from it, which Python may
        have made the same object (``"" + B$``, a whole LEFT$)."""
        temps = self.temps
        if temps:
            top = temps[-1]
            if not below and top[0] is s and top[2] == LIVE:
                temps.pop()
                self.used -= top[1]
                return s
            for e in reversed(temps[-9:-1] if below else temps[-8:]):
                if e[0] is s and e[2] == LIVE:
                    e[2] = FREED
                    break
        return s

    def keep(self, s: str) -> str:
        """LET of a temporary: the variable keeps the bytes where they are."""
        for e in reversed(self.temps[-8:]):
            if e[0] is s and e[2] == LIVE:
                e[2] = KEPT
                break
        return s

    def copy(self, s: str) -> str:
        """LET of another variable's string: a copy, unless it is the program's text."""
        if s and s not in self.literals:
            self.new(s)
            self.temps[-1][2] = KEPT
        return s

    def typed(self, s: str) -> str:
        """A string read from the console or a file buffer is always copied."""
        if s:
            self.new(s)
            self.temps[-1][2] = KEPT
        return s

    # -- function shapes
    def call(self, fn, mask: int, *args):
        """``fn`` makes a string; the temporaries among ``args`` (bits of ``mask``) are
        let go after (LEFT$, RIGHT$, MID$, ``+``: last operand first)."""
        r = self.new(fn(*args))
        made = bool(r)
        for i in range(len(args) - 1, -1, -1):
            if mask >> i & 1:
                self.free(args[i], made and args[i] is r)
        return r

    def call_first(self, fn, mask: int, *args):
        """As ``call``, but the temporaries are let go first (STRING$ of a string)."""
        for i in range(len(args) - 1, -1, -1):
            if mask >> i & 1:
                self.free(args[i])
        return self.new(fn(*args))

    def use(self, fn, mask: int, *args):
        """``fn`` reads strings and makes none (LEN, ASC, VAL, INSTR, CVS ...)."""
        for i in range(len(args) - 1, -1, -1):
            if mask >> i & 1:
                self.free(args[i])
        return fn(*args)

    def collect(self) -> None:
        """GARBA2: only what variables and live temporaries hold is kept."""
        self.temps = [e for e in self.temps if e[2] == LIVE]
        self.used = self.live() + sum(e[1] for e in self.temps)

    def clear(self) -> None:
        self.used = 0
        self.temps = []
