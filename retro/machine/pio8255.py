"""The Intel 8255 PIO that drives DINO's valves (ports 0E4H-0E7H).

PORTS writes the mode word 88H: mode 0, port A out, port B out, port C lower out,
port C upper in.  AXES puts direction 2 of axis n on port A bit n-1, direction 1 on
port B bit n-1, and the drive enable on port C bit 0.  As on the chip, a mode word
clears the output latches, a port set to input drives nothing, and a control word
with bit 7 clear sets or resets one bit of port C.
"""

from __future__ import annotations

from ..hardware import PIO_BASE as BASE
from ..hardware import PIO_CONTROL as CONTROL
from ..hardware import PORT_A, PORT_B, PORT_C


def line_names() -> list[str]:
    """All 24 port lines, named as the DINO wiring uses them."""
    names = []
    for port, letter in ((PORT_A, "a"), (PORT_B, "b"), (PORT_C, "c")):
        for bit in range(8):
            names.append(line_name(port, bit) or f"p{letter}{bit}")
    return names


def line_name(port: int, bit: int) -> str | None:
    if port == PORT_A and bit < 5:
        return f"axis{bit + 1}.dir2"
    if port == PORT_B and bit < 5:
        return f"axis{bit + 1}.dir1"
    if port == PORT_C and bit == 0:
        return "enable"
    return None


class PIO8255:
    def __init__(self):
        self.latch = {PORT_A: 0, PORT_B: 0, PORT_C: 0}
        self.mode = None            # no mode word yet: every port is an input
        self.out_mask = {PORT_A: 0, PORT_B: 0, PORT_C: 0}
        self.inputs = {PORT_A: 0xFF, PORT_B: 0xFF, PORT_C: 0xFF}   # what the wires give
        self.changes: list[tuple[int, int, int]] = []   # (tstates, port, new driven byte)

    def driven(self, port: int) -> int:
        """The byte the chip drives onto the output lines of ``port``."""
        return self.latch[port] & self.out_mask[port]

    def lines_on(self) -> list[str]:
        on = []
        for port in (PORT_A, PORT_B, PORT_C):
            v = self.driven(port)
            for bit in range(8):
                if v >> bit & 1:
                    on.append(line_name(port, bit) or f"p{'abc'[port - BASE]}{bit}")
        return on

    def read(self, port: int, tstates: int) -> int:
        if port == CONTROL:
            return 0xFF                  # the control register cannot be read
        mask = self.out_mask[port]
        return (self.latch[port] & mask) | (self.inputs[port] & ~mask & 0xFF)

    def write(self, port: int, value: int, tstates: int) -> None:
        if port != CONTROL:              # a port's latch: only its own lines can change
            mask = self.out_mask[port]
            old = self.latch[port] & mask
            self.latch[port] = value & 0xFF
            if value & mask != old:
                self.changes.append((tstates, port, value & mask))
            return
        before = {p: self.driven(p) for p in self.latch}
        if port == CONTROL:
            if value & 0x80:
                self._set_mode(value)
            else:
                bit = (value >> 1) & 7
                c = self.latch[PORT_C]
                self.latch[PORT_C] = c | (1 << bit) if value & 1 else c & ~(1 << bit)
        else:
            self.latch[port] = value & 0xFF
        for p in self.latch:
            if self.driven(p) != before[p]:
                self.changes.append((tstates, p, self.driven(p)))

    def _set_mode(self, word: int) -> None:
        self.mode = word
        self.latch = {PORT_A: 0, PORT_B: 0, PORT_C: 0}     # a mode word clears the latches
        self.out_mask[PORT_A] = 0x00 if word & 0x10 else 0xFF
        self.out_mask[PORT_B] = 0x00 if word & 0x02 else 0xFF
        upper = 0x00 if word & 0x08 else 0xF0
        lower = 0x00 if word & 0x01 else 0x0F
        self.out_mask[PORT_C] = upper | lower
