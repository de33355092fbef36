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
    with open(DATA, newline="") as f:
        for r in csv.DictReader(x for x in f if not x.startswith("#")):
            out.setdefault((r["variant"], int(r["line"])), []).extend(
                [int(r["tstates"])] * int(r["count"]))
    return out


REAL = _real()
SECONDS = 35            # of the routine's ~100 virtual seconds: the test stays quick


@pytest.mark.parametrize("name", sorted(tv.VARIANTS))
def test_motion_loop_passes_on_other_arms(tmp_path, name):
    """Every pass of 2510, 2070 and 3100 (the first 35 virtual seconds; the whole
    routine's were checked the same way when measured) within 0.5 % of the real
    program's same pass, or
    of the pass next to it: on the floppy arm a position is reached one pass apart
    (the pots read at times 0.2 % apart), which moves a long pass by one."""
    positions, got = tv.passes("interp", name, tmp_path, seconds=SECONDS)
    assert positions == [str(k) for k in range(1, len(positions) + 1)] and len(positions) >= 5
    for line in tv.LINES:
        ours, real = got[line][:-1], REAL[(name, line)]     # the last pass cut by the budget
        # (the close-coupled stop, 2070, comes later in the routine)
        assert (len(ours) > 300 or line == 2070) and len(ours) < len(real), (line, len(ours))
        exact = shifted = 0
        for k, t in enumerate(ours):
            if abs(t - real[k]) <= 0.005 * real[k]:
                exact += 1
            else:
                near = [real[j] for j in (k - 1, k + 1) if 0 <= j < len(real)]
                assert any(abs(t - m) <= 0.005 * m for m in near), (line, k, t, real[k])
                shifted += 1
        assert shifted <= 0.002 * len(ours), (line, shifted)
