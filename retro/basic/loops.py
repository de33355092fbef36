"""FOR/NEXT and WHILE/WEND.

Matching is found once, in text order, the way MBASIC scans for it: a FOR's zero-trip
exit goes after the NEXT that closes it textually; WHILE goes past its WEND.  At run
time the FOR entries sit on the control stack with the GOSUB entries, so RETURN drops
the loops begun in a subroutine and NEXT searches down to the nearest GOSUB, as MBASIC
does.  The common case -- the NEXT closes the innermost active loop, the one that
textually matches -- is a few Python lines; anything else takes ``NEXTSLOW``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from . import bascomcost
from . import model as m
from .exprs import NOCONST, CompileFault
from .names import BREAK, BUDGET, CLOCK, STACK
from .statements import charge, expr_cost


@dataclass
class LoopInfo:
    closing: dict = field(default_factory=dict)      # id(For) -> (id(Next), var index)
    guess: dict = field(default_factory=dict)        # (id(Next), var index) -> For
    labelled_nexts: set = field(default_factory=set)
    wrong_next: dict = field(default_factory=dict)   # id(For) -> line of a NEXT naming another
    bad_next: set = field(default_factory=set)       # id(Next) that skipped open FORs
    reused_var: set = field(default_factory=set)     # id(For) inside an open FOR of its variable
    wend_of: dict = field(default_factory=dict)      # id(While) -> Wend
    while_of: dict = field(default_factory=dict)     # id(Wend) -> While
    # MBASIC's own pairing (_mbasic_scan): id(For) -> (Next, var index, line, name)
    mb_closing: dict = field(default_factory=dict)
    mb_guess: dict = field(default_factory=dict)     # (id(Next), var index) -> For


def _all_statements(program: m.Program):
    """(line number, statement) of every statement, in text order."""
    def walk(stmts):
        for s in stmts:
            yield s
            if isinstance(s, m.If):
                for b in (s.then, s.orelse):
                    if isinstance(b, list):
                        yield from walk(b)
    for ln in program.lines:
        for s in walk(ln.statements):
            yield ln.number, s


def _mbasic_scan(info: LoopInfo, stmts: list) -> None:
    """MBASIC's FOR looks ahead in the text for its NEXT by counting alone: each FOR
    counts up, each variable of a NEXT (or a bare NEXT) counts down, and the one that
    brings the count to zero is this FOR's NEXT whatever it names.  The FOR keeps that
    place, and at run time only a NEXT at that place may step the loop (NXTSCN and the
    text-pointer test in NEXT; measured: tests/corpus/lm_nf_*)."""
    for p, (_n, f) in enumerate(stmts):
        if not isinstance(f, m.For):
            continue
        count = 1
        for number, s in stmts[p + 1:]:
            if isinstance(s, m.For):
                count += 1
            elif isinstance(s, m.Next):
                for k, name in enumerate(s.vars or [None]):
                    count -= 1
                    if not count:
                        info.mb_closing[id(f)] = (s, k, number, name)
                        info.mb_guess[(id(s), k)] = f
                        info.labelled_nexts.add(id(s))
                        break
                if not count:
                    break


def match_loops(program: m.Program) -> LoopInfo:
    info = LoopInfo()
    fors: list[m.For] = []
    whiles: list[m.While] = []
    stmts = list(_all_statements(program))
    _mbasic_scan(info, stmts)
    for number, s in stmts:
        if isinstance(s, m.For):
            if any(f.var == s.var for f in fors):
                info.reused_var.add(id(s))
            fors.append(s)
        elif isinstance(s, m.Next):
            names = s.vars or [None]
            for k, name in enumerate(names):
                # BASCOM's pairing: the nearest open FOR of that name closes, the ones
                # inside it are dropped (FN at this NEXT); none of that name: FN, and
                # the open FORs stay open (measured: lm_nested_for, for_next_names_other)
                at = next((i for i in range(len(fors) - 1, -1, -1)
                           if name is None or fors[i].var == name), None)
                if at is None:
                    if name is not None:        # (a bare NEXT with none open: SN)
                        info.bad_next.add(id(s))
                    continue
                for f in fors[at + 1:]:
                    info.wrong_next.setdefault(id(f), number)
                    info.bad_next.add(id(s))
                f = fors[at]
                del fors[at:]
                info.closing[id(f)] = (id(s), k)
                info.guess[(id(s), k)] = f
                info.labelled_nexts.add(id(s))
        elif isinstance(s, m.While):
            whiles.append(s)
        elif isinstance(s, m.Wend) and whiles:
            w = whiles.pop()
            info.wend_of[id(w)] = s
            info.while_of[id(s)] = w
            info.labelled_nexts.add(id(s))
    return info


def _for_names(c, f: m.For) -> dict:
    key = id(f)
    entry = c.for_loops.get(key)
    if entry is None:
        n = len(c.for_loops)
        entry = {"id": f"FS{n}", "lim": f"F{n}_lim", "step": f"F{n}_step", "sgn": f"F{n}_sgn",
                 "body": None, "exit": None}
        c.for_loops[key] = entry
    return entry


def _for(c, s: m.For):
    key, type_ = c.resolve(s.var)
    if type_ == "str" and c.dialect == "bascom":
        raise CompileFault("SN")        # measured: FOR A$=1 TO 5 (b8_ce_for_str)
    if type_ == "str" or (type_ == "dbl" and c.dialect == "mbasic"):
        raise CompileFault("TM")        # BASCOM takes a double index, MBASIC does not
    if c.dialect == "bascom" and id(s) in c.loop_info.reused_var:
        raise CompileFault("FN")        # measured: FOR I inside FOR I is refused
    # loopcost.for_setup_cost covers a literal start and a plain variable limit, as
    # measured; anything more elaborate adds its own expression cost
    extra = 0 if isinstance(s.start, m.Num) else expr_cost(c, s.start)[0]
    extra += 0 if isinstance(s.end, (m.Num, m.Var)) else expr_cost(c, s.end)[0]
    extra += expr_cost(c, s.step)[0] if s.step is not None else 0
    c.em.cost(extra)
    bascomcost.charge_for(c, s, type_)
    names = _for_names(c, s)
    var = c.scalar(key)
    names.update(key=key, var=var, type=type_)
    lim = c.exprs.compile(s.end).const
    names["const_lim"] = lim if type(lim) is int else None
    em = c.em
    c.made(var)
    em.emit(f"{var} = {c.exprs.as_type(s.start, type_)}")
    em.emit(f"{names['lim']} = {c.exprs.as_type(s.end, type_)}")
    one = {"int": "1", "sng": "1.0", "dbl": "TO_D(1)"}[type_]
    step = c.exprs.convert(c.exprs.compile(s.step), type_) if s.step is not None else None
    step_code = step.code if step is not None else one
    em.emit(f"{names['step']} = {step_code}")
    if step is None or step.const is not NOCONST:
        value = 1 if step is None else step.const
        names["const_step"] = value
        names["const_sgn"] = (value > 0) - (value < 0)
        if c.dialect == "bascom" and not value:
            names["const_sgn"] = 1      # BASCOM: STEP 0 counts up (measured: it loops)
        em.emit(f"{names['sgn']} = {names['const_sgn']}")
    else:
        names["const_sgn"] = names["const_step"] = None
        if c.dialect == "bascom":
            em.emit(f"{names['sgn']} = -1 if {names['step']} < 0 else 1")
        else:
            em.emit(f"{names['sgn']} = ({names['step']} > 0) - ({names['step']} < 0)")
    em.flush()
    if type_ == "dbl":
        # no measurement of a double loop: charged as the single loop of its values
        em.emit(f"{CLOCK} += FORCOST('sng', TO_S({var}), TO_S({names['lim']}), "
                f"TO_S({names['step']}))")
    else:
        em.emit(f"{CLOCK} += FORCOST({type_!r}, {var}, {names['lim']}, {names['step']})")
    if c.dialect == "mbasic":
        # MBASIC's FOR looks ahead in the text for its NEXT (measured: the body never
        # runs): none is FOR Without NEXT here; one naming another variable is NEXT
        # without FOR at that NEXT's line
        closing = c.loop_info.mb_closing.get(id(s))
        if closing is None:
            em.flush()
            em.emit("ERR('FN')")
        elif closing[3] is not None and c.resolve(closing[3])[0] != key:
            em.flush()
            em.emit(f"ERR('NF', {closing[2]})")
    else:
        closing = c.loop_info.closing.get(id(s))
    em.emit(f"FORPUSH({names['id']})")
    exit_label = em.new_label()
    names["exit"] = exit_label
    if closing is None:
        if c.dialect == "bascom" and id(s) not in c.loop_info.wrong_next:
            # the compiler finds the unclosed FOR at the end of the program (one a
            # NEXT of another variable skipped was reported at that NEXT)
            c.end_errors.append((None, "FN", ""))
        exit_code = "ERR('FN')"
    else:
        exit_code = str(exit_label)
    em.flush()
    if not (c.dialect == "bascom" and "T" in c.switches):
        # /T (BASIC-80 4.51's conventions): the body runs once before any test
        # (measured: FOR I=1 TO 0 prints I=1, then I is 2)
        em.emit(f"if {_done(names, var)}:")
        em.emit(f"    {STACK}.pop(); return {exit_code}")
    body = em.new_label()
    names["body"] = body
    em.place(body)


def _done(names: dict, var: str) -> str:
    """Python test: has the loop run past its limit (MBASIC: sign(v-lim) == sign(step))?"""
    sgn = names["const_sgn"]
    lim = names["lim"]
    if sgn == 1:
        return f"{var} > {lim}"
    if sgn == -1:
        return f"{var} < {lim}"
    if sgn == 0:
        return f"{var} == {lim}"
    return f"(({var} > {lim}) - ({var} < {lim})) == {names['sgn']}"


def _next(c, s: m.Next):
    names_list = s.vars or [None]
    em = c.em
    guess = c.loop_info.mb_guess if c.dialect == "mbasic" else c.loop_info.guess
    if c.dialect == "bascom" and id(s) in c.loop_info.bad_next:
        # measured (tests/corpus/lm_nested_for): FOR I, FOR J, NEXT I, NEXT J is FN at
        # both NEXTs, and none at the end
        raise CompileFault("FN")
    for k, name in enumerate(names_list):
        f = guess.get((id(s), k))
        entry = c.for_loops.get(id(f)) if f is not None else None
        # MBASIC: only the loop whose FOR found this place may step here
        mine = entry["id"] if entry is not None and c.dialect == "mbasic" else None
        key = c.resolve(name)[0] if name is not None else None
        type_ = entry["type"] if entry else (c.resolve(name)[1] if name else "sng")
        em.flush()
        if (c.dialect == "bascom" and type_ == "int" and entry is not None
                and entry.get("const_lim") is not None
                and type(entry.get("const_step")) is int and entry["const_step"] >= 0
                and entry["const_lim"] == 32767):
            # the compiler tests I% > lim as I% >= lim+1, so FOR I%=1 TO 32767 is
            # refused at its NEXT whatever the step (measured: STEP 5 too), but FOR
            # I%=32760 TO 32766 STEP 2 compiles and wraps round past 32766 for ever
            # (tests/corpus/b6_forint, hung), as does a loop down to -32768
            # (b6_forlim2: no lim-1)
            raise CompileFault("OV")
        if entry is not None and entry.get("body") is not None:
            var = entry["var"]
            add = {"int": "IADD", "sng": "SADD", "dbl": "DADDN"}[type_]
            step = entry["step"]
            em.emit(f"if {STACK} and {STACK}[-1] is {entry['id']}:")
            em.emit(f"    {CLOCK} += {_next_cost_code(c, entry, type_, var)}")
            _emit_step(em, c, type_, var, add, step)
            em.emit(f"    if not ({_done(entry, var)}):")
            em.emit(f"        if {CLOCK} > {BUDGET}: {BREAK}({c.current_line})")
            em.emit(f"        return {entry['body']}")
            em.emit(f"    {STACK}.pop()")
            if c.dialect == "bascom":
                # BASCOM's NEXT is the index's add and a compare with the FOR's limit,
                # whether or not that FOR ran (measured: a GOTO to the NEXT of a loop
                # not begun leaves it with the index past the limit, lm_nf_8; a GOTO
                # back into a finished loop runs it again, goto_into_loop hangs)
                em.emit(f"elif not any(_e is {entry['id']} for _e in {STACK}):")
                _emit_step(em, c, type_, var, add, step)
                em.emit(f"    if not ({_done(entry, var)}):")
                em.emit(f"        if {CLOCK} > {BUDGET}: {BREAK}({c.current_line})")
                em.emit(f"        return {entry['body']}")
            em.emit("else:")
            em.emit(f"    _r = NEXTSLOW({key!r}, {c.current_line}, {mine})")
            em.emit("    if _r is not None: return _r")
        else:
            if c.dialect == "bascom" and not (f is not None
                                              and id(f) in c.loop_info.reused_var):
                # the compiler pairs every NEXT with a FOR; a bare NEXT with none open
                # is a syntax error to it (measured: 20 NEXT gives SN, 20 NEXT I FN)
                raise CompileFault("FN" if name is not None else "SN")
            em.emit(f"_r = NEXTSLOW({key!r}, {c.current_line}, {mine})")
            em.emit("if _r is not None: return _r")
        if f is not None and entry is not None and entry.get("exit") is not None \
                and em.indent == 1:
            em.place(entry["exit"])


def _emit_step(em, c, type_: str, var: str, add: str, step: str) -> None:
    """The NEXT's add, one level in.  A single's is the raw add, redone soft only on a
    fault (as the compiled expressions do): the soft wrapper's Python call was a fifth
    of an empty loop's pass."""
    if type_ == "sng":
        em.emit("    try:")
        em.emit(f"        {var} = R{add}({var}, {step})")
        em.emit("    except MathError:")
        em.emit(f"        {var} = {add}({var}, {step})")
    else:
        em.emit(f"    {var} = {_int_store(c, type_, f'{add}({var}, {step})')}")


def _next_cost_code(c, entry: dict, type_: str, var: str) -> str:
    """Python text of the NEXT's T-states (loopcost.py), from the index before the step."""
    step_one = entry.get("const_step") == 1
    if type_ == "dbl":
        return f"NCG('sng', TO_S({var}), TO_S({entry['step']}), TO_S({entry['lim']}))"
    if type_ == "int" and c.dialect == "bascom":
        return "129"                     # BASCOM's inline integer NEXT: any values
    if step_one and type_ == "sng":
        return f"NC1S({var}, {entry['lim']})"
    if step_one and type_ == "int":
        return f"NC1I({var}, {entry['lim']})"
    return f"NCG({type_!r}, {var}, {entry['step']}, {entry['lim']})"


def _int_store(c, type_: str, code: str) -> str:
    if type_ == "int" and c.dialect == "mbasic":
        return f"TO_I({code})"
    return code


def _while(c, s: m.While):
    em = c.em
    top = em.new_label()
    em.place(top)
    charge(c, "IF", s.cond)
    from .statements import _truth
    wend = c.loop_info.wend_of.get(id(s))
    try:
        cond = _truth(c, s.cond)
    except CompileFault:
        if wend is not None:
            # a refused condition still opens the loop for its WEND (measured: WHILE A$
            # is TM alone, tests/corpus/m6_whilestr)
            c.while_loops[id(wend)] = {"top": top, "exit": em.new_label(),
                                       "k": len(c.while_loops)}
        raise
    if wend is None:
        if c.dialect == "bascom":
            # the compiler finds the unclosed WHILE at the end of the program
            c.end_errors.append((None, "WE", ""))
        else:
            em.flush()
            em.emit("ERR('WH')")    # MBASIC looks for the WEND when the WHILE starts
        exit_code = "ERR('WH')"
    else:
        exit_label = em.new_label()
        c.while_loops[id(wend)] = {"top": top, "exit": exit_label, "k": len(c.while_loops)}
        exit_code = str(exit_label)
        if c.dialect == "mbasic":
            em.flush()
            em.emit(f"WHILEAT_({c.while_loops[id(wend)]['k']})")
    em.flush()
    em.emit(f"if not {cond}: return {exit_code}")


def _wend(c, s: m.Wend):
    info = c.while_loops.get(id(s))
    if info is None:
        if c.dialect == "bascom":
            raise CompileFault("WE")
        c.em.emit("ERR('WE')")
        return
    charge(c, "GOTO")
    if c.dialect == "mbasic":
        c.em.flush()
        c.em.emit(f"WENDAT_({info['k']})")
    c.em.jump(info["top"])
    c.em.place(info["exit"])


# The statements this module compiles (retro/basic/handlers.py gathers the tables).
HANDLERS = {
    m.For: _for,
    m.Next: _next,
    m.While: _while,
    m.Wend: _wend,
}
