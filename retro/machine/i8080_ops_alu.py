"""8080 arithmetic, logical, rotate and flag instructions.

Flag rules, as the 8080 (not the 8085 or Z80) sets them:

* ADD/ADC: AC = carry out of bit 3, CY = carry out of bit 7.
* SUB/SBB/CMP: the 8080 adds the complement (A + ~B + 1, or + ~CY for
  SBB), so AC is the carry out of bit 3 of *that* sum (set when the low
  nibble did NOT borrow) while CY is the borrow (inverted carry).
* ANA/ANI: AC = bit 3 of (A OR operand); CY = 0.
* XRA/XRI/ORA/ORI: AC = 0, CY = 0.
* INR/DCR: CY untouched; AC from r+1 / r+0FFH (see DCR_F).
* DAA: AC = carry out of bit 3 of the low correction; CY set or left.

The S, Z and P bits come from the precomputed SZP table.  Each factory
returns its instruction's template (see ``i8080_room``).
"""

from .i8080_room import REG_NAMES, REGS, ROOM

# ---- the eight accumulator operations --------------------------------------
# Each takes A in ``a`` and the operand byte in ``b`` and sets A and the flags;
# the operand fetch (register s, M or an immediate) comes before it.

_ADD = """x = a + b
F = SZP[x & 0xFF] | ((a ^ b ^ x) & 0x10) | (x >> 8)
A = x & 0xFF"""

_ADC = """x = a + b + (F & 1)
F = SZP[x & 0xFF] | ((a ^ b ^ x) & 0x10) | (x >> 8)
A = x & 0xFF"""

_SUB = """x = a - b
F = SZP[x & 0xFF] | (~(a ^ b ^ x) & 0x10) | ((x >> 8) & 1)
A = x & 0xFF"""

_SBB = """x = a - b - (F & 1)
F = SZP[x & 0xFF] | (~(a ^ b ^ x) & 0x10) | ((x >> 8) & 1)
A = x & 0xFF"""

_ANA = """x = a & b
F = SZP[x] | (((a | b) << 1) & 0x10)
A = x"""

_XRA = """x = a ^ b
F = SZP[x]
A = x"""

_ORA = """x = a | b
F = SZP[x]
A = x"""

_CMP = """x = a - b
F = SZP[x & 0xFF] | (~(a ^ b ^ x) & 0x10) | ((x >> 8) & 1)"""

# operand of register s, M (s=6) or an immediate (s=8)
_OPERAND = {6: "MEM[H << 8 | L]", 8: "IMM8"}


def _accumulator(compute, s):
    """The template applying ``compute`` to register s, M or d8."""
    operand = _OPERAND.get(s) or REG_NAMES[s]
    return "a = A\nb = %s\n%s" % (operand, compute)


def _forms(base):
    return [(base | s, dict(s=s)) for s in REGS]


@ROOM.family("ADD {s}", 4, _forms(0x80))
@ROOM.op(0x86, "ADD M", 7, s=6)
@ROOM.op(0xC6, "ADI d8", 7, s=8)
def add(n, s):
    return _accumulator(_ADD, s)


@ROOM.family("ADC {s}", 4, _forms(0x88))
@ROOM.op(0x8E, "ADC M", 7, s=6)
@ROOM.op(0xCE, "ACI d8", 7, s=8)
def adc(n, s):
    return _accumulator(_ADC, s)


@ROOM.family("SUB {s}", 4, _forms(0x90))
@ROOM.op(0x96, "SUB M", 7, s=6)
@ROOM.op(0xD6, "SUI d8", 7, s=8)
def sub(n, s):
    return _accumulator(_SUB, s)


@ROOM.family("SBB {s}", 4, _forms(0x98))
@ROOM.op(0x9E, "SBB M", 7, s=6)
@ROOM.op(0xDE, "SBI d8", 7, s=8)
def sbb(n, s):
    return _accumulator(_SBB, s)


@ROOM.family("ANA {s}", 4, _forms(0xA0))
@ROOM.op(0xA6, "ANA M", 7, s=6)
@ROOM.op(0xE6, "ANI d8", 7, s=8)
def ana(n, s):
    return _accumulator(_ANA, s)


@ROOM.family("XRA {s}", 4, _forms(0xA8))
@ROOM.op(0xAE, "XRA M", 7, s=6)
@ROOM.op(0xEE, "XRI d8", 7, s=8)
def xra(n, s):
    return _accumulator(_XRA, s)


@ROOM.family("ORA {s}", 4, _forms(0xB0))
@ROOM.op(0xB6, "ORA M", 7, s=6)
@ROOM.op(0xF6, "ORI d8", 7, s=8)
def ora(n, s):
    return _accumulator(_ORA, s)


@ROOM.family("CMP {s}", 4, _forms(0xB8))
@ROOM.op(0xBE, "CMP M", 7, s=6)
@ROOM.op(0xFE, "CPI d8", 7, s=8)
def cmp(n, s):
    return _accumulator(_CMP, s)


# ---- increment / decrement -------------------------------------------------

@ROOM.family("INR {d}", 5, [(0x04 | d << 3, dict(d=d)) for d in REGS])
def inr_r(n, d):
    return """x = ({d} + 1) & 0xFF
{d} = x
F = (F & 1) | INR_F[x]""".format(d="BCDEHL?A"[d])


@ROOM.op(0x34, "INR M", 10)
def inr_m(n):
    return """addr = H << 8 | L
x = (MEM[addr] + 1) & 0xFF
F = (F & 1) | INR_F[x]
MEM[addr] = x"""


@ROOM.family("DCR {d}", 5, [(0x05 | d << 3, dict(d=d)) for d in REGS])
def dcr_r(n, d):
    return """x = ({d} - 1) & 0xFF
{d} = x
F = (F & 1) | DCR_F[x]""".format(d="BCDEHL?A"[d])


@ROOM.op(0x35, "DCR M", 10)
def dcr_m(n):
    return """addr = H << 8 | L
x = (MEM[addr] - 1) & 0xFF
F = (F & 1) | DCR_F[x]
MEM[addr] = x"""


@ROOM.family("INX {rp}", 5, [(0x03 | p << 4, dict(rp=p)) for p in (0, 1, 2)])
def inx(n, rp):
    return """x = {lo} + 1
if x == 0x100:
    {lo} = 0
    {hi} = ({hi} + 1) & 0xFF
else:
    {lo} = x""".format(hi="BDH"[rp], lo="CEL"[rp])


@ROOM.family("DCX {rp}", 5, [(0x0B | p << 4, dict(rp=p)) for p in (0, 1, 2)])
def dcx(n, rp):
    return """x = {lo} - 1
if x < 0:
    {lo} = 0xFF
    {hi} = ({hi} - 1) & 0xFF
else:
    {lo} = x""".format(hi="BDH"[rp], lo="CEL"[rp])


@ROOM.op(0x33, "INX SP", 5)
def inx_sp(n):
    return "SP = (SP + 1) & 0xFFFF"


@ROOM.op(0x3B, "DCX SP", 5)
def dcx_sp(n):
    return "SP = (SP - 1) & 0xFFFF"


# ---- 16-bit add: only CY changes -------------------------------------------

@ROOM.family("DAD {rp}", 10, [(0x09 | p << 4, dict(rp=p)) for p in (0, 1, 2, 3)])
def dad(n, rp):
    pair = "SP" if rp == 3 else "(%s << 8 | %s)" % ("BDH"[rp], "CEL"[rp])
    return """x = (H << 8 | L) + %s
H = (x >> 8) & 0xFF
L = x & 0xFF
F = (F & 0xFE) | (x >> 16)""" % pair


# ---- accumulator specials ----------------------------------------------------

@ROOM.op(0x27, "DAA", 4)
def daa(n):
    return """a = A
f = F
fix = 0x06 if ((a & 0x0F) > 9 or f & 0x10) else 0
carry = f & 1
# the high-nibble test sees the nibble after the low correction's carry
if a > 0x99 or carry:
    fix |= 0x60
    carry = 1
x = a + fix
A = x & 0xFF
F = SZP[x & 0xFF] | (((a & 0x0F) + (fix & 0x0F)) & 0x10) | carry"""


@ROOM.op(0x07, "RLC", 4)
def rlc(n):
    return """a = A
cy = a >> 7
A = ((a << 1) | cy) & 0xFF
F = (F & 0xFE) | cy"""


@ROOM.op(0x0F, "RRC", 4)
def rrc(n):
    return """a = A
cy = a & 1
A = (a >> 1) | (cy << 7)
F = (F & 0xFE) | cy"""


@ROOM.op(0x17, "RAL", 4)
def ral(n):
    return """a = A
f = F
A = ((a << 1) | (f & 1)) & 0xFF
F = (f & 0xFE) | (a >> 7)"""


@ROOM.op(0x1F, "RAR", 4)
def rar(n):
    return """a = A
f = F
A = (a >> 1) | ((f & 1) << 7)
F = (f & 0xFE) | (a & 1)"""


@ROOM.op(0x2F, "CMA", 4)
def cma(n):
    return "A ^= 0xFF"


@ROOM.op(0x37, "STC", 4)
def stc(n):
    return "F |= 1"


@ROOM.op(0x3F, "CMC", 4)
def cmc(n):
    return "F ^= 1"
