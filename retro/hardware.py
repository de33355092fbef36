"""The 1983 rig's hardware constants, in one place: the clock, the ports, the A/D coding;
and the one reader of the project's commented CSV data files (``retro/data``).

This module imports nothing of retro (only the standard library), so any layer may use
it.  The clock comes from ``retro/data/machine.csv``, where it carries its source.
"""

from __future__ import annotations

import csv
from pathlib import Path

DATA = Path(__file__).with_name("data")


def uncommented(lines):
    """The lines of a CSV text that are data: blank lines and ``#`` comments left out."""
    return (line for line in lines if line.strip() and not line.lstrip().startswith("#"))


def data_rows(name: str) -> list[dict]:
    """The rows of ``retro/data/NAME`` (a CSV with a header and ``#`` comments), as
    ``csv.DictReader`` gives them (a short row's missing fields None, a long row's extra
    ones a list under None), through the C reader: the timing table is read at every
    start-up, and DictReader's Python loop cost more than the reading."""
    with open(DATA / name, newline="", encoding="utf-8") as f:
        rows = csv.reader(uncommented(f))
        header = next(rows, None)
        if header is None:
            return []
        n = len(header)
        out = []
        for row in rows:
            if not row:
                continue
            if len(row) == n:
                out.append(dict(zip(header, row)))
                continue
            d = dict(zip(header, row))
            if len(row) > n:
                d[None] = row[n:]
            else:
                for key in header[len(row):]:
                    d[key] = None
            out.append(d)
        return out


def machine_constant(name: str) -> float:
    """A constant of retro/data/machine.csv (each row carries its source)."""
    return float(next(r["value"] for r in data_rows("machine.csv") if r["quantity"] == name))


#: The 8080's clock: 2.407 MHz, calibrated on SQBODE's 1.2 ms per count (machine.csv).
DEFAULT_CLOCK_HZ = machine_constant("clock_hz")

# The Intel 8255 PIO that drives the valves (AXES.MAC: PORTA EQU 0E4H ... CNTL EQU 0E7H).
PIO_BASE = 0xE4
PORT_A, PORT_B, PORT_C, PIO_CONTROL = PIO_BASE, PIO_BASE + 1, PIO_BASE + 2, PIO_BASE + 3

# The Cromemco D+7A's A/D: base port 18H, channels 1..7 at 19H..1FH (asm_src/ADC08.MAC:
# BASE EQU 18H -- assumed, the report does not give the board's switches).
ADC_BASE = 0x18
ADC_CHANNELS = range(1, 8)
ADC_FULL_SCALE = 10.0        # volts: +-10 V (USERLIB: -10.00 < XX.XX < 10.00)
ADC_STEPS = 128              # two's complement codes per full scale
ADC_LSB = ADC_FULL_SCALE / ADC_STEPS   # volts per count


def volts_to_byte(v: float) -> int:
    """Two's complement code of a voltage: 128 steps per 10 V, clipped to the range."""
    code = round(v * ADC_STEPS / ADC_FULL_SCALE)        # a float's round() is already an int
    if code < -ADC_STEPS:                # every A/D read comes here: no max/min calls
        code = -ADC_STEPS
    elif code > ADC_STEPS - 1:
        code = ADC_STEPS - 1
    return code & 0xFF


def byte_to_volts(b: int) -> float:
    """The voltage at the middle of byte ``b``'s step."""
    return ((b ^ 0x80) - 0x80) * ADC_FULL_SCALE / ADC_STEPS
