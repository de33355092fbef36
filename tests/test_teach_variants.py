"""TEACH's motion loop pass by pass on other arms and settings (a stiff and a floppy
fully extended mode, other seeds, the horizontal control removed): retro's T-states of
each pass against the real compiled TEACH's on the same arm and seed
(retro/data/measured/TEACH.variants.bascom.csv, tools/teach_variants_oracle.py)."""

import csv
import sys

import pytest
from conftest import REPO

sys.path.insert(0, str(REPO / "tools"))
import teach_variants_oracle as tv  # noqa: E402

DATA = REPO / "retro" / "data" / "measured" / "TEACH.variants.bascom.csv"


def _real():
    out: dict = {}
    positions: dict = {}
    with open(DATA, newline="") as f:
        for r in csv.DictReader(x for x in f if not x.startswith("#")):
            if r["line"] == "POSITION":
                positions.setdefault(r["variant"], []).append(r["tstates"])
                continue
            out.setdefault((r["variant"], int(r["line"])), []).extend(
                [int(r["tstates"])] * int(r["count"]))
    return out, positions


REAL, POSITIONS = _real()
SECONDS = 35            # of the routine's ~100 virtual seconds: the test stays quick


@pytest.mark.parametrize("name", sorted(tv.VARIANTS))
def test_motion_loop_passes_on_other_arms(tmp_path, name):
    """Every pass of 2510, 2070 and 3100 (the first 35 virtual seconds; the whole
    routine's were checked the same way when measured) within 0.5 % of the real
    program's same pass of the same position, or of one up to eight passes from it: a
    position is reached a pass or two apart on the floppy and the slow arms (the pots
    read at times 0.2 % apart), a sweeping bench voltage steps a pass apart, which
    moves a pass's path by a pass or two without changing what the path costs.  Noisy
    pots read a byte the other side of a step at random: on t7_noisy one pass in 7,300
    takes a path (axis 3 not yet in its window) the real program took on other passes
    with other bytes, but not near that one (counted, at most one in 2,000): the
    real program read the byte one step up there (axis 2 at 61H, in its window; retro
    60H), a byte read, not a cost.  From the t8_ variants on, the POSITIONs the real
    program printed are stored too, and retro's must be the same, in order."""
    positions, got = tv.passes("interp", name, tmp_path, seconds=SECONDS)
    if name in POSITIONS:                  # the real program's POSITIONs, in order
        assert positions == POSITIONS[name][:len(positions)] and len(positions) >= 3
    elif name == "t7_stop1":                 # axis 1 held on its stop: no position reached
        assert positions == []
    elif name == "t7_sweep":               # AXES stops the program after position 2
        assert positions[-1] == "stopped" and positions[:-1] == ["1", "2"]
    else:
        assert positions == [str(k) for k in range(1, len(positions) + 1)]
        assert len(positions) >= 3
    for line in tv.LINES:
        ours, real = got[line][:-1], REAL.get((name, line), [])   # the last cut by the budget
        # (the close-coupled stop, 2070, comes later in the routine, or never)
        assert len(ours) > 300 or line == 2070, (line, len(ours))
        assert len(ours) < len(real) or not real
        n, shifted, moved, bad = tv.compare(ours, real)
        assert n == len(ours) - sum(t > tv.LONG for t in ours)
        assert shifted <= 0.003 * n, (line, shifted)
        assert moved + len(bad) <= (0.0005 * n if name == "t7_noisy" else 0), (line, bad)
