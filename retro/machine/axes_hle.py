"""AXES.MAC (Appendix E) and ADC08 in Python: the same instruction paths, the same cost.

Each routine below walks the code of ``asm_src/AXES.MAC`` (and of our reconstruction
``asm_src/ADC08.MAC``) label by label.  Every instruction on the path is charged by
naming it -- ``p("STA TEMP3")`` -- and its T-states come from the 8080 core's own
datasheet table, so the routine, its timing and the LLE machine cannot drift apart.
Each OUT and IN reaches the bus stamped at the end of its instruction, as the core
stamps them.  The error paths print the routine's own messages through BDOS function 2,
clear the ports and end with ``CALL CPM`` (CALL 0000H), the warm boot.
"""

from __future__ import annotations

from functools import cache

from ..hardware import ADC_BASE
from ..hardware import PIO_CONTROL as CNTL
from ..hardware import PORT_A as PORTA
from ..hardware import PORT_B as PORTB
from ..hardware import PORT_C as PORTC

CR, LF = 0x0D, 0x0A

MESS1 = b"ERROR!!! AXIS DIRECTION OUT OF RANGE, ENTER 0 OR 1"
MESS2 = bytes((CR, LF, LF)) + b"ERROR!!! AXIS # OUT OF RANGE 1 TO 5" + bytes((CR, LF, LF))
MESS3 = b" DRIVING IN BOTH DIRECTIONS" + bytes((CR, LF, LF))
MESS4 = bytes((CR, LF, LF)) + b"ERROR!!!  AXIS #"


_KNOWN: dict | None = None       # (instruction, taken) -> T-states, as kept between runs


def _known_path():
    """The file of the table, named by what it comes from: the core and the assembler."""
    import zlib

    from ..usercache import directory, stamp

    d = directory()
    if d is None:
        return None, None
    key = ";".join(["hle-cycles-1"] + stamp("machine", lambda name: name.endswith(".py") and (
        name.startswith("i8080") or name.startswith("asm80"))))
    return d / f"hle-cycles-{zlib.crc32(key.encode()):08x}.marshal", key


def _known() -> dict:
    global _KNOWN
    if _KNOWN is None:
        import marshal
        _KNOWN = {}
        try:
            path, key = _known_path()
            if path is not None:
                stored, table = marshal.loads(path.read_bytes())
                if stored == key:
                    _KNOWN = table
        except Exception:      # noqa: BLE001 -- a missing or corrupt table is only a miss
            pass
    return _KNOWN


@cache
def cycles(instruction: str, taken: bool = True) -> int:
    """T-states of one instruction, from the core's table (labels become 0000H).

    Importing the core and the assembler to look one up cost 125 M instructions at a
    program's first CALL (TEACH's whole run is 3.7 G), so what they said is kept in
    the user's cache (``retro/usercache.py``) under a key of their files' sizes and
    times, and read back on later runs."""
    known = _known()
    n = known.get((instruction, taken))
    if n is None:
        n = known[instruction, taken] = _assembled(instruction, taken)
        try:
            import marshal
            import os
            path, key = _known_path()
            if path is not None:
                path.parent.mkdir(parents=True, exist_ok=True)
                tmp = path.with_suffix(f".{os.getpid()}.tmp")
                tmp.write_bytes(marshal.dumps((key, known)))
                os.replace(tmp, path)          # atomic: a concurrent reader sees all or none
        except Exception:      # noqa: BLE001 -- a cache that cannot be written is no cache
            pass
    return n


def _assembled(instruction: str, taken: bool) -> int:
    """T-states of one instruction: assembled, its opcode looked up in the core's table."""
    from .asm80 import assemble  # at the first CALL, not at start-up
    from .i8080 import CYCLES, CYCLES_TAKEN
    op, _, operands = instruction.partition(" ")
    parts = [o.strip() for o in operands.split(",")] if operands else []
    fixed = []
    for o in parts:
        if o[:1].isalpha() and len(o) > 1 and o.upper() not in ("SP", "PSW"):
            fixed.append("0")                 # a label or symbol: the value is irrelevant
        else:
            fixed.append(o)
    image = assemble(f" {op} {','.join(fixed)}\n").image
    return (CYCLES_TAKEN if taken else CYCLES)[image[0]]


@cache
def _total(instructions: tuple) -> int:
    """T-states of a straight run of instructions (the HLE's hot path: summed once)."""
    return sum(cycles(ins) for ins in instructions)


class WarmBootRequest(Exception):
    """The routine did CALL CPM: ``tstates`` spent in the routine up to the boot."""

    def __init__(self, tstates: int):
        super().__init__(tstates)
        self.tstates = tstates


class Path:
    """T-states spent since the routine was entered; I/O on the bus at the right time."""

    __slots__ = ("t", "t0", "bus", "console")

    def __init__(self, t0: int, bus, console):
        self.t = 0
        self.t0 = t0
        self.bus = bus
        self.console = console        # console(byte): BDOS function 2

    def __call__(self, *instructions: str) -> None:
        self.t += _total(instructions)

    def branch(self, instruction: str, taken: bool) -> bool:
        self.t += cycles(instruction, taken)
        return taken

    def out(self, port_name: str, port: int, value: int) -> None:
        self.t += cycles(f"OUT {port_name}")
        self.bus.write(port, value & 0xFF, self.t0 + self.t)

    def inp(self, port: int) -> int:
        self.t += cycles("IN 0")
        return self.bus.read(port, self.t0 + self.t)


class _Tape(Path):
    """A Path that also notes each OUT (T-states into the routine, port, value)."""

    __slots__ = ("outs",)

    def __init__(self, t0: int, bus, console):
        super().__init__(t0, bus, console)
        self.outs = []

    def out(self, port_name: str, port: int, value: int) -> None:
        super().out(port_name, port, value)
        self.outs.append((self.t, port, value & 0xFF))


class AxesHLE:
    """The AXES.MAC module: its five TEMP bytes and its routines."""

    def __init__(self):
        self.temp = 0      # TEMP:  the direction argument
        self.temp1 = 0     # TEMP1: what port A drives (direction 2 bits)
        self.temp2 = 0     # TEMP2: what port B drives (direction 1 bits)
        self.temp3 = 0     # TEMP3: the bit of the axis being handled
        self.temp4 = 0     # TEMP4: the axis argument
        # AXIS is a function of its two argument bytes and the five TEMPs: each path it
        # took once is replayed (its OUTs at their T-states, its TEMPs), not walked again
        self._paths: dict = {}

    # ------------------------------------------------------------ PUBLIC routines
    def PORTS(self, p: Path, mem, hl, de, bc) -> None:
        p("MVI A,88H")
        p.out("CNTL", CNTL, 0x88)
        p("RET")

    def CLRALL(self, p: Path, mem, hl, de, bc) -> None:
        p("MVI A,00")
        p.out("PORTA", PORTA, 0)
        p.out("PORTB", PORTB, 0)
        p("STA TEMP", "STA TEMP1", "STA TEMP2", "STA TEMP3", "STA TEMP4")
        self.temp = self.temp1 = self.temp2 = self.temp3 = self.temp4 = 0
        p("RET")

    def ENABLE(self, p: Path, mem, hl, de, bc) -> None:
        a = mem[hl]
        p("MOV A,M", "CPI 00")
        if p.branch("JNZ ON", a != 0):
            p("MVI A,01H")
            p.out("PORTC", PORTC, 1)
        else:
            p("MVI A,00")
            p.out("PORTC", PORTC, 0)
        p("RET")

    def AXIS(self, p: Path, mem, hl, de, bc) -> None:
        key = (mem[hl], mem[de], self.temp, self.temp1, self.temp2, self.temp3, self.temp4)
        path = self._paths.get(key)
        if path is None:
            tape = _Tape(p.t0 + p.t, p.bus, p.console)
            try:
                self._axis(tape, mem, hl, de, bc)
            finally:
                p.t += tape.t                  # an error path (never kept) ends here too
            self._paths[key] = (tape.t, tuple(tape.outs), (self.temp, self.temp1, self.temp2,
                                                           self.temp3, self.temp4))
            return
        spent, outs, temps = path
        t0 = p.t0 + p.t
        for dt, port, value in outs:
            p.bus.write(port, value, t0 + dt)
        p.t += spent
        self.temp, self.temp1, self.temp2, self.temp3, self.temp4 = temps

    def _axis(self, p: Path, mem, hl, de, bc) -> None:
        p("CALL ERRCHK")
        self._errchk(p, mem, de)
        a = mem[hl]
        p("MOV A,M", "STA TEMP4")
        self.temp4 = a
        for number, bit in ((1, 0x01), (2, 0x02), (3, 0x04), (4, 0x08), (5, 0x10)):
            p("CPI 01")
            if p.branch("JZ AX1", a == number):
                return self._axn(p, bit)
        p("LXI H,MESS2", "MVI B,LMESS2", "CALL MSG")
        self._msg(p, MESS2)
        self._fail(p)

    # ------------------------------------------------------------ internal labels
    def _errchk(self, p: Path, mem, de) -> None:
        d = mem[de]
        p("LDAX D", "STA TEMP", "CPI 03H")
        self.temp = d
        # JP: jump when the sign of A-3 is clear -- a signed compare, so 131..255 pass
        if p.branch("JP ERR1", ((d - 3) & 0x80) == 0):
            p("LXI H,MESS1", "MVI B,LMESS1", "CALL MSG")
            self._msg(p, MESS1)
            self._fail(p)
        p("RET")

    def _axn(self, p: Path, bit: int) -> None:
        p("MVI A,01H", "STA TEMP3", "LDA TEMP", "CPI 00")
        self.temp3 = bit
        if p.branch("JZ CLR", self.temp == 0):
            return self._clr(p)
        p("CPI 01H")
        if p.branch("JZ AX1A", self.temp == 1):
            p("MVI A,01H", "CALL SETB")
            value = self._set(p, "TEMP2")
            p.out("PORTB", PORTB, value)
        else:
            p("MVI A,01H", "CALL SETA")
            value = self._set(p, "TEMP1")
            p.out("PORTA", PORTA, value)
        p("RET")

    def _set(self, p: Path, which: str) -> int:
        """SETA / SETB: or the axis bit into TEMP1 / TEMP2, then CHECK."""
        p("MOV B,A", f"LDA {which}", "ORA B", f"STA {which}")
        if which == "TEMP1":
            self.temp1 |= self.temp3
        else:
            self.temp2 |= self.temp3
        p("CALL CHECK")
        p("LDA TEMP1", "MOV B,A", "LDA TEMP2", "ANA B")
        if p.branch("JNZ ERROR2", (self.temp1 & self.temp2) != 0):
            self._error2(p)
        p("RET")                                     # CHECK returns
        p(f"LDA {which}", "RET")                     # SETx returns
        return self.temp1 if which == "TEMP1" else self.temp2

    def _clr(self, p: Path) -> None:
        b = self.temp3
        p("LDA TEMP3", "MOV B,A", "LDA TEMP1", "ANA B")
        if not p.branch("JZ CLRB", (self.temp1 & b) == 0):
            p("LDA TEMP1", "XRA B", "STA TEMP1")
            self.temp1 ^= b
            p.out("PORTA", PORTA, self.temp1)
            p("RET")
            return
        p("LDA TEMP2", "ANA B")
        if not p.branch("JZ CLRC", (self.temp2 & b) == 0):
            p("LDA TEMP2", "XRA B", "STA TEMP2")
            self.temp2 ^= b
            p.out("PORTB", PORTB, self.temp2)
        p("RET")

    def _error2(self, p: Path) -> None:
        p("LXI H,MESS4", "MVI B,LMESS4", "CALL MSG")
        self._msg(p, MESS4)
        p("LDA TEMP4", "CALL NMOUT")
        self._nmout(p, self.temp4)
        p("LXI H,MESS3", "MVI B,LMESS3", "CALL MSG")
        self._msg(p, MESS3)
        self._fail(p)

    def _fail(self, p: Path) -> None:
        """CALL CLRALL / CALL CROUT / CALL CPM: every error path ends so."""
        p("CALL CLRALL")
        self.CLRALL(p, None, 0, 0, 0)
        p("CALL CROUT")
        self._crout(p)
        # CALL 0000H; there JMP WBOOT, the table's JMP to the body, which costs 0
        p("CALL CPM", "JMP 0E603H", "JMP 0E643H")
        raise WarmBootRequest(p.t)

    # ------------------------------------------------------------ console output
    def _co(self, p: Path, ch: int) -> None:
        """CO: BDOS function 2 with the character in E (our BDOS: JMP, 0 T, RET)."""
        p("PUSH H", "PUSH D", "PUSH B", "MVI C,02H", "MOV E,A", "CALL 05H", "JMP 0D811H")
        p.console(ch)
        p("RET", "POP B", "POP D", "POP H", "RET")

    def _msg(self, p: Path, text: bytes) -> None:
        for ch in text:
            p("MOV A,M", "CALL CO")
            self._co(p, ch)
            p("INX H", "DCR B", "JNZ MSG")
        p("RET")

    def _crout(self, p: Path) -> None:
        for ch in (CR, LF):
            p("MVI A,0DH", "CALL CO")
            self._co(p, ch)
        p("RET")

    def _nmout(self, p: Path, a: int) -> None:
        p("PUSH H", "PUSH D", "PUSH B", "PUSH PSW", "RRC", "RRC", "RRC", "RRC", "ANI 0FH",
          "CALL PRVAL")
        self._co(p, self._prval(p, (a >> 4) & 0x0F))   # CALL CO after PRVAL
        p("POP PSW", "ANI 0FH", "CALL PRVAL")
        self._co(p, self._prval(p, a & 0x0F))
        p("POP B", "POP D", "POP H", "RET")

    def _prval(self, p: Path, nibble: int) -> int:
        a = (nibble + 0x30) & 0xFF
        p("ADI '0'", "CPI 3AH")
        if p.branch("RM", ((a - 0x3A) & 0x80) != 0):
            p("CALL CO")
            return a
        p("ADI 7", "RET", "CALL CO")
        return a + 7


class Adc08HLE:
    """asm_src/ADC08.MAC (our reconstruction): read one A/D channel into a byte."""

    _costs = None      # (T-states to the end of the IN, after it): the path, summed once

    def costs(self) -> tuple[int, int]:
        costs = self._costs
        if costs is None:
            costs = Adc08HLE._costs = (_total(("MOV A,M", "ADI 18H", "STA INOP", "IN 0")),
                                       _total(("STAX D", "RET")))
        return costs

    def ADC08(self, p: Path, mem, hl, de, bc) -> None:
        costs = self._costs
        if costs is None:
            costs = self.costs()
        channel = mem[hl]
        t = p.t + costs[0]                      # MOV A,M / ADI 18H / STA INOP / IN 0
        mem[de] = p.bus.read((channel + ADC_BASE) & 0xFF, p.t0 + t)   # STAX D: the low byte
        p.t = t + costs[1]                      # STAX D / RET
