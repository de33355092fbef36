"""Our CP/M 2.2 system: page zero, the BDOS entry, the BIOS table, and the run loop.

Memory map (the 62K layout of the ground-truth rig, so that programs that size
themselves from 0006H -- MBASIC's ``Bytes free``, BASCOM's ``Bytes Free`` -- see the
same memory)::

    0000H  JMP WBOOT    (0001H: the BIOS table + 3, how programs find the BIOS)
    0003H  IOBYTE, 0004H current drive/user
    0005H  JMP BDOS     (0006H: the top of the TPA for programs that look)
    005CH  default FCB 1, 006CH default FCB 2, 0080H command tail / default DMA
    0100H  the program (TPA)
    D000H  the CCP: a program that RETs comes back here (a trap: the command ends)
    D811H  BDOS: trap, RET
    E600H  the BIOS jump table, 17 JMPs; E640H their bodies (trap, RET)

A trap is an ``OUT TRAP_PORT`` at a known address.  The core stops after it, we give
the OUT's 10 T-states back and run the routine in Python, then the body's RET runs.
So a BDOS call costs CALL 17 + JMP 10 + RET 10 and a BIOS call through its target
CALL 17 + RET 10, with 0 T-states for the routine itself -- as in the ground truth,
whose BIOS bodies cost nothing.  (Its BDOS was DRI's code and cost what that code
cost; ours does not, so console and file calls are cheaper here.  ``call_cost``
charges a fixed number of T-states per BDOS or BIOS call for those who want one.)
An OUT to ``TRAP_PORT`` anywhere else goes to the devices like any other port.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..i8080 import HALT, I8080, MAX_CYCLES, MAX_INSTRUCTIONS, UNTIL_PC
from .bdos import BDOS, InputEnded, NameRefused, Unprovided
from .bios import BIOS, VECTORS, Console

TPA = 0x0100
CCP_BASE = 0xD000
BDOS_ENTRY = 0xD811
BIOS_BASE = 0xE600
BIOS_BODIES = BIOS_BASE + 0x40
TRAP_PORT = 0xFF
OUT_TSTATES = 10             # the trap's OUT, given back
TRAP = "cpm-trap"
TPA_END = CCP_BASE           # a program is loaded below the CCP


@dataclass
class Stop:
    """How a run of the core ended.

    ``kind``: 'boot' (warm boot: JMP 0000H, BDOS 0 or BIOS WBOOT), 'ccp' (RET to the
    CCP), 'input' (the scripted input ran out at a key read), 'budget', 'halt',
    'until' (reached the address asked for) or 'error' (an unprovided function, a
    refused name).
    """

    kind: str
    message: str = ""
    pc: int = 0


class _TrapBus:
    __slots__ = ("cpu", "devices", "traps", "pending")

    def __init__(self, devices):
        self.cpu = None
        self.devices = devices
        self.traps: dict = {}
        self.pending = None

    def io_in(self, port, cycles):
        devices = self.devices
        return 0xFF if devices is None else devices.read(port, cycles)

    def io_out(self, port, value, cycles):
        if port == TRAP_PORT:
            handler = self.traps.get(self.cpu.pc)
            if handler is not None:
                self.pending = handler
                self.cpu.stop_reason = TRAP
                return
        if self.devices is not None:
            self.devices.write(port, value, cycles)


class CPM:
    """One CP/M machine: 64 KiB, the 8080, our BDOS and BIOS, drive A: and a console.

    ``devices``: an object with ``read(port, tstates)`` and ``write(port, value,
    tstates)`` (e.g. ``retro.machine.bus.IOBus`` with the 8255 and the A/D) or None for
    an open bus.  ``drive``: a ``HostDrive`` or None (then file calls fail).
    """

    def __init__(self, drive=None, memory=None, devices=None, console=None, call_cost=0):
        self.mem = bytearray(0x10000) if memory is None else memory
        self.bus = _TrapBus(devices)
        self.cpu = I8080(self.mem, self.bus)
        self.bus.cpu = self.cpu
        self.drive = drive
        self.console = console if console is not None else Console()
        self.printer = bytearray()          # what went to the LIST device (LPRINT)
        self.call_cost = call_cost
        self.bdos = BDOS(self)
        self.bios = BIOS(self)
        traps = self.bus.traps
        traps[BDOS_ENTRY + 2] = self.bdos.call
        traps[CCP_BASE + 2] = lambda: "ccp"
        for i in range(len(VECTORS)):
            traps[BIOS_BODIES + 3 * i + 2] = self.bios.handler(i)
        self.install()

    # ---- memory -----------------------------------------------------------
    def install(self) -> None:
        """Page zero and the system's code, as a warm boot leaves them."""
        mem = self.mem
        wboot = BIOS_BASE + 3
        mem[0:3] = bytes([0xC3, wboot & 0xFF, wboot >> 8])
        mem[5:8] = bytes([0xC3, BDOS_ENTRY & 0xFF, BDOS_ENTRY >> 8])
        trap = bytes([0xD3, TRAP_PORT, 0xC9])
        mem[CCP_BASE:CCP_BASE + 3] = trap
        mem[BDOS_ENTRY:BDOS_ENTRY + 3] = trap
        for i in range(len(VECTORS)):
            body = BIOS_BODIES + 3 * i
            mem[BIOS_BASE + 3 * i:BIOS_BASE + 3 * i + 3] = bytes([0xC3, body & 0xFF, body >> 8])
            mem[body:body + 3] = trap

    @staticmethod
    def bios_vector(index: int) -> int:
        return BIOS_BASE + 3 * index

    def caller(self) -> int:
        """Inside a trap body: the return address on top of the stack."""
        mem, sp = self.mem, self.cpu.sp
        return mem[sp] | mem[(sp + 1) & 0xFFFF] << 8

    # ---- running ----------------------------------------------------------
    def run(self, max_cycles=None, until_pc=None, max_instructions=None, watch=None) -> Stop:
        """Run the core, serving traps, until the program stops; return how.

        ``watch``: {address: callback(cpu)} called before the instruction at each
        address runs (the core then steps one instruction at a time: slower).
        """
        cpu = self.cpu
        bus = self.bus
        end = None if max_cycles is None else cpu.cycles + max_cycles
        last = None if max_instructions is None else cpu.instructions + max_instructions
        cost = self.call_cost - OUT_TSTATES
        while True:
            if watch:
                why = _stepped(cpu, watch, end, until_pc)
            else:
                why = cpu.run(max_cycles=None if end is None else end - cpu.cycles,
                              until_pc=until_pc,
                              max_instructions=None if last is None else last - cpu.instructions)
            if why != TRAP:
                return self._stopped(why)
            cpu.cycles += cost
            try:
                kind = bus.pending()
            except InputEnded:
                cpu.cycles -= cost + OUT_TSTATES   # back before the trap: no key was read
                cpu.pc = (cpu.pc - 2) & 0xFFFF
                return Stop("input", "scripted input ran out", self.caller())
            except (Unprovided, NameRefused) as exc:
                return Stop("error", str(exc), self.caller())
            if kind is not None:
                return Stop(kind, "", self.caller())

    def _stopped(self, why) -> Stop:
        cpu = self.cpu
        if why == UNTIL_PC:
            return Stop("until", "", cpu.pc)
        if why == MAX_CYCLES:
            return Stop("budget", f"budget used up at PC={cpu.pc:04X}H", cpu.pc)
        if why == MAX_INSTRUCTIONS:
            return Stop("budget", f"instruction budget used up at PC={cpu.pc:04X}H", cpu.pc)
        if why == HALT:
            pc = (cpu.pc - 1) & 0xFFFF
            return Stop("halt", f"HLT at {pc:04X}H with no interrupts to wake it: the "
                        "program hangs (a CP/M program ends with RET or JMP 0)", pc)
        return Stop("error", f"stopped ({why}) at PC={cpu.pc:04X}H", cpu.pc)


def _stepped(cpu, watch, end, until_pc):
    """cpu.run, one instruction at a time, calling ``watch[pc](cpu)`` on the way."""
    step = cpu.step
    cpu.stop_reason = None
    end = (1 << 62) if end is None else end
    if cpu.cycles >= end:
        return MAX_CYCLES
    while True:
        hook = watch.get(cpu.pc)
        if hook is not None:
            hook(cpu)
        step()
        if cpu.stop_reason:
            return cpu.stop_reason
        if cpu.pc == until_pc:
            return UNTIL_PC
        if cpu.cycles >= end:
            return MAX_CYCLES
