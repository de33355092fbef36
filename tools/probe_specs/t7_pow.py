"""Samples for tools/bascom_line_probe.py: a power of a computed value (BASCOM's $BEXC k,
the FAC to a constant: TRIDENT2's 140 Y = W*(1-Z^2)^.5) against a variable's power
($BEXA), around TRIDENT2's values (random.Random(1917))."""
import random

r = random.Random(1917)


def g(x):
    return f"{x:.7g}"


S = []
for _ in range(8):
    S.append(("pap", f"A={g(r.uniform(0.05, 400))}", "C = A^.5"))
for _ in range(8):
    a, b = r.uniform(0.05, 200), r.uniform(0.05, 200)
    S.append(("pcp", f"A={g(a)}:B={g(b)}", "C = (A+B)^.5"))
for _ in range(8):
    S.append(("pcq", f"A={g(r.uniform(1, 40))}:D={g(r.uniform(0.02, 0.95))}",
              "C = A*(1-D^2)^.5"))
SAMPLES = S
