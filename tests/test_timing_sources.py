"""No cost that the four listings' runs charge under BASCOM is a median or an assumption:
every bascom-5.30a row of retro/data/timing.csv whose source says "median" or "assumed"
is raised by 10,000 T in a fresh process, and CONTROL, SQBODE, TRIDENT2 (1,100) and
TEACH's saved routine (its first 10 virtual seconds) must run to the same T-states, valve
OUTs and line starts as with the rows as they are (issue 19)."""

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
for name, typed, secs in (("CONTROL", ["1", "240", "79", "2000", "240", "79"], 3600),
                          ("SQBODE", ["1", "11", "3"], 3600), ("TRIDENT2", ["1,100"], 3600),
                          ("TEACH", ["YES", "NO", "1"], 10)):
    r = Session(RunSpec(name, inputs=typed, max_virtual_seconds=secs)).run()
    out[name] = [r.tstates, [(e.tstates, e.port, e.value) for e in r.events][-50:],
                 len(r.events)]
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
