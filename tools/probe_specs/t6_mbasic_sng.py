"""Samples for tools/bascom_line_probe.py under MBASIC 5.21: the single multiply, add,
subtract and divide of retro/data/measured/bascom_sng_lines.csv (programs MUL, ADD, DIV:
the same operands), for the interpreter's FMULT, FADD and FDIV by value."""
import csv
from pathlib import Path

DIALECT = "mbasic"
SNG = Path(__file__).resolve().parents[2] / "retro/data/measured/bascom_sng_lines.csv"
rows = list(csv.DictReader(x for x in open(SNG) if not x.startswith("#")))
SAMPLES = [(f"t6_m{r['program'].lower()}", r["setup"], r["statement"]) for r in rows
           if r["program"] in ("MUL", "ADD", "DIV")]
