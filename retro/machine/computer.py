"""The 1983 computer behind CALL: 64 KiB of memory, the I/O bus, the 8255, the A/D,
and the machine routines -- in Python (HLE) or assembled and run on the 8080 (LLE).

BASCOM passes each CALL argument by address, the first three in HL, DE and BC.  So a
variable passed to CALL lives in the memory image for the call: its bytes are written
there (integers 16-bit little-endian, singles and doubles in MBF), the routine sees only
bytes, and what it left there is read back.  AXES reads only the low byte of each
argument; ADC08 writes only the low byte, so an integer's high byte survives the call.
"""

from __future__ import annotations

from pathlib import Path as FilePath

from ..hardware import ADC_BASE, DEFAULT_CLOCK_HZ, PIO_BASE
from ..numbers.values import SIZE, from_bytes, to_bytes, to_i
from .adc import D7A, ConstantSource
from .axes_hle import Adc08HLE, AxesHLE, Path, WarmBootRequest
from .bus import IOBus
from .clock import KEY as CLOCK_KEY
from .clock import Clock
from .errors import MachineFault, WarmBoot
from .pio8255 import PIO8255


def _asm_source(name: str) -> FilePath:
    """asm_src/NAME, through the package's link retro/asm (installed with it)."""
    from importlib import resources

    return FilePath(str(resources.files("retro").joinpath("asm", name)))
VARIABLES = 0x6000          # where CALL arguments are placed (our own memory map)
STRINGS = 0x7800

class Machine:
    """One 8080 system: ``kind`` is 'hle' (routines in Python) or 'lle' (on the core)."""

    def __init__(self, clock_hz: float = DEFAULT_CLOCK_HZ, source=None, kind: str = "hle"):
        self.clock = Clock(clock_hz)     # a run attaches its namespace's T to it
        self.memory = bytearray(0x10000)
        self.bus = IOBus()
        self.pio = PIO8255()
        self.bus.attach(self.pio, range(PIO_BASE, PIO_BASE + 4))
        self.adc = D7A(source if source is not None else ConstantSource(), self.clock)
        self.bus.attach(self.adc, range(ADC_BASE, ADC_BASE + 8))
        self.kind = kind
        self._addresses: dict = {}
        self._console_run = self._path = None    # the routines' Path (its BDOS 2), per run
        self._sites: dict = {}                     # CALL arguments' addresses, per call site
        self._next = VARIABLES
        self._page_zero = False          # CP/M's page zero, put there when first read
        self._hle = None
        if kind == "hle":
            axes, adc = AxesHLE(), Adc08HLE()
            self._hle = {"AXIS": axes, "ADC08": adc}
            self.routines = {name: getattr(axes, name)
                             for name in ("AXIS", "PORTS", "CLRALL", "ENABLE")}
            self.routines["ADC08"] = adc.ADC08
        elif kind == "lle":
            from .lle import LowLevel
            self.lle = LowLevel(self, [_asm_source("AXES.MAC"), _asm_source("ADC08.MAC")])
            self.routines = {name: self.lle.routine(name) for name in self.lle.entries}
        else:
            raise ValueError(f"unknown machine kind {kind!r}")

    @property
    def clock_hz(self) -> float:
        return self.clock.hz

    def seconds_of(self, tstates: int) -> float:
        return self.clock.seconds(tstates)

    def has(self, name: str) -> bool:
        return name in self.routines

    # ------------------------------------------------------------ CALL
    def address(self, key, type_: str, run) -> int:
        """A stable address for a variable (or an array element) passed to CALL."""
        addr = self._addresses.get(key)
        if addr is None:
            if isinstance(key, tuple) and key[0] == "$arg":
                addr = self._alloc(SIZE[type_])     # a literal: BASCOM's temporary
            elif isinstance(key, tuple) and (key[1] is None or not
                                           0 <= key[1] < max(len(run.ns[key[0]].data), 11)):
                addr = self._alloc(SIZE[type_])     # an element past the bounds: its own
            elif isinstance(key, tuple):            # (array, index): one block per array
                base = self._addresses.get(key[0])
                if base is None:
                    length = max(len(run.ns[key[0]].data), 11)
                    base = self._alloc(length * SIZE[type_])
                    self._addresses[key[0]] = base
                addr = base + key[1] * SIZE[type_]
            else:
                addr = self._alloc(SIZE[type_])
            self._addresses[key] = addr
        return addr

    def _alloc(self, n: int) -> int:
        addr = self._next
        self._next += n
        if self._next > STRINGS:
            raise MachineFault("OM")
        return addr

    def _site(self, keys: tuple, types: tuple, run) -> tuple:
        """A CALL site's plan: the (address, is an integer) of each argument, the
        addresses HL, DE and BC get, and the two addresses when the arguments are two
        integer variables (TEACH's every CALL; else None)."""
        site = []
        for k, type_ in enumerate(types):
            if type_ == "str":
                raise MachineFault("TM")
            key = keys[k]
            site.append((self.address(key if key is not None else ("$arg", k), type_, run),
                         type_ == "int"))
        site = tuple(site)
        n = len(site)
        regs = tuple(site[k][0] if n > k else 0 for k in range(3))
        pair = None
        if n == 2 and site[0][1] and site[1][1] and keys[0] is not None and keys[1] is not None:
            pair = (site[0][0], site[1][0])
        plan = (site, *regs, pair)
        self._sites[keys, types] = plan
        return plan

    def site(self, name: str, keys: tuple, types: tuple, run, fault):
        """One CALL site's own call, a function of its values (retro/machine/sites.py):
        what ``call(name, values, keys, types, run)`` does, its plan made now (so the
        arguments' addresses are given when the site first runs).  ``fault`` turns a
        MachineFault raised inside a later call into the caller's error."""
        from . import sites

        plan = self._sites.get((keys, types))
        if plan is None:
            plan = self._site(keys, types, run)
        slow = sites.general(self, name, keys, types, run, fault)
        pair = plan[4]
        if self._hle is not None and pair is not None and pair[0] != pair[1] and \
                name in ("AXIS", "ADC08"):
            if name == "AXIS":          # a path not taken yet goes the slow way
                return sites.axis(self, self._hle[name], *pair, slow)
            return sites.adc08(self, self._hle[name], *pair)
        return slow

    def call(self, name: str, values: tuple, keys: tuple, types: tuple, run) -> tuple:
        mem = self.memory
        plan = self._sites.get((keys, types))
        if plan is None:
            plan = self._site(keys, types, run)
        site, hl, de, bc, pair = plan
        if pair is not None:                   # two integer variables, written in order
            a, b = pair
            v = values[0]
            if type(v) is not int:
                v = to_i(v)
            mem[a] = v & 0xFF
            mem[a + 1] = (v >> 8) & 0xFF
            v = values[1]
            if type(v) is not int:
                v = to_i(v)
            mem[b] = v & 0xFF
            mem[b + 1] = (v >> 8) & 0xFF
        else:
            for (addr, is_int), v, type_ in zip(site, values, types):
                if is_int:                     # the common case, without a bytes object
                    if type(v) is not int:
                        v = to_i(v)
                    mem[addr] = v & 0xFF
                    mem[addr + 1] = (v >> 8) & 0xFF
                else:
                    mem[addr:addr + SIZE[type_]] = to_bytes(v, type_)
        cell = self.clock._cell                # the count itself (Clock.tstates), read once
        t0 = cell[CLOCK_KEY]
        if run is not self._console_run:
            self._console_run = run
            self._path = Path(0, self.bus, lambda ch: run.con.write(chr(ch)))
        p = self._path                         # one Path per run, reset: no routine keeps it
        p.t, p.t0 = 0, t0
        try:
            self.routines[name](p, mem, hl, de, bc)
        except WarmBootRequest as boot:
            cell[CLOCK_KEY] = t0 + boot.tstates
            raise WarmBoot(f"CALL {name}: the routine jumped to 0000H (CP/M warm boot)")
        cell[CLOCK_KEY] = t0 + p.t
        if pair is not None:
            x, y = mem[a] | mem[a + 1] << 8, mem[b] | mem[b + 1] << 8
            return (x - 0x10000 if x & 0x8000 else x, y - 0x10000 if y & 0x8000 else y)
        out = []
        for (addr, is_int), key, v, type_ in zip(site, keys, values, types):
            if key is None:
                out.append(v)
            elif is_int:
                v = mem[addr] | mem[addr + 1] << 8
                out.append(v - 0x10000 if v & 0x8000 else v)
            else:
                out.append(from_bytes(bytes(mem[addr:addr + SIZE[type_]]), type_))
        return tuple(out)

    # ------------------------------------------------------------ OUT, INP, PEEK, POKE
    def out(self, port: int, value: int, run) -> None:
        self.bus.write(port, value, self.clock.tstates)

    def driven(self, port: int) -> bool:
        """Whether a device answers at ``port`` (else an IN reads the open bus, FFH)."""
        return port in self.bus.devices

    def inp(self, port: int, run) -> int:
        return self.bus.read(port, self.clock.tstates)

    def peek(self, addr: int) -> int:
        if not self._page_zero:
            self._install_page_zero()
        return self.memory[addr]

    def poke(self, addr: int, value: int) -> None:
        if not self._page_zero:
            self._install_page_zero()
        self.memory[addr] = value

    def _install_page_zero(self) -> None:
        """CP/M's JMP WBOOT and JMP BDOS at 0000H and 0005H, as the system the real
        binaries ran on has them (PEEK(0) is 195 in both dialects, measured); put there
        at the first PEEK or POKE, so a run without one never imports the CP/M."""
        from .cpm.system import BDOS_ENTRY, BIOS_BASE

        self._page_zero = True
        wboot = BIOS_BASE + 3
        self.memory[0:3] = bytes([0xC3, wboot & 0xFF, wboot >> 8])
        self.memory[5:8] = bytes([0xC3, BDOS_ENTRY & 0xFF, BDOS_ENTRY >> 8])
