"""Measure BASCOM 5.30a's INPUT lines with the oracle for typed lines that take other
paths than bascom_fin_probe.py's: an integer target given a number with a point or an
exponent (read as a single, then made an integer), and a line the runtime refuses
(``?Redo from start``, then the line typed again), each line from its start to the next
line's (retro/data/measured/bascom_input_redo_lines.csv).

    RETRO_BINARIES=/work/bin83 python tools/bascom_input_probe.py OUT.csv
    RETRO_BINARIES=/work/bin83 python tools/bascom_input_probe.py OUT.csv --strings

With ``--strings``: INPUT of string variables never set, set to an empty line, and set
again (STRINGS; retro/data/measured/bascom_string3_lines.csv, with each one's old
string).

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

# (variable, typed line) in turn: rt.INSTR.oldempty's -430 and -436
STRINGS = [("A$", "Y"), ("B$", "NO"), ("C$", "YES"), ("D$", "MAYBE"), ("E$", ""), ("E$", "Y"),
           ("F$", ""), ("F$", "YES"), ("A$", ""), ("A$", "YES"), ("G$", "YESTERDAY"),
           ("H$", "AB"), ("H$", ""), ("H$", "AB"), ("I$", "ABCD"), ("J$", "Q"), ("J$", ""),
           ("J$", "QQ"), ("K$", ""), ("K$", "ABC"), ("L$", ""), ("L$", "ABCD"), ("M$", ""),
           ("M$", "A")]
if "--strings" in sys.argv[2:]:
    SAMPLES = [(f"INPUT {v}", [t]) for v, t in STRINGS]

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
old: dict = {}
with open(sys.argv[1], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["line", "statement", "typed", "tstates"] + (["old"] if "--strings" in
                                                             sys.argv[2:] else []))
    for ln, st, t in rows:
        if "--strings" in sys.argv[2:]:
            var = st.split()[1]
            w.writerow([ln, st, t, after[ln], old.get(var, "")])
            old[var] = t
        else:
            w.writerow([ln, st, t, after[ln]])
