"""A MACRO-80 (M80) compatible 8080 assembler, the subset real modules of
AXES.MAC's kind need.

    asm = assemble(source_text, origin=0, filename="AXES.MAC")
    asm.image, asm.origin, asm.symbols["LMESS2"], print(asm.listing)

Accepted: labels ``NAME:`` (``NAME::`` also makes it PUBLIC) and, beyond
M80, a colon-less label before an instruction; ``NAME EQU/SET/DEFL/ASET
expr``; PUBLIC/ENTRY/GLOBAL, EXTRN/EXT/EXTERNAL (and ``NAME##``); DB/DEFB/
DEFM, DC, DW/DEFW, DS/DEFS, ORG, ASEG/CSEG, END [start]; IF/IFT/IFE/IFF/
IF1/IF2/IFDEF/IFNDEF/ELSE/ENDIF; .RADIX; .COMMENT; TITLE/SUBTTL/PAGE/NAME/
.LIST/.XLIST/.8080/.PRINTX/*EJECT (accepted, no effect on code); ``;``
comments and lines beginning with ``*`` in column 1 (comment lines).
Not supported: macros (MACRO/REPT/IRP/IRPC), DSEG/COMMON, INCLUDE, Z80
mode, opcodes as operands.

Semantics worth knowing:

* Two passes.  Sizes never depend on values (8080 has no short forms),
  except DS and ORG, whose operands must be known in pass 1 (M80's V error).
* A SET symbol used before its (first) definition takes, in pass 2, the
  last value it was given in pass 1 -- M80 does not forget SET values
  between passes.  That is how AXES.MAC's DBs use CR and LF before
  ``CR SET 0DH``.
* Symbols are significant to 6 characters, as in M80 (``significant``).
* Code-relative (default, CSEG) addresses are relative to ``origin``: the
  module is placed at ``origin`` like LINK-80's /P would.  Under ASEG, ORG
  is absolute.
* Byte operands must have a high byte of 00H or 0FFH (M80's rule; -1 is
  fine, 300 is not).  DS space is filled with zeros.

Errors: every problem found is collected with its line number; at the end
``AsmError`` (see asm80_expr) is raised listing them all, e.g.
``AXES.MAC: line 12: undefined symbol 'FOO'``.
"""

from dataclasses import dataclass, field

from .asm80_expr import (
    REGISTER_VALUES,
    AsmError,
    Evaluator,
    LineError,
    split_comment,
    split_operands,
    tokenize,
)
from .asm80_listing import format_listing
from .asm80_ops import INSTRUCTIONS, encode, length

__all__ = ["assemble", "Assembly", "AsmError"]

_NAME_DEFS = {"EQU": "equ", "SET": "set", "DEFL": "set", "ASET": "set"}
_DIRECTIVES = {
    "ORG", "DB", "DEFB", "DEFM", "DC", "DW", "DEFW", "DS", "DEFS", "END",
    "PUBLIC", "ENTRY", "GLOBAL", "EXTRN", "EXT", "EXTERNAL", "ASEG", "CSEG",
    "IF", "IFT", "IFE", "IFF", "IF1", "IF2", "IFDEF", "IFNDEF", "ELSE", "ENDIF",
    ".RADIX", ".COMMENT", "TITLE", "SUBTTL", "PAGE", "NAME", ".LIST", ".XLIST",
    ".8080", ".PRINTX", ".CREF", ".XCREF", ".LALL", ".SALL", ".XALL",
    ".SFCOND", ".LFCOND", ".TFCOND",
}
_UNSUPPORTED = {"MACRO", "REPT", "IRP", "IRPC", "ENDM", "EXITM", "LOCAL",
                "DSEG", "COMMON", "INCLUDE", "$INCLUDE", "MACLIB", ".Z80",
                ".PHASE", ".DEPHASE", ".REQUEST", "IFB", "IFNB", "IFIDN", "IFDIF"}
_CONDITIONALS = {"IF", "IFT", "IFE", "IFF", "IF1", "IF2", "IFDEF", "IFNDEF"}
_RAW_TEXT = {"TITLE", "SUBTTL", "NAME", ".PRINTX", "PAGE"}


@dataclass
class Symbol:
    name: str
    value: object          # int, or None while unknown in pass 1
    kind: str              # "label", "equ", "set", "extern", "undef" (PUBLIC, not yet defined)
    line: int
    public: bool = False


@dataclass
class Assembly:
    """The result: ``image`` holds the bytes from ``origin`` to ``end``."""
    origin: int
    image: bytes
    symbols: dict
    publics: list
    externals: dict        # name -> [address of each 16-bit reference]
    start: object          # END operand, or None
    listing: str
    warnings: list = field(default_factory=list)

    @property
    def end(self):
        return self.origin + len(self.image)

    def load_into(self, memory):
        """Copy the image into ``memory`` at ``origin``."""
        for i, byte in enumerate(self.image):
            memory[self.origin + i] = byte


@dataclass
class _Line:
    number: int
    source: str
    addr: object = None
    data: bytes = b""
    value: object = None
    error: str = ""


def assemble(source, origin=0, filename="<source>", externals=None, significant=6):
    """Assemble M80 source text; return an Assembly or raise AsmError."""
    return _Assembler(source, origin, filename, externals or {}, significant).run()


class _Assembler:
    def __init__(self, source, origin, filename, externals, significant):
        self.lines = source.splitlines()
        self.origin = origin & 0xFFFF
        self.filename = filename
        self.significant = significant
        self.given_externals = {self._key(k): v for k, v in externals.items()}
        self.symbols = {}
        self.errors = {}               # (line, message) -> None, ordered
        self.warnings = []
        self.unknown_in_pass1 = set()  # lines whose DS/ORG/IF value pass 1 lacked
        self.number = 0

    def _key(self, name):
        name = name.upper()
        return name[:self.significant] if self.significant else name

    # ---- driver ---------------------------------------------------------------
    def run(self):
        for self.pass_no in (1, 2):
            self._start_pass()
            for number, text in enumerate(self.lines, 1):
                if self.ended:
                    break
                self.number = number
                line = _Line(number, text)
                try:
                    self._line(line, text)
                except LineError as exc:
                    line.error = exc.code
                    self._error(number, str(exc), pass1_too=exc.code in "MV")
                if self.pass_no == 2:
                    self.listed.append(line)
        self._finish()
        listing = format_listing(self.filename, self.listed, self.symbols,
                                 [msg for (_, msg) in self.errors])
        if self.errors:
            raise AsmError(sorted(self.errors), self.filename, listing)
        lo, hi = (self.lo, self.hi) if self.lo is not None else (self.origin, self.origin)
        return Assembly(
            origin=lo, image=bytes(self.memory[lo:hi]),
            symbols={s.name: s.value for s in self.symbols.values()
                     if s.kind not in ("extern", "undef")},
            publics=sorted(s.name for s in self.symbols.values() if s.public),
            externals={s.name: self.fixups.get(s.name, []) for s in self.symbols.values()
                       if s.kind == "extern"},
            start=self.start, listing=listing, warnings=self.warnings)

    def _start_pass(self):
        self.loc = self.origin
        self.segments = {"C": self.origin, "A": 0}
        self.segment = "C"
        self.radix = 10
        self.ended = False
        self.comment_delim = None
        self.conds = []                # one [active, else_seen] per open IF
        self.memory = bytearray(0x10000)
        self.lo = self.hi = None
        self.start = None
        self.listed = []
        self.fixups = {}

    def _finish(self):
        last = len(self.lines)
        if not self.ended:
            self.warnings.append("no END statement")
        if self.conds:
            self._error(last, "unterminated conditional (IF without ENDIF)")
        if self.comment_delim is not None:
            self._error(last, "unterminated .COMMENT block")
        for sym in self.symbols.values():
            if sym.public and (sym.kind == "extern" or sym.value is None):
                self._error(sym.line, "PUBLIC symbol '%s' is not defined" % sym.name)

    def _error(self, number, message, pass1_too=False):
        if self.pass_no == 2 or pass1_too:
            self.errors.setdefault((number, message), None)

    # ---- one line ---------------------------------------------------------------
    def _line(self, line, text):
        if self.comment_delim is not None:          # inside .COMMENT
            if self.comment_delim in text:
                self.comment_delim = None
            return
        if text[:1] == "*":                          # '*' in column 1: comment
            return
        code, _ = split_comment(text)
        label, public, op, rest = _split_head(code)
        active = all(c[0] for c in self.conds)
        if op in _CONDITIONALS or op in ("ELSE", "ENDIF"):
            self._conditional(op, rest, active)
            return
        if not active:
            return
        if op in _NAME_DEFS:
            self._define(label, _NAME_DEFS[op], rest, line)
            return
        if label:
            self._label(label, public, line)
        if not op:
            return
        if op == ".COMMENT":
            body = text[text.upper().index(".COMMENT") + len(".COMMENT"):].lstrip()
            if not body:
                raise LineError(".COMMENT needs a delimiter character", "A")
            if body[0] not in body[1:]:          # the block goes on past this line
                self.comment_delim = body[0]
            return
        if op in _RAW_TEXT or (op.startswith(".") and op in _DIRECTIVES
                                and op not in (".RADIX",)):
            return
        if op in _UNSUPPORTED:
            raise LineError("%s is not supported by this assembler subset" % op, "O")
        tokens = tokenize(rest, self.radix)
        operands = split_operands(tokens) if tokens else []
        if op in INSTRUCTIONS:
            line.addr = self.loc
            try:
                data = encode(op, operands, self)
            except LineError:
                self._reserve(length(op))     # keep the addresses that follow right
                raise
            self._emit(line, data)
        elif op in _DIRECTIVES:
            self._directive(op, operands, line)
        else:
            raise LineError("unknown mnemonic '%s'" % op, "O")

    # ---- symbols ------------------------------------------------------------
    def lookup(self, name):
        """Value of a symbol for an expression: (value or None, ext or None).

        ``NAME##`` declares NAME external on the spot, as in M80.
        """
        if name.endswith("##"):
            name = name[:-2]
            key = self._key(name)
            sym = self.symbols.get(key)
            if sym is None:
                self.symbols[key] = Symbol(key, None, "extern", 0)
            elif sym.kind != "extern":
                raise LineError("'%s' is defined here and cannot be external" % name, "M")
        sym = self.symbols.get(self._key(name))
        if sym is None or (sym.value is None and sym.kind != "extern"):
            if self.pass_no == 2:
                raise LineError("undefined symbol '%s'" % name, "U")
            return None, None
        if sym.kind == "extern":
            if sym.name in self.given_externals:
                return self.given_externals[sym.name] & 0xFFFF, None
            return 0, sym.name
        return sym.value, None

    def _check_name(self, name):
        key = self._key(name)
        if key in REGISTER_VALUES:
            raise LineError("'%s' is a register name and cannot be redefined" % name, "M")
        return key

    def _label(self, name, public, line):
        key = self._check_name(name)
        line.addr = self.loc
        sym = self.symbols.get(key)
        if self.pass_no == 1:
            if sym is not None and sym.kind != "undef":
                raise LineError("multiply defined symbol '%s' (first defined at line %d)"
                                % (name, sym.line), "M")
            was_public = sym is not None and sym.public
            self.symbols[key] = Symbol(key, self.loc, "label", line.number,
                                       public or was_public)
        elif sym is None or sym.line != line.number:
            line.error = "M"                   # pass 1 reported it
        else:
            if sym.value != self.loc:
                raise LineError("phase error: '%s' was %04XH in pass 1, %04XH in pass 2"
                                % (name, sym.value, self.loc), "P")

    def _define(self, name, kind, rest, line):
        if not name:
            raise LineError("%s needs a name" % kind.upper(), "O")
        key = self._check_name(name)
        value, ext = self.expression(split_operands(tokenize(rest, self.radix)), 1)
        if ext is not None:
            raise LineError("%s of an external symbol" % kind.upper(), "E")
        line.value = value
        sym = self.symbols.get(key)
        if sym is None or sym.kind == "undef":
            public = sym is not None and sym.public
            self.symbols[key] = Symbol(key, value, kind, line.number, public)
            return
        if kind == "set" and sym.kind == "set":
            sym.value = value                  # redefinition is what SET is for
            return
        if kind == "equ" and sym.kind == "equ" and sym.line == line.number:
            if sym.value is not None and value is not None and sym.value != value:
                raise LineError("phase error: '%s' changed value in pass 2" % name, "P")
            sym.value = value if value is not None else sym.value
            return
        if sym.kind == "equ" and kind == "equ" and sym.value == value:
            return                             # M80 allows an equal redefinition
        raise LineError("multiply defined symbol '%s' (first defined at line %d)"
                        % (name, sym.line), "M")

    # ---- expressions -------------------------------------------------------------
    def expression(self, operands, count=None, need_pass1=False):
        """Evaluate a single-expression operand list."""
        if not operands or not operands[0]:
            raise LineError("missing operand", "O")
        if count is not None and len(operands) != count:
            raise LineError("expected %d operand(s), got %d" % (count, len(operands)), "O")
        value, ext = Evaluator(operands[0], self.lookup, self.loc).evaluate()
        if need_pass1 and (value is None or self.number in self.unknown_in_pass1):
            # pass 2 must size the line as pass 1 did, or every later label moves
            self.unknown_in_pass1.add(self.number)
            raise LineError("value must be known in pass 1 (forward reference)", "V")
        return value, ext

    def byte(self, tokens, what="value"):
        value, ext = Evaluator(tokens, self.lookup, self.loc).evaluate()
        if ext is not None:
            raise LineError("external symbol %s in a byte operand" % ext, "E")
        if value is None:
            return 0
        if 0x100 <= value < 0xFF00:
            raise LineError("%s out of range for a byte: %d (%04XH)" % (what, value, value), "A")
        return value & 0xFF

    def word(self, tokens, offset):
        """A 16-bit operand at ``self.loc + offset``; records external fixups."""
        value, ext = Evaluator(tokens, self.lookup, self.loc).evaluate()
        if ext is not None:
            self.fixups.setdefault(ext, []).append((self.loc + offset) & 0xFFFF)
        return 0 if value is None else value

    # ---- output --------------------------------------------------------------------
    def _emit(self, line, data):
        line.data = bytes(data)
        self._reserve(len(data), data)

    def _reserve(self, size, data=None):
        if size:
            start, end = self.loc, self.loc + size
            if end > 0x10000:
                raise LineError("code runs past FFFFH", "A")
            if data is not None and self.pass_no == 2:
                self.memory[start:end] = bytes(data)
            self.lo = start if self.lo is None else min(self.lo, start)
            self.hi = end if self.hi is None else max(self.hi, end)
        self.loc = (self.loc + size) & 0xFFFF

    # ---- directives ---------------------------------------------------------------
    def _directive(self, op, operands, line):
        # One dispatch over MACRO-80's directives, each a few lines: clearer whole than
        # as a table of one-use functions.
        if op in ("DB", "DEFB", "DEFM", "DC", "DW", "DEFW", "DS", "DEFS") and (
                not operands or not all(operands)):
            raise LineError("%s: missing operand" % op, "O")
        if op in ("DB", "DEFB", "DEFM", "DC"):
            line.addr = self.loc
            data, problem = bytearray(), None
            for tokens in operands:
                if len(tokens) == 1 and tokens[0].kind == "str" and (
                        len(tokens[0].value) != 1 or op == "DC"):
                    data += tokens[0].value.encode("latin-1")
                    continue
                try:
                    data.append(self.byte(tokens))
                except LineError as exc:      # a bad value still takes its byte
                    data.append(0)
                    problem = problem or exc
            if op == "DC":
                if not data:
                    raise LineError("DC needs a non-empty string", "A")
                data[-1] |= 0x80
            self._emit(line, data)
            if problem:
                raise problem
        elif op in ("DW", "DEFW"):
            line.addr = self.loc
            data, problem = bytearray(), None
            for tokens in operands:
                try:
                    value = self.word(tokens, len(data))
                except LineError as exc:
                    value, problem = 0, problem or exc
                data += bytes((value & 0xFF, value >> 8))
            self._emit(line, data)
            if problem:
                raise problem
        elif op in ("DS", "DEFS"):
            line.addr = self.loc
            size, _ = self.expression(operands[:1], None, need_pass1=True)
            fill = self.byte(operands[1]) if len(operands) > 1 else 0
            self._reserve(size, bytes([fill]) * size)
        elif op == "ORG":
            value, _ = self.expression(operands, 1, need_pass1=True)
            self.loc = value if self.segment == "A" else (self.origin + value) & 0xFFFF
            line.addr = self.loc
        elif op in ("ASEG", "CSEG"):
            self.segments[self.segment] = self.loc
            self.segment = op[0]
            self.loc = self.segments[self.segment]
        elif op == "END":
            if operands:
                self.start = self.word(operands[0], 0)
            self.ended = True
        elif op in ("PUBLIC", "ENTRY", "GLOBAL"):
            for name in self._names(operands):
                key = self._check_name(name)
                sym = self.symbols.get(key)
                if sym is None:       # defined later: a placeholder until then
                    sym = self.symbols[key] = Symbol(key, None, "undef", line.number)
                if sym.kind == "extern":
                    raise LineError("'%s' is external and cannot be PUBLIC" % name, "M")
                sym.public = True
        elif op in ("EXTRN", "EXT", "EXTERNAL"):
            for name in self._names(operands):
                key = self._check_name(name)
                sym = self.symbols.get(key)
                if sym is None:
                    self.symbols[key] = Symbol(key, None, "extern", line.number)
                elif sym.kind != "extern":
                    raise LineError("'%s' is defined here and cannot be EXTRN" % name, "M")
        elif op == ".RADIX":
            tokens = tokenize(" ".join(t.text for t in operands[0]), 10) if operands else []
            value, _ = Evaluator(tokens, self.lookup, self.loc).evaluate()
            if value is None or not 2 <= value <= 16:
                raise LineError(".RADIX must be 2..16", "A")
            self.radix = value

    def _names(self, operands):
        names = []
        for tokens in operands:
            if len(tokens) != 1 or tokens[0].kind != "name":
                raise LineError("expected a list of symbol names", "A")
            names.append(tokens[0].value)
        return names

    def _conditional(self, op, rest, active):
        if op == "ENDIF":
            if not self.conds:
                raise LineError("ENDIF without IF", "C")
            self.conds.pop()
            return
        if op == "ELSE":
            if not self.conds or self.conds[-1][1]:
                raise LineError("ELSE without IF (or a second ELSE)", "C")
            cond = self.conds[-1]
            cond[0], cond[1] = not cond[0], True
            return
        truth = True
        if active:
            if op == "IF1":
                truth = self.pass_no == 1
            elif op == "IF2":
                truth = self.pass_no == 2
            elif op in ("IFDEF", "IFNDEF"):
                sym = self.symbols.get(self._key(rest.strip()))
                defined = sym is not None and (sym.value is not None or sym.kind == "extern")
                truth = defined == (op == "IFDEF")
            else:
                value, _ = self.expression(split_operands(tokenize(rest, self.radix)), 1,
                                           need_pass1=True)
                truth = (value != 0) == (op in ("IF", "IFT"))
        self.conds.append([truth, False])


def _split_head(code):
    """Split a comment-free line into (label, public, operator, rest).

    The operator is upper-cased.  For ``NAME EQU x`` the name comes back
    as the label.  A first word that is not an operator but is followed by
    one is taken as a colon-less label.
    """
    s = code.strip()
    label, public = "", False
    word, tail = _word(s)
    if word and tail.startswith(":"):
        label = word
        public = tail.startswith("::")
        s = tail[2:] if public else tail[1:]
        word, tail = _word(s.strip())
    if not word:
        if s.strip():
            raise LineError("cannot read '%s'" % s.strip(), "O")
        return label, public, "", ""
    upper = word.upper()
    second, after = _word(tail.strip())
    if not label and second.upper() in _NAME_DEFS:
        return word, False, second.upper(), after
    if upper in INSTRUCTIONS or upper in _DIRECTIVES or upper in _UNSUPPORTED:
        return label, public, upper, tail
    if not label and (second.upper() in INSTRUCTIONS or second.upper() in _DIRECTIVES):
        return word, False, second.upper(), after
    return label, public, upper, tail


def _word(s):
    """Leading symbol-like word of ``s`` (may start with '.') and the rest."""
    i = 0
    while i < len(s) and (s[i].isalnum() or s[i] in "$.?@_"):
        i += 1
    if i and s[0].isdigit():
        return "", s
    return s[:i], s[i:]
