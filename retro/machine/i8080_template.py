"""The templates of the 8080's instructions (see ``i8080_room``): their parse, and
the handler ``run(cpu) -> T-states`` each opcode's template makes.

A handler runs with ``cpu.pc`` past the opcode byte; it maps the template's state
names to the CPU (``A`` -> ``r[7]``, ``F`` -> ``cpu.f``, ``SP`` -> ``cpu.sp``),
reads its operand from memory at ``cpu.pc`` and moves ``cpu.pc`` past it before
the body runs (so a bus called from IN/OUT sees PC at the next instruction).
Every store is checked against ``cpu.code``, the map of the bytes that
translated blocks were made from (``i8080_blocks``): a hit drops those blocks.
"""

import marshal
import os
import re
import sys
import textwrap
import zlib

# PSW flag bits: S Z 0 AC 0 P 1 CY
FLAG_S, FLAG_Z, FLAG_AC, FLAG_P, FLAG_CY = 0x80, 0x40, 0x10, 0x04, 0x01
FLAG_ONE = 0x02           # bit 1 always reads 1 on the 8080
FLAG_KEEP = 0xD5          # bits that are real flags (5 and 3 always read 0)


def _szp(v):
    parity_even = bin(v).count("1") % 2 == 0
    return (v & 0x80) | (0x40 if v == 0 else 0) | (0x04 if parity_even else 0) | FLAG_ONE


# S, Z, P (and the constant 1 of bit 1) of every byte result.
SZP = tuple(_szp(v) for v in range(256))
# INR/DCR flags of a result (CY is kept by the caller).  The 8080 computes
# INR as r+1 and DCR as r+0FFH, so AC is the carry out of bit 3 of that sum.
INR_F = tuple(SZP[v] | (FLAG_AC if v & 0x0F == 0x00 else 0) for v in range(256))
DCR_F = tuple(SZP[v] | (FLAG_AC if v & 0x0F != 0x0F else 0) for v in range(256))


# the template's state names and where a handler finds them
SLOTS = {"B": "r[0]", "C": "r[1]", "D": "r[2]", "E": "r[3]", "H": "r[4]", "L": "r[5]",
         "A": "r[7]", "F": "cpu.f", "SP": "cpu.sp"}
REGISTER_INDEX = {"B": 0, "C": 1, "D": 2, "E": 3, "H": 4, "L": 5, "A": 7}
STATE = re.compile(r"\b(A|B|C|D|E|H|L|F|SP)\b")
OPERANDS = re.compile(r"\b(IMM8|IMM16|IMMLO|IMMHI|NEXT)\b")
STORE = re.compile(r"^(\s*)MEM\[(.+)\] = (.+)$")
JUMP = re.compile(r"^(\s*)PC = (.+)$")
_ASSIGN = re.compile(r"([A-Za-z_][\w, ]*?)\s*[-+|&^]?=(?!=)")


def written(cpu, cyc, *addresses):
    """A store hit translated code: drop the blocks holding ``addresses``; ``cyc``."""
    cpu.code_written(*addresses)
    return cyc


# what every handler and block sees as globals
SCOPE = {"SZP": SZP, "INR_F": INR_F, "DCR_F": DCR_F, "FLAG_KEEP": FLAG_KEEP,
         "FLAG_ONE": FLAG_ONE, "WRITTEN": written}


class Template:
    """One instruction's template, parsed: ``lines``, the state names it uses
    (``names``) and assigns (``writes``), whether it stores (``stores``) and whether
    it always transfers control (``jumps``)."""

    __slots__ = ("lines", "names", "writes", "stores", "jumps")

    def __init__(self, text):
        self.lines = textwrap.dedent(text).strip("\n").split("\n")
        self.names = set(STATE.findall(text))
        self.writes = set()
        for line in self.lines:
            m = _ASSIGN.match(line.strip())
            if m:
                self.writes |= {t.strip() for t in m.group(1).split(",")} & set(SLOTS)
        self.stores = any(STORE.match(line) for line in self.lines)
        last = [line for line in self.lines if not line.startswith(" ")][-1]
        self.jumps = last.startswith("PC = ")


def handler_source(name, template, length, n, t):
    """The source of ``def <name>(cpu)``, the handler of one opcode."""
    ops = {"IMM8": "m[pc]", "IMM16": "(m[pc] | m[(pc + 1) & 0xFFFF] << 8)",
           "IMMLO": "m[pc]", "IMMHI": "m[(pc + 1) & 0xFFFF]",
           "NEXT": "pc" if length == 1 else "((pc + %d) & 0xFFFF)" % (length - 1)}
    def sub(text):
        text = OPERANDS.sub(lambda m: ops[m.group(1)], text)
        return STATE.sub(lambda m: SLOTS[m.group(1)], text).replace("MEM", "m")

    body = []
    for line in template.lines:
        store, jump = STORE.match(line), JUMP.match(line)
        if store:
            ind, addr, value = store.groups()
            body += ["%sw = %s" % (ind, sub(addr)), "%sm[w] = %s" % (ind, sub(value)),
                     "%sif cpu.code[w]:" % ind, "%s    WRITTEN(cpu, 0, w)" % ind]
        elif jump:
            ind, target = jump.groups()
            body += ["%scpu.pc = %s" % (ind, sub(target)), "%sreturn %d" % (ind, t)]
        else:
            body.append(sub(line))
    text = "\n".join(body)
    head = []
    if re.search(r"\br\[", text):
        head.append("r = cpu.r")
    if re.search(r"\bm\[", text) or "m[pc]" in text:
        head.append("m = cpu.mem")
    if re.search(r"(?<![.\w])pc\b", text) or (length > 1 and not template.jumps):
        head.append("pc = cpu.pc")
    if length > 1 and not template.jumps:
        head.append("cpu.pc = (pc + %d) & 0xFFFF" % (length - 1))
    if not template.jumps:
        body.append("return %d" % n)
    return "def %s(cpu):\n%s\n" % (name, "\n".join("    " + ln for ln in head + body))


def handlers_code(entries):
    """The code object defining every opcode's handler (``op_XX``), compiled once per
    version of the templates and this generator and kept in the user's cache
    (``retro/usercache.py``; never inside the package, which an installed wheel may
    not own: ``RETRO_CACHE_DIR=off``, compiled each time); compiling the 256 handlers
    is most of the core's import time."""
    from ..usercache import directory

    text = open(__file__, "rb").read() + repr([
        (e.opcode, e.template.lines, e.length, e.cycles, e.taken) for e in entries]).encode()
    key = "%08x%08x" % (zlib.crc32(text), zlib.adler32(text))
    where = directory()
    path = None if where is None else os.path.join(
        where, "i8080-handlers-%s-%s.marshal" % (sys.implementation.cache_tag, key))
    if path is not None:
        try:
            with open(path, "rb") as f:
                return marshal.load(f)
        except (OSError, EOFError, ValueError, TypeError):
            pass
    source = "".join(handler_source("op_%02X" % e.opcode, e.template, e.length,
                                    e.cycles, e.taken) for e in entries)
    code = compile(source, "<i8080 handlers>", "exec")
    if path is not None:
        try:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            part = "%s.%d" % (path, os.getpid())
            with open(part, "wb") as f:
                marshal.dump(code, f)
            os.replace(part, path)
        except OSError:
            pass
    return code
