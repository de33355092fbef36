"""The real compiled TEACH (``retro run --engine real``: BASCOM, L80, BRUN from
RETRO_BINARIES and the real AXES.MAC) on the simulated arm in several settings, and the
motion loop's passes it takes, for tests/test_teach_variants.py.

    RETRO_BINARIES=... PYTHONPATH=. python tools/teach_variants_oracle.py OUT.csv [NAME...]

Each variant (VARIANTS: the seed, the typed answers, the arm's fully extended zeta and
wn, and optionally its pose at the start) runs the saved routine once; the output has,
for each of the lines 2510, 2070 and 3100 (a pass of the motion loop, of the
close-coupled stop's wait, of subroutine 3100), the T-states from each start of the
line to the next, run-length coded (variant,line,tstates,count).
"""

from __future__ import annotations

import contextlib
import csv
import io
import re
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
LINES = (2510, 2070, 3100)
# name: (seed, typed lines, fully extended zeta, wn)
VARIANTS = {
    "seed1": (1, "YES\nNO\n1\n", None, None),
    "stiff_removed": (2, "YES\nYES\n1\n", 0.3, 12.4),
    "floppy": (3, "YES\nNO\n1\n", 0.08, 5.5),
    # more settings (17 Dec 2026): the routine run twice, a stiff arm with the control
    # kept, a floppy one with it removed
    "t6_twice": (5, "YES\nNO\n2\n", None, None),
    "t6_stiff": (9, "YES\nNO\n1\n", 0.3, 12.4),
    "t6_floppy_removed": (11, "YES\nYES\n1\n", 0.08, 5.5),
    # the arm started (--pose) with its pots near 0 V, A/D bytes near 0 and 255: the
    # first move reads them across TEACH's A%(I) - 255
    "t6_zero_start": (17, "YES\nNO\n1\n", None, None, "axis1=77,axis2=70,axis3=66"),
}


def plant_config(tmp: Path, zeta, wn) -> list[str]:
    """--plant-config for the arm with its fully extended mode's zeta and wn."""
    if zeta is None:
        return []
    text = (REPO / "plant" / "dino.toml").read_text()
    text = re.sub(r"^zeta = \{ value = [0-9.]+,", f"zeta = {{ value = {zeta},", text, flags=re.M)
    text = re.sub(r"^wn = \{ value = [0-9.]+,", f"wn = {{ value = {wn},", text, flags=re.M)
    path = tmp / f"arm_{zeta}_{wn}.toml"
    path.write_text(text)
    return ["--plant-config", str(path)]


def passes(engine: str, name: str, tmp: Path, seconds: float | None = None):
    """(the POSITIONs printed, {line: [T-states of each pass]}) of TEACH for ``name``
    (its first ``seconds`` of virtual time only, if given)."""
    from retro.cli import main
    from retro.linetrace import read_lines
    seed, typed, zeta, wn, *start = VARIANTS[name]
    (tmp / "in.txt").write_text(typed)
    lines = tmp / f"{name}.{engine}.lines.csv"
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
        main(["run", "--engine", engine, str(REPO / "basic_src" / "TEACH.BAS"), "--input",
              str(tmp / "in.txt"), "--seed", str(seed), "--line-trace", str(lines),
              *plant_config(tmp, zeta, wn), *(["--pose", start[0]] if start else []),
              *(["--max-virtual-seconds", str(seconds)] if seconds else [])])
    trace = read_lines(lines)
    got = {}
    for line in LINES:
        at = [t for t, n in trace if n == line]
        got[line] = [b - a for a, b in zip(at, at[1:])]
    return re.findall(r"POSITION\s+(\d+)", out.getvalue()), got


def rle(values):
    out = []
    for v in values:
        if out and out[-1][0] == v:
            out[-1][1] += 1
        else:
            out.append([v, 1])
    return out


if __name__ == "__main__":
    names = sys.argv[2:] or list(VARIANTS)
    tmp = Path(tempfile.mkdtemp())
    with open(sys.argv[1], "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant", "line", "tstates", "count"])
        for name in names:
            pos, got = passes("real", name, tmp)
            print(name, "positions", len(pos), {k: len(v) for k, v in got.items()},
                  file=sys.stderr, flush=True)
            for line, values in got.items():
                for v, n in rle(values):
                    w.writerow([name, line, v, n])
            f.flush()
