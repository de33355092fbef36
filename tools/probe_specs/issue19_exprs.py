"""Samples for tools/bascom_line_probe.py: TRIDENT2's double parts (150, 320), its compares
(340, 350), which operand of an add is in the FAC (360, 390), 118's 2*W, the terms of 180,
190 and 330, drawn around TRIDENT2's values (random.Random(1919)) and the value sets of
retro/data/measured/TRIDENT2.shapes.bascom.csv."""
import csv
import random
from pathlib import Path

r = random.Random(1919)
SHAPES = Path(__file__).resolve().parents[2] / "retro/data/measured/TRIDENT2.shapes.bascom.csv"
rows = list(csv.DictReader(x for x in open(SHAPES) if not x.startswith("#")))
sets = {}
for x in rows:
    sets.setdefault(int(x["source"]), []).append(x["setup"])
def g(x):
    return f"{x:.7g}"
S = []
# 150 / 320: the double parts
for _ in range(8):
    q = r.uniform(1.40, 1.57)
    S.append(("dsub", f"Q={g(q)}", "P = 3.14159265# - Q"))
for _ in range(4):
    q = r.uniform(0.2, 1.57)
    S.append(("dsubd", f"Q={g(q)}", "D# = 3.14159265# - Q"))
for _ in range(4):
    S.append(("d2s", f"D#={r.uniform(1.5,3.0):.15g}#", "P = D#"))
for _ in range(12):
    q, y = r.uniform(0.2, 1.57), r.uniform(5, 23)
    S.append(("dsubdiv", f"Q={g(q)}:Y={g(y)}", "T = (3.14159265# - Q)/Y"))
for _ in range(10):
    d, y = r.uniform(1.5, 3.0), r.uniform(5, 23)
    S.append(("ddivs", f"D#={d:.15g}#:Y={g(y)}", "T = D#/Y"))
for _ in range(20):
    a, b = r.uniform(0.5, 30) * r.choice((1, 1, -1)), r.uniform(0.5, 30)
    S.append(("ddiv", f"A#={a:.15g}#:B#={b:.15g}#", "C# = A#/B#"))
for _ in range(10):
    a, b = r.uniform(0.5, 30), r.uniform(0.5, 30) * r.choice((1, -1))
    S.append(("dsubdd", f"A#={a:.15g}#:B#={b:.15g}#", "C# = A#-B#"))
# 340 / 350: the compare
for x in (0.5, 0.9991932, 0.6418633, 1.000746, 1.005688, 1.5, 2.5, 1, 0, -1, -0.5, 0.99999,
          1.0000001, 3):
    S.append(("lt1", f"M={g(x)}", "IF M < 1 GOTO n"))
for x in (0.0005, 0.0009, 0.000687, 0.0011, 0.002, 0.4214246, 0.426955, 0, 0.001, -0.2, 0.0009999):
    S.append(("ltc", f"C={g(x)}", "IF C < .001 GOTO n"))
for s in sets[340]:
    S.append(("msub1", s, "C = M-1"))
    S.append(("absm1", s, "C = ABS(M-1)"))
for x in (0.3, 0.9, 0.999, 1.0004, 1.0009, 1.2, 1.9):
    S.append(("absm1", f"M={g(x)}", "C = ABS(M-1)"))
    S.append(("if340", f"M={g(x)}", "IF ABS(M-1) < .001 GOTO n"))
# 360/390: which operand is in the FAC for an add
for s in sets[360]:
    S.append(("swap", s, "C = (B-A)/2+A"))
    S.append(("half", s, "C = (B-A)/2"))
for _ in range(6):
    a = r.uniform(0.01, 0.3)
    b = a + r.uniform(0.01, 0.3)
    s = f"B={g(b)}:A={g(a)}"
    S.append(("swap", s, "B = A+(B-A)/2"))
    S.append(("swap", s, "C = (B-A)/2+A"))
for _ in range(8):
    a, b, d = r.uniform(0.01, 40), r.uniform(0.1, 3), r.uniform(0.1, 3)
    s = f"A={g(a)}:B={g(b)}:D={g(d)}"
    S.append(("addorder", s, "C = A+B*D"))
    S.append(("addorder", s, "C = B*D+A"))
    S.append(("suborder", s, "C = A-B*D"))
    S.append(("suborder", s, "C = B*D-A"))
# 118
for s in sets[118]:
    S.append(("twow", s, "C = 2*W"))
    S.append(("ddivw", s + ":E=2*W", "C = D/E"))
# 180/190 terms
for s in sets[180] + sets[190]:
    for st in ("C = Y*COS(P)", "C = -Y*COS(P)", "C = S*SIN(P)", "C = -Y*COS(P)-S*SIN(P)",
               "C = EXP(S*B)", "C = Y*EXP(S*B)", "C = COS(Y*B+P)", "C = Y*EXP(S*B)*COS(Y*B+P)",
               "C = S*EXP(S*B)*SIN(Y*B+P)", "C = -Y*COS(P)-S*SIN(P)+Y*EXP(S*B)*COS(Y*B+P)"):
        S.append(("t180", s, st))
# 330 terms
for s in sets[330]:
    for st in ("C = EXP(-S*T)", "C = E*EXP(-S*T)", "C = SIN(Y*T-P)", "C = E*EXP(-S*T)*SIN(Y*T-P)",
               "C = EXP(-S*(T-B))", "C = E*EXP(-S*(T-B))*SIN(Y*(T-B)-P)"):
        S.append(("t330", s, st))
SAMPLES = S
