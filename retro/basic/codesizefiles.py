"""BASCOM 5.30a's code for the file statements and MID$ =, in bytes (codesize.py's walk).

Read from the listing of a probe of each form (``retro.real.compile_bascom(...,
listing=True)``, the forms of tests/corpus/file_*): the file number and each operand
go to a register (``LXI H``, ``LXI D``, ``LXI B``: 3 bytes each when a constant or a
scalar), then one runtime call::

    OPEN m,#f,n,r   LXI H,n CALL $DKN LXI B,f LXI D,m LXI H,r CALL $DKM     18
    CLOSE #f        LXI H,f CALL $DKC (each file; CLOSE alone: LXI H,0)       6
    (after an OPEN of #f or a CLOSE #f, the next statement's f into HL is
    MOV H,B MOV L,C: 2 bytes)
    FIELD #f,w AS v LXI H,f CALL $FLDA, each field LXI D,v [LXI H,w] CALL $FLDB
                    (the width left out when it is the one before)
    GET/PUT #f,r    LXI D,f LXI H,r CALL $RGT / $RPT                          9
    KILL n          LXI H,n CALL $DKK                                         6
    NAME a AS b     LXI D,a LXI H,b CALL $DKR                                 9
    MID$(A$,s,l)=x  LXI H,x PUSH H LXI B,A$ LXI D,l LXI H,s CALL $MD$A       16
    PRINT #f,...    LXI H,f CALL $PR0C (for CALL $PR0A), then the items
    INPUT #f,...    LXI H,f CALL $IN0B CALL $IPUA DB n, a DB each, each target
    LINE INPUT #f,v LXI H,f CALL $IN0B LXI H,v CALL $LIPA                    12

An operand that is not a constant or a scalar is sized as an expression; such a shape
was not measured and counts in ``guessed``.
"""

from __future__ import annotations

from . import model as m


class FileSizer:
    """The file statements' bytes (mixed into :class:`codesize.Sizer`)."""

    def _reg(self, e) -> int:
        """An operand into a register pair: a constant or a scalar is 3 bytes."""
        if isinstance(e, (m.Num, m.Str, m.Var)):
            self.const(e)
            return 3
        self.guessed += 1
        return self.str_or_int(e) + 1

    def _file(self, e) -> int:
        """The file number into HL: ``MOV H,B MOV L,C`` when BC holds it, as it does
        after an OPEN's ``LXI B,f`` and a CLOSE of it, to the next statement
        (file_append: OPEN ... : PRINT #1; file_close_twice: CLOSE #1: CLOSE #1)."""
        if isinstance(e, m.Num) and self.bc == e.value:
            return 2
        return self._reg(e)

    def s_Open(self, s: m.Open) -> int:
        self.add_const(("str", s.mode.text)) if isinstance(s.mode, m.Str) else None
        regs = [s.name, s.number, s.mode] + ([s.reclen] if s.reclen is not None else [])
        n = sum(self._reg(e) for e in regs) + 3 + 3 + 3 * (s.reclen is None)
        self.bc_next = s.number.value if isinstance(s.number, m.Num) else None
        return n

    def s_Close(self, s: m.Close) -> int:
        if not s.numbers:
            return 6                       # LXI H,0 CALL $DKC
        n = 0
        for e in s.numbers:
            n += self._file(e) + 3
        self.bc_next = self.bc
        return n

    def s_Field(self, s: m.Field) -> int:
        n = self._file(s.number) + 3
        width = None
        for w, target in s.fields:
            n += (3 if self.is_mem(target) else self.address(target)) + 3
            if not (isinstance(w, m.Num) and w.value == width):
                n += self._reg(w)
            width = w.value if isinstance(w, m.Num) else None
        return n

    def s_GetPut(self, s: m.GetPut) -> int:
        if s.record is None:
            self.guessed += 1
            return self._reg(s.number) + 3 + 3
        return self._reg(s.number) + self._reg(s.record) + 3

    def s_Kill(self, s: m.Kill) -> int:
        return self._reg(s.name) + 3

    def s_Rename(self, s: m.Rename) -> int:
        return self._reg(s.old) + self._reg(s.new) + 3

    def s_MidAssign(self, s: m.MidAssign) -> int:
        src = 3 if self.is_mem(s.expr) else self.str_hl(s.expr)
        self.const(s.expr)
        tgt = 3 if self.is_mem(s.target) else self.address(s.target)
        length = 3 if s.length is None else self._reg(s.length)
        start = self._reg(s.start)
        if (isinstance(s.length, m.Num) and isinstance(s.start, m.Num)
                and s.length.value == s.start.value):
            start = 2                      # MOV H,D MOV L,E (b6_midassign's MID$(A$,1,1))
        return src + 1 + tgt + length + start + 3
