"""8080 branch, I/O and machine-control instructions, and the undocumented
opcodes as the 8080 executes them (08/10/18/20/28/30/38 NOP, CB JMP, D9 RET,
DD/ED/FD CALL).

I/O stamping: IN/OUT call the bus with ``cpu.cycles + n``, the T-state count
at the END of the instruction (``cpu.cycles`` holds the
count at its start while a handler runs).
"""

from .i8080_room import CONDITIONS, ROOM, compiled

_CC = [(c, dict(cc=c)) for c in range(8)]


def _holds(cc):
    """The Python test of condition ``cc`` on the flag byte ``cpu.f``."""
    _, mask, want = CONDITIONS[cc]
    return ("cpu.f & %d" if want else "not cpu.f & %d") % mask


# ---- jumps ------------------------------------------------------------------

@ROOM.op(0xC3, "JMP a16", 10)
@ROOM.op(0xCB, "JMP a16", 10, undocumented=True)
def jmp(n):
    def run(cpu):
        pc = cpu.pc
        m = cpu.mem
        cpu.pc = m[pc] | m[(pc + 1) & 0xFFFF] << 8
        return n
    return run


@ROOM.family("J{cc} a16", 10, [(0xC2 | c << 3, p) for c, p in _CC])
def jcc(n, cc):
    return compiled("""def run(cpu):
    pc = cpu.pc
    if %s:
        m = cpu.mem
        cpu.pc = m[pc] | m[(pc + 1) & 0xFFFF] << 8
    else:
        cpu.pc = (pc + 2) & 0xFFFF
    return %d
""" % (_holds(cc), n), "jump")


@ROOM.op(0xE9, "PCHL", 5)
def pchl(n):
    def run(cpu):
        r = cpu.r
        cpu.pc = r[4] << 8 | r[5]
        return n
    return run


# ---- calls and returns ------------------------------------------------------

@ROOM.op(0xCD, "CALL a16", 17)
@ROOM.op(0xDD, "CALL a16", 17, undocumented=True)
@ROOM.op(0xED, "CALL a16", 17, undocumented=True)
@ROOM.op(0xFD, "CALL a16", 17, undocumented=True)
def call(n):
    def run(cpu):
        pc = cpu.pc
        m = cpu.mem
        back = (pc + 2) & 0xFFFF
        sp = (cpu.sp - 1) & 0xFFFF
        m[sp] = back >> 8
        sp = (sp - 1) & 0xFFFF
        m[sp] = back & 0xFF
        cpu.sp = sp
        cpu.pc = m[pc] | m[(pc + 1) & 0xFFFF] << 8
        return n
    return run


@ROOM.family("C{cc} a16", 11, [(0xC4 | c << 3, p) for c, p in _CC], taken=17)
def ccc(n, t, cc):
    return compiled("""def run(cpu):
    pc = cpu.pc
    if not (%s):
        cpu.pc = (pc + 2) & 0xFFFF
        return %d
    m = cpu.mem
    back = (pc + 2) & 0xFFFF
    sp = (cpu.sp - 1) & 0xFFFF
    m[sp] = back >> 8
    sp = (sp - 1) & 0xFFFF
    m[sp] = back & 0xFF
    cpu.sp = sp
    cpu.pc = m[pc] | m[(pc + 1) & 0xFFFF] << 8
    return %d
""" % (_holds(cc), n, t), "call")


@ROOM.op(0xC9, "RET", 10)
@ROOM.op(0xD9, "RET", 10, undocumented=True)
def ret(n):
    def run(cpu):
        m = cpu.mem
        sp = cpu.sp
        cpu.pc = m[sp] | m[(sp + 1) & 0xFFFF] << 8
        cpu.sp = (sp + 2) & 0xFFFF
        return n
    return run


@ROOM.family("R{cc}", 5, [(0xC0 | c << 3, p) for c, p in _CC], taken=11)
def rcc(n, t, cc):
    return compiled("""def run(cpu):
    if not (%s):
        return %d
    m = cpu.mem
    sp = cpu.sp
    cpu.pc = m[sp] | m[(sp + 1) & 0xFFFF] << 8
    cpu.sp = (sp + 2) & 0xFFFF
    return %d
""" % (_holds(cc), n, t), "return")


@ROOM.family("RST {k}", 11, [(0xC7 | k << 3, dict(k=k)) for k in range(8)])
def rst(n, k):
    target = k << 3

    def run(cpu):
        m = cpu.mem
        pc = cpu.pc
        sp = (cpu.sp - 1) & 0xFFFF
        m[sp] = pc >> 8
        sp = (sp - 1) & 0xFFFF
        m[sp] = pc & 0xFF
        cpu.sp = sp
        cpu.pc = target
        return n
    return run


# ---- input / output -----------------------------------------------------------

@ROOM.op(0xDB, "IN p8", 10)
def in_(n):
    def run(cpu):
        pc = cpu.pc
        cpu.pc = (pc + 1) & 0xFFFF
        cpu.r[7] = cpu.bus.io_in(cpu.mem[pc], cpu.cycles + n) & 0xFF
        return n
    return run


@ROOM.op(0xD3, "OUT p8", 10)
def out(n):
    def run(cpu):
        pc = cpu.pc
        cpu.pc = (pc + 1) & 0xFFFF
        cpu.bus.io_out(cpu.mem[pc], cpu.r[7], cpu.cycles + n)
        return n
    return run


# ---- machine control ------------------------------------------------------------

@ROOM.op(0xFB, "EI", 4)
def ei(n):
    def run(cpu):
        cpu.inte = True
        # an interrupt is accepted only after the instruction following EI
        cpu.ei_at = cpu.cycles + n
        return n
    return run


@ROOM.op(0xF3, "DI", 4)
def di(n):
    def run(cpu):
        cpu.inte = False
        return n
    return run


@ROOM.op(0x76, "HLT", 7)
def hlt(n):
    def run(cpu):
        cpu.halted = True
        cpu.stop_reason = "halt"
        return n
    return run


@ROOM.op(0x00, "NOP", 4)
@ROOM.family("NOP", 4, [(op, {}) for op in (0x08, 0x10, 0x18, 0x20, 0x28, 0x30, 0x38)],
             undocumented=True)
def nop(n):
    def run(cpu):
        return n
    return run
