"""The real compiled TEACH on the simulated arm (``--engine real``: BASCOM, L80 and BRUN
from RETRO_BINARIES, the real AXES.MAC) against ``retro run TEACH.BAS`` on the same arm
and seed: the saved routine once, no horizontal control, every valve OUT compared.

Needs RETRO_BINARIES; the real run takes a minute or two."""

import csv
import os
import re
from functools import cache

import pytest
from conftest import REPO

from retro.linetrace import read_lines

BINARIES = os.environ.get("RETRO_BINARIES")
pytestmark = pytest.mark.skipif(
    not BINARIES or not os.path.isdir(BINARIES),
    reason="RETRO_BINARIES is not set to a folder with the real BASCOM, BASLIB, L80 and BRUN")


def _run(tmp, engine: str):
    from retro.cli import main
    answers = tmp / "teach.in"
    answers.write_text("YES\nNO\n1\n")
    events = tmp / f"{engine}.csv"
    out = tmp / f"{engine}.out"
    lines = tmp / f"{engine}.lines.csv"
    import contextlib
    with open(out, "w") as f, contextlib.redirect_stdout(f):
        main(["run", "--engine", engine, str(REPO / "basic_src" / "TEACH.BAS"), "--input",
              str(answers), "--seed", "0", "--events", str(events), "--line-trace", str(lines)])
    rows = list(csv.DictReader(open(events)))
    outs = [(int(r["tstates"]), r["port"], r["value"]) for r in rows if r["kind"] == "OUT"]
    _LINES[engine] = read_lines(lines)
    _INS[engine] = [r["value"] for r in rows if r["kind"] == "IN"]
    return re.findall(r"POSITION\s+(\d+)", out.read_text()), outs


_LINES: dict = {}
_INS: dict = {}


@cache
def _both(tmp):
    return _run(tmp, "interp"), _run(tmp, "real")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    return _both(tmp_path_factory.mktemp("teach"))


def _gaps(outs):
    return [b[0] - a[0] for a, b in zip(outs, outs[1:])]


def test_the_same_positions_and_valve_outs_and_end(runs):
    (pos, ours), (pos_real, real) = runs
    assert pos == pos_real == [str(k) for k in range(1, 19)]
    assert [(p, v) for _, p, v in ours] == [(p, v) for _, p, v in real]
    # the routine's end: its last valve OUT, within 0.5 % of the real program's
    assert abs(ours[-1][0] - real[-1][0]) <= 0.005 * real[-1][0]
    # nearly every gap between valve OUTs within 0.5 %, and all within 2 %
    pairs = list(zip(_gaps(ours), _gaps(real)))
    off = [(a, b) for a, b in pairs if abs(a - b) > 0.005 * b]
    assert len(off) <= 0.001 * len(pairs), off
    assert all(abs(a - b) <= 0.02 * b for a, b in pairs)


def test_every_gap_between_valve_outs_within_half_a_percent(runs):
    (_, ours), (_, real) = runs
    for k, (a, b) in enumerate(zip(_gaps(ours), _gaps(real))):
        assert abs(a - b) <= 0.005 * b, (k, a, b)


@pytest.mark.parametrize("line", [2510, 2070, 3100])
def test_motion_loop_passes_on_the_moving_arm(runs, line):
    """The motion loop on the simulated arm (the pots move: the A/D bytes take well over
    a hundred values), pass by pass: from each start of ``line`` to the next, retro's
    T-states within 0.5 % of the real program's."""
    assert len(set(_INS["real"])) > 100 and len(_INS["real"]) == len(_INS["interp"])
    ours = [t for t, n in _LINES["interp"] if n == line]
    real = [t for t, n in _LINES["real"] if n == line]
    assert len(ours) == len(real) > 1000
    for k, (a0, a1, b0, b1) in enumerate(zip(ours, ours[1:], real, real[1:])):
        assert abs((a1 - a0) - (b1 - b0)) <= 0.005 * (b1 - b0), (k, a1 - a0, b1 - b0)
