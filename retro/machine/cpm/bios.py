"""The BIOS of our CP/M 2.2 and its console.

The jump table at ``BIOS_BASE`` holds the seventeen CP/M 2.2 vectors as real ``JMP``s
to routine bodies (MBASIC and the BASCOM runtime read the targets and call them
directly).  Each body is a trap (``OUT TRAP_PORT``, whose cost is given back) and a
``RET``.  Provided: BOOT and WBOOT (the program ends: a warm boot), CONST, CONIN,
CONOUT, and LIST and LISTST (a printer always ready, whose bytes are kept in the
system's ``printer``: LPRINT).  The paper tape and the disk routines are not: our BDOS
works on host files and never needs them, and a program that calls them stops with an
error naming the routine.

The console reads typed keys from a :class:`Keyboard` and writes to a
:class:`Console`; with scripted input CONST never says a key is waiting (a key is
there only when the program asks for one), as in the ground-truth rig.
"""

from __future__ import annotations

from .bdos import InputEnded, Unprovided

VECTORS = ("BOOT", "WBOOT", "CONST", "CONIN", "CONOUT", "LIST", "PUNCH", "READER", "HOME",
           "SELDSK", "SETTRK", "SETSEC", "SETDMA", "READ", "WRITE", "LISTST", "SECTRAN")


class Keyboard:
    """Typed keys: lines typed one key at a time, each followed by CR.

    ``lines`` is an iterable of str (without line ends).  After them, ``interactive``
    gives more: a callable returning the next line (or None at the end), or a live
    keyboard, an object with ``read_key() -> int | None`` and ``ready() -> bool`` (a
    terminal: keys go to the program as they are pressed, and CONST sees them).
    """

    def __init__(self, lines=(), interactive=None):
        self._lines = iter(lines)
        self._interactive = interactive
        self._keys = interactive if hasattr(interactive, "read_key") else None
        self._scripted = self._keys is None or bool(lines)
        self._pending: list[int] = []
        self.typed = 0                   # keys handed to the program so far

    def ready(self) -> bool:
        # scripted keys are there only when the program asks for one (as in the ground
        # truth's rig); a live keyboard is asked
        return not self._pending and not self._scripted and self._keys.ready()

    def read(self) -> int:
        if not self._pending:
            line = next(self._lines, None) if self._scripted else None
            if line is None:
                self._scripted = self._keys is None
                if self._keys is not None:
                    key = self._keys.read_key()
                    if key is None:
                        raise InputEnded()
                    self.typed += 1
                    return key
                if self._interactive is not None:
                    line = self._interactive()
            if line is None:
                raise InputEnded()
            self._pending = list(line.encode("latin-1", "replace")) + [0x0D]
        self.typed += 1
        return self._pending.pop(0)


class Console:
    """Where the program's characters go: a byte buffer, and an optional sink."""

    def __init__(self, sink=None):
        self.output = bytearray()
        self.sink = sink                 # sink(byte) e.g. to stream to a terminal
        self.keyboard = Keyboard()

    def write(self, ch: int) -> None:
        self.output.append(ch)
        if self.sink is not None:
            self.sink(ch)

    def read(self) -> int:
        return self.keyboard.read()

    def ready(self) -> bool:
        return self.keyboard.ready()


class BIOS:
    """The BIOS routines bound to one CP/M system."""

    def __init__(self, system):
        self.sys = system
        self.calls = dict.fromkeys(VECTORS, 0)

    def handler(self, index: int):
        name = VECTORS[index]
        own = {"BOOT": self._boot, "WBOOT": self._boot, "CONST": self._const,
               "CONIN": self._conin, "CONOUT": self._conout, "LIST": self._list,
               "LISTST": self._listst}.get(name)

        def unprovided():
            raise Unprovided(f"BIOS {name} (vector {index}, {self.sys.bios_vector(index):04X}H) "
                             "is not provided by retro's CP/M (called from "
                             f"{self.sys.caller():04X}H)")

        fn = own or unprovided

        def run():
            self.calls[name] += 1
            return fn()
        return run

    def _boot(self):
        return "boot"

    def _const(self):
        self.sys.cpu.r[7] = 0xFF if self.sys.console.ready() else 0

    def _conin(self):
        self.sys.cpu.r[7] = self.sys.console.read() & 0x7F

    def _conout(self):
        self.sys.console.write(self.sys.cpu.r[1])

    def _list(self):
        self.sys.printer.append(self.sys.cpu.r[1])

    def _listst(self):
        self.sys.cpu.r[7] = 0xFF
