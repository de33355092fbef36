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

The S, Z and P bits come from the precomputed SZP table.
"""

from .i8080_room import DCR_F, INR_F, REGS, ROOM, SZP, compiled

# ---- the eight accumulator operations --------------------------------------
# Each is the source of a statement block that takes A in ``a`` and the
# operand byte in ``b`` and sets A (``r[7]``) and the flags.  The block is
# compiled once per opcode, inlined with its operand fetch, so a handler is
# one Python call with no helper call inside.

_ADD = """x = a + b
cpu.f = SZP[x & 0xFF] | ((a ^ b ^ x) & 0x10) | (x >> 8)
r[7] = x & 0xFF"""

_ADC = """x = a + b + (cpu.f & 1)
cpu.f = SZP[x & 0xFF] | ((a ^ b ^ x) & 0x10) | (x >> 8)
r[7] = x & 0xFF"""

_SUB = """x = a - b
cpu.f = SZP[x & 0xFF] | (~(a ^ b ^ x) & 0x10) | ((x >> 8) & 1)
r[7] = x & 0xFF"""

_SBB = """x = a - b - (cpu.f & 1)
cpu.f = SZP[x & 0xFF] | (~(a ^ b ^ x) & 0x10) | ((x >> 8) & 1)
r[7] = x & 0xFF"""

_ANA = """x = a & b
cpu.f = SZP[x] | (((a | b) << 1) & 0x10)
r[7] = x"""

_XRA = """x = a ^ b
cpu.f = SZP[x]
r[7] = x"""

_ORA = """x = a | b
cpu.f = SZP[x]
r[7] = x"""

_CMP = """x = a - b
cpu.f = SZP[x & 0xFF] | (~(a ^ b ^ x) & 0x10) | ((x >> 8) & 1)"""

# operand fetch of register s, M (s=6) or an immediate (s=8)
_FETCH = {6: "b = cpu.mem[r[4] << 8 | r[5]]",
          8: "pc = cpu.pc\ncpu.pc = (pc + 1) & 0xFFFF\nb = cpu.mem[pc]"}


def _accumulator(compute, n, s):
    """Compile the handler applying ``compute`` to register s, M or d8."""
    fetch = _FETCH.get(s, "b = r[%d]" % s)
    body = "r = cpu.r\na = r[7]\n%s\n%s\nreturn %d" % (fetch, compute, n)
    source = "def run(cpu):\n" + "".join("    " + line + "\n" for line in body.split("\n"))
    scope = {"SZP": SZP}
    exec(compile(source, "<i8080 accumulator op>", "exec"), scope)  # noqa: S102
    return scope["run"]


def _forms(base):
    return [(base | s, dict(s=s)) for s in REGS]


@ROOM.family("ADD {s}", 4, _forms(0x80))
@ROOM.op(0x86, "ADD M", 7, s=6)
@ROOM.op(0xC6, "ADI d8", 7, s=8)
def add(n, s):
    return _accumulator(_ADD, n, s)


@ROOM.family("ADC {s}", 4, _forms(0x88))
@ROOM.op(0x8E, "ADC M", 7, s=6)
@ROOM.op(0xCE, "ACI d8", 7, s=8)
def adc(n, s):
    return _accumulator(_ADC, n, s)


@ROOM.family("SUB {s}", 4, _forms(0x90))
@ROOM.op(0x96, "SUB M", 7, s=6)
@ROOM.op(0xD6, "SUI d8", 7, s=8)
def sub(n, s):
    return _accumulator(_SUB, n, s)


@ROOM.family("SBB {s}", 4, _forms(0x98))
@ROOM.op(0x9E, "SBB M", 7, s=6)
@ROOM.op(0xDE, "SBI d8", 7, s=8)
def sbb(n, s):
    return _accumulator(_SBB, n, s)


@ROOM.family("ANA {s}", 4, _forms(0xA0))
@ROOM.op(0xA6, "ANA M", 7, s=6)
@ROOM.op(0xE6, "ANI d8", 7, s=8)
def ana(n, s):
    return _accumulator(_ANA, n, s)


@ROOM.family("XRA {s}", 4, _forms(0xA8))
@ROOM.op(0xAE, "XRA M", 7, s=6)
@ROOM.op(0xEE, "XRI d8", 7, s=8)
def xra(n, s):
    return _accumulator(_XRA, n, s)


@ROOM.family("ORA {s}", 4, _forms(0xB0))
@ROOM.op(0xB6, "ORA M", 7, s=6)
@ROOM.op(0xF6, "ORI d8", 7, s=8)
def ora(n, s):
    return _accumulator(_ORA, n, s)


@ROOM.family("CMP {s}", 4, _forms(0xB8))
@ROOM.op(0xBE, "CMP M", 7, s=6)
@ROOM.op(0xFE, "CPI d8", 7, s=8)
def cmp(n, s):
    return _accumulator(_CMP, n, s)


# ---- increment / decrement -------------------------------------------------

@ROOM.family("INR {d}", 5, [(0x04 | d << 3, dict(d=d)) for d in REGS])
def inr_r(n, d):
    return compiled("""def run(cpu):
    r = cpu.r
    x = (r[%d] + 1) & 0xFF
    r[%d] = x
    cpu.f = (cpu.f & 1) | INR_F[x]
    return %d
""" % (d, d, n), "inr", INR_F=INR_F)


@ROOM.op(0x34, "INR M", 10)
def inr_m(n):
    def run(cpu):
        r = cpu.r
        m = cpu.mem
        addr = r[4] << 8 | r[5]
        x = (m[addr] + 1) & 0xFF
        m[addr] = x
        cpu.f = (cpu.f & 1) | INR_F[x]
        return n
    return run


@ROOM.family("DCR {d}", 5, [(0x05 | d << 3, dict(d=d)) for d in REGS])
def dcr_r(n, d):
    return compiled("""def run(cpu):
    r = cpu.r
    x = (r[%d] - 1) & 0xFF
    r[%d] = x
    cpu.f = (cpu.f & 1) | DCR_F[x]
    return %d
""" % (d, d, n), "dcr", DCR_F=DCR_F)


@ROOM.op(0x35, "DCR M", 10)
def dcr_m(n):
    def run(cpu):
        r = cpu.r
        m = cpu.mem
        addr = r[4] << 8 | r[5]
        x = (m[addr] - 1) & 0xFF
        m[addr] = x
        cpu.f = (cpu.f & 1) | DCR_F[x]
        return n
    return run


@ROOM.family("INX {rp}", 5, [(0x03 | p << 4, dict(rp=p)) for p in (0, 1, 2)])
def inx(n, rp):
    hi, lo = 2 * rp, 2 * rp + 1

    def run(cpu):
        r = cpu.r
        x = r[lo] + 1
        if x == 0x100:
            r[lo] = 0
            r[hi] = (r[hi] + 1) & 0xFF
        else:
            r[lo] = x
        return n
    return run


@ROOM.family("DCX {rp}", 5, [(0x0B | p << 4, dict(rp=p)) for p in (0, 1, 2)])
def dcx(n, rp):
    hi, lo = 2 * rp, 2 * rp + 1

    def run(cpu):
        r = cpu.r
        x = r[lo] - 1
        if x < 0:
            r[lo] = 0xFF
            r[hi] = (r[hi] - 1) & 0xFF
        else:
            r[lo] = x
        return n
    return run


@ROOM.op(0x33, "INX SP", 5)
def inx_sp(n):
    def run(cpu):
        cpu.sp = (cpu.sp + 1) & 0xFFFF
        return n
    return run


@ROOM.op(0x3B, "DCX SP", 5)
def dcx_sp(n):
    def run(cpu):
        cpu.sp = (cpu.sp - 1) & 0xFFFF
        return n
    return run


# ---- 16-bit add: only CY changes -------------------------------------------

@ROOM.family("DAD {rp}", 10, [(0x09 | p << 4, dict(rp=p)) for p in (0, 1, 2, 3)])
def dad(n, rp):
    hi, lo = 2 * rp, 2 * rp + 1

    if rp == 3:
        def run(cpu):
            r = cpu.r
            x = (r[4] << 8 | r[5]) + cpu.sp
            r[4] = (x >> 8) & 0xFF
            r[5] = x & 0xFF
            cpu.f = (cpu.f & 0xFE) | (x >> 16)
            return n
    else:
        def run(cpu):
            r = cpu.r
            x = (r[4] << 8 | r[5]) + (r[hi] << 8 | r[lo])
            r[4] = (x >> 8) & 0xFF
            r[5] = x & 0xFF
            cpu.f = (cpu.f & 0xFE) | (x >> 16)
            return n
    return run


# ---- accumulator specials ----------------------------------------------------

@ROOM.op(0x27, "DAA", 4)
def daa(n):
    def run(cpu):
        r = cpu.r
        a = r[7]
        f = cpu.f
        low = a & 0x0F
        fix = 0x06 if (low > 9 or f & 0x10) else 0
        carry = f & 1
        # the high-nibble test sees the nibble after the low correction's carry
        if a > 0x99 or carry:
            fix |= 0x60
            carry = 1
        x = a + fix
        ac = ((a & 0x0F) + (fix & 0x0F)) & 0x10
        r[7] = x & 0xFF
        cpu.f = SZP[x & 0xFF] | ac | carry
        return n
    return run


@ROOM.op(0x07, "RLC", 4)
def rlc(n):
    def run(cpu):
        r = cpu.r
        a = r[7]
        cy = a >> 7
        r[7] = ((a << 1) | cy) & 0xFF
        cpu.f = (cpu.f & 0xFE) | cy
        return n
    return run


@ROOM.op(0x0F, "RRC", 4)
def rrc(n):
    def run(cpu):
        r = cpu.r
        a = r[7]
        cy = a & 1
        r[7] = (a >> 1) | (cy << 7)
        cpu.f = (cpu.f & 0xFE) | cy
        return n
    return run


@ROOM.op(0x17, "RAL", 4)
def ral(n):
    def run(cpu):
        r = cpu.r
        a = r[7]
        f = cpu.f
        r[7] = ((a << 1) | (f & 1)) & 0xFF
        cpu.f = (f & 0xFE) | (a >> 7)
        return n
    return run


@ROOM.op(0x1F, "RAR", 4)
def rar(n):
    def run(cpu):
        r = cpu.r
        a = r[7]
        f = cpu.f
        r[7] = (a >> 1) | ((f & 1) << 7)
        cpu.f = (f & 0xFE) | (a & 1)
        return n
    return run


@ROOM.op(0x2F, "CMA", 4)
def cma(n):
    def run(cpu):
        r = cpu.r
        r[7] ^= 0xFF
        return n
    return run


@ROOM.op(0x37, "STC", 4)
def stc(n):
    def run(cpu):
        cpu.f |= 1
        return n
    return run


@ROOM.op(0x3F, "CMC", 4)
def cmc(n):
    def run(cpu):
        cpu.f ^= 1
        return n
    return run
