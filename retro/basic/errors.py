"""BASIC errors, with the words each dialect prints for them.

MBASIC 5.21 prints ``<message> in <line>`` (from its error table, numbered as ERR
gives them).  The BASCOM 5.30a runtime prints ``<message> at address <hhhh>``; its
wording differs in places (``Out of Data``, ``?Redo from Start``).  The BASCOM
compiler refuses some programs outright and names a two-letter code.
"""

from __future__ import annotations

from ..machine.errors import WarmBoot  # noqa: F401  (raised by the machine; BASIC ends on it)

# code -> (error number as ERR gives it, MBASIC 5.21's message).  The texts and the
# BASCOM ones below were printed by the real binaries for ERROR 1 ... ERROR 79
# (tools/corpus_oracle.py); every number not listed is "Unprintable error".
MESSAGES = {
    "NF": (1, "NEXT without FOR"),
    "SN": (2, "Syntax error"),
    "RG": (3, "RETURN without GOSUB"),
    "OD": (4, "Out of DATA"),
    "FC": (5, "Illegal function call"),
    "OV": (6, "Overflow"),
    "OM": (7, "Out of memory"),
    "UL": (8, "Undefined line number"),
    "BS": (9, "Subscript out of range"),
    "DD": (10, "Duplicate Definition"),
    "/0": (11, "Division by zero"),
    "ID": (12, "Illegal direct"),
    "TM": (13, "Type mismatch"),
    "OS": (14, "Out of string space"),
    "LS": (15, "String too long"),
    "ST": (16, "String formula too complex"),
    "CN": (17, "Can't continue"),
    "UF": (18, "Undefined user function"),
    "NR": (19, "No RESUME"),
    "RE": (20, "RESUME without error"),
    "UE": (21, "Unprintable error"),
    "MO": (22, "Missing operand"),
    "LB": (23, "Line buffer overflow"),
    "FN": (26, "FOR Without NEXT"),
    "WH": (29, "WHILE without WEND"),
    "WE": (30, "WEND without WHILE"),
    "FO": (50, "FIELD overflow"),
    "IE": (51, "Internal error"),
    "BN": (52, "Bad file number"),
    "FF": (53, "File not found"),
    "BM": (54, "Bad file mode"),
    "AO": (55, "File already open"),
    "IO": (57, "Disk I/O error"),
    "FE": (58, "File already exists"),
    "DF": (61, "Disk full"),
    "EF": (62, "Input past end"),
    "RN": (63, "Bad record number"),
    "NM": (64, "Bad file name"),
    "DS": (66, "Direct statement in file"),
    "TF": (67, "Too many files"),
}
BY_NUMBER = {num: code for code, (num, _msg) in MESSAGES.items()}

# The BASCOM 5.30a runtime's own texts (capitalised); the codes it has no text for
# print "Unprintable Error".
BASCOM_MESSAGES = {
    "SN": "Syntax Error in DATA", "RG": "RETURN without GOSUB", "OD": "Out of Data",
    "FC": "Illegal Function Call", "OV": "Overflow", "OM": "Out of Memory",
    "BS": "Subscript Out of Range", "/0": "Division By Zero", "TM": "Type Mismatch",
    "OS": "Out of String Space", "ST": "String Formula Too Complex",
    "RE": "RESUME without Error", "FO": "Field Overflow", "IE": "Internal Error",
    "BN": "Bad File Number", "FF": "File Not Found", "BM": "Bad File Mode",
    "AO": "File Already Open", "IO": "Disk I/O Error", "FE": "File Already Exists",
    "DF": "Disk Full", "EF": "Input Past End", "RN": "Bad Record Number",
    "NM": "Bad File Name", "TF": "Too Many Files",
}


def error_number(code) -> int:
    """ERR of an error: its number (``ERROR n`` keeps n)."""
    if isinstance(code, int):
        return code
    return MESSAGES.get(code, (21, ""))[0]


# The BASCOM compiler's own names for the errors it finds at compile time.
BASCOM_COMPILE = {
    "SN": "Syntax error",
    "OM": "Out of memory",
    "UC": "Unrecognizable statement",
    "TM": "Type mismatch",
    "OV": "Overflow",
    "/0": "Division by zero",
    "FN": "FOR/NEXT error",
    "UL": "Undefined line number",
    "DD": "Duplicate definition",
    "UF": "Undefined DEF FN",
    "WE": "WHILE/WEND error",
    "/E": "ON ERROR GOTO needs the /E switch",
    "/X": "RESUME needs the /X switch",
    "SI": "Statement illegal in the compiler",
    "BS": "Bad subscript (DIM bounds must be constants)",
    "ND": "Array not dimensioned",
    "FD": "Function already defined",
    "SQ": "Sequence error (a line number not above the one before it)",
    "LL": "Line too long (over 252 characters)",
}


class BasicError(Exception):
    """A BASIC run-time error: ``code`` is the two-letter code above."""

    def __init__(self, code: str, line: int | None = None, detail: str = ""):
        super().__init__(code)
        self.code = code
        self.line = line
        self.detail = detail

    def message(self, dialect: str) -> str:
        code = BY_NUMBER.get(self.code, self.code) if isinstance(self.code, int) else self.code
        if dialect == "bascom":
            return BASCOM_MESSAGES.get(code, "Unprintable Error")
        return MESSAGES.get(code, (21, "Unprintable error"))[1]


class CompileError(Exception):
    """Errors BASCOM reports while compiling: a list of (line, code, text)."""

    def __init__(self, errors: list[tuple[int, str, str]], fatal: int | None = None):
        self.fatal = len(errors) if fatal is None else fatal    # the rest are warnings
        super().__init__(f"{self.fatal} fatal error(s)")
        self.errors = errors


class LinkError(Exception):
    """BASCOM compiled the program but L80 could not link it (too big)."""


class ProgramEnd(Exception):
    """END, or falling off the last line; ``quiet``: BASCOM's RET to CP/M's CCP, which
    skips the runtime's final CRLF (a RETURN after CLEAR, tests/corpus/lm_clear2)."""

    def __init__(self, quiet: bool = False):
        super().__init__()
        self.quiet = quiet


class ProgramStop(Exception):
    """STOP: ``line`` is where."""

    def __init__(self, line: int):
        super().__init__(line)
        self.line = line


class InputExhausted(Exception):
    """Scripted input ran out at an INPUT in ``line``."""

    def __init__(self, line: int):
        super().__init__(line)
        self.line = line


class NotModelled(Exception):
    """The program asked for something retro does not do (CHAIN to a program that
    exists: retro runs one program).  Not a BASIC error and not a bug: retro says so
    in one line and exits with status 5."""


class BudgetExceeded(Exception):
    """The virtual-time budget ran out in ``line``."""

    def __init__(self, line: int):
        super().__init__(line)
        self.line = line


class ChainRequest(Exception):
    """Raised by CHAIN (retro/basic/chain.py); the run loop catches it and goes on in
    the new program.  Here, not in chain.py, so a run without CHAIN never imports it."""

    def __init__(self, text: str, name: str, line, all_: bool, merge: bool, delete):
        super().__init__(name)
        self.text, self.name, self.line = text, name, line
        self.all, self.merge, self.delete = all_, merge, delete
        self.restart = False             # RUN: the same program, nothing carried
        self.fresh = False               # RUN "file": another program, nothing carried


class CommonMismatch(Exception):
    """BASCOM: the two programs' COMMON blocks differ in size."""
