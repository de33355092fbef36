"""The instruction "room" of the 8080 core: where every opcode is declared.

Each instruction form is declared once, with a decorator that carries its
assembler text, its T-states (and the taken-branch T-states for conditional
CALL/RET) and the opcode(s) it occupies.  The decorated function is a
*factory*: called once per opcode with the declared T-states ``n`` (and
``t`` for the taken count) plus the variant parameters (register numbers,
condition codes...), it returns the instruction's behaviour as a *template*:
a few lines of Python over the machine's state.  The same template makes the
opcode's handler ``run(cpu) -> T-states`` (``handler_source``) and its part
of a translated block of instructions (``i8080_blocks``), so behaviour, name
and timing live side by side and nowhere else; the declarations also fill
the cycle tables and the disassembly table (see ``ROOM.build()``).

The template language:

* ``A B C D E H L`` the registers, ``F`` the flag byte, ``SP`` the stack
  pointer: read and assigned as names (a handler maps them to ``cpu.r[i]``,
  ``cpu.f``, ``cpu.sp``; a block keeps them in locals).
* ``MEM[x]`` reads memory; a line ``MEM[x] = y`` is a store (a handler and a
  block check it against the translated code; stores are the last lines of
  their path, before a ``PC =`` line if any).
* ``IMM8``, ``IMM16``: the operand byte / word (``IMMLO``, ``IMMHI``: the
  word's two bytes); ``NEXT``: the address of the
  next instruction (a block has them as constants).
* ``PC = x``: the instruction transfers control to ``x`` and takes the taken
  T-states ``t`` (``n`` without ``taken``); it is the last line of its
  branch.  A template whose last unindented line is ``PC = ...`` always
  transfers (JMP, CALL, RET, RST, PCHL) and ends a block.
* Lowercase names are temporaries; ``cpu`` is the CPU itself (for the few
  instructions declared ``stamped``: IN, OUT, EI, HLT, which read
  ``cpu.cycles`` or may stop the run and so never enter a block).

Operand placeholders in the text are literal words: ``d8`` (immediate
byte), ``p8`` (port byte), ``d16`` (immediate word), ``a16`` (address).
They also give the instruction length.

Register numbers are the 8080's own encoding, which is also the index into
``cpu.r``: B=0 C=1 D=2 E=3 H=4 L=5 (6 is M, the byte at HL) A=7.
"""

import re
from typing import NamedTuple

from .i8080_template import SCOPE, Template, handlers_code

REG_NAMES = ("B", "C", "D", "E", "H", "L", "M", "A")
REGS = (0, 1, 2, 3, 4, 5, 7)            # real registers; 6 (M) is memory
PAIR_NAMES = ("B", "D", "H", "SP")        # LXI/DAD/INX/DCX operand names
STACK_PAIR_NAMES = ("B", "D", "H", "PSW")  # PUSH/POP operand names
# condition code -> (name, flag mask, flag value when the condition holds)
CONDITIONS = (("NZ", 0x40, 0x00), ("Z", 0x40, 0x40), ("NC", 0x01, 0x00),
              ("C", 0x01, 0x01), ("PO", 0x04, 0x00), ("PE", 0x04, 0x04),
              ("P", 0x80, 0x00), ("M", 0x80, 0x80))

OPERAND_WORDS = re.compile(r"\b(d8|p8|d16|a16)\b")


class Entry(NamedTuple):
    opcode: int
    text: str            # e.g. "MVI B,d8"
    length: int
    cycles: int          # T-states (not-taken count for conditional CALL/RET)
    taken: int           # T-states when a conditional CALL/RET is taken
    handler: object      # run(cpu) -> T-states, made from the template
    undocumented: bool
    template: object     # i8080_template.Template: the behaviour
    stamped: bool        # reads cpu.cycles or may stop a run: IN OUT EI HLT


class Room:
    """Collects the instruction declarations; ``build()`` makes the tables."""

    def __init__(self):
        self.entries = [None] * 256
        self.built = None

    def op(self, opcode, text, cycles, taken=None, undocumented=False, stamped=False,
           **params):
        """Declare one opcode; the factory gets ``n`` (and ``t``) + params."""
        return self.family(text, cycles, [(opcode, params)], taken, undocumented, stamped)

    def family(self, text, cycles, variants, taken=None, undocumented=False, stamped=False):
        """Declare a family: ``variants`` is [(opcode, params), ...].

        ``text`` may name params in braces; register numbers are shown by
        name: {r} {d} {s} -> B..A, {rp} -> B/D/H/SP, {pp} -> B/D/H/PSW,
        {cc} -> NZ..M, {k} -> the number itself.  The factory returns the
        template (see the module's docstring).
        """
        def decorate(factory):
            for opcode, params in variants:
                names = _display(params)
                shown = text.format(**names)
                if taken is None:
                    source = factory(n=cycles, **params)
                else:
                    source = factory(n=cycles, t=taken, **params)
                self._add(Entry(opcode, shown, _length(shown), cycles,
                                cycles if taken is None else taken, None,
                                undocumented, Template(source), stamped))
            return factory
        return decorate

    def _add(self, entry):
        if self.entries[entry.opcode] is not None:
            raise ValueError("opcode %02XH declared twice" % entry.opcode)
        self.entries[entry.opcode] = entry

    def build(self):
        """Return (dispatch, cycles, taken, entries) as 256-long tuples (made once)."""
        if self.built is not None:
            return self.built
        missing = [i for i, e in enumerate(self.entries) if e is None]
        if missing:
            raise ValueError("opcodes not declared: %s" %
                             " ".join("%02X" % i for i in missing))
        scope = dict(SCOPE)
        exec(handlers_code(self.entries), scope)  # noqa: S102
        es = tuple(e._replace(handler=scope["op_%02X" % e.opcode]) for e in self.entries)
        self.built = (tuple(e.handler for e in es), tuple(e.cycles for e in es),
                      tuple(e.taken for e in es), es)
        return self.built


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
