"""t6_dadd: BASCOM 5.30a's double add and subtract by value (C# = A# op B#): exponent
differences 0-60 bits, like and unlike signs, either operand the larger, cancellations
that leave 1-40 bits to normalise, and exact binary fractions (zero low bytes)."""
import random

r = random.Random(619)


def lit(x):
    s = repr(x)
    return s + "#" if "e" not in s else f"{x:.16E}".replace("E", "D")


SAMPLES = []
for d in [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 15, 16, 17, 20, 23, 24, 25, 31, 32, 33, 40, 47,
          48, 49, 54, 55, 56, 57, 60]:
    for op in "+-":
        a = r.uniform(1, 2) * 2 ** r.randint(0, 4)
        b = r.uniform(1, 2) * a / 2 ** d / r.uniform(1, 2)
        if r.random() < .5:
            a, b = b, a
        SAMPLES.append(("t6_dadd" if op == "+" else "t6_dsub", f"A#={lit(a)}:B#={lit(b)}",
                        f"C# = A#{op}B#"))
for _ in range(24):          # unlike signs: cancellation
    a = r.uniform(1, 30)
    bits = r.choice([1, 2, 3, 5, 8, 9, 12, 16, 17, 24, 30, 40])
    b = a * (1 - r.choice([1, -1]) * r.uniform(1, 2) * 2.0 ** -bits)
    op = r.choice("+-")
    if op == "+":
        b = -b
    SAMPLES.append(("t6_dcanc", f"A#={lit(a)}:B#={lit(b)}", f"C# = A#{op}B#"))
for a, b in [(1, 1), (1, .5), (1.5, .25), (2, -1), (1, -.75), (.5, .5), (3, 1), (1, 2 ** -20),
             (1, -2 ** -30), (1.75, 1.75), (4, -3), (1, 1 - 2 ** -40)]:
    SAMPLES.append(("t6_dexact", f"A#={lit(float(a))}:B#={lit(float(b))}", "C# = A#+B#"))
    SAMPLES.append(("t6_dexact", f"A#={lit(float(a))}:B#={lit(float(b))}", "C# = A#-B#"))
for _ in range(12):          # TRIDENT2 150 and 320: a double constant less a single
    q = round(r.uniform(.05, 1.6), 7)
    SAMPLES.append(("t6_dsubq", f"Q={q}", "D# = 3.14159265# - Q"))
