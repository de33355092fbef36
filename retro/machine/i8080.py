"""Intel 8080 CPU core with exact T-state timing.

Usage::

    cpu = I8080(memory, bus)      # memory: bytearray(65536) or any [i] get/set
    cpu.pc = 0x0100
    why = cpu.run(max_cycles=2_000_000)

State: byte registers ``a b c d e h l`` (properties over the list ``cpu.r``,
indexed by the 8080 register code B=0 C=1 D=2 E=3 H=4 L=5 A=7), pairs
``bc de hl psw``, ``sp``, ``pc``, the flag byte ``f`` (alias ``flags``,
laid out as the PSW low byte: S Z 0 AC 0 P 1 CY) and the single flags
``s z ac p cy``; ``inte`` (interrupt enable), ``halted``.  ``cycles`` is
the T-state counter (monotonic; never reset), ``instructions`` the count of
instructions executed.

Timing: every instruction costs the T-states of the Intel 8080A datasheet /
8080 Microcomputer Systems User's Manual (conditional CALL 11/17, conditional
RET 5/11 not taken/taken; see ``CYCLES`` and ``CYCLES_TAKEN``).  No wait
states are modelled.

Bus protocol and stamping convention::

    bus.io_in(port: int, cycles: int) -> int      # IN  port
    bus.io_out(port: int, value: int, cycles: int)  # OUT port

``cycles`` is the core's T-state count at the END of the IN/OUT instruction,
i.e. ``cycles before the instruction + 10``.  (While the bus call runs,
``cpu.cycles`` still holds the count at the START of the instruction; the
bus must use the stamp it is given.)  Anything emulating these I/O
instructions in Python (e.g. the machine layer's emulation of AXES) must
stamp an OUT/IN the same way: start-of-instruction count + 10.

A bus may call ``cpu.stop(reason)`` from IN/OUT: ``run()`` then returns
``reason`` after that instruction.  (IN and OUT are the only calls out of the
core during ``run()``; its fast loop checks for a stop only after them, EI
and HLT.)  If the bus raises, the
exception propagates out of ``run()``/``step()`` and ``cycles`` stays at the
start of the instruction that raised.

The instruction set itself is declared in the ``i8080_ops_*`` modules
through the room of ``i8080_room`` (one decorated factory per instruction
form carrying text, length and T-states).
"""

from . import i8080_blocks
from .i8080_room import OPERAND_WORDS, ROOM
from .i8080_template import FLAG_KEEP, FLAG_ONE

DISPATCH, CYCLES, CYCLES_TAKEN, ENTRIES = ROOM.build()
_MISS, _COLD, _UNTIL_STOP = i8080_blocks.miss, i8080_blocks.cold, i8080_blocks.until_stop
_NO_CODE = bytearray(0x10000)   # the code map of a CPU with no blocks yet: read, never written

# run() stop reasons
MAX_CYCLES = "max_cycles"
MAX_INSTRUCTIONS = "max_instructions"
UNTIL_PC = "until_pc"
HALT = "halt"

_NEVER = 1 << 62
# What run()'s fast table returns for an instruction that reads cpu.cycles
# (IN and OUT stamp the bus with it, EI records it) or may stop the run (the
# bus of IN/OUT, HLT): above any limit, so the inner loop ends and run()
# executes the real handler with cpu.cycles set and rereads the limit.  A
# block or the cold loop adds the same to ask the block loop to stop.
_STAMPED = i8080_blocks.STOPPED


def _needs_stamp(cpu):
    return _STAMPED            # cpu.pc stays past the opcode for the real handler


FAST_DISPATCH = tuple(_needs_stamp if e.stamped else e.handler for e in ENTRIES)


class NullBus:
    """No devices: IN reads 0FFH (a floating data bus), OUT is ignored."""

    def io_in(self, port, cycles):
        return 0xFF

    def io_out(self, port, value, cycles):
        pass


def _byte_property(index, doc):
    def get(self):
        return self.r[index]

    def set(self, value):
        self.r[index] = value & 0xFF
    return property(get, set, doc=doc)


def _pair_property(hi, lo, doc):
    def get(self):
        return self.r[hi] << 8 | self.r[lo]

    def set(self, value):
        self.r[hi] = (value >> 8) & 0xFF
        self.r[lo] = value & 0xFF
    return property(get, set, doc=doc)


def _flag_property(bit, doc):
    def get(self):
        return bool(self.f & bit)

    def set(self, value):
        self.f = (self.f | bit) if value else (self.f & ~bit)
    return property(get, set, doc=doc)


class I8080:
    __slots__ = ("r", "f", "pc", "sp", "mem", "bus", "cycles", "instructions",
                 "inte", "halted", "_stop_reason", "_limit", "ei_at", "code", "_bk",
                 "_until", "translate")

    def __init__(self, memory=None, bus=None):
        self.mem = bytearray(65536) if memory is None else memory
        self.bus = NullBus() if bus is None else bus
        self.r = [0] * 8
        self.f = FLAG_ONE
        self.pc = 0
        self.sp = 0
        self.cycles = 0
        self.instructions = 0
        self.inte = False
        self.halted = False
        self._stop_reason = None
        self._limit = _NEVER
        self.ei_at = -1
        self.code = _NO_CODE       # i8080_blocks.Blocks.code once blocks are made
        self._bk = None            # the translated blocks of self.mem
        self._until = -1
        self.translate = True      # run hot code as translated blocks (see run())

    # ---- registers --------------------------------------------------------
    a = _byte_property(7, "accumulator")
    b = _byte_property(0, "register B")
    c = _byte_property(1, "register C")
    d = _byte_property(2, "register D")
    e = _byte_property(3, "register E")
    h = _byte_property(4, "register H")
    l = _byte_property(5, "register L")  # noqa: E741  (the 8080's own name)
    bc = _pair_property(0, 1, "register pair B (BC)")
    de = _pair_property(2, 3, "register pair D (DE)")
    hl = _pair_property(4, 5, "register pair H (HL)")

    s = _flag_property(0x80, "sign flag")
    z = _flag_property(0x40, "zero flag")
    ac = _flag_property(0x10, "auxiliary carry flag")
    p = _flag_property(0x04, "parity flag (set = even)")
    cy = _flag_property(0x01, "carry flag")

    @property
    def flags(self):
        """The flag byte as PUSH PSW stores it: S Z 0 AC 0 P 1 CY."""
        return self.f

    @flags.setter
    def flags(self, value):
        self.f = (value & FLAG_KEEP) | FLAG_ONE

    @property
    def psw(self):
        return self.r[7] << 8 | self.f

    @psw.setter
    def psw(self, value):
        self.r[7] = (value >> 8) & 0xFF
        self.flags = value

    def reset(self):
        """The RESET pin: PC=0, interrupts disabled, out of HALT."""
        self.pc = 0
        self.inte = False
        self.halted = False

    def stop(self, reason="stop"):
        """Ask run() to return ``reason`` after the current instruction."""
        self.stop_reason = reason

    @property
    def stop_reason(self):
        """Why run() should stop (None: keep going); set it or call stop()."""
        return self._stop_reason

    @stop_reason.setter
    def stop_reason(self, reason):
        self._stop_reason = reason
        if reason:
            # run() tests one number per instruction: a stop drops the
            # cycle limit it compares against below any count
            self._limit = -1

    # ---- execution ----------------------------------------------------------
    def step(self):
        """Execute one instruction; return its T-states (0 while halted)."""
        if self.halted:
            return 0
        pc = self.pc
        self.pc = (pc + 1) & 0xFFFF
        n = DISPATCH[self.mem[pc]](self)
        self.cycles += n
        self.instructions += 1
        return n

    def code_written(self, *addresses):
        """Memory at ``addresses`` was written from outside the core during a run
        (a device of IN/OUT): drop the translated blocks made from those bytes.
        (The core's own stores do this themselves; writes between runs are found
        by the next run.)"""
        if self._bk is not None:
            self._bk.written([a & 0xFFFF for a in addresses])

    def run(self, max_cycles=None, max_instructions=None, until_pc=None):
        """Run until a limit is met; return why it stopped.  (Long, and kept whole: the
        core's hot loop, its locals bound once; a call per instruction costs measured time.)

        ``max_cycles``: stop once this many T-states have elapsed (the
        instruction that crosses the budget completes).  ``max_instructions``:
        stop after that many instructions.  ``until_pc``: stop when PC
        reaches this address after at least one instruction.  Returns
        MAX_CYCLES, MAX_INSTRUCTIONS, UNTIL_PC, HALT (a HLT executed, or the
        CPU was already halted) or the reason given to ``stop()``.

        Without ``max_instructions``, on a bytearray memory and with
        ``translate`` set, hot code runs as translated blocks (``i8080_blocks``):
        the same T-states, stops and bus stamps, fewer Python calls.
        """
        if self.halted:
            return HALT
        if max_cycles is not None and max_cycles <= 0:
            return MAX_CYCLES
        if max_instructions is not None and max_instructions <= 0:
            return MAX_INSTRUCTIONS
        self._stop_reason = None
        self._limit = _NEVER       # stop() drops it below zero
        mem = self.mem
        table = DISPATCH
        cyc = self.cycles
        cyc_end = _NEVER if max_cycles is None else cyc + max_cycles
        until = -1 if until_pc is None else until_pc
        if max_instructions is None and self.translate and type(mem) is bytearray:
            bk = self._bk
            if bk is None or bk.mem is not mem:
                bk = self._bk = i8080_blocks.Blocks(mem)
                self.code = bk.code
            if until < 0 or until not in bk.interior:
                return self._run_blocks(bk, cyc, cyc_end, until)
        count = 0
        try:
            if max_instructions is None:
                # the common case: the fast table leaves cpu.cycles alone and
                # calls nothing outside the core; the few instructions that
                # read cpu.cycles or may stop() (IN, OUT, EI, HLT) return
                # _STAMPED, which ends the inner loop, and then run with their
                # stamp set, so only there can a stop() come
                fast = FAST_DISPATCH
                while True:
                    if until < 0:
                        while True:
                            pc = self.pc
                            self.pc = (pc + 1) & 0xFFFF
                            cyc += fast[mem[pc]](self)
                            count += 1
                            if cyc >= cyc_end:
                                break
                    else:
                        while True:
                            pc = self.pc
                            self.pc = (pc + 1) & 0xFFFF
                            cyc += fast[mem[pc]](self)
                            count += 1
                            if cyc >= cyc_end or self.pc == until:
                                break
                    if cyc < _STAMPED:
                        break
                    cyc -= _STAMPED
                    count -= 1
                    self.cycles = cyc      # start-of-instruction stamp for I/O
                    cyc += table[mem[pc]](self)
                    count += 1
                    if self._limit < 0 or cyc >= cyc_end or self.pc == until:
                        break
            else:
                count_end = max_instructions
                while True:
                    self.cycles = cyc
                    pc = self.pc
                    self.pc = (pc + 1) & 0xFFFF
                    cyc += table[mem[pc]](self)
                    count += 1
                    if (self._limit < 0 or cyc >= cyc_end or count >= count_end
                            or self.pc == until):
                        break
        finally:
            self.cycles = cyc
            self.instructions += count
            self._limit = _NEVER
        return self._why(cyc, cyc_end, until_pc)

    def _run_blocks(self, bk, cyc, cyc_end, until):
        """run() by translated blocks: each returns the count at its exit (plus
        _STAMPED when the run must stop) and counts its own instructions."""
        bk.sync()
        blocks = bk.blocks
        get = blocks.get
        miss = _MISS
        self._until = bk.until = until
        try:
            if until >= 0:
                if self.pc == until:            # at least one instruction
                    cyc = _COLD(self, cyc, cyc_end)
                blocks[until] = _UNTIL_STOP
            while cyc < cyc_end:
                cyc = get(self.pc, miss)(self, cyc, cyc_end)
        finally:
            if cyc >= _STAMPED:
                cyc -= _STAMPED
            self.cycles = cyc
            self._limit = _NEVER
            self._until = bk.until = -1
            if until >= 0:
                held = bk.meta.get(until)
                if held is None:
                    blocks.pop(until, None)
                else:
                    blocks[until] = held[3]
            if bk.meta:
                bk.snap = bytes(self.mem)
        return self._why(cyc, cyc_end, None if until < 0 else until)

    def _why(self, cyc, cyc_end, until_pc):
        if self._stop_reason:
            return self._stop_reason
        if until_pc is not None and self.pc == until_pc:
            return UNTIL_PC
        if cyc >= cyc_end:
            return MAX_CYCLES
        return MAX_INSTRUCTIONS

    def interrupt(self, opcode=0xFF):
        """Offer an interrupt carrying a one-byte instruction (RST n).

        Accepted only if interrupts are enabled and the instruction after an
        EI has run; then INTE is cleared, HALT is left and the instruction
        executes with PC at the next instruction.  Returns its T-states, or
        0 if refused.
        """
        if not self.inte or self.cycles == self.ei_at:
            return 0
        if ENTRIES[opcode].length != 1:
            raise ValueError("interrupt instruction must be one byte (RST n)")
        self.inte = False
        self.halted = False
        n = DISPATCH[opcode](self)
        self.cycles += n
        self.instructions += 1
        return n

    def __repr__(self):
        r = self.r
        flags = "".join(ch if self.f & bit else "-" for ch, bit in
                        (("S", 0x80), ("Z", 0x40), ("A", 0x10), ("P", 0x04), ("C", 0x01)))
        return ("<I8080 PC=%04X SP=%04X A=%02X BC=%02X%02X DE=%02X%02X HL=%02X%02X "
                "%s cycles=%d>" % (self.pc, self.sp, r[7], r[0], r[1], r[2], r[3],
                                   r[4], r[5], flags, self.cycles))


def _hex(value, digits):
    text = "%0*XH" % (digits, value)
    return "0" + text if text[0] in "ABCDEF" else text


def disassemble(mem, addr):
    """Disassemble the instruction at ``addr``: return (text, length).

    Operands are written as M80 accepts them (e.g. ``MVI A,0FFH``,
    ``JMP 0100H``); undocumented opcodes show the instruction they execute
    as (``ENTRIES[op].undocumented`` tells them apart).
    """
    entry = ENTRIES[mem[addr & 0xFFFF]]
    if entry.length == 1:
        return entry.text, 1
    low = mem[(addr + 1) & 0xFFFF]
    if entry.length == 2:
        operand = _hex(low, 2)
    else:
        operand = _hex(low | mem[(addr + 2) & 0xFFFF] << 8, 4)
    return OPERAND_WORDS.sub(operand, entry.text), entry.length
