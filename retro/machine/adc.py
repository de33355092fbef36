"""The Cromemco D+7A's 8-bit A/D converter, read by ADC08, and bench voltage sources.

Seven analog input channels, +-10 V full scale, read as a two's complement byte
(USERLIB's notes: CROMIN converts -10.00 .. +10.00 V; ADC08 passes the byte).  The
board's port address is set by switches the report does not give: we assume base
18H, channels at 19H..1FH (assumed, because the report does not say).  A conversion
takes 5.5 us (D+7A manual), well inside the IN that reads it, so a read returns the
voltage at the time of the IN.

A source gives ``voltage(channel, seconds)``: the plant feeds the real one; until
then, a bench source of constant or scripted voltages.
"""

from __future__ import annotations

import bisect
import csv
from pathlib import Path

from ..hardware import ADC_BASE as BASE
from ..hardware import ADC_CHANNELS as CHANNELS
from ..hardware import ADC_FULL_SCALE as FULL_SCALE
from ..hardware import byte_to_volts, uncommented, volts_to_byte

__all__ = ["BASE", "CHANNELS", "FULL_SCALE", "byte_to_volts", "volts_to_byte",
           "ConstantSource", "ScriptedSource", "D7A"]


class ConstantSource:
    def __init__(self, volts: dict[int, float] | None = None):
        self.volts = dict(volts or {})

    def voltage(self, channel: int, seconds: float) -> float:
        return self.volts.get(channel, 0.0)


class ScriptedSource:
    """Voltages that step at given times: rows ``seconds,channel,volts`` (CSV)."""

    def __init__(self, rows: list[tuple[float, int, float]]):
        self.steps: dict[int, tuple[list[float], list[float]]] = {}
        for t, ch, v in sorted(rows):
            times, values = self.steps.setdefault(ch, ([], []))
            times.append(t)
            values.append(v)

    @classmethod
    def from_csv(cls, path: Path) -> ScriptedSource:
        rows = []
        with open(path, newline="") as f:
            for row in csv.reader(uncommented(f)):
                if row[0].strip().lower() == "seconds":
                    continue
                rows.append((float(row[0]), int(row[1]), float(row[2])))
        return cls(rows)

    def voltage(self, channel: int, seconds: float) -> float:
        times, values = self.steps.get(channel, ([], []))
        i = bisect.bisect_right(times, seconds) - 1
        return values[i] if i >= 0 else 0.0


class D7A:
    """The A/D side of the board on the bus: IN from BASE+n reads channel n."""

    def __init__(self, source, clock):
        self.source = source
        self.clock = clock                # the machine's Clock: T-states -> seconds

    def read(self, port: int, tstates: int) -> int:
        channel = port - BASE
        if channel not in CHANNELS:
            return 0x00                   # BASE itself: the board's digital input, idle
        # Clock.seconds(tstates) written out (every ADC08 comes here)
        return volts_to_byte(self.source.voltage(channel, tstates / self.clock.hz))

    def write(self, port: int, value: int, tstates: int) -> None:
        pass                              # the D/A outputs are not wired to DINO
