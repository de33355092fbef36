"""8080 data transfer and stack instructions (MOV ... SPHL).

Each factory returns its instruction's template (see ``i8080_room``).  Pairs
are kept as two byte registers: pair number p is r[2p] (high) / r[2p+1]
(low) for B, D, H.  Timings: Intel 8080 Microcomputer Systems User's Manual.
"""

from .i8080_room import REG_NAMES, REGS, ROOM

_HI, _LO = "BDH", "CEL"      # pair number -> its high and low register

# ---- 8-bit moves ---------------------------------------------------------

@ROOM.family("MOV {d},{s}", 5,
             [(0x40 | d << 3 | s, dict(d=d, s=s)) for d in REGS for s in REGS])
def mov_r_r(n, d, s):
    return "%s = %s" % (REG_NAMES[d], REG_NAMES[s])


@ROOM.family("MOV {d},M", 7, [(0x46 | d << 3, dict(d=d)) for d in REGS])
def mov_r_m(n, d):
    return "%s = MEM[H << 8 | L]" % REG_NAMES[d]


@ROOM.family("MOV M,{s}", 7, [(0x70 | s, dict(s=s)) for s in REGS])
def mov_m_r(n, s):
    return "MEM[H << 8 | L] = %s" % REG_NAMES[s]


@ROOM.family("MVI {d},d8", 7, [(0x06 | d << 3, dict(d=d)) for d in REGS])
def mvi_r(n, d):
    return "%s = IMM8" % REG_NAMES[d]


@ROOM.op(0x36, "MVI M,d8", 10)
def mvi_m(n):
    return "MEM[H << 8 | L] = IMM8"


# ---- loads and stores ----------------------------------------------------

@ROOM.family("LXI {rp},d16", 10, [(0x01 | p << 4, dict(rp=p)) for p in (0, 1, 2)])
def lxi(n, rp):
    return """%s = IMMLO
%s = IMMHI""" % (_LO[rp], _HI[rp])


@ROOM.op(0x31, "LXI SP,d16", 10)
def lxi_sp(n):
    return "SP = IMM16"


@ROOM.op(0x3A, "LDA a16", 13)
def lda(n):
    return "A = MEM[IMM16]"


@ROOM.op(0x32, "STA a16", 13)
def sta(n):
    return "MEM[IMM16] = A"


@ROOM.op(0x2A, "LHLD a16", 16)
def lhld(n):
    return """addr = IMM16
L = MEM[addr]
H = MEM[(addr + 1) & 0xFFFF]"""


@ROOM.op(0x22, "SHLD a16", 16)
def shld(n):
    return """addr = IMM16
MEM[addr] = L
MEM[(addr + 1) & 0xFFFF] = H"""


@ROOM.family("LDAX {rp}", 7, [(0x0A | p << 4, dict(rp=p)) for p in (0, 1)])
def ldax(n, rp):
    return "A = MEM[%s << 8 | %s]" % (_HI[rp], _LO[rp])


@ROOM.family("STAX {rp}", 7, [(0x02 | p << 4, dict(rp=p)) for p in (0, 1)])
def stax(n, rp):
    return "MEM[%s << 8 | %s] = A" % (_HI[rp], _LO[rp])


@ROOM.op(0xEB, "XCHG", 4)
def xchg(n):
    return "D, E, H, L = H, L, D, E"


# ---- stack ---------------------------------------------------------------

@ROOM.family("PUSH {pp}", 11, [(0xC5 | p << 4, dict(pp=p)) for p in (0, 1, 2)])
def push(n, pp):
    return """sp = (SP - 2) & 0xFFFF
SP = sp
MEM[(sp + 1) & 0xFFFF] = %s
MEM[sp] = %s""" % (_HI[pp], _LO[pp])


@ROOM.op(0xF5, "PUSH PSW", 11)
def push_psw(n):
    return """sp = (SP - 2) & 0xFFFF
SP = sp
MEM[(sp + 1) & 0xFFFF] = A
MEM[sp] = F"""


@ROOM.family("POP {pp}", 10, [(0xC1 | p << 4, dict(pp=p)) for p in (0, 1, 2)])
def pop(n, pp):
    return """sp = SP
%s = MEM[sp]
%s = MEM[(sp + 1) & 0xFFFF]
SP = (sp + 2) & 0xFFFF""" % (_LO[pp], _HI[pp])


@ROOM.op(0xF1, "POP PSW", 10)
def pop_psw(n):
    # bits 5 and 3 always read 0 and bit 1 always 1, whatever was pushed
    return """sp = SP
F = (MEM[sp] & FLAG_KEEP) | FLAG_ONE
A = MEM[(sp + 1) & 0xFFFF]
SP = (sp + 2) & 0xFFFF"""


@ROOM.op(0xE3, "XTHL", 18)
def xthl(n):
    return """sp = SP
sp1 = (sp + 1) & 0xFFFF
low = MEM[sp]
high = MEM[sp1]
l, h = L, H
L = low
H = high
MEM[sp] = l
MEM[sp1] = h"""


@ROOM.op(0xF9, "SPHL", 5)
def sphl(n):
    return "SP = H << 8 | L"
