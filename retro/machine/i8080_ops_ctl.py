"""8080 branch, I/O and machine-control instructions, and the undocumented
opcodes as the 8080 executes them (08/10/18/20/28/30/38 NOP, CB JMP, D9 RET,
DD/ED/FD CALL).  Each factory returns its instruction's template (see
``i8080_room``).

I/O stamping: IN/OUT call the bus with ``cpu.cycles + n``, the T-state count
at the END of the instruction (``cpu.cycles`` holds the count at its start
while a handler runs); they, EI and HLT are declared ``stamped``, so they
never enter a translated block and always run with ``cpu.cycles`` set.
"""

from .i8080_room import CONDITIONS, ROOM

_CC = [(c, dict(cc=c)) for c in range(8)]


def _holds(cc):
    """The Python test of condition ``cc`` on the flag byte."""
    _, mask, want = CONDITIONS[cc]
    return ("F & %d" if want else "not F & %d") % mask


# ---- jumps ------------------------------------------------------------------

@ROOM.op(0xC3, "JMP a16", 10)
@ROOM.op(0xCB, "JMP a16", 10, undocumented=True)
def jmp(n):
    return "PC = IMM16"


@ROOM.family("J{cc} a16", 10, [(0xC2 | c << 3, p) for c, p in _CC])
def jcc(n, cc):
    return """if %s:
    PC = IMM16""" % _holds(cc)


@ROOM.op(0xE9, "PCHL", 5)
def pchl(n):
    return "PC = H << 8 | L"


# ---- calls and returns ------------------------------------------------------

_PUSH_BACK = """back = NEXT
sp = (SP - 2) & 0xFFFF
SP = sp
MEM[(sp + 1) & 0xFFFF] = back >> 8
MEM[sp] = back & 0xFF
"""
_CALL = _PUSH_BACK + "PC = IMM16"


@ROOM.op(0xCD, "CALL a16", 17)
@ROOM.op(0xDD, "CALL a16", 17, undocumented=True)
@ROOM.op(0xED, "CALL a16", 17, undocumented=True)
@ROOM.op(0xFD, "CALL a16", 17, undocumented=True)
def call(n):
    return _CALL


@ROOM.family("C{cc} a16", 11, [(0xC4 | c << 3, p) for c, p in _CC], taken=17)
def ccc(n, t, cc):
    return "if %s:\n%s" % (_holds(cc), "\n".join("    " + ln for ln in _CALL.split("\n")))


_RET = """sp = SP
SP = (sp + 2) & 0xFFFF
PC = MEM[sp] | MEM[(sp + 1) & 0xFFFF] << 8"""


@ROOM.op(0xC9, "RET", 10)
@ROOM.op(0xD9, "RET", 10, undocumented=True)
def ret(n):
    return _RET


@ROOM.family("R{cc}", 5, [(0xC0 | c << 3, p) for c, p in _CC], taken=11)
def rcc(n, t, cc):
    return "if %s:\n%s" % (_holds(cc), "\n".join("    " + ln for ln in _RET.split("\n")))


@ROOM.family("RST {k}", 11, [(0xC7 | k << 3, dict(k=k)) for k in range(8)])
def rst(n, k):
    return _PUSH_BACK + "PC = %d" % (k << 3)


# ---- input / output -----------------------------------------------------------

@ROOM.op(0xDB, "IN p8", 10, stamped=True)
def in_(n):
    return "A = cpu.bus.io_in(IMM8, cpu.cycles + %d) & 0xFF" % n


@ROOM.op(0xD3, "OUT p8", 10, stamped=True)
def out(n):
    return "cpu.bus.io_out(IMM8, A, cpu.cycles + %d)" % n


# ---- machine control ------------------------------------------------------------

@ROOM.op(0xFB, "EI", 4, stamped=True)
def ei(n):
    # an interrupt is accepted only after the instruction following EI
    return """cpu.inte = True
cpu.ei_at = cpu.cycles + %d""" % n


@ROOM.op(0xF3, "DI", 4)
def di(n):
    return "cpu.inte = False"


@ROOM.op(0x76, "HLT", 7, stamped=True)
def hlt(n):
    return """cpu.halted = True
cpu.stop_reason = "halt\""""


@ROOM.op(0x00, "NOP", 4)
@ROOM.family("NOP", 4, [(op, {}) for op in (0x08, 0x10, 0x18, 0x20, 0x28, 0x30, 0x38)],
             undocumented=True)
def nop(n):
    return "pass"
