"""Measure BASCOM 5.30a's INPUT of singles by the typed text with the oracle: each
``INPUT D,X`` and ``INPUT F`` line's T-states (the prompt, the echo and the reading) for
a grid of typed numbers: whole numbers of 1 to 9 digits, signs, decimal points with 1 to
7 places and trailing zeros, exponents up and down
(retro/data/measured/bascom_fin_lines.csv).

    RETRO_BINARIES=/work/bin83 python tools/bascom_fin_probe.py OUT.csv
    RETRO_BINARIES=/work/bin83 python tools/bascom_fin_probe.py OUT.csv --double

With ``--double``, ``INPUT F`` lines only, of the numbers of more than seven digits in
DOUBLE, which the runtime reads on in double precision
(retro/data/measured/bascom_fin_dbl_lines.csv).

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
# more than seven digits (17 Dec 2026): the first 24 as first measured, then whole
# numbers of 8 to 12 digits, zeros and nines, places down 1 to 10, exponents up and down,
# signs, leading zeros
DOUBLE = [
    "12345678", "123456789", "99999999", "10000000", "10000001", "1234567890",
    "-12345678", "1234567.8", "123456.78", "12345.678", "2.7182818", "3.1415926",
    "3.14159265", "0.12345678", ".12345678", "1.0000000", "1.00000000", "12345678E2",
    "12345678E-2", "1.2345678E-5", "9.9999999", "7.7777777", "1.1111111", "5.5555555",
    "11111111", "22222222", "55555555", "77777777", "88888888", "98765432", "10101010",
    "16777216", "16777215", "33554432", "12345670", "12345600", "10000010", "90000000",
    "100000000", "999999999", "1000000000", "9999999999", "12345678901", "123456789012",
    "-99999999", "-10000000", "+12345678", "1234567.9", "9999999.9", "1000000.0",
    "123.45678", "12.345678", "1.2345678", "9.8765432", "1.9999999", "4.4444444",
    ".99999999", ".10000000", ".00012345678", "0.000000012345678", "2.71828182",
    "2.718281828", "3.141592653", "1.23456789012", "12345678E5", "12345678E-5",
    "12345678E-10", "1.2345678E10", "1.2345678E-10", "99999999E-8", "-1.2345678",
    "-.12345678", "1.00000001", "10000000.5", "65432.109",
]

lines, typed, rows, n = [], [], [], 100
double = "--double" in sys.argv[2:]
for x in () if double else NUMBERS:
    lines.append(f"{n} INPUT D,X")
    rows.append((n, "INPUT D,X", f"{x},1"))
    typed.append(f"{x},1")
    n += 10
for x in () if double else SECOND:
    lines.append(f"{n} INPUT D,X")
    rows.append((n, "INPUT D,X", f"1,{x}"))
    typed.append(f"1,{x}")
    n += 10
for x in DOUBLE if double else NUMBERS:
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
