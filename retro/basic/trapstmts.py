"""Error trapping: ON ERROR GOTO, RESUME, ERROR; ERR and ERL are functions (ops).

With an ON ERROR anywhere in the program, every statement starts a block of its own
(statements.compile_statements), so the runner knows which statement an error left
and where RESUME (that statement) and RESUME NEXT (the one after it) go.  BASCOM
compiles these only with its switches: ON ERROR GOTO and RESUME to a line need /E,
RESUME and RESUME NEXT need /X; it refuses the program otherwise, naming the switch.
"""

from __future__ import annotations

from . import model as m
from .exprs import CompileFault
from .statements import charge


def _needs_switch(c, switch: str) -> None:
    # /X implies /E (BASCOM manual; measured: ON ERROR GOTO compiles under /X alone)
    have = c.switches | ({"E"} if "X" in c.switches else set())
    if c.dialect == "bascom" and switch not in have:
        raise CompileFault("/" + switch)


def _on_error(c, s: m.OnError):
    _needs_switch(c, "E")
    charge(c, "ONERROR")
    if s.target == 0:
        c.em.emit("ONERR_(None)")
        return
    label = c.label_of_line(s.target)
    if label is None:
        if c.dialect == "bascom":
            raise CompileFault("UL", str(s.target))
        c.em.emit("ERR('UL')")
        return
    c.em.emit(f"ONERR_({label})")


def _resume(c, s: m.Resume):
    if not (isinstance(s.target, int) and s.target):
        # RESUME, RESUME 0 and RESUME NEXT need /X; RESUME n does not (BASCOM manual;
        # measured: tests/corpus/lm_strspace compiles its RESUME 60 without /X)
        _needs_switch(c, "X")
    charge(c, "RESUME")
    if isinstance(s.target, int):
        label = c.label_of_line(s.target)
        if label is None:
            if c.dialect == "bascom":
                raise CompileFault("UL", str(s.target))
            # MBASIC leaves the handler first: the Undefined line is trapped again
            # (measured: the real one loops, ON ERROR GOTO 100 with 100 RESUME 999)
            c.em.jump("RESUME_(None)")
            return
        c.em.jump(f"RESUME_({label})")
    else:
        c.em.jump(f"RESUME_({-2 if s.target == 'NEXT' else -1})")


def _error(c, s: m.ErrorStmt):
    charge(c, "ERROR", s.code)
    v = c.exprs.compile(s.code).const
    if c.dialect == "bascom" and type(v) is int and not 0 <= v <= 255:
        raise CompileFault("OV")
    c.em.flush()
    c.em.emit(f"ERROR_({c.exprs.as_type(s.code, 'int')})")


# The statements this module compiles (retro/basic/handlers.py gathers the tables).
HANDLERS = {
    m.OnError: _on_error,
    m.Resume: _resume,
    m.ErrorStmt: _error,
}
