"""Measure BASCOM 5.30a's INPUT of singles by the typed text with the oracle: each
``INPUT D,X`` and ``INPUT F`` line's T-states (the prompt, the echo and the reading) for
a grid of typed numbers: whole numbers of 1 to 9 digits, signs, decimal points with 1 to
7 places and trailing zeros, exponents up and down
(retro/data/measured/bascom_fin_lines.csv).

    RETRO_BINARIES=/work/bin83 python tools/bascom_fin_probe.py OUT.csv

It needs the real binaries (the oracle); nothing of them is stored, only the T-states.
"""
import csv
import sys

from retro.oracle import run_real

NUMBERS = [
    "0", "1", "9", "10", "99", "100", "999", "1000", "3276", "3277", "9999", "10000",
    "32767", "32768", "40000", "99999", "123456", "1000000", "123456789",
    "-1", "-10", "-999", "-32768", "-40000", "+5",
    "1.5", "1.25", "1.125", "1.0", "1.00", "1.000", "10.0", "0.5", ".5", ".05", ".005",
    ".0005", "12.34", "123.4", "1234.5", "12345.6", "9.99", "99.9", "0.0", ".0", "1.05",
    "1.50", "1.005", "3.14159", "2.7182818", "-1.5", "-.25", "6.120", "14.120", "51.518",
    "29.10",
    "1E0", "1E1", "1E2", "1E5", "1E-1", "1E-2", "1E-5", "1.5E2", "1.5E-2", "-2E-3",
    "1E+2", "2.5E10", "1E20", "1E-20", "12E3", "12.5E-1", "-3E1",
]
SECOND = ["0", "7", "-7", "3276", "40000", "1.5", ".05", "14.120", "1E2", "1E-2", "-2.5"]

lines, typed, rows, n = [], [], [], 100
for x in NUMBERS:
    lines.append(f"{n} INPUT D,X")
    rows.append((n, "INPUT D,X", f"{x},1"))
    typed.append(f"{x},1")
    n += 10
for x in SECOND:
    lines.append(f"{n} INPUT D,X")
    rows.append((n, "INPUT D,X", f"1,{x}"))
    typed.append(f"1,{x}")
    n += 10
for x in NUMBERS:
    lines.append(f"{n} INPUT F")
    rows.append((n, "INPUT F", x))
    typed.append(x)
    n += 10
lines.append(f"{n} END")
text, kind, tr = run_real("\n".join(lines) + "\n", "bascom", typed, trace=True)
assert kind == "end", (kind, text[-300:])
assert "Redo" not in text and "Overflow" not in text, text
after = {}
for (t, ln), (t2, _) in zip(tr.lines, tr.lines[1:]):
    after.setdefault(ln, t2 - t)
with open(sys.argv[1], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["line", "statement", "typed", "tstates"])
    for ln, st, t in rows:
        w.writerow([ln, st, t, after[ln]])
