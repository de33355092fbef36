"""Measure BASCOM 5.30a statement lines with the oracle: each sample a generated line
pair (line n sets the variables, line n+1 is the statement, ``|`` going on at n+2;
``GOTO n`` and ``THEN n`` in a statement go to the next sample), all in one program, and
the T-states of line n+1 (its first start to the next line start the trace shows) as CSV.

    RETRO_BINARIES=/work/bin83 python tools/bascom_line_probe.py SPEC.py OUT.csv

SPEC.py defines ``SAMPLES``, a list of (group, setup, statement), and may set
``PRELUDE`` (a line 10 before the samples) and ``DIALECT`` ("mbasic": the interpreter,
each line timed from its SHLD CURLIN).  It needs the real
binaries (the oracle); nothing of them is stored, only the T-states.
"""

from __future__ import annotations

import csv
import runpy
import sys

from retro.oracle import run_real


def measure(samples, chunk: int = 120, prelude: str = "", dialect: str = "bascom"):
    """[(group, setup, statement, tstates)] for ``samples``, ``chunk`` samples a program."""
    out = []
    for at in range(0, len(samples), chunk):
        part = samples[at:at + chunk]
        lines, n = [], 100
        for _, setup, statement in part:
            nxt = f"{n + 10}"
            parts = statement.replace("GOTO n", "GOTO " + nxt).replace("THEN n", "THEN " + nxt)
            parts = parts.split("|")
            lines += [f"{n} {setup}"] + [f"{n + 1 + j} {x}" for j, x in enumerate(parts)]
            n += 10
        lines.append(f"{n} END")
        if prelude:
            lines.insert(0, f"10 {prelude}")
        text, kind, tr = run_real("\n".join(lines) + "\n", dialect, [], trace=True)
        assert kind == "end", (kind, text[-300:])
        after = {}                      # each line's first start, and the next start
        for (t, ln), (t2, _) in zip(tr.lines, tr.lines[1:]):
            after.setdefault(ln, t2 - t)
        for k, (group, setup, statement) in enumerate(part):
            out.append((group, setup, statement, after[101 + 10 * k]))
        print(f"{at + len(part)}/{len(samples)}", file=sys.stderr, flush=True)
    return out


if __name__ == "__main__":
    spec = runpy.run_path(sys.argv[1])
    rows = measure(spec["SAMPLES"], prelude=spec.get("PRELUDE", ""),
                   dialect=spec.get("DIALECT", "bascom"))
    with open(sys.argv[2], "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["group", "setup", "statement", "tstates"])
        w.writerows(rows)
