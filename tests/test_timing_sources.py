"""No cost that the four listings' runs charge under BASCOM is a median or an assumption:
every bascom-5.30a row of retro/data/timing.csv whose source says "median" or "assumed"
is raised by 10,000 T in a fresh process, and CONTROL and SQBODE (each with other answers
too: direction 2, T1 = 0, fractions, a negative, 12345678), TRIDENT2 (1,100, and
.5,64, 3,400, 2.97,386 in one run), TEACH's saved routine (the whole routine, the
close-coupled stop included) and TEACH with a routine taught (N = 2.5, the zero key 0
and an empty line, a NO refused for T%, T% = -1 and 1.6, R1$ = YESS) must run to the
same T-states and valve OUTs as with the rows as they are (issue 19)."""

import csv
import json
import os
import subprocess
import sys

from conftest import REPO

SCRIPT = r"""
import json, sys
import retro.basic.timing as tm
costs = tm._table()["bascom-5.30a"]
for k in json.loads(sys.argv[1]):
    costs[k] = costs.get(k, costs.get("other", 0)) + 10000
from retro.session import RunSpec, Session
out = {}
RUNS = (("CONTROL", ["1", "240", "79", "2000", "240", "79"], 3600),
        ("CONTROL", ["2", "0", "79.5", "-3", "1E3", ".4", "1", "12345678", "1", "1", "1", "1"],
         3600),
        ("SQBODE", ["1", "11", "3"], 3600), ("SQBODE", ["3", "2.5", "2"], 3600),
        ("TRIDENT2", ["1,100"], 3600), ("TRIDENT2", [".5,64", "3,400", "2.97,386"], 3600),
        ("TEACH", ["YES", "NO", "1"], 120),
        ("TEACH", ["NO", "2.5", "0", "", "NO", "NO", "-1", "YES", "YES", "1.6", "NO", "NO",
                   "YESS"], 30))
for k, (name, typed, secs) in enumerate(RUNS):
    r = Session(RunSpec(name, inputs=typed, max_virtual_seconds=secs)).run()
    out[f"{name}{k}"] = [
        r.tstates, [(e.tstates, e.port, e.value) for e in r.events][-50:], len(r.events)]
print(json.dumps(out))
"""


def _flagged() -> list[str]:
    with open(REPO / "retro" / "data" / "timing.csv", newline="") as f:
        rows = list(csv.DictReader(x for x in f if not x.startswith("#")))
    return sorted(r["construct"] for r in rows if r["profile"] == "bascom-5.30a"
                  and ("median" in r["source"] or "assumed" in r["source"]))


def _run(keys, cache):
    env = dict(os.environ, PYTHONPATH=str(REPO), RETRO_CACHE_DIR=str(cache))
    p = subprocess.run([sys.executable, "-c", SCRIPT, json.dumps(keys)], env=env,
                       capture_output=True, text=True, timeout=600, check=True)
    return json.loads(p.stdout.splitlines()[-1])


def test_the_listings_charge_no_median_or_assumed_cost(tmp_path):
    keys = _flagged()
    assert "fn.SIN" in keys and "op.sng.add" in keys and len(keys) > 20
    assert _run(keys, tmp_path / "raised") == _run([], tmp_path / "as_is")
