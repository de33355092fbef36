"""Translated blocks: straight runs of 8080 instructions as one Python function each.

``I8080.run`` looks the PC up in a CPU's ``Blocks.blocks`` ({address: function});
an address it misses ``THRESHOLD`` times is translated: the instructions from there
up to the first that always transfers control (JMP, CALL, RET, RST, PCHL), the first
``stamped`` one (IN, OUT, EI, HLT: they run alone, with ``cpu.cycles`` set) or
``MAX_INSTRUCTIONS``, their templates (the opcode declarations of ``i8080_room``,
the same text that makes the handlers) written one after the other with the registers
in locals and the operands as constants.  A conditional jump, call or return leaves
the block when taken; a block whose last instruction jumps back to its start loops
inside the function.  Until then the address runs ``cold``: one handler call per
instruction, as before blocks.

Exactly the T-states of one instruction at a time: a block starts only if the run's
cycle limit lies beyond all of its instructions but the last (else ``cold`` runs it
one instruction at a time), so a run stops after the same instruction as before; no
bus call happens inside a block, and every block returns the count at its exit.

Self-modifying code: ``code`` counts, for each byte, the blocks made from it.  A store
into such a byte (from a block or a handler) drops those blocks; a block storing there
leaves after that instruction, so the next one runs the new bytes.  A byte stored
into ``VOLATILE`` times is not translated again.  Writes from outside the core (a
loader, the BDOS, a test) are found at the next ``run()``: the memory is compared with
the copy taken when the last run ended, page by page where blocks lie.  A device that
writes memory from inside an IN or OUT must call ``cpu.code_written(address...)``.
"""

from . import i8080_ops_alu, i8080_ops_ctl, i8080_ops_data  # noqa: F401  (fill ROOM)
from .i8080_room import ROOM
from .i8080_template import JUMP, OPERANDS, REGISTER_INDEX, SCOPE, STORE

DISPATCH, _, _, ENTRIES = ROOM.build()

THRESHOLD = 48          # misses at an address before its block is translated
MAX_INSTRUCTIONS = 24   # per block
MAX_BYTES = 3 * MAX_INSTRUCTIONS
VOLATILE = 4            # stores into a translated byte before it stays cold
STOPPED = 1 << 64       # added to a returned count: the run must stop (stop(), until_pc)
_COLD_FOREVER = -(1 << 40)

# per opcode: 0 runs on, 1 may transfer control (cold stops after it, so the
# address it goes to is counted), 2 stamped
KIND = tuple(2 if e.stamped else 1 if any(JUMP.match(ln) for ln in e.template.lines)
             else 0 for e in ENTRIES)

# (start, bytes, may loop) -> function, shared by every CPU: the same program at the
# same address (a test suite's many runs of MBASIC) is translated once per process
_FUNCS = {}


def cold(cpu, cyc, end):
    """Run instructions one handler at a time up to the end of a block's worth (a
    transfer, a stamped instruction, the limit or ``until``); return the count."""
    mem = cpu.mem
    until = cpu._until
    n = 0
    while True:
        pc = cpu.pc
        op = mem[pc]
        k = KIND[op]
        if k == 2:
            if n:
                break
            cpu.cycles = cyc           # the start-of-instruction stamp of IN/OUT/EI
            cpu.pc = (pc + 1) & 0xFFFF
            cyc += DISPATCH[op](cpu)
            cpu.instructions += 1
            return cyc + STOPPED if cpu._limit < 0 else cyc
        cpu.pc = (pc + 1) & 0xFFFF
        cyc += DISPATCH[op](cpu)
        n += 1
        if k or cyc >= end or cpu.pc == until:
            break
    cpu.instructions += n
    return cyc


def miss(cpu, cyc, end):
    """The run loop's default for an address with no block: count it, translate it
    once it is hot, else run it cold."""
    bk = cpu._bk
    pc = cpu.pc
    heat = bk.heat
    h = heat.get(pc, 0) + 1
    heat[pc] = h
    if h >= THRESHOLD:
        fn = bk.translate(pc)
        if fn is not None:
            return fn(cpu, cyc, end)
        heat[pc] = _COLD_FOREVER
    return cold(cpu, cyc, end)


def until_stop(cpu, cyc, end):
    """What a run with ``until_pc`` finds at that address: stop."""
    return cyc + STOPPED


_SCOPE = dict(SCOPE, COLD=cold)


class Blocks:
    """One memory's translated blocks (see the module's docstring)."""

    __slots__ = ("mem", "code", "blocks", "meta", "heat", "pages", "interior", "vol",
                 "snap", "until")

    def __init__(self, mem):
        self.mem = mem
        self.code = bytearray(0x10000)   # blocks made from each byte
        self.blocks = {}                 # start -> function (the run loop's view)
        self.meta = {}                   # start -> (end, bytes, inner starts, function)
        self.heat = {}                   # start -> misses so far
        self.pages = {}                  # page -> starts of blocks on it
        self.interior = {}               # address -> starts of blocks with it inside
        self.vol = bytearray(0x10000)    # stores into translated code, per byte
        self.snap = None                 # the memory when the last run ended
        self.until = -1                  # the running run's until_pc

    def translate(self, start):
        """Make (or find) the block at ``start``, enter it; None if it has none."""
        mem, vol, until = self.mem, self.vol, self.until
        instrs = []
        a = start
        while len(instrs) < MAX_INSTRUCTIONS:
            e = ENTRIES[mem[a]]
            size = e.length
            if (e.stamped or a + size > 0x10000 or (a == until and a != start)
                    or max(vol[a:a + size]) >= VOLATILE):
                break
            instrs.append((a, e, mem[a:a + size]))
            a += size
            if e.template.jumps:
                break
        if not instrs:
            return None
        code = bytes(mem[start:a])
        key = (start, code, start != until)
        fn = _FUNCS.get(key)
        if fn is None:
            fn = _FUNCS[key] = _compile(start, instrs, start != until)
        inner = tuple(i[0] for i in instrs[1:])
        self.meta[start] = (a, code, inner, fn)
        if start != until:
            self.blocks[start] = fn
        counts = self.code
        for b in range(start, a):
            counts[b] += 1
        for p in range(start >> 8, ((a - 1) >> 8) + 1):
            self.pages.setdefault(p, set()).add(start)
        for b in inner:
            self.interior.setdefault(b, set()).add(start)
        return fn

    def drop(self, start):
        """Forget the block at ``start``."""
        end, _, inner, fn = self.meta.pop(start)
        if self.blocks.get(start) is fn:
            del self.blocks[start]
        counts = self.code
        for b in range(start, end):
            counts[b] -= 1
        for p in range(start >> 8, ((end - 1) >> 8) + 1):
            self.pages[p].discard(start)
        for b in inner:
            holders = self.interior[b]
            holders.discard(start)
            if not holders:
                del self.interior[b]

    def written(self, addresses):
        """The core stored into translated bytes: drop the blocks made from them."""
        for w in addresses:
            if not self.code[w]:
                continue
            if self.vol[w] < 255:
                self.vol[w] += 1
            for s in range(max(0, w - MAX_BYTES), w + 1):
                held = self.meta.get(s)
                if held is not None and held[0] > w:
                    self.drop(s)

    def sync(self):
        """Before a run: drop the blocks whose bytes changed since the last one."""
        mem, snap = self.mem, self.snap
        if snap is None or not self.meta or mem == snap:
            return
        for p, starts in self.pages.items():
            lo = p << 8
            if starts and mem[lo:lo + 256] != snap[lo:lo + 256]:
                for s in list(starts):
                    held = self.meta.get(s)
                    if held is not None and mem[s:held[0]] != held[1]:
                        self.drop(s)


def _compile(start, instrs, may_loop):
    """The function of one block (see the module's docstring)."""
    source = _source(start, instrs, may_loop)
    scope = dict(_SCOPE)
    exec(compile(source, "<i8080 block %04X>" % start, "exec"), scope)  # noqa: S102
    return scope["block"]


def _source(start, instrs, may_loop):
    names, writes, stores = set(), set(), False
    for _, e, _ in instrs:
        names |= e.template.names
        writes |= e.template.writes
        stores = stores or e.template.stores
    k = len(instrs)
    pre = sum(e.cycles for _, e, _ in instrs[:-1])
    last_addr, last, last_bytes = instrs[-1]

    def back_edge(a, e, b, line):
        # a jump to the block's own start: the block loops inside its function
        return (may_loop and e.length == 3 and line.strip() == "PC = IMM16"
                and (b[1] | b[2] << 8) == start)

    loop = any(back_edge(a, e, b, ln) for a, e, b in instrs for ln in e.template.lines)
    base = "        " if loop else "    "
    regs = sorted(REGISTER_INDEX[x] for x in names if x in REGISTER_INDEX)
    back = ["r[%d] = %s" % (REGISTER_INDEX[x], x) for x in sorted(writes)
            if x in REGISTER_INDEX]
    back += ["cpu.f = F"] if "F" in writes else []
    back += ["cpu.sp = SP"] if "SP" in writes else []

    def leave(ind, target, cycles, j, ret=None):
        count = ("n + %d" % j if j else "n") if loop else str(j)
        done = "cyc + %d" % cycles if cycles else "cyc"
        return [ind + ln for ln in back + ["cpu.pc = %s" % target,
                                           "cpu.instructions += %s" % count,
                                           "return %s" % (ret(done) if ret else done)]]

    out = ["def block(cpu, cyc, end):"]
    if pre:
        out += ["    if cyc + %d >= end:" % pre, "        return COLD(cpu, cyc, end)"]
    if regs:
        out.append("    r = cpu.r")
    out += ["    %s = r[%d]" % ("BCDEHL?A"[i], i) for i in regs]
    out += ["    F = cpu.f"] if "F" in names else []
    out += ["    SP = cpu.sp"] if "SP" in names else []
    out += ["    code = cpu.code"] if stores else []
    if loop:
        out += ["    n = 0", "    while True:"]
    head = len(out)
    done = 0
    for i, (a, e, b) in enumerate(instrs):
        size = e.length
        ops = {"NEXT": str((a + size) & 0xFFFF)}
        if size > 1:
            ops["IMM8"] = ops["IMMLO"] = str(b[1])
        if size > 2:
            ops["IMMHI"] = str(b[2])
            ops["IMM16"] = str(b[1] | b[2] << 8)

        def sub(text, ops=ops):
            return OPERANDS.sub(lambda m: ops[m.group(1)], text).replace("MEM", "m")

        lines = e.template.lines
        n_stores = sum(1 for ln in lines if STORE.match(ln))
        s_index = 0
        for li, line in enumerate(lines):
            store, jump = STORE.match(line), JUMP.match(line)
            if store:
                ind, addr, value = store.groups()
                out += [base + "%sw%d = %s" % (ind, s_index, sub(addr)),
                        base + "%sm[w%d] = %s" % (ind, s_index, sub(value))]
                s_index += 1
                if s_index == n_stores:
                    follow = JUMP.match(lines[li + 1]) if li + 1 < len(lines) else None
                    if follow:
                        target, cycles = sub(follow.group(2)), done + e.taken
                    else:
                        target, cycles = ops["NEXT"], done + e.cycles
                    ws = ", ".join("w%d" % x for x in range(n_stores))
                    out.append(base + "%sif %s:" % (ind, " or ".join(
                        "code[w%d]" % x for x in range(n_stores))))
                    out += leave(base + ind + "    ", target, cycles, i + 1,
                                 lambda d, ws=ws: "WRITTEN(cpu, %s, %s)" % (d, ws))
            elif jump:
                ind, target = jump.groups()
                if back_edge(a, e, b, line):
                    out += [base + ind + "cyc += %d" % (done + e.taken),
                            base + ind + "n += %d" % (i + 1),
                            base + ind + "if cyc + %d < end:" % pre,
                            base + ind + "    continue"]
                    out += leave(base + ind, str(start), 0, 0)
                else:
                    out += leave(base + ind, sub(target), done + e.taken, i + 1)
            else:
                out.append(base + sub(line))
        done += e.cycles
    if not last.template.jumps:
        out += leave(base, str((last_addr + last.length) & 0xFFFF), done, k)
    if any("m[" in line for line in out[head:]):
        out.insert(head - 2 if loop else head, "    m = cpu.mem")
    return "\n".join(out) + "\n"
