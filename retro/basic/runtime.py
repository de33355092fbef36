"""Running a compiled program: the namespace its code sees, and how a run ends.

A ``Run`` holds one execution: console, clock (``T``, 8080 T-states, a global of the
compiled code's namespace, which the machine's ``Clock`` is attached to), control stack
``S`` (GOSUB labels and FOR entries together, as on the 8080 stack), DATA pointer, RND
state and the machine it CALLs into.
"""

from __future__ import annotations

from fractions import Fraction
from functools import partial

from ..machine.errors import MachineFault
from ..numbers import fin, mathb, mathfn, mbf
from ..numbers.errors import DivisionByZero, IllegalFunctionCall, MathError, Overflow
from ..record import Record
from . import arrays, memory, ops
from .arrays import BasicArray
from .console import Console, UserBreak
from .errors import (
    BY_NUMBER,
    BasicError,
    BudgetExceeded,
    ChainRequest,
    CommonMismatch,
    InputExhausted,
    NotModelled,
    ProgramEnd,
    ProgramStop,
    WarmBoot,
    error_number,
)
from .files import Files
from .names import BLOCK, BLOCKS, BREAK, BUDGET, CLOCK, END, STACK, builtin
from .program import CompiledProgram

ZERO = {"int": 0, "sng": 0.0, "dbl": Fraction(0), "str": ""}

# The stack (STACK_BYTES): (bytes of a GOSUB entry, bytes of a FOR entry, bytes for them all).
# Measured on the real binaries with tests/corpus/mem_gosub_deep (GOSUB recursion) and
# mem_for_gosub_deep (a FOR and a GOSUB per level), both under ON ERROR: MBASIC 5.21
# says "Out of memory" at the 85th GOSUB and at the 18th level, which 7 bytes per GOSUB
# (5.21's frame) and 26 per FOR of a single give.  BASCOM's FOR loops are inline code
# (no stack) and a GOSUB takes 2 bytes; how many fit depends on the program's layout
# (bascomstr.gosub_levels; 19334 is mem_gosub_deep's, for a program without one).
STACK_BYTES = {"mbasic": (7, 26, 600), "bascom": (1, 0, 19334)}
# MBASIC checks for room (GETSTK) before it pushes, and each check wants its own amount
# left free: a GOSUB 10 bytes, a FOR 26, the expression of the statement a GOSUB goes to
# 12 (so a GOSUB that fits can still fail in the line it goes to).  Fitted to what the
# real 5.21 says in tests/corpus: mem_gosub_deep (85th level), mem_for_deep and
# gosub_deep_recursion_small ("in" the line gone to), mem_for_gosub_deep (18th level)
# and lm_deepfor (a FOR per level: "in" the GOSUB's own line); only the differences
# with the total (600, our own origin) mean anything.
MBASIC_NEED = {"gosub": 10, "for": 26, "expr": 12}


# How a run ended, and the process exit status the command line gives it.
EXIT = {"end": 0, "input": 0, "error": 1, "usage": 2, "budget": 3, "warmboot": 4,
        "unmodelled": 5, "break": 130, "internal": 70}   # 130: ^C (SIGINT), as shells count it


# BASCOM: a RESUME NEXT past the last statement (its "Internal Error - No Line Number")
NO_LINE = "no line number"

# BASCOM: the stack's bottom after CLEAR, the start-up's return into CP/M (an entry
# as a GOSUB's, no block's label)
_CP_M_RETURN = -1

# The names a program may use and still run without the cost model: the clock, its
# budget and ^C, END/STOP, the console's plain printing, the blocks (B0, B1, ...).
_PLAIN = frozenset((CLOCK, BUDGET, BREAK, END, "STOP", "CON", "item", "newline", BLOCKS))


def _global_names(code) -> set[str]:
    """Every name the compiled ``code`` (and the functions in it) loads or stores, the
    blocks' own names (B0, B1 ...) left out."""
    names = {n for n in code.co_names if not (n[:1] == BLOCK and n[1:].isdigit())}
    for c in code.co_consts:
        if hasattr(c, "co_names"):
            names |= _global_names(c)
    return names


class ForState(Record):
    _fields = ("key", "var", "lim", "step", "sgn", "body", "type")

    def __init__(self, key: str, var: str, lim: str, step: str, sgn: str, body: int,
                 type: str):
        self.key, self.var, self.lim, self.step = key, var, lim, step
        self.sgn, self.body, self.type = sgn, body, type


class Outcome(Record):
    _fields = ("how", "line", "message")

    def __init__(self, how: str, line: int | None = None, message: str = ""):
        self.how = how            # a key of EXIT
        self.line = line
        self.message = message

    @property
    def status(self) -> int:
        return EXIT[self.how]


class Run:
    def __init__(self, compiled: CompiledProgram, dialect: str, console: Console,
                 machine=None, max_tstates: int | None = None, drive=None, files=None):
        # Long on purpose: every attribute of a run and every name of its namespace is
        # declared here, once (none appears on the fly).
        self.compiled = compiled
        self.dialect = dialect
        self.con = console
        console.mbasic = dialect == "mbasic"     # MBASIC's OUTDO (console.py)
        self.machine = machine
        self.rnd = mathfn.Rnd()
        self.data_ptr = 0
        self.profile_next = None
        self.harness = None          # see _input: e.g. retro.machine.byhand.Hand
        # error trapping: the handler's label, whether it is running, ERR, ERL, and the
        # statement RESUME goes back to
        self.trap = None
        self.in_trap = False
        self.err_code = None
        self.err = 0
        self.erl = 0
        self.resume_stmt = 0
        self.tron = False
        self.option_base_set = False
        self.files = files if files is not None else Files(drive, dialect)
        self.start = compiled.start_label   # where the run starts (CHAIN's line)
        self.source_text: str | None = None   # the BASIC text, for CHAIN MERGE
        # MBASIC's CLEAR ,top,stack: memory.MBASIC_TOP and _STACK moved by mem_shift bytes
        self.mem_top, self.mem_stack, self.mem_shift = memory.MBASIC_TOP, memory.MBASIC_STACK, 0
        self.pinned: dict[int, tuple] = {}     # VARPTR'd variables: address -> (name, type)
        self.while_depth: dict[int, int] = {}  # MBASIC: WHILE k -> the stack's depth there
        ns: dict = {}
        self.ns = ns
        ns.update(ops.Arith(self._soft_fault, dialect).namespace())
        ns["DADDN"] = ns["DADD"]    # a double FOR's step: loopcost charges its NEXT whole
        for name, fn in ops.FUNCTIONS.items():
            ns[builtin(name)] = fn
        if dialect == "mbasic":
            # VAL of a number too big: MBASIC says Overflow and goes on with the largest
            # double (measured); BASCOM stops there
            ns[builtin("VAL")] = self._val_soft
        else:
            ns[builtin("VAL")] = ops.f_val_bascom
        ns[CLOCK] = 0
        ns[BUDGET] = max_tstates if max_tstates is not None else float("inf")
        ns[STACK] = []
        ns[BREAK], ns[END] = self._brk, self._end
        ns.update(
            MathError=MathError, CON=console, INPUT=self._input, READ=self._read,
            RESTORE_=self._restore, ERR=self._err, STOP=self._stop, RET=self._ret,
            USING=self._using, ONERR_=self._onerr, RESUME_=self._resume,
            ERROR_=self._error_stmt, F_ERR=lambda: self.err, F_ERL=lambda: float(self.erl),
            FILES=self.files, FOUT_=self.files.out, F_EOF=self.files.eof,
            F_LOF=lambda n: float(self.files.lof(n)), F_LOC=lambda n: float(self.files.loc(n)),
            SETG_=ns.__setitem__, MIDSET=ops.mid_set, WQ=ops.write_quote,
            OPTBASE_=self._option_base, TRACE_=self._trace, TRON_=False, WAIT_=self._wait,
            WIDTH_=self._width, VARPTR_=self._varptr, F_USR=self._usr,
            CLEAR_=self._clear, LIST_=self._list, RUN_=self._run_again, NULLS_=self._nulls,
            SLIM=self._stack_levels(compiled),
            STACKFULL=self._stack_full, CHAIN_=self._chain,
            F_LPOS=lambda _x=0: 1,
            WHILEAT_=self._while_at, WENDAT_=self._wend_at,
            ONK=self._onk, FORPUSH=self._forpush, NEXTSLOW=self._nextslow, CALL=self._caller(),
            OUTP=self._out, POKE_=self._poke, RANDOMIZE_=self._randomize, RND=self.rnd.rnd,
            F_PEEK=self._peek, F_INP=self._inp, F_POS=lambda _x=0: console.pos(),
            # FRE: no BASIC heap to measure; the figure BASCOM printed as "Bytes Free"
            F_FRE=self._fre, F_INKEY_S=lambda: "",   # INKEY$: no key is down
            F_INPUT_S=self._input_chars,
        )
        if compiled.code is None:          # made once per program (and kept by the cache)
            compiled.code = compile(compiled.source, "<basic>", "exec")
        # A program that names nothing beyond the plain ones (10 END, PRINT "HI", A=1)
        # neither needs nor imports the cost model and BASCOM's arithmetic below
        # (sngcost, loopcost, dblcost, exprcost, bascomcost, dmathb: 14 M instructions)
        plain = _global_names(compiled.code) <= _PLAIN.union(compiled.scalars)
        if not plain:
            from . import loopcost
            ns.update(FORCOST=partial(loopcost.for_setup_cost, dialect),
                      NCG=partial(loopcost.next_cost, dialect),
                      NC1S=loopcost.sng_step1_counter(dialect),
                      NC1I=partial(loopcost.next_cost_int_step1, dialect))
        ns["WN"] = ops.write_number
        self.strings = None
        arrays.MEMORY.pop("room", None)
        if dialect == "mbasic":
            self._string_space(compiled)
        else:
            self._bascom_strings(compiled)
        if dialect == "bascom" and not plain:   # value-dependent IF costs (bascomcost.py)
            from . import bascomcost, sngcost, sngio
            from .exprcost import SC, one_pass_names
            ns.update(one_pass_names())
            ns.update(CINA_=bascomcost.cina, SCJ_=bascomcost.sng_compare_jump, SC_=SC,
                      SCL_=bascomcost.sng_less_jump, FORX_=bascomcost.for_entry,
                      CSNG_=sngcost.csng, CINT_=sngcost.cint,
                      STRCMP_=sngio.string_compare)
        self.line_starts: list[tuple[int, int]] = []    # (T-state, line): --line-trace
        ns["LT_"] = lambda line, t, starts=self.line_starts: starts.append((t, line))
        if dialect == "bascom" and not plain:
            from ..numbers import dmathb
            from . import dblcost, sngfn
            # BASLIB's double math: it shares the run's doubles (their extension byte)
            doubles = ns["RDDIV"].__self__
            # each divide's cost by its quotient (dblcost.py); the math functions'
            # own divides stay in their profile costs
            ns["RDDIV"] = dblcost.timed(doubles.ddiv, ns)
            ns["RDADD"] = dblcost.timed_add(doubles.dadd, ns)
            ns["RDSUB"] = dblcost.timed_add(doubles.dsub, ns, sub=True)
            soft = ops.Arith(self._soft_fault, dialect).soft2
            ns.update(DDIV=soft(ns["RDDIV"]), DADD=soft(ns["RDADD"]), DSUB=soft(ns["RDSUB"]))
            ns.update({"D" + k: partial(fn, doubles) for k, fn in dmathb.FUNCTIONS.items()})
            ns["DPOW"] = partial(dmathb.dpow, doubles)
            ns.update(ops.bascom_double_effects(doubles))
            # the raw multiply stays MBASIC's (the fast path); on its overflow the
            # guarded code redoes the statement with SMUL, which gives BASCOM's product
            ns.update(SMUL=ops.Arith(self._soft_fault, dialect).soft2(ops.smul_bascom))
            ns.update(SDIV=ops.Arith(self._soft_fault, dialect).soft2(mathb.sdiv_bascom),
                      RSDIV=mathb.sdiv_bascom)
            ns.update(IMOD=ops.imod_bascom, RIMOD=ops.imod_bascom,
                      F_INSTR=ops.f_instr_bascom, F_CONCAT=ops.concat_bascom,
                      F_HEX_S=partial(ops.f_hex, wrap=True),
                      F_OCT_S=partial(ops.f_oct, wrap=True),
                      F_MID_S=ops.f_mid_bascom, F_ABS=ops.f_abs_bascom,
                      # BASCOM: an EXP overflow, a 0^-1 stop the program
                      EXP=ns["REXP"], POW=ns["RPOW"])
            ns.update(sngfn.shared_functions(ns))     # a value the costing computed
        if dialect == "bascom" and "T" in compiled.switches:
            ns.update(TO_I=ops.to_i_floor, F_CINT=ops.to_i_floor)   # /T: INT, not rounding
        if dialect == "bascom" and "D" in compiled.switches:
            checked_ops = ops.bascom_checked_int_ops()
            ns.update(checked_ops)
            ns.update(("R" + k, v) for k, v in checked_ops.items())
        ns.update(compiled.constants)
        for py, type_ in compiled.scalars.items():
            ns[py] = ZERO[type_]
        # MBASIC checks subscripts, BASCOM with /D (BasicArray.checked: who checks)
        checked = "mbasic" if dialect == "mbasic" else "D" in compiled.switches and "bascom"
        arrays.MEMORY["used"] = 0
        for py, (key, type_) in compiled.arrays.items():
            ns[py] = BasicArray(key, type_, ZERO[type_], checked)
        for key, bounds in compiled.static_dims.items():   # BASCOM's, made at compile time
            ns["a" + key].lay_out(bounds)
        for entry in compiled.for_loops.values():
            if "key" in entry:
                ns[entry["id"]] = ForState(entry["key"], entry["var"], entry["lim"],
                                           entry["step"], entry["sgn"], entry["body"],
                                           entry["type"])
                ns[entry["lim"]] = ns[entry["step"]] = ZERO[entry["type"]]
                ns[entry["sgn"]] = 0
        for fn in compiled.functions.values():
            ns[fn.pyname] = self._undefined_fn
        if machine is not None:
            machine.clock.attach(ns)        # the machine's clock counts in ns[CLOCK]
        ns[CLOCK] += compiled.startup       # BRUN's start-up (retro/basic/startup.py)
        self.code = compiled.code
        exec(self.code, ns)

    # ------------------------------------------------------------ the run
    @property
    def tstates(self) -> int:
        return self.ns[CLOCK]

    def _loop(self) -> None:
        blocks = self.ns[BLOCKS]
        b = self.start
        while True:
            try:
                while True:
                    b = blocks[b]()
            except (BasicError, MathError, RecursionError) as exc:
                err = _as_basic_error(exc, self._line_of(exc))
                if self.trap is None or self.in_trap:
                    if err is exc:
                        raise
                    raise err from exc
                b = self._trapped(err, b)

    def run(self) -> Outcome:
        while True:
            try:
                return self._run_once()
            except ChainRequest as req:
                from . import chain
                try:
                    chain.go_on(self, req)
                    continue
                except BasicError as err:     # e.g. the line to start at is not there
                    self._report(err, None)
                    return Outcome("error", None, self._error_text(err, None))
                except NotModelled as nm:
                    self.con.flush()
                    return Outcome("unmodelled", None, str(nm))
                except CommonMismatch:
                    self.files.close_all()
                    self.con.write("COMMON mismatch")   # measured: and the run ends
                    self.con.newline()
                    self.con.flush()
                    return Outcome("end")

    def _run_once(self) -> Outcome:
        for message in self.compiled.load_messages:   # MBASIC's, as it loaded the lines
            self.con.write(message)
            self.con.newline()
        if "LOADSTOP_" in self.compiled.constants:      # the load stopped: nothing runs
            self.con.flush()
            return Outcome("end")
        try:
            self._loop()
        except ProgramEnd as end:
            self._finish(quiet=end.quiet)
            return Outcome("end")
        except ProgramStop as stop:
            self._stopped(stop.line)
            return Outcome("end", stop.line, f"STOP in {stop.line}")
        except UserBreak as brk:              # ^C typed at an INPUT
            self._stopped(brk.line)
            return Outcome("break", brk.line, self._break_text(brk.line))
        except KeyboardInterrupt as exc:      # ^C (SIGINT) while the program ran
            line = self._line_of(exc)
            self.con.ctrl_c(typed=True)
            self._stopped(line)
            return Outcome("break", line, self._break_text(line))
        except InputExhausted as ex:
            self.con.flush()
            line = ex.line if ex.line is not None else self._line_of(ex)
            return Outcome("input", line, f"the input ran out at the INPUT in line {line}")
        except BudgetExceeded as ex:
            self.con.flush()
            return Outcome("budget", ex.line, f"Break in {ex.line}")
        except WarmBoot as wb:
            self.con.flush()
            return Outcome("warmboot", None, str(wb) or "CALL 0: CP/M warm boot")
        except BasicError as err:
            line = err.line if err.line is not None else self._line_of(err)
            self._report(err, line)
            return Outcome("error", line, self._error_text(err, line))
        except ChainRequest:
            raise
        except NotModelled as nm:           # e.g. CHAIN to a tokenized program
            self.con.flush()
            return Outcome("unmodelled", self._line_of(nm), str(nm))
        except BrokenPipeError:
            return Outcome("end", None, "the output was closed")
        except Exception as exc:              # a fault of ours, not of the program
            self.con.flush()
            import traceback  # only for a fault of ours: not at start-up
            return Outcome("internal", self._line_of(exc),
                           "internal error: " + "".join(
                               traceback.format_exception_only(type(exc), exc)).strip())

    def _stopped(self, line: int | None) -> None:
        """STOP, and ^C, which ends a run the same way.  MBASIC 5.21 (STPEND): ``Break
        in NNN``.  BASCOM 5.30a's runtime: a blank line, ``STOP at address HHHH`` and
        another (the real BRUN prints this for a ^C typed at an INPUT, as asked through
        ``retro oracle``)."""
        self.files.close_all()
        if self.dialect == "mbasic":
            self.con.newline_if_needed()
            self.con.write(f"Break in {line}" if line is not None else "Break")
            self.con.newline()
        else:
            self.con.newline()
            self.con.write(f"STOP at address {self.address_of(line, 'STOP'):04X}")
            self.con.newline()
            self.con.newline()
        self.con.flush()

    def _break_text(self, line: int | None) -> str:
        return f"^C: Break in {line}" if line is not None else "^C: Break"

    def _finish(self, quiet: bool = False) -> None:
        self.files.close_all()
        if quiet:
            pass
        elif self.dialect == "bascom":
            self.con.newline()        # the runtime's CRLF when the program ends
        else:
            self.con.newline_if_needed()   # MBASIC's CRLF before "Ok"
        self.con.flush()

    def _line_of(self, exc: BaseException) -> int | None:
        """The BASIC line of the innermost compiled block in the traceback."""
        where = self.compiled.pylines
        line = None
        tb = exc.__traceback__
        while tb is not None:
            code = tb.tb_frame.f_code
            if code.co_filename == "<basic>" and code.co_name.startswith(BLOCK):
                i = tb.tb_lineno - 1
                if 0 <= i < len(where) and where[i]:
                    line = where[i]
            tb = tb.tb_next
        return line

    def address_of(self, line: int | None, code: str = "") -> int:
        """The address BASCOM's runtime prints for an error ``code`` (or ``STOP``) in
        ``line``: the return address of the runtime call that stopped, from the model
        of the linked program's code (retro/basic/erraddr.py; exact where codesize's
        sizes are and the line's first node that can raise the error is the one that
        did).  Without that table (an older cached program), 4000H plus 10H a line."""
        lay = self.compiled.layout or {}
        table = lay.get("errors", {}).get(line)
        if table:
            return table.get(code, table.get(""))
        if line in lay.get("lines", {}):
            return lay["lines"][line]
        lines = self.compiled.lines
        index = lines.index(line) if line in lines else 0
        return 0x4000 + 0x10 * index

    def _error_text(self, err: BasicError, line: int | None) -> str:
        msg = err.message(self.dialect)
        if err.detail == NO_LINE:
            return f"{msg} - No Line Number"
        if self.dialect == "mbasic":
            return f"{msg} in {line}" if line is not None else msg
        if self.compiled.switches & {"D", "E", "X"} and line is not None:
            return f"{msg} at line {line}"     # /D, /E, /X keep the line numbers in the code
        code = BY_NUMBER.get(err.code, err.code) if isinstance(err.code, int) else err.code
        return f"{msg} at address {self.address_of(line, code):04X}"

    def _report(self, err: BasicError, line: int | None) -> None:
        if self.dialect == "bascom":
            self.con.newline()          # the runtime starts its message on a new line
        else:
            self.con.newline_if_needed()
        self.con.write(self._error_text(err, line))
        self.con.newline()
        if self.dialect == "bascom" and err.detail != NO_LINE:
            self.con.newline()          # and ends the program with its CRLF
        self.con.flush()

    def _soft_fault(self, exc: MathError) -> None:
        if self.trap is not None or self.dialect == "bascom":
            # trapped (in the handler too, where it stops the program: measured, a 1/0
            # in the handler is "Division by zero in 110"); and the BASCOM runtime
            # stops at a floating overflow or /0
            raise BasicError("OV" if isinstance(exc, Overflow) else "/0")
        self._print_soft(exc)

    def _print_soft(self, exc: MathError) -> None:
        # where the cursor is, then CR LF (tests/corpus/loop_doubling)
        self.con.write(exc.message)
        self.con.newline()

    # ------------------------------------------------------------ error trapping
    def _trapped(self, err: BasicError, b: int) -> int:
        """An error under ON ERROR GOTO: note ERR, ERL and the statement, go to the handler."""
        owner = self.compiled.owners.get(b)
        entries = self.compiled.stmt_entries
        self.resume_stmt = owner if owner is not None else 0
        line = err.line
        if line is None and owner is not None and owner < len(entries):
            line = entries[owner][1]
        self.err_code = err.code
        self.err = error_number(err.code)
        self.erl = line if line is not None else 65535
        self.in_trap = True
        return self.trap

    def _onerr(self, label) -> None:
        if label is None and self.in_trap:
            # ON ERROR GOTO 0 in the handler: the error stops the program after all
            raise BasicError(self.err_code, self.erl)
        self.trap = label

    def _resume(self, where: int) -> int:
        """RESUME: -1 the statement again, -2 the one after it, else a line's label."""
        if not self.in_trap:
            raise BasicError("RE")
        self.in_trap = False
        if self.dialect == "mbasic":
            self.err = 0       # measured: after RESUME NEXT, ERR is 0 and ERL stays
        if where is None:      # RESUME to a line the program does not have
            raise BasicError("UL")
        if where >= 0:
            return where
        entries = self.compiled.stmt_entries
        k = self.resume_stmt + (1 if where == -2 else 0)
        if k >= len(entries):
            if self.dialect == "bascom":
                # no statement after the last: the runtime finds no line to go on at
                # and stops, untrapped (measured: RESUME NEXT of an RE raised by the
                # program's last statement, tests/corpus/b6_resnoerr)
                self.in_trap = True
                raise BasicError("IE", detail=NO_LINE)
            raise ProgramEnd()
        return entries[k][0]

    def _error_stmt(self, n: int) -> None:
        if n == 0 and self.dialect == "bascom":
            raise BasicError(0)          # the BASCOM runtime: Unprintable Error
        if not 0 < n <= 255:
            raise BasicError("FC")
        raise BasicError(BY_NUMBER.get(n, n))

    # ------------------------------------------------------------ statements' helpers
    def _val_soft(self, text: str):
        try:
            return ops.f_val(text)
        except Overflow as e:
            self._soft_fault(e)
            return -mbf.MAX_D if text.lstrip(" ").startswith("-") else mbf.MAX_D

    def _err(self, code: str, line: int | None = None):
        raise BasicError(code, line)

    def _chain(self, name: str, line, all_: bool, merge: bool, delete) -> None:
        """CHAIN (chain.py, imported only by a program that chains)."""
        from . import chain
        chain.request(self, name, line, all_, merge, delete)

    def _using(self, fmt: str, values: tuple, newline: bool, dest=None) -> None:
        """PRINT USING: the text, or what came out before its error, then the error."""
        from ..numbers import using  # only a program with PRINT USING
        con = dest if dest is not None else self.con
        try:
            text = using.print_using(fmt, values, self.dialect == "bascom")
        except using.UsingError as exc:
            con.write(exc.partial)
            raise BasicError(exc.code) from None
        con.write(text)
        if newline:
            con.newline()

    # -- small statements
    def _option_base(self, base: int) -> None:
        arrays = [v for v in self.ns.values() if isinstance(v, BasicArray)]
        if self.dialect == "mbasic" and (self.option_base_set or
                                         any(a.bounds is not None for a in arrays)):
            raise BasicError("DD")       # MBASIC: once, and before any array exists
        self.option_base_set = True
        for a in arrays:
            a.lo = base

    def _clear(self, top=None, stack=None) -> None:
        """CLEAR: numbers 0, strings empty, arrays gone, files closed.  MBASIC's
        ``top`` and ``stack`` (CLEAR ,top,stack) move what FRE counts."""
        if top is not None:
            self.mem_top = int(top) & 0xFFFF
        if stack is not None:
            self.mem_stack = int(stack)
        self.mem_shift = (self.mem_top - memory.MBASIC_TOP) + (memory.MBASIC_STACK
                                                              - self.mem_stack)
        ns = self.ns
        for py, type_ in self.compiled.scalars.items():
            ns[py] = ZERO[type_]
        for v in ns.values():
            if isinstance(v, BasicArray):
                v.bounds = None
                v.data = []
                v.stray = {}
                v.nbytes = 0
        arrays.MEMORY["used"] = 0             # the arrays' bytes are free again
        self.files.close_all()
        if self.dialect == "bascom":
            for key, bounds in self.compiled.static_dims.items():
                ns["a" + key].lay_out(bounds)   # the compiler's arrays stay, all zero
            self.strings.clear()
            # BASCOM's CLEAR sets the stack afresh: what a RETURN then pops is the
            # start-up's return to CP/M, and the program ends without its final CRLF
            # (measured: CLEAR in a subroutine, tests/corpus/lm_clear2)
            ns[STACK][:] = [_CP_M_RETURN]
        else:
            # MBASIC's CLEAR resets the stack: a RETURN after it has no GOSUB (measured:
            # lm_clear2); and it forgets every DEF FN (m6_clearvars: UF after CLEAR)
            ns[STACK].clear()
            for fn in self.compiled.functions.values():
                ns[fn.pyname] = self._undefined_fn
            if self.strings is not None:
                self.strings.clear()
                self.ns["MADE_"].clear()

    def _list(self, lo: int, hi: int) -> None:
        """LIST in a program: the lines, then the run ends (back at MBASIC's Ok)."""
        from . import lister  # only for a program that lists itself
        for text in lister.listing(self.source_text or "", lo, hi):
            self.con.write(text)
            self.con.newline()
        raise ProgramEnd()

    def _run_again(self, line: int | None) -> None:
        """RUN [line]: the same text again, as CHAIN starts a program but with nothing
        carried over."""
        if self.source_text is None:
            raise ProgramEnd()
        req = ChainRequest(self.source_text, "", line, False, False, None)
        req.restart = True
        raise req

    def _nulls(self, n: int) -> int:
        if not 0 <= n <= 255:
            raise BasicError("FC")
        return n

    def _trace(self, on: bool) -> None:
        self.ns["TRON_"] = on

    def _width(self, n: int, printer: bool = False) -> None:
        # MBASIC takes any byte (WIDTH 0 too: measured), the BASCOM runtime 15 up
        if not (15 if self.dialect == "bascom" else 0) <= n <= 255:
            raise BasicError("FC")
        if not printer:             # WIDTH LPRINT sets the printer's, which we lack
            self.con.set_width(n)

    def _wait(self, port: int, mask: int, xor: int, line: int) -> None:
        """WAIT: read the port until a bit comes up; a port nothing drives never does."""
        ns = self.ns
        while not ((self._inp(port) ^ xor) & mask):
            ns[CLOCK] += 100
            if ns[CLOCK] > ns[BUDGET]:
                raise BudgetExceeded(line)

    def _usr(self, _x):
        raise BasicError("FC")         # no DEF USR routine: USR is an illegal call

    def _varptr(self, name, type_: str, _value=None) -> int:
        """VARPTR(v): the variable's address in the machine's memory; its bytes are
        kept in step with the variable for PEEK and POKE."""
        from ..numbers.values import SIZE, to_bytes
        if self.machine is None or name is None:
            raise BasicError("FC")
        addr = self.machine.address(name, type_, self)
        if type_ != "str":
            self.machine.memory[addr:addr + SIZE[type_]] = to_bytes(self.ns[name], type_)
            self.pinned[addr] = (name, type_)
        else:
            # a string's descriptor starts with its length (measured: PEEK(VARPTR(C$)),
            # tests/corpus/lm_varptr); the address after it is not modelled
            self.machine.memory[addr] = len(self.ns[name]) & 0xFF
        return addr if addr < 32768 else addr - 65536

    def _end(self, past_last_line: bool = False):
        if past_last_line and self.in_trap and self.dialect == "mbasic":
            raise BasicError("NR")       # the handler ran off the end: "No RESUME"
        raise ProgramEnd()

    def _stop(self, line: int):
        raise ProgramStop(line)

    def _brk(self, line: int):
        raise BudgetExceeded(line)

    def _undefined_fn(self, *args):
        raise BasicError("UF")

    def _ret(self) -> int:
        stack = self.ns[STACK]
        while stack and type(stack[-1]) is not int:
            stack.pop()                 # loops begun in the subroutine end with it
        if not stack:
            raise BasicError("RG")
        if stack[-1] == _CP_M_RETURN:
            raise ProgramEnd(quiet=True)
        return stack.pop()

    def _onk(self, k: int, n: int) -> int:
        if not 0 <= k <= 255:
            raise BasicError("FC")
        return k if 1 <= k <= n else 0

    def _fre(self, x=0, made: int = 0) -> float:
        """FRE.  MBASIC: its free bytes as memory.py counts them, ``made`` the bytes of
        the variables made so far (the compiler's count), less string space with its
        garbage (strspace.py); FRE of a string collects the garbage first.  BASCOM: FRE
        of a number is 0 (tests/corpus/fre_values); of a string, what its string space
        has left (bascomstr.py)."""
        if self.dialect == "bascom":
            return float(self.strings.free()) if isinstance(x, str) else 0.0
        if isinstance(x, str):
            self.strings.collect()
        if made is None:              # the variables the run has made so far
            made = sum(self.ns["MADE_"].values())
        return float(memory.EMPTY_FREE + self.mem_shift - self.compiled.text_bytes - made
                     - arrays.MEMORY["used"] - self.strings.used)

    def _bascom_strings(self, compiled) -> None:
        """BASCOM's string space (bascomstr.py), where the program's layout puts it."""
        from .bascomstr import BascomStrings
        base = (compiled.layout or {}).get("strings", 0x4000)
        scalars = [py for py, t in compiled.scalars.items() if t == "str"]
        self.strings = BascomStrings(base, self.ns, scalars)
        self.ns["BSS_"] = self.strings.store

    def _string_space(self, compiled) -> None:
        """MBASIC's string space (strspace.py) and the names the compiled code calls."""
        from operator import eq, ge, gt, le, lt, ne

        from .strspace import StringSpace
        literals = compiled.literals
        scalars = [py for py, t in compiled.scalars.items() if t == "str"]
        # the room as the run sees it: every variable of the program counted as made
        fixed = memory.EMPTY_FREE - compiled.text_bytes - sum(
            memory.scalar_bytes(py[1:], t) for py, t in compiled.scalars.items())
        ns = self.ns
        ns["MADE_"] = {}
        fields = self.files.field_keys

        def live() -> int:        # a FIELD's string and a literal take no string space
            return sum(len(v) for py, v in arrays.held_strings(ns, scalars)
                       if v and py not in fields and v not in literals)

        def room() -> int:
            return fixed + self.mem_shift - arrays.MEMORY["used"] - strings.used

        def array_room(nbytes: int) -> bool:
            """Is there room for an array of ``nbytes`` (REASON: collect, then look again)?"""
            if nbytes > room():
                strings.collect()
            return nbytes <= room()

        def own(s: str) -> str:
            if s and s in literals:
                strings.typed(s)
            return s

        strings = self.strings = StringSpace(room, live, literals)
        arrays.MEMORY["room"] = array_room
        ns.update(SSN=strings.new, SSF=strings.free, SSK=strings.keep, SSY=strings.copy,
                  SST=strings.typed, SSC=strings.call, SSP=strings.call_first,
                  SSU=strings.use, SSO=own,
                  SSOP={"=": eq, "<>": ne, "<": lt, ">": gt, "<=": le, ">=": ge})

    def _input_chars(self, count: int, n=None) -> str:
        """INPUT$(count[, #n]): characters typed (not echoed) or read from a file."""
        if not 1 <= count <= 255:
            raise BasicError("FC")
        if n is not None:
            return self.files.chars(n, count)
        text = self.con.read_chars(count)
        if text is None:
            raise InputExhausted(None)      # its line: from the traceback
        return text

    def _stack_levels(self, compiled) -> int:
        """The fewest entries that can fill the stack (below it, no check); BASCOM: the
        GOSUBs the program's layout leaves room for (bascomstr.gosub_levels)."""
        self.stack_total = STACK_BYTES[self.dialect][2]
        if self.dialect == "bascom" and compiled.layout:
            from .bascomstr import gosub_levels
            self.stack_total = gosub_levels(compiled.layout, "E" in compiled.switches)
        room = self.stack_total
        if self.dialect == "mbasic":
            room -= max(MBASIC_NEED.values())     # a check may fail this far below the top
        return room // max(STACK_BYTES[self.dialect][:2])

    def _stack_full(self, line=None, more: int | None = None):
        """Is there room on the stack for another GOSUB (or ``more`` bytes)?  STACK_BYTES."""
        g, f, _ = STACK_BYTES[self.dialect]
        total = self.stack_total
        used = sum(g if type(e) is int else f for e in self.ns[STACK])
        if self.dialect == "mbasic":
            free = total - used
            if free < MBASIC_NEED["gosub" if more is None else "for"]:
                raise BasicError("OM")                  # in this statement's own line
            if more is None and free - g < MBASIC_NEED["expr"]:
                raise BasicError("OM", line)            # in the line it goes to
            return
        if used + (g if more is None else more) > total:
            raise BasicError(0, line)

    def _while_at(self, k: int) -> None:
        self.while_depth[k] = len(self.ns[STACK])

    def _wend_at(self, k: int) -> None:
        """MBASIC's WEND finds its WHILE's entry only on top of the stack: a FOR left
        open (or a GOSUB) since the WHILE is WEND without WHILE (measured: lm_nf_12)."""
        if len(self.ns[STACK]) != self.while_depth.get(k, -1):
            raise BasicError("WE")

    def _forpush(self, fs: ForState) -> None:
        stack = self.ns[STACK]
        if len(stack) >= self.ns["SLIM"]:
            self._stack_full(None, STACK_BYTES[self.dialect][1])
        for i in range(len(stack) - 1, -1, -1):
            e = stack[i]
            if type(e) is int:
                break
            # MBASIC drops only this FOR's own earlier entry (measured: FOR I inside
            # FOR I, the outer NEXT I still finds its loop); BASCOM refuses that nesting
            if e is fs if self.dialect == "mbasic" else e.key == fs.key:
                del stack[i:]
                break
        stack.append(fs)

    def _nextslow(self, key: str | None, line: int, mine: ForState | None = None):
        """NEXT that does not close the innermost loop the compiler expected.  MBASIC:
        the loop found must be ``mine``, the one whose FOR found this NEXT in the text
        (None: no FOR did), else NEXT without FOR."""
        ns = self.ns
        stack = ns[STACK]
        i = len(stack) - 1
        while i >= 0:
            e = stack[i]
            if type(e) is int:
                i = -1
                break
            if key is None or e.key == key:
                break
            i -= 1
        if i < 0:
            raise BasicError("NF")
        del stack[i + 1:]
        fs = stack[i]
        if self.dialect == "mbasic" and fs is not mine:
            raise BasicError("NF")
        v = ns[fs.var]
        step = ns[fs.step]
        from . import loopcost  # (a program with a NEXT has it already)
        if fs.type == "dbl":
            ns[CLOCK] += loopcost.next_cost(self.dialect, "sng", ops.to_s(v), ops.to_s(step),
                                          ops.to_s(ns[fs.lim]))
            v = ns["DADDN"](v, step)
        else:
            ns[CLOCK] += loopcost.next_cost(self.dialect, fs.type, v, step, ns[fs.lim])
        if fs.type == "dbl":
            pass
        elif fs.type == "int":
            v = ns["IADD"](v, step)
            if self.dialect == "mbasic":
                v = ops.to_i(v)
        else:
            v = ns["SADD"](v, step)
        ns[fs.var] = v
        lim = ns[fs.lim]
        if ((v > lim) - (v < lim)) == ns[fs.sgn]:
            stack.pop()
            return None
        if ns[CLOCK] > ns[BUDGET]:
            raise BudgetExceeded(line)
        return fs.body

    # -- INPUT
    # The harness hook: ``self.harness``, when set, stands between the typed lines and
    # INPUT (the hand on the simulated arm, retro/machine/byhand.py).  It has two methods:
    # ``before_input(run)``, called once when an INPUT starts waiting, and
    # ``take(text, run) -> bool``, called with each line read; True means the line was
    # the harness's own (e.g. "!pose axis1=80"), not BASIC's: INPUT shows its prompt
    # again, as the first time, and goes on waiting.  A harness may advance the
    # machine's clock (virtual time passing while the program waits).  None (the
    # default): no change.
    def _input(self, prompt, question, types, line, line_input=False, keep_line=False):
        con = self.con
        harness = self.harness
        if harness is not None:
            harness.before_input(self)
        first = True
        while True:
            if prompt is not None and (first or self.dialect == "mbasic"):
                con.write(prompt)
            if question or not first:
                con.write("? ")
            try:
                # BASCOM keeps the cursor (INPUT;) only at the first asking (measured:
                # the line typed after ?Redo from Start ends with CR LF,
                # tests/corpus/x6_input_redo_semicolon)
                text = con.read_line(keep_line and (first or self.dialect == "mbasic"))
            except UserBreak as brk:
                brk.line = line
                raise
            if text is None:
                raise InputExhausted(line)
            if harness is not None and harness.take(text, self):
                continue
            if line_input:
                return (text,)
            if self.dialect == "bascom":     # the runtime reads the line by its text
                from . import sngio
                self.ns[CLOCK] += sngio.input_line(text, types)
            try:
                return parse_input(text, types, self.dialect == "bascom")
            except ValueError:
                pass
            except Overflow as exc:
                if self.dialect == "bascom":
                    pass        # measured: 1E40 for a single is only ?Redo from Start
                elif exc.value is not None:        # a float out of range: soft
                    self._print_soft(exc)
                else:                              # an integer out of range: fatal
                    raise BasicError("OV", line)
            con.write("?Redo from start" if self.dialect == "mbasic" else "?Redo from Start")
            con.newline()
            first = False

    # -- DATA
    def _read(self, type_: str):
        data = self.compiled.data
        if self.data_ptr >= len(data):
            # BASCOM: a program without DATA reads "Syntax Error in DATA" (ERR 2)
            raise BasicError("SN" if not data and self.dialect == "bascom" else "OD")
        line, text, quoted = data[self.data_ptr]
        self.data_ptr += 1
        if type_ == "str" and quoted is not None:
            return text
        try:
            if quoted or quoted is None:
                raise ValueError(text)
            return (fin.input_value(text, type_, self.dialect == "bascom") if text.strip()
                    else ZERO[type_])
        except Overflow as exc:
            if exc.fatal or self.dialect == "bascom":
                # an integer out of range, or in BASCOM any number: Overflow at the
                # READ; MBASIC leaves the pointer on the item, BASCOM goes past it
                # (measured: tests/corpus/x6_data_int_overflow, x6_data_fin_overflow,
                # x6_data_ov_resume)
                if self.dialect == "mbasic":
                    self.data_ptr -= 1
                raise BasicError("OV") from None
            # MBASIC: too big for its type is a warning and the largest value
            self._print_soft(exc)
            v = exc.value
            return fin.convert(v, "dbl" if isinstance(v, Fraction) else "sng", type_)
        except ValueError:
            self.data_ptr -= 1          # the pointer stays on the bad item (measured)
            # ERL: the DATA's line in MBASIC, the READ's in BASCOM (tests/corpus/lm_data*)
            raise BasicError("SN", line if self.dialect == "mbasic" else None)

    def _restore(self, line: int | None) -> None:
        if line is None:
            self.data_ptr = 0
            return
        data = self.compiled.data
        self.data_ptr = next((i for i, d in enumerate(data) if d[0] >= line), len(data))

    # -- the machine
    def _caller(self):
        """The compiled code's ``CALL``: a routine the machine has goes to it directly
        (TEACH makes 51,106 CALLs: one Python call fewer each); any other name, and no
        machine, through ``_call``."""
        machine = self.machine
        if machine is None:
            return self._call
        routines, call, run = machine.routines, machine.call, self

        def call_(name: str, values: tuple, keys: tuple, types: tuple, line: int,
                  where=None):
            if name in routines:
                try:
                    return call(name, values, keys, types, run)
                except MachineFault as fault:     # as _call reports it
                    raise BasicError(fault.code) from None
            return run._call(name, values, keys, types, line, where)
        return call_

    def _call(self, name: str, values: tuple, keys: tuple, types: tuple, line: int,
              where=None):
        if self.machine is None or not self.machine.has(name):
            # No routine of that name.  BASCOM: L80 links the program with NAME an
            # undefined global, at 0000H; MBASIC: the variable holds the address.  A
            # jump to 0000H is CP/M's warm boot: the program ends there (status 4), and
            # after MBASIC the CCP's prompt shows (the real runs: tests/corpus/call_*)
            if self.dialect == "bascom" or where == 0:
                if self.dialect == "mbasic":
                    self.con.newline()
                    self.con.write("A>")
                why = ("L80 links it as an undefined global at 0000H"
                       if self.dialect == "bascom" else f"{name} is 0")
                raise WarmBoot(f"CALL {name} in line {line}: no routine {name} is linked "
                               f"({why}): the jump to 0000H is CP/M's warm boot")
            raise BasicError("FC", line, f"no machine routine {name} (an address "
                                         "retro cannot run)")
        try:
            return self.machine.call(name, values, keys, types, self)
        except MachineFault as fault:        # the machine's refusal, as BASIC reports it
            raise BasicError(fault.code) from None

    def _out(self, port: int, value: int) -> None:
        if not (0 <= port <= 255 and 0 <= value <= 255):
            raise BasicError("FC")
        if self.machine is not None:
            self.machine.out(port, value, self)

    def _inp(self, port) -> int:
        port = ops.to_i(port)
        if not 0 <= port <= 255:
            raise BasicError("FC")
        return self.machine.inp(port, self) if self.machine is not None else 255

    def _pinned_at(self, addr: int):
        from ..numbers.values import SIZE
        for base, (name, type_) in self.pinned.items():
            if base <= addr < base + SIZE[type_]:
                return base, name, type_
        return None

    def _peek(self, addr) -> int:
        addr = _address(addr, self.dialect)
        if self.machine is None:
            return 0
        pin = self._pinned_at(addr) if self.pinned else None
        if pin is not None:
            from ..numbers.values import SIZE, to_bytes
            base, name, type_ = pin
            self.machine.memory[base:base + SIZE[type_]] = to_bytes(self.ns[name], type_)
        return self.machine.peek(addr)

    def _poke(self, addr, value: int) -> None:
        addr = _address(addr, self.dialect)
        if not 0 <= value <= 255:
            raise BasicError("FC")
        if self.machine is not None:
            self.machine.poke(addr, value)
            pin = self._pinned_at(addr) if self.pinned else None
            if pin is not None:
                from ..numbers.values import SIZE, from_bytes
                base, name, type_ = pin
                self.ns[name] = from_bytes(bytes(self.machine.memory[base:base + SIZE[type_]]),
                                           type_)

    def _randomize(self, seed) -> None:
        """RANDOMIZE [seed]: without one, MBASIC asks for it (an integer)."""
        if seed is None:
            self.con.write("Random number seed (-32768 to 32767)" if self.dialect == "mbasic"
                           else "Random Number Seed (-32768 to 32767) ")
            seed = self._input(None, True, ("int",), 0)[0]
        self.rnd.randomize(ops.to_i(seed))


def _address(x, dialect: str) -> int:
    """A PEEK/POKE address, as the integer or single it was given: -32768..65535 in
    MBASIC, -32768..98303 in BASCOM (measured: PEEK(70000) is PEEK(4464) there)."""
    v = x if type(x) is int else int(ops.f_int(ops.to_s(x)))
    if not -32768 <= v <= (98303 if dialect == "bascom" else 65535):
        raise BasicError("OV")
    return v & 0xFFFF


_FATAL = {Overflow: "OV", DivisionByZero: "/0", IllegalFunctionCall: "FC"}


def _as_basic_error(exc: BaseException, line: int | None) -> BasicError:
    """Fatal math faults and a Python stack too deep, as the BASIC errors they are."""
    if isinstance(exc, BasicError):
        if exc.line is None:
            exc.line = line
        return exc
    if isinstance(exc, RecursionError):
        return BasicError("OM", line)
    return BasicError(_FATAL.get(type(exc), "FC"), line)


def parse_input(text: str, types: tuple, tenth: bool = False) -> tuple:
    """The typed items for INPUT's variables; ValueError means ?Redo.  ``tenth``:
    BASCOM's reading of a double (fin.input_value)."""
    values = []
    i, n = 0, len(text)
    for k, type_ in enumerate(types):
        while i < n and text[i] == " ":
            i += 1
        if type_ == "str" and i < n and text[i] == '"':
            j = text.find('"', i + 1)
            if j < 0:
                item, i = text[i + 1:], n
            else:
                item, i = text[i + 1:j], j + 1
                while i < n and text[i] == " ":
                    i += 1
                if i < n and text[i] != ",":
                    raise ValueError("text after a quoted string")
        else:
            j = text.find(",", i)
            j = n if j < 0 else j
            item, i = text[i:j].rstrip(" "), j
        if type_ == "str":
            values.append(item)
        else:
            values.append(fin.input_value(item, type_, tenth) if item else ZERO[type_])
        if k + 1 < len(types):
            if i >= n or text[i] != ",":
                raise ValueError("too few items")
            i += 1
    if i < n:
        raise ValueError("too many items")
    return tuple(values)
