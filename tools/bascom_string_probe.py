"""Measure BASCOM 5.30a's INPUT of a string and IF X$ = "YES" THEN n with the oracle:
each INPUT's T-states by the typed text and the variable's old value, each compare's by
the text (retro/data/measured/bascom_string2_lines.csv).

    RETRO_BINARIES=/work/bin83 python tools/bascom_string_probe.py OUT.csv

It needs the real binaries (the oracle); nothing of them is stored, only the T-states.
"""
import csv
import sys

from retro.oracle import run_real

SEQ = ["", "YES", "", "Y", "YE", "YES", "YESS", "YESSS", "NO", "", "", "N", "YEP", "YAS",
       "XES", "YEX", "ABC", "ABC", "Y", "ABC", "A", "HELLO WORLD", "YES", "YES", "NO", "NO",
       "MAYBE", "", "MAYBE", "Q", "QQ", "QQQ", "QQQQ", "QQQQQ", "QQQQQQ", "QQQQQQQ",
       "QQQQQQQQ", "ABCDEFGHIJKL", "A", "", "YESTERDAY", "YES", "B", "BC", "BCD", "BCDE", "Y",
       "ABC", "Z", "ZZZ", "YES", "ZZZ", "Z", "HELLO WORLD", "X", "WXYZ", "YES", "Y"]
# TEACH's shape: four variables in turn, each read and compared once a round
ROUNDS = [("YES", "NO", "YES", "NO"), ("NO", "YES", "NO", "YES"), ("YES", "YES", "YES", "YES"),
          ("NO", "NO", "NO", "NO"), ("Y", "YES", "", "NO"), ("YES", "", "YES", "")]
NAMES = ["R2$", "R1$", "U$", "T$"]

lines, typed, rows, n = [], [], [], 100
old = {"R$": ""}
for t in SEQ:
    lines += [f"{n} INPUT R$", f"{n + 1} IF R$ = \"YES\" THEN {n + 10}"]
    rows += [(n, "INPUT R$", t, old["R$"]), (n + 1, 'IF R$ = "YES" THEN n', t, old["R$"])]
    old["R$"] = t
    typed.append(t)
    n += 10
for rnd in ROUNDS:
    for name, t in zip(NAMES, rnd):
        lines += [f"{n} INPUT {name}", f"{n + 1} IF {name} = \"YES\" THEN {n + 10}"]
        rows += [(n, f"INPUT {name}", t, old.get(name, "")),
                 (n + 1, f'IF {name} = "YES" THEN n', t, old.get(name, ""))]
        old[name] = t
        typed.append(t)
        n += 10
lines.append(f"{n} END")
text, kind, tr = run_real("\n".join(lines) + "\n", "bascom", typed, trace=True)
assert kind == "end", (kind, text[-300:])
after = {}
for (t, ln), (t2, _) in zip(tr.lines, tr.lines[1:]):
    after.setdefault(ln, t2 - t)
with open(sys.argv[1], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["line", "statement", "typed", "old", "tstates"])
    for ln, st, t, o in rows:
        w.writerow([ln, st, t, o, after[ln]])
