"""BASCOM's code for a single expression (retro/basic/bascomplan.py): the calls its plan
makes are the calls BASCOM's listing shows (retro/data/measured/bascom_plan_calls.csv),
and the lines measured with the oracle by those shapes (bascom_plan_lines.csv) come out
within 1 % through retro run --line-trace."""

import csv
import re
import sys

import pytest
from conftest import REPO

from retro.basic import bascomplan
from retro.basic.compiler import compile_program
from retro.basic.parser import parse_program
from retro.linetrace import read_lines

MEASURED = REPO / "retro" / "data" / "measured"
_NAMES = {"mul": "FMU", "add": "FAD", "sub": "BSU", "div": "DVD", "pow": "BEX"}
# what the plan leaves to the profile, on purpose: 2*W is $FSLA (an exponent increment;
# retro charges a multiply, README), and a double's operations (TRIDENT2's 150 and 320:
# only their single part, ATN(...), is planned)
NOT_PLANNED = {"C=2*W"}


def _rows(name):
    with open(MEASURED / name, newline="") as f:
        return list(csv.DictReader(x for x in f if not x.startswith("#")))


def _calls(steps) -> list[str]:
    out = []
    for s in steps:
        k = s[0]
        if k in ("A", "C", "G", "E"):
            out.append(f"${_NAMES[s[1]]}{k}")
        else:
            out.append({"ST": "$STMA", "LD": "$LTMA", "UM": "$UMFA", "ABS": "$ABS",
                        "NEG": "$NEG"}.get(k) or f"${s[1]}")
    return out


def _plans(monkeypatch, statement: str) -> list:
    got = []
    orig = bascomplan.plan

    def spy(tree, leaves):
        s = orig(tree, leaves)
        # the plans the cost is charged by (exprcost); the code's size (codesizeexpr)
        # asks for one too, of the tree as written, which is not what is charged
        if s is not None and sys._getframe(1).f_globals["__name__"].endswith(".exprcost"):
            got.append(s)
        return s
    monkeypatch.setattr(bascomplan, "plan", spy)
    compile_program(parse_program(f"10 {statement}\n"), "bascom")
    monkeypatch.setattr(bascomplan, "plan", orig)
    return got


def test_the_plans_make_the_listings_calls(monkeypatch):
    rows = [r for r in _rows("bascom_plan_calls.csv") if r["statement"] not in NOT_PLANNED]
    assert len(rows) >= 70
    for r in rows:
        real = r["calls"].split()
        if "#" in r["statement"]:
            # a double around a single part: the single part's calls, up to $CDPB
            real = real[:real.index("$CDPB")]
        plans = _plans(monkeypatch, r["statement"])
        assert len(plans) == 1, r["statement"]
        assert _calls(plans[0]) == real, r["statement"]


def test_the_plan_shapes_lines_within_one_percent(tmp_path):
    from retro.cli import main
    rows = _rows("bascom_plan_lines.csv")
    assert len(rows) >= 120
    lines, n = [], 100
    for r in rows:
        lines += [f"{n} {r['setup']}", f"{n + 1} {r['statement']}"]
        n += 10
    (tmp_path / "p.bas").write_text("\n".join(lines + [f"{n} END"]) + "\n")
    main(["run", str(tmp_path / "p.bas"), "--plant", "none", "--line-trace",
          str(tmp_path / "p.csv")])
    trace = read_lines(tmp_path / "p.csv")
    after = {}
    for (t, ln), (t2, _) in zip(trace, trace[1:]):
        after.setdefault(ln, t2 - t)
    for k, r in enumerate(rows):
        m = int(r["tstates"])
        assert abs(after[101 + 10 * k] - m) <= 0.01 * m, (r["statement"], r["setup"],
                                                          after[101 + 10 * k], m)


@pytest.mark.parametrize("text, want", [
    ("C = (A+B)-D*E", "FMUA BSUG FADC"), ("C = A*B/(D*E)", "FMUA DVDG FMUC")])
def test_the_chains_are_reordered_as_bascom_does(monkeypatch, text, want):
    (steps,) = _plans(monkeypatch, text)
    assert " ".join(re.sub(r"^\$", "", c) for c in _calls(steps)) == want


def test_the_compiled_plan_charges_what_run_charges():
    """bascomplan.function_source (the compiled code's term) against bascomplan.run on
    TRIDENT2's 180, 190 and 330 and the probes' shapes, on random values."""
    import random

    from retro.basic import exprcost
    ns = exprcost.one_pass_names()
    r = random.Random(5)
    shapes = list(bascomplan_steps())
    assert len(shapes) >= 30
    for k, steps in enumerate(shapes):
        n = 1 + max(o[1] for s in steps for o in s[1:] if isinstance(o, tuple) and o[0] == "x")
        exec(bascomplan.function_source(f"F{k}_", steps, n), ns)
        for _ in range(5):
            args = tuple(r.uniform(-3, 3) for _ in range(n))
            assert ns[f"F{k}_"](*args) == bascomplan.run(steps, args)[1], steps


def bascomplan_steps():
    mp = pytest.MonkeyPatch()
    try:
        for row in _rows("bascom_plan_calls.csv"):
            if row["statement"] not in NOT_PLANNED and "#" not in row["statement"]:
                yield from (s for s in _plans(mp, row["statement"])
                            if not bascomplan.as_written(s))
    finally:
        mp.undo()
