"""Samples for tools/bascom_line_probe.py: PRINT of a single (TEACH's 1080 and 2545,
PRINT "...";I with I the position, 1 to 18) by value: whole numbers 1 to 20 and some
larger, halves, negatives, after a literal of 9 and of 24 characters and alone."""
S = []
for k in list(range(1, 21)) + [25, 99, 100, 127, 1000, 32767, 65536]:
    S.append(("pos", f"I={k}", 'PRINT "POSITION ";I'))
for k in (1, 2, 3, 6, 7, 15, 16, 100):
    S.append(("place", f"I={k}", 'PRINT "PLACE ROBOT IN POSITION ";I'))
for v in ("1", "2", "5", "9", "10", "17", ".5", "1.5", "-1", "-18", "123.25", "1E6"):
    S.append(("alone", f"A={v}", "PRINT A"))
SAMPLES = S
