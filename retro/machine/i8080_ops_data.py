"""8080 data transfer and stack instructions (MOV ... SPHL).

Handlers run with ``cpu.pc`` already pointing past the opcode byte.  Pairs
are kept as two byte registers: pair number p is r[2p] (high) / r[2p+1]
(low) for B, D, H.  Timings: Intel 8080 Microcomputer Systems User's Manual.
"""

from .i8080_room import FLAG_KEEP, FLAG_ONE, REGS, ROOM, compiled

# ---- 8-bit moves ---------------------------------------------------------

@ROOM.family("MOV {d},{s}", 5,
             [(0x40 | d << 3 | s, dict(d=d, s=s)) for d in REGS for s in REGS])
def mov_r_r(n, d, s):
    return compiled("""def run(cpu):
    r = cpu.r
    r[%d] = r[%d]
    return %d
""" % (d, s, n), "mov")


@ROOM.family("MOV {d},M", 7, [(0x46 | d << 3, dict(d=d)) for d in REGS])
def mov_r_m(n, d):
    return compiled("""def run(cpu):
    r = cpu.r
    r[%d] = cpu.mem[r[4] << 8 | r[5]]
    return %d
""" % (d, n), "mov")


@ROOM.family("MOV M,{s}", 7, [(0x70 | s, dict(s=s)) for s in REGS])
def mov_m_r(n, s):
    return compiled("""def run(cpu):
    r = cpu.r
    cpu.mem[r[4] << 8 | r[5]] = r[%d]
    return %d
""" % (s, n), "mov")


@ROOM.family("MVI {d},d8", 7, [(0x06 | d << 3, dict(d=d)) for d in REGS])
def mvi_r(n, d):
    return compiled("""def run(cpu):
    pc = cpu.pc
    cpu.r[%d] = cpu.mem[pc]
    cpu.pc = (pc + 1) & 0xFFFF
    return %d
""" % (d, n), "mvi")


@ROOM.op(0x36, "MVI M,d8", 10)
def mvi_m(n):
    def run(cpu):
        pc = cpu.pc
        r = cpu.r
        m = cpu.mem
        m[r[4] << 8 | r[5]] = m[pc]
        cpu.pc = (pc + 1) & 0xFFFF
        return n
    return run


# ---- loads and stores ----------------------------------------------------

@ROOM.family("LXI {rp},d16", 10, [(0x01 | p << 4, dict(rp=p)) for p in (0, 1, 2)])
def lxi(n, rp):
    hi, lo = 2 * rp, 2 * rp + 1

    def run(cpu):
        pc = cpu.pc
        m = cpu.mem
        r = cpu.r
        r[lo] = m[pc]
        r[hi] = m[(pc + 1) & 0xFFFF]
        cpu.pc = (pc + 2) & 0xFFFF
        return n
    return run


@ROOM.op(0x31, "LXI SP,d16", 10)
def lxi_sp(n):
    def run(cpu):
        pc = cpu.pc
        m = cpu.mem
        cpu.sp = m[pc] | m[(pc + 1) & 0xFFFF] << 8
        cpu.pc = (pc + 2) & 0xFFFF
        return n
    return run


@ROOM.op(0x3A, "LDA a16", 13)
def lda(n):
    def run(cpu):
        pc = cpu.pc
        m = cpu.mem
        cpu.r[7] = m[m[pc] | m[(pc + 1) & 0xFFFF] << 8]
        cpu.pc = (pc + 2) & 0xFFFF
        return n
    return run


@ROOM.op(0x32, "STA a16", 13)
def sta(n):
    def run(cpu):
        pc = cpu.pc
        m = cpu.mem
        m[m[pc] | m[(pc + 1) & 0xFFFF] << 8] = cpu.r[7]
        cpu.pc = (pc + 2) & 0xFFFF
        return n
    return run


@ROOM.op(0x2A, "LHLD a16", 16)
def lhld(n):
    def run(cpu):
        pc = cpu.pc
        m = cpu.mem
        r = cpu.r
        addr = m[pc] | m[(pc + 1) & 0xFFFF] << 8
        r[5] = m[addr]
        r[4] = m[(addr + 1) & 0xFFFF]
        cpu.pc = (pc + 2) & 0xFFFF
        return n
    return run


@ROOM.op(0x22, "SHLD a16", 16)
def shld(n):
    def run(cpu):
        pc = cpu.pc
        m = cpu.mem
        r = cpu.r
        addr = m[pc] | m[(pc + 1) & 0xFFFF] << 8
        m[addr] = r[5]
        m[(addr + 1) & 0xFFFF] = r[4]
        cpu.pc = (pc + 2) & 0xFFFF
        return n
    return run


@ROOM.family("LDAX {rp}", 7, [(0x0A | p << 4, dict(rp=p)) for p in (0, 1)])
def ldax(n, rp):
    hi, lo = 2 * rp, 2 * rp + 1

    def run(cpu):
        r = cpu.r
        r[7] = cpu.mem[r[hi] << 8 | r[lo]]
        return n
    return run


@ROOM.family("STAX {rp}", 7, [(0x02 | p << 4, dict(rp=p)) for p in (0, 1)])
def stax(n, rp):
    hi, lo = 2 * rp, 2 * rp + 1

    def run(cpu):
        r = cpu.r
        cpu.mem[r[hi] << 8 | r[lo]] = r[7]
        return n
    return run


@ROOM.op(0xEB, "XCHG", 4)
def xchg(n):
    def run(cpu):
        r = cpu.r
        r[2], r[3], r[4], r[5] = r[4], r[5], r[2], r[3]
        return n
    return run


# ---- stack ---------------------------------------------------------------

@ROOM.family("PUSH {pp}", 11, [(0xC5 | p << 4, dict(pp=p)) for p in (0, 1, 2)])
def push(n, pp):
    hi, lo = 2 * pp, 2 * pp + 1

    def run(cpu):
        m = cpu.mem
        r = cpu.r
        sp = (cpu.sp - 1) & 0xFFFF
        m[sp] = r[hi]
        sp = (sp - 1) & 0xFFFF
        m[sp] = r[lo]
        cpu.sp = sp
        return n
    return run


@ROOM.op(0xF5, "PUSH PSW", 11)
def push_psw(n):
    def run(cpu):
        m = cpu.mem
        sp = (cpu.sp - 1) & 0xFFFF
        m[sp] = cpu.r[7]
        sp = (sp - 1) & 0xFFFF
        m[sp] = cpu.f
        cpu.sp = sp
        return n
    return run


@ROOM.family("POP {pp}", 10, [(0xC1 | p << 4, dict(pp=p)) for p in (0, 1, 2)])
def pop(n, pp):
    hi, lo = 2 * pp, 2 * pp + 1

    def run(cpu):
        m = cpu.mem
        r = cpu.r
        sp = cpu.sp
        r[lo] = m[sp]
        r[hi] = m[(sp + 1) & 0xFFFF]
        cpu.sp = (sp + 2) & 0xFFFF
        return n
    return run


@ROOM.op(0xF1, "POP PSW", 10)
def pop_psw(n):
    def run(cpu):
        m = cpu.mem
        sp = cpu.sp
        # bits 5 and 3 always read 0 and bit 1 always 1, whatever was pushed
        cpu.f = (m[sp] & FLAG_KEEP) | FLAG_ONE
        cpu.r[7] = m[(sp + 1) & 0xFFFF]
        cpu.sp = (sp + 2) & 0xFFFF
        return n
    return run


@ROOM.op(0xE3, "XTHL", 18)
def xthl(n):
    def run(cpu):
        m = cpu.mem
        r = cpu.r
        sp = cpu.sp
        sp1 = (sp + 1) & 0xFFFF
        low, high = m[sp], m[sp1]
        m[sp] = r[5]
        m[sp1] = r[4]
        r[5] = low
        r[4] = high
        return n
    return run


@ROOM.op(0xF9, "SPHL", 5)
def sphl(n):
    def run(cpu):
        r = cpu.r
        cpu.sp = r[4] << 8 | r[5]
        return n
    return run
