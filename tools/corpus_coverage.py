"""docs/corpus_coverage.md: which cases of tests/corpus cover each item of the manual.

Each reserved word of BASIC-80 5.21 (retro.basic.tokens.RESERVED, MBASIC's own table)
is looked up in the cases' tokens (so a variable named LETTER does not count as LET);
each operator likewise; each PRINT USING field by its characters in a PRINT USING
format string; each error message by its text in the real binaries' stored outputs.

    python tools/corpus_coverage.py            # rewrite docs/corpus_coverage.md
    python tools/corpus_coverage.py --check    # exit 1 if the file is not up to date
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from retro.basic.errors import BASCOM_MESSAGES, MESSAGES  # noqa: E402
from retro.basic.tokens import RESERVED, split_line_number, terminal_name, tokenize  # noqa: E402

CORPUS = REPO / "tests" / "corpus"
OUT = REPO / "docs" / "corpus_coverage.md"

# Words of the manual that are commands of the interpreter's direct mode (or need a
# second program or a printer): a program in the corpus cannot show them.
DIRECT = {"AUTO", "CONT", "DELETE", "EDIT", "FILES", "LIST", "LLIST", "LOAD", "MERGE",
          "NEW", "RENUM", "SAVE", "RUN", "SYSTEM", "CHAIN", "COMMON", "LPRINT"}
OPERATORS = {"+": "PLUS", "-": "MINUS", "*": "STAR", "/": "SLASH", "^": "CARET",
             "\\": "BSLASH", "=": "EQ", "<": "LT", ">": "GT"}
USING_FIELDS = {"#": "#", ".": ".", "+": "+", "-": "-", "**": "**", "$$": "$$",
                "**$": "**$", ",": ",", "^^^^": "^^^^", "!": "!", "&": "&",
                "\\ \\": "\\", "_": "_"}


def _tokens(text: str) -> set[str]:
    found: set[str] = set()
    for raw in text.splitlines():
        _n, body = split_line_number(raw)
        try:
            found.update(t.type for t in tokenize(body))
        except ValueError:
            pass
    return found


def table() -> str:
    cases = {p.stem: p.read_text(encoding="latin-1") for p in sorted(CORPUS.glob("*.bas"))}
    toks = {name: _tokens(text) for name, text in cases.items()}
    outs = {name: "".join((CORPUS / f"{name}.{d}.out").read_text(encoding="latin-1")
                          for d in ("mbasic", "bascom")
                          if (CORPUS / f"{name}.{d}.out").exists())
            for name in cases}
    out = ["# The corpus against the BASIC-80 reference manual", "",
           "Made by `python tools/corpus_coverage.py` from `tests/corpus` (each case ran on "
           "the real MBASIC 5.21 and BASCOM 5.30a; `tests/test_corpus.py` holds retro to "
           f"their output). {len(cases)} cases.", "",
           "## Statements and functions (every reserved word)", "",
           "| word | cases |", "|---|---|"]
    missing = []
    # INPUT$ is INPUT's token and a "$" (no word of its own in the table)
    for words in [*RESERVED.values(), ["INPUT$"]]:
        for w in words:
            term = terminal_name(w)
            hits = [n for n in cases if term in toks[n]]
            if w in DIRECT and not hits:
                cell = "direct-mode command (or needs a second program / a printer)"
            elif not hits:
                cell = "**none yet**"
                missing.append(w)
            else:
                cell = ", ".join(hits[:12]) + (f" (+{len(hits) - 12})" if len(hits) > 12 else "")
            out.append(f"| `{w}` | {cell} |")
    out += ["", "## Operators", "", "| operator | cases |", "|---|---|"]
    for op, term in OPERATORS.items():
        hits = [n for n in cases if term in toks[n]]
        out.append(f"| `{op}` | {', '.join(hits[:12])}{' …' if len(hits) > 12 else ''} |")
    out += ["", "## PRINT USING fields", "", "| field | cases |", "|---|---|"]
    for field, needle in USING_FIELDS.items():
        hits = [n for n, t in cases.items()
                if any(needle in f for f in re.findall(r'USING\s*"([^"]*)"', t))]
        out.append(f"| `{field}` | {', '.join(hits) or '**none yet**'} |")
    out += ["", "## Error messages (as the real binaries printed them)", "",
            "| ERR | MBASIC | cases | BASCOM | cases |", "|---|---|---|---|---|"]
    for code, (num, text) in sorted(MESSAGES.items(), key=lambda kv: kv[1][0]):
        mb = [n for n in cases if re.search(rf"^{re.escape(text)}( in \d+)?$", outs[n], re.M)]
        bt = BASCOM_MESSAGES.get(code, "Unprintable Error")
        bc = [n for n in cases if re.search(rf"^{re.escape(bt)} at ", outs[n], re.M)]
        out.append(f"| {num} | {text} | {', '.join(mb[:6]) or '—'} | {bt} | "
                   f"{', '.join(bc[:6]) or '—'} |")
    out += ["", "## Not covered yet", "",
            ", ".join(f"`{w}`" for w in missing) if missing else "Every program word has a case.",
            ""]
    return "\n".join(out)


def main(argv: list[str]) -> int:
    text = table()
    if argv[:1] == ["--check"]:
        return 0 if OUT.exists() and OUT.read_text() == text else 1
    OUT.parent.mkdir(exist_ok=True)
    OUT.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
