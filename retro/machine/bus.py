"""The 8080's I/O bus: ports mapped to devices, every IN and OUT an event on the clock.

Devices implement ``read(port, tstates) -> int`` and ``write(port, value, tstates)``.
The bus is the one object both machines use: the Python routines (HLE) and the 8080
core (LLE, through ``io_in``/``io_out``) stamp each access with the T-state count at
the end of its IN or OUT instruction.
"""

from __future__ import annotations

from typing import NamedTuple


class Event(NamedTuple):
    """One access (a named tuple: a frozen dataclass cost twice as much to make, and
    TEACH's run makes 37,000)."""

    tstates: int
    kind: str        # 'IN' or 'OUT'
    port: int
    value: int


_new = tuple.__new__                  # Event(...) without its Python-level __new__


class IOBus:
    def __init__(self):
        self.devices: dict[int, object] = {}
        self.events: list[Event] = []
        self.out_listeners: list = []  # called as listener(event) after each OUT, first
        self.listeners: list = []     # called as listener(event) after each access
        self.before: list = []        # called as hook(tstates) before each access

    def attach(self, device, ports) -> None:
        for p in ports:
            self.devices[p] = device

    def read(self, port: int, tstates: int) -> int:
        for hook in self.before:
            hook(tstates)
        dev = self.devices.get(port)
        value = dev.read(port, tstates) if dev is not None else 0xFF   # an open bus
        ev = _new(Event, (tstates, "IN", port, value))   # every A/D read comes here
        self.events.append(ev)
        for fn in self.listeners:
            fn(ev)
        return value

    def write(self, port: int, value: int, tstates: int) -> None:
        for hook in self.before:
            hook(tstates)
        dev = self.devices.get(port)
        if dev is not None:
            dev.write(port, value, tstates)
        ev = _new(Event, (tstates, "OUT", port, value))
        self.events.append(ev)
        for fn in self.out_listeners:
            fn(ev)
        for fn in self.listeners:
            fn(ev)

    # the 8080 core's bus protocol
    def io_in(self, port: int, cycles: int) -> int:
        return self.read(port, cycles)

    def io_out(self, port: int, value: int, cycles: int) -> None:
        self.write(port, value, cycles)
