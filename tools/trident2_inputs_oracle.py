"""TRIDENT2 under the real BASCOM 5.30a (the oracle) on 20 different converging inputs:
for each typed line, the T-states from the INPUT at line 116 to the next one (the
answer's whole run) and the number of BASIC lines it ran.

    RETRO_BINARIES=... python tools/trident2_inputs_oracle.py tests/data/trident2_inputs.bascom.csv

The inputs walk 2*zeta*wn over 0.6..2.99 and wn^2 over 60..400 with co-prime strides
(``inputs()``); one run of the real program takes them all (line 435 goes back to the
INPUT).  Only the T-states are stored, nothing of the binaries.
"""

from __future__ import annotations

import sys
from pathlib import Path

from retro.oracle import run_real

REPO = Path(__file__).resolve().parents[1]


def inputs(n: int = 20) -> list[str]:
    return [f"{round(0.6 + (i * 0.53) % 2.4, 2)},{60 + (i * 71) % 341}" for i in range(n)]


def spans(trace_lines, line: int = 116):
    """[(T from one INPUT to the next, lines run in between)] from a line trace."""
    at = [k for k, (_, n) in enumerate(trace_lines) if n == line]
    return [(trace_lines[b][0] - trace_lines[a][0], b - a) for a, b in zip(at, at[1:])]


def main(out: str) -> None:
    typed = inputs()
    source = (REPO / "basic_src" / "TRIDENT2.BAS").read_text()
    text, kind, tr = run_real(source, "bascom", typed, trace=True)
    rows = spans(tr.lines)
    assert len(rows) == len(typed), (kind, len(rows), text[-400:])
    with open(out, "w") as f:
        f.write("# TRIDENT2 compiled by the real BASCOM 5.30a (BASLIB, L80 3.44, BRUN 5.30a on\n"
                "# retro's CP/M and 8080 core): for each typed line, the T-states from line 116's\n"
                "# INPUT to the next (tstates) and the BASIC lines run in between (lines).  Made\n"
                "# with `RETRO_BINARIES=... python tools/trident2_inputs_oracle.py FILE`: one run\n"
                "# of the real program typed all 20 lines (tools/trident2_inputs_oracle.inputs).\n")
        f.write("typed,tstates,lines\n")
        for t, (span, count) in zip(typed, rows):
            f.write(f"\"{t}\",{span},{count}\n")


if __name__ == "__main__":
    main(sys.argv[1])
