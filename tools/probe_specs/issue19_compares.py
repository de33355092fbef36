"""Samples for tools/bascom_line_probe.py: TEACH's FOR J = 1 TO F%(I) and IF B%(I) < 0 AND
C%(I) > 0 (lines 8000 and 2059) by value, IF M < c by where the compare decides, and single
ABS, subtract and negation of a variable."""
S = []

for i in (1, 3, 9):
    for f in (0, -2, 1, 3, 1000, 10000):
        S.append(("forel", f"I={i}:F%({i})={f}", "FOR J = 1 TO F%(I)|NEXT J"))
for l in (0, 0.5, -1, 1, 3, 1000):
    S.append(("forsng", f"L={l}", "FOR J = 1 TO L|NEXT J"))
for i in (1, 3, 9, 14):
    for b, c in ((-5, 7), (5, 7), (-5, -7), (5, -7), (0, 0), (-25, 100)):
        S.append(("ifand", f"I={i}:B%({i})={b}:C%({i})={c}", "IF B%(I) < 0 AND C%(I) > 0 THEN n"))
for m in (1.25, 1.5, 1.75, 1.4999999, 1.5000001, 2, 0.5, -1.25, 0):
    S.append(("lt15", f"M={m}", "IF M < 1.5 GOTO n"))
for m in (1.0000001, 0.9999999, 1.0078125, 0.75):
    S.append(("lt1", f"M={m}", "IF M < 1 GOTO n"))
for m in (-2, -1, -0.5, 0.5, 0, -1.5):
    S.append(("ltm1", f"M={m}", "IF M < -1 GOTO n"))
for a in (1.5, -1.5, 0, 22.3, -0.001):
    S.append(("abs", f"A={a}", "C = ABS(A)"))
for a, b in ((1.5, 0.25), (0.25, 1.5), (3, 3.5), (-2, 1)):
    S.append(("absab", f"A={a}:B={b}", "C = ABS(A-B)"))
    S.append(("subab", f"A={a}:B={b}", "C = A-B"))
for a in (1.5, -1.5, 22.3):
    S.append(("neg", f"A={a}", "C = -A"))
SAMPLES = S
PRELUDE = "DIM B%(20),C%(20),F%(20)"
