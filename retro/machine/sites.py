"""One CALL site's own call: its arguments' addresses fixed, its routine bound.

``Machine.call`` finds a site's plan by its keys and types, writes the arguments into
memory, runs the routine on a ``Path`` and reads the variables back, on every pass.  A
compiled BASCOM site whose arguments are plain variables or values (no array element:
its keys are constants) asks ``Machine.site`` once for a function of the values alone.
For the Python ADC08 and AXIS (HLE) with two different integer variables, TEACH's
every CALL, that function does the routine's work itself; everything else goes
through ``Machine.call``.  Each does what ``Machine.call`` does, in the same order:
the same bytes in memory, the same bus accesses at the same T-states, the same clock.
"""

from __future__ import annotations

from ..hardware import ADC_BASE
from ..hardware import ADC_CHANNELS as CHANNELS
from ..hardware import ADC_FULL_SCALE as FULL
from ..hardware import ADC_STEPS as STEPS
from ..numbers.values import to_i
from .bus import Event, _new
from .clock import KEY
from .errors import MachineFault


def general(machine, name: str, keys: tuple, types: tuple, run, fault):
    """``Machine.call`` with this site's name, keys and types."""
    call = machine.call

    def go(*values):
        try:
            return call(name, values, keys, types, run)
        except MachineFault as exc:
            raise fault(exc) from None
    return go


def adc08(machine, adc, a: int, b: int):
    """ADC08(channel%, value%): Adc08HLE.ADC08 on the two variables' bytes at ``a`` and
    ``b`` (HL and DE): the channel's low byte picks the port; the byte read is the low
    byte of the value, whose high byte stays.  The IN is ``IOBus.read`` written out,
    and for the A/D board ``D7A.read`` and ``volts_to_byte`` too (the same expressions,
    in the same order)."""
    mem, bus, cell = machine.memory, machine.bus, machine.clock._cell
    hooks, devices, events, listeners = bus.before, bus.devices, bus.events, bus.listeners
    board, clock = machine.adc, machine.clock
    before, after = adc.costs()          # T-states to the end of the IN, after it

    def go(x, y):
        if type(x) is not int:
            x = to_i(x)
        if type(y) is not int:
            y = to_i(y)
        mem[a] = x & 0xFF
        mem[a + 1] = (x >> 8) & 0xFF
        mem[b] = y & 0xFF
        mem[b + 1] = (y >> 8) & 0xFF
        t0 = cell[KEY]
        t = t0 + before
        port = (mem[a] + ADC_BASE) & 0xFF
        for hook in hooks:
            hook(t)
        dev = devices.get(port)
        if dev is board:
            channel = port - ADC_BASE
            if channel in CHANNELS:           # volts_to_byte, written out
                value = round(board.source.voltage(channel, t / clock.hz) * STEPS / FULL)
                if value < -STEPS:
                    value = -STEPS
                elif value > STEPS - 1:
                    value = STEPS - 1
                value &= 0xFF
            else:
                value = 0x00
        else:
            value = dev.read(port, t) if dev is not None else 0xFF   # an open bus
        ev = _new(Event, (t, "IN", port, value))
        events.append(ev)
        for fn in listeners:
            fn(ev)
        mem[b] = value
        cell[KEY] = t0 + before + after
        x, y = mem[a] | mem[a + 1] << 8, mem[b] | mem[b + 1] << 8
        return (x - 0x10000 if x & 0x8000 else x, y - 0x10000 if y & 0x8000 else y)
    return go


def axis(machine, axes, a: int, b: int, slow):
    """AXIS(axis%, direction%): a path AxesHLE.AXIS has taken once (its two argument
    bytes and the five TEMPs the same) replayed: its OUTs at their T-states, its TEMPs.
    A path not taken yet is walked by ``slow`` (``Machine.call``), which keeps it."""
    mem, cell, paths = machine.memory, machine.clock._cell, axes._paths
    write = machine.bus.write

    def go(x, y):
        if type(x) is not int:
            x = to_i(x)
        if type(y) is not int:
            y = to_i(y)
        path = paths.get((x & 0xFF, y & 0xFF, axes.temp, axes.temp1, axes.temp2,
                          axes.temp3, axes.temp4))
        if path is None:
            return slow(x, y)
        mem[a] = x & 0xFF
        mem[a + 1] = (x >> 8) & 0xFF
        mem[b] = y & 0xFF
        mem[b + 1] = (y >> 8) & 0xFF
        spent, outs, temps = path
        t0 = cell[KEY]
        for dt, port, value in outs:
            write(port, value, t0 + dt)
        cell[KEY] = t0 + spent
        axes.temp, axes.temp1, axes.temp2, axes.temp3, axes.temp4 = temps
        x, y = mem[a] | mem[a + 1] << 8, mem[b] | mem[b + 1] << 8
        return (x - 0x10000 if x & 0x8000 else x, y - 0x10000 if y & 0x8000 else y)
    return go
