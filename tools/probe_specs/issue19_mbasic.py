"""Samples for tools/bascom_line_probe.py under MBASIC 5.21: TRIDENT2's statement shapes
with the value sets of retro/data/measured/TRIDENT2.shapes.bascom.csv, and the compare
of 350 against 1 on both sides."""
import csv
from pathlib import Path

DIALECT = "mbasic"
SHAPES = Path(__file__).resolve().parents[2] / "retro/data/measured/TRIDENT2.shapes.bascom.csv"
rows = list(csv.DictReader(x for x in open(SHAPES) if not x.startswith("#")))
SAMPLES = [(f"s{r['source']}", r["setup"], r["statement"]) for r in rows]
for m in ("0.5", "1.5", "1", "-1", "0"):
    SAMPLES.append(("lt1", f"M={m}", "IF M < 1 GOTO n"))
