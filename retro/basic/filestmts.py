"""Disk file statements (OPEN, CLOSE, FIELD, GET, PUT, LSET, RSET, KILL, NAME): what
each compiles to and costs.  PRINT #, WRITE # and INPUT # are PRINT, WRITE and INPUT
with a file (statements.py, morestmts.py); the files themselves are files.py."""

from __future__ import annotations

from . import model as m
from .exprs import CompileFault
from .statements import assign, charge, file_number


def _str(c, e) -> str:
    x = c.exprs.compile(e)
    if x.type != "str":
        raise CompileFault("TM")
    return c.exprs.consumed(x)


def _int(c, e) -> str:
    return c.exprs.as_type(e, "int")


def _open(c, s: m.Open):
    charge(c, "FILE.open", s.mode, s.number, s.name, s.reclen)
    reclen = _int(c, s.reclen) if s.reclen is not None else "None"
    c.em.emit(f"FILES.open({_str(c, s.mode)}, {file_number(c, s.number)}, {_str(c, s.name)}, "
              f"{reclen})")


def _close(c, s: m.Close):
    charge(c, "FILE.open", *s.numbers)
    c.em.emit(f"FILES.close([{', '.join(file_number(c, n) for n in s.numbers)}])")


def _kill(c, s: m.Kill):
    charge(c, "FILE.open", s.name)
    c.em.emit(f"FILES.kill({_str(c, s.name)})")


def _chain(c, s: m.Chain):
    """CHAIN [MERGE] name [,line][,ALL][,DELETE a-b]: the run goes on in another program
    (retro/basic/chain.py).  BASCOM's compiler takes only CHAIN name (measured: a line,
    ALL and MERGE are SN)."""
    if s.alone and c.dialect == "bascom":
        raise CompileFault("UC")        # MERGE: no statement BASCOM knows (m8_merge)
    if c.dialect == "bascom" and (s.merge or s.line is not None or s.all or s.delete
                                  or s.keep):
        raise CompileFault("SN")        # measured too: RUN "file",R (m7_runfile2)
    charge(c, "FILE.open", s.name, s.line)
    line = _int(c, s.line) if s.line is not None else "None"
    run = ("keep" if s.keep else True) if s.run else "merge" if s.alone else False
    c.em.emit(f"CHAIN_({_str(c, s.name)}, {line}, {s.all!r}, {s.merge!r}, {s.delete!r}, "
              f"{run!r})")
    if s.run and c.em.indent == 1:
        c.em.reachable = False


def _common(c, s: m.Common):
    """COMMON names what a CHAIN passes on; by itself it does nothing.  The program's
    COMMON variables, in text order, are the constant ``COMMON_`` of its namespace:
    (key, is an array) each.  BASCOM's compiler wants every COMMON before the code (CO;
    measured: DIM, REM, OPTION BASE and COMMON may come first, DATA, an assignment and
    a DEF FN may not: tests/corpus/b8_common_*) and an array in one DIMmed before it
    (CN)."""
    if c.dialect == "bascom":
        before, dims = _statements_before(c, s)
        if any(not isinstance(t, (m.Dim, m.Common, m.DefType, m.Rem, m.OptionBase))
               for t in before):
            raise CompileFault("CO")
        if any(is_array and c.resolve(name)[0] not in dims for name, is_array in s.items):
            raise CompileFault("CN")
    kept = c.constants.setdefault("COMMON_", ())
    c.constants["COMMON_"] = kept + tuple((c.resolve(name)[0], is_array)
                                          for name, is_array in s.items)


def _statements_before(c, s) -> tuple[list, set]:
    """The statements of the program before ``s`` in the text, and the keys of the
    arrays their DIMs name."""
    before, dims = [], set()
    for line in c.program.lines:
        for t in line.statements:
            if t is s:
                return before, dims
            before.append(t)
            if isinstance(t, m.Dim):
                dims.update(c.resolve(name)[0] for name, _bounds in t.arrays)
    return before, dims


def _rename(c, s: m.Rename):
    charge(c, "FILE.open", s.old, s.new)
    c.em.emit(f"FILES.rename({_str(c, s.old)}, {_str(c, s.new)})")


def _field_target(c, target) -> tuple[str, str]:
    """(key, setter) of a FIELD variable: the key names a scalar for LSET/RSET."""
    key, type_ = c.resolve(target.name)
    if type_ != "str":
        raise CompileFault("TM")
    if isinstance(target, m.Var):
        py = c.scalar(key)
        return repr(py), f"lambda _v: SETG_({py!r}, _v)"
    arr = c.array(key)
    subs = [c.exprs.as_type(x, "int") for x in target.subscripts]
    return "None", f"lambda _v, _i=({', '.join(subs)},): {arr}.set(_i, _v)"


def _field(c, s: m.Field):
    charge(c, "FILE.io", s.number, *(w for w, _t in s.fields))
    parts = []
    for width, target in s.fields:
        key, setter = _field_target(c, target)
        parts.append(f"({_int(c, width)}, {key}, {setter})")
    c.em.emit(f"FILES.field({file_number(c, s.number)}, [{', '.join(parts)}])")


def _get_put(c, s: m.GetPut):
    charge(c, "FILE.io", s.number, s.record)
    rec = _int(c, s.record) if s.record is not None else "None"
    c.em.emit(f"FILES.get_put({file_number(c, s.number)}, {rec}, {s.put!r})")


def _lrset(c, s: m.LRSet):
    charge(c, "FILE.io", s.expr)
    key, type_ = c.resolve(s.target.name)
    if type_ != "str":
        raise CompileFault("TM")
    current = c.exprs.compile(s.target).code
    value = _str(c, s.expr)
    name = repr(c.scalar(key)) if isinstance(s.target, m.Var) else "None"
    assign(c, s.target,
           lambda _t: f"FILES.lrset({name}, {current}, {value}, {s.right!r})", c.current_line)


# The statements this module compiles (retro/basic/handlers.py gathers the tables).
HANDLERS = {
    m.Open: _open,
    m.Close: _close,
    m.Kill: _kill,
    m.Chain: _chain,
    m.Common: _common,
    m.Rename: _rename,
    m.Field: _field,
    m.GetPut: _get_put,
    m.LRSet: _lrset,
}
