"""The instruction "room" of the 8080 core: where every opcode is declared.

Each instruction form is declared once, with a decorator that carries its
assembler text, its T-states (and the taken-branch T-states for conditional
CALL/RET) and the opcode(s) it occupies.  The decorated function is a
*factory*: called once per opcode with the declared T-states ``n`` (and
``t`` for the taken count) plus the variant parameters (register numbers,
condition codes...), it returns the handler ``run(cpu) -> T-states``.
Behaviour, name and timing therefore live side by side, and the same
declaration fills the dispatch table, the cycle tables and the disassembly
table (see ``ROOM.build()``).

Operand placeholders in the text are literal words: ``d8`` (immediate
byte), ``p8`` (port byte), ``d16`` (immediate word), ``a16`` (address).
They also give the instruction length.

Register numbers are the 8080's own encoding, which is also the index into
``cpu.r``: B=0 C=1 D=2 E=3 H=4 L=5 (6 is M, the byte at HL) A=7.
"""

import re
from typing import NamedTuple

REG_NAMES = ("B", "C", "D", "E", "H", "L", "M", "A")
REGS = (0, 1, 2, 3, 4, 5, 7)            # real registers; 6 (M) is memory
PAIR_NAMES = ("B", "D", "H", "SP")        # LXI/DAD/INX/DCX operand names
STACK_PAIR_NAMES = ("B", "D", "H", "PSW")  # PUSH/POP operand names
# condition code -> (name, flag mask, flag value when the condition holds)
CONDITIONS = (("NZ", 0x40, 0x00), ("Z", 0x40, 0x40), ("NC", 0x01, 0x00),
              ("C", 0x01, 0x01), ("PO", 0x04, 0x00), ("PE", 0x04, 0x04),
              ("P", 0x80, 0x00), ("M", 0x80, 0x80))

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

def compiled(source, label, **scope):
    """Compile ``source`` (``def run(cpu): ...``) and return ``run``.

    For the hottest handlers: their variant numbers are written into the
    source as constants, which CPython reads faster than a closure's cells
    (measured on CPUTEST: 3% fewer machine instructions per T-state).
    """
    exec(compile(source, "<i8080 %s>" % label, "exec"), scope)  # noqa: S102
    return scope["run"]


OPERAND_WORDS = re.compile(r"\b(d8|p8|d16|a16)\b")


class Entry(NamedTuple):
    opcode: int
    text: str            # e.g. "MVI B,d8"
    length: int
    cycles: int          # T-states (not-taken count for conditional CALL/RET)
    taken: int           # T-states when a conditional CALL/RET is taken
    handler: object      # run(cpu) -> T-states
    undocumented: bool


class Room:
    """Collects the instruction declarations; ``build()`` makes the tables."""

    def __init__(self):
        self.entries = [None] * 256

    def op(self, opcode, text, cycles, taken=None, undocumented=False, **params):
        """Declare one opcode; the factory gets ``n`` (and ``t``) + params."""
        return self.family(text, cycles, [(opcode, params)], taken, undocumented)

    def family(self, text, cycles, variants, taken=None, undocumented=False):
        """Declare a family: ``variants`` is [(opcode, params), ...].

        ``text`` may name params in braces; register numbers are shown by
        name: {r} {d} {s} -> B..A, {rp} -> B/D/H/SP, {pp} -> B/D/H/PSW,
        {cc} -> NZ..M, {k} -> the number itself.
        """
        def decorate(factory):
            for opcode, params in variants:
                names = _display(params)
                shown = text.format(**names)
                if taken is None:
                    handler = factory(n=cycles, **params)
                else:
                    handler = factory(n=cycles, t=taken, **params)
                self._add(Entry(opcode, shown, _length(shown), cycles,
                                cycles if taken is None else taken, handler,
                                undocumented))
            return factory
        return decorate

    def _add(self, entry):
        if self.entries[entry.opcode] is not None:
            raise ValueError("opcode %02XH declared twice" % entry.opcode)
        self.entries[entry.opcode] = entry

    def build(self):
        """Return (dispatch, cycles, taken, entries) as 256-long tuples."""
        missing = [i for i, e in enumerate(self.entries) if e is None]
        if missing:
            raise ValueError("opcodes not declared: %s" %
                             " ".join("%02X" % i for i in missing))
        es = tuple(self.entries)
        return (tuple(e.handler for e in es), tuple(e.cycles for e in es),
                tuple(e.taken for e in es), es)


def _display(params):
    names = {}
    for key, value in params.items():
        if key in ("r", "d", "s") and value < 8:   # s=8 marks an immediate
            names[key] = REG_NAMES[value]
        elif key == "rp":
            names[key] = PAIR_NAMES[value]
        elif key == "pp":
            names[key] = STACK_PAIR_NAMES[value]
        elif key == "cc":
            names[key] = CONDITIONS[value][0]
        else:
            names[key] = value
    return names


def _length(text):
    m = OPERAND_WORDS.search(text)
    if m is None:
        return 1
    return 2 if m.group(1) in ("d8", "p8") else 3


ROOM = Room()
