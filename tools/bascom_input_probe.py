"""Measure BASCOM 5.30a's INPUT lines with the oracle for typed lines that take other
paths than bascom_fin_probe.py's: an integer target given a number with a point or an
exponent (read as a single, then made an integer), and a line the runtime refuses
(``?Redo from start``, then the line typed again), each line from its start to the next
line's (retro/data/measured/bascom_input_redo_lines.csv).

    RETRO_BINARIES=/work/bin83 python tools/bascom_input_probe.py OUT.csv

It needs the real binaries (the oracle); nothing of them is stored, only the T-states.
"""
import csv
import sys

from retro.oracle import run_real

# (statement, typed lines: the first refused and typed again when more than one)
SAMPLES = [
    ("INPUT T%", ["1.6"]), ("INPUT T%", ["2.5"]), ("INPUT T%", [".4"]),
    ("INPUT T%", ["-1.6"]), ("INPUT T%", ["100.7"]), ("INPUT T%", ["1E2"]),
    ("INPUT T%", ["3.0"]), ("INPUT T%", ["1234.5"]), ("INPUT T%", ["7"]),
    ("INPUT T%", ["NO", "-1"]), ("INPUT T%", ["NO", "5"]), ("INPUT T%", ["ABC", "5"]),
    ("INPUT T%", ["X", "5"]), ("INPUT T%", ["YES", "1"]), ("INPUT T%", ["NO", "1.6"]),
    ("INPUT F", ["NO", "1"]), ("INPUT F", ["A", "2.5"]), ("INPUT F", ["ABCDEF", "0"]),
    ("INPUT N", ["NO", "3"]), ("INPUT D,X", ["A,1", "1,1"]), ("INPUT T%", ["N", "O", "5"]),
]

lines, typed, rows, n = [], [], [], 100
for statement, keys in SAMPLES:
    lines.append(f"{n} {statement}")
    rows.append((n, statement, "|".join(keys)))
    typed += keys
    n += 10
lines.append(f"{n} END")
text, kind, tr = run_real("\n".join(lines) + "\n", "bascom", typed, trace=True)
assert kind == "end", (kind, text[-300:])
print(text, file=sys.stderr)
after = {}
for (t, ln), (t2, _) in zip(tr.lines, tr.lines[1:]):
    after.setdefault(ln, t2 - t)
with open(sys.argv[1], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["line", "statement", "typed", "tstates"])
    for ln, st, t in rows:
        w.writerow([ln, st, t, after[ln]])
