"""Samples for tools/bascom_line_probe.py: the shapes of BASCOM's generated code for a
single expression (what its listing, BASCOM P,P=P, shows it emits): a product of two
leaves then a leaf ($FMUA, $FMUC), a computed value times a leaf, two computed operands
($STMA, then $FMUE / $FADE / $BSUE / $DVDE on the kept one), a negated variable
($UMFA), a subexpression met twice ($STMA, then the kept value: $FADE, $LTMA, a
function of it), drawn around TRIDENT2's values (random.Random(2019))."""
import random

r = random.Random(2019)


def g(x):
    return f"{x:.7g}"


def v(lo=0.02, hi=25.0, neg=0.25):
    x = r.uniform(lo, hi) if r.random() < .5 else 10 ** r.uniform(-1.5, 1.3)
    return -x if r.random() < neg else x


S = []
SHAPES = [("p2m", "C = A*B*D", 8), ("pam", "C = (A+B)*D", 8), ("pee", "C = (A+B)*(D+E)", 8),
          ("ped", "C = (A+B)/(D+E)", 6), ("pes", "C = (A+B)-D*E", 8),
          ("pea", "C = A*B+D*E", 8), ("pum", "C = -A*B", 6), ("pu", "C = -A", 6),
          ("pue", "C = -A*(B+D)", 6), ("pcs", "C = A*B+A*B", 6),
          ("pcl", "C = (A-B)*D+(A-B)*E", 8), ("pcf", "C = SIN(A*B)+SIN(A*B)", 4),
          ("p3", "C = (A+B)*D*(E+F)", 6), ("psm", "C = A*SIN(B)*D", 4),
          ("pse", "C = SIN(A)*COS(B)", 4), ("pfa", "C = SIN(A*B)", 4),
          # a second batch: the kept value's subtract and divide, functions of a kept value
          ("pss", "C = A*B-D*E", 8), ("pds", "C = A*B/(D*E)", 6),
          ("pcx", "C = EXP(A*B)*SIN(A*B)", 6), ("pcy", "C = EXP(A*B)-COS(A*B)", 6),
          ("psx", "C = SIN(A)-COS(B)", 4)]
for group, statement, n in SHAPES:
    for _ in range(n):
        vals = {k: v() for k in "ABDEF"}
        if group in ("pcf", "pfa", "psm", "pse", "pcx", "pcy", "psx"):
            vals = {k: r.uniform(-3, 3) for k in "ABDEF"}
        S.append((group, ":".join(f"{k}={g(x)}" for k, x in vals.items()), statement))
SAMPLES = S
