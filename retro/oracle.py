"""The oracle: ask the real 1983 binaries what a BASIC program prints, and when.

    from retro.oracle import run_real
    text, kind, trace = run_real(source, "bascom", ["1", "100"])

``text`` is the console as the conformance corpus stores it (``../shared/conformance/
README.md``: CR LF made LF; MBASIC: from after ``NNNNN Bytes free`` up to the first
line that is exactly ``Ok``; BASCOM: the compiled program's output, or the compiler's
report when BASCOM refused the program).  ``kind``: 'end' (the program ended),
'error' (a BASIC error ended it), 'refused' (BASCOM's fatal errors), 'input' (the
scripted input ran out while it waited), 'budget' (the T-state budget ran out),
'boot' (MBASIC left by a jump to 0000H, e.g. a CALL to a routine at address 0),
'hang' (a HLT with no interrupt to end it) or 'crash' (our CP/M stopped it: a
function it does not provide).

``trace`` (a :class:`Trace`, with ``trace=True``): every IN and OUT with its T-state,
every CALL of a machine routine (entry and return: BASCOM names the routine, MBASIC
gives its address), and the T-state at which
each BASIC line starts: for BASCOM where the line's code starts (line addresses from
BASCOM's listing, made absolute with L80's start address); for MBASIC when the
interpreter makes it the current line (its ``SHLD CURLIN``, found by
``retro.real.mbasic_line_marker``).  T-states count from the program's start
(``P``, or ``MBASIC P``).  ``retro oracle`` (retro/cpmcli.py) writes the same to files.
"""

from __future__ import annotations

import re
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from .machine.cpm import CCP_BASE, Session, text_for_cpm
from .real import NEEDED, binaries_folder, compile_bascom, layout, stage

DEFAULT_BUDGET = 2_000_000_000
_BASCOM_ERROR = re.compile(r" at (address [0-9A-F]{4}|line \d+)\s*$")   # /D: line numbers
_MBASIC_ERROR = re.compile(r"(^|\n)[^\n]* in \d+\n$")


@dataclass
class Trace:
    io: list = field(default_factory=list)       # (tstates, 'IN'|'OUT', port, value)
    calls: list = field(default_factory=list)    # (tstates, 'CALL'|'RET', name, line)
    lines: list = field(default_factory=list)    # (tstates, BASIC line number)
    t_end: int = 0

    def write(self, stem: Path) -> list[Path]:
        """STEM.io.csv, STEM.calls.csv, STEM.lines.csv; returns the paths."""
        out = []
        io_rows = [(t, kind, f"0x{port:02X}", f"0x{value:02X}") for t, kind, port, value
                   in self.io]
        for name, rows, head in (("io", io_rows, "tstates,kind,port,value"),
                                 ("calls", self.calls, "tstates,kind,routine,line"),
                                 ("lines", self.lines, "tstates,line")):
            path = stem.with_name(f"{stem.name}.{name}.csv")
            with open(path, "w") as f:
                f.write(head + "\n")
                for row in rows:
                    f.write(",".join(map(str, row)) + "\n")
            out.append(path)
        return out


@dataclass
class RealRun:
    """Everything one run of the real binaries left."""

    text: str                       # the stripped console text
    kind: str
    raw: bytes = b""                # the run's console bytes, unstripped
    trace: Trace | None = None
    message: str = ""
    tstates: int = 0
    build: object = None
    printer: bytes = b""            # what went to CP/M's LIST device (LPRINT)


def strip_mbasic(raw: str) -> str:
    """Keep what follows the ``Bytes free`` banner line, up to a line that is ``Ok``."""
    text = raw.replace("\r\n", "\n")
    m = re.search(r"\d+ Bytes free\n", text)
    if m:
        text = text[m.end():]
    ok = re.search(r"(^|\n)Ok\n", text)
    if ok:
        text = text[:ok.start() + len(ok.group(1))]
    return text


def run_real(source: str, dialect: str = "bascom", input_lines=(), trace: bool = False,
             devices=None, sink=None, max_tstates: int = DEFAULT_BUDGET, interactive=None,
             switches: str = "", disk=None):
    """Run ``source`` through the real binaries: (console text, kind, trace or None).

    See the module docstring; :func:`run_real_full` returns the whole :class:`RealRun`.
    """
    r = run_real_full(source, dialect, input_lines, trace, devices, sink, max_tstates,
                      interactive, switches, disk)
    return r.text, r.kind, r.trace


def run_real_full(source, dialect="bascom", input_lines=(), trace=False, devices=None,
                  sink=None, max_tstates=DEFAULT_BUDGET, interactive=None,
                  switches="", disk=None) -> RealRun:
    """``disk``: more files for drive A: (name -> bytes), e.g. the programs a CHAIN
    loads; for BASCOM each ``NAME.BAS`` among them is also compiled, with the same
    switches, to the ``NAME.COM`` its runtime's CHAIN loads (none when it refuses
    it)."""
    if dialect not in ("bascom", "mbasic"):
        raise ValueError(f"unknown dialect {dialect!r}")
    if dialect == "mbasic":
        binaries = binaries_folder(NEEDED["mbasic"])
        build = None
        command, files = "MBASIC P", NEEDED["mbasic"]
    else:
        build = compile_bascom(source, listing=trace, switches=switches)
        if build.refused:
            return RealRun(build.report.replace("\r\n", "\n"), "refused",
                           build.report.encode("latin-1"), build=build)
        binaries = binaries_folder(("BRUN.COM",))
        command, files = "P", ("BRUN.COM",)
    extra = dict(disk or {})
    for name, data in list(extra.items()) if dialect == "bascom" else ():
        if name.upper().endswith(".BAS"):
            other = compile_bascom(data.decode("latin-1"), switches=switches)
            if not other.refused:          # a program BASCOM refused has no .COM
                extra[name[:-4] + ".COM"] = other.com
    tr = Trace() if trace else None
    recorder = _Recorder(devices, tr)
    with tempfile.TemporaryDirectory(prefix="retro-real-") as tmp:
        drive = Path(tmp)
        stage(drive, files, binaries)
        (drive / "P.BAS").write_bytes(text_for_cpm(source))
        for name, data in extra.items():
            (drive / name.upper()).write_bytes(
                text_for_cpm(data.decode("latin-1")) if name.upper().endswith(".BAS")
                else data)
        if build is not None:
            (drive / "P.COM").write_bytes(build.com)
        session = Session(drive, input_lines, devices=recorder, sink=sink,
                          interactive=interactive)
        recorder.t0 = session.cpu.cycles
        watch = None
        if tr is not None:
            watch = _watch(build, tr, recorder) if build is not None else _mbasic_watch(
                tr, recorder, 0x100 + (binaries / "MBASIC.COM").stat().st_size)
        if watch:
            cmd = session.run(command, max_cycles=max_tstates, watch=watch)
        else:
            cmd = session.run(command, max_cycles=max_tstates)
    raw = cmd.output
    printer = bytes(session.cpm.printer)
    text = raw.decode("latin-1")
    if dialect == "mbasic":
        stripped = strip_mbasic(text)
        kind = _mbasic_kind(text, stripped, cmd.stop.kind)
    else:
        stripped = text.replace("\r\n", "\n")
        kind = _bascom_kind(stripped, cmd.stop.kind)
    if tr is not None:
        tr.t_end = cmd.tstates
    shutil.rmtree(drive, ignore_errors=True)
    return RealRun(stripped, kind, raw, tr, cmd.stop.message, cmd.tstates, build, printer)


def _mbasic_kind(text: str, stripped: str, stop: str) -> str:
    if re.search(r"(^|\n)Ok\r?\n", text.replace("\r\n", "\n").split("Bytes free", 1)[-1]):
        return "error" if _MBASIC_ERROR.search(stripped) else "end"
    # MBASIC leaves only by SYSTEM; a warm boot without its Ok is a CALL to 0000H
    return {"input": "input", "budget": "budget", "boot": "boot", "ccp": "boot",
            "halt": "hang"}.get(stop, "crash")


def _bascom_kind(text: str, stop: str) -> str:
    if stop in ("boot", "ccp"):
        return "error" if _BASCOM_ERROR.search(text) else "end"
    return {"input": "input", "budget": "budget", "halt": "hang"}.get(stop, "crash")


class _Recorder:
    """Between the CP/M and the devices: every IN and OUT into the trace."""

    def __init__(self, devices, trace):
        self.devices = devices
        self.trace = trace
        self.t0 = 0

    def read(self, port, tstates):
        value = 0xFF if self.devices is None else self.devices.read(port, tstates)
        if self.trace is not None:
            self.trace.io.append((tstates - self.t0, "IN", port, value))
        return value

    def write(self, port, value, tstates):
        if self.devices is not None:
            self.devices.write(port, value, tstates)
        if self.trace is not None:
            self.trace.io.append((tstates - self.t0, "OUT", port, value))


def _watch(build, tr: Trace, recorder: _Recorder) -> dict:
    lay = layout(build)
    if lay is None:
        return {}
    watch = {}
    at_address: dict[int, list[int]] = {}
    for number, addr in sorted(lay.lines.items()):
        at_address.setdefault(addr, []).append(number)
    for addr, numbers in at_address.items():
        # lines without code of their own (REM, DIM, DATA) start where the next does
        def at_line(cpu, numbers=tuple(numbers)):
            t = cpu.cycles - recorder.t0
            tr.lines.extend((t, n) for n in numbers)
        watch[addr] = at_line
    for site, name, line in lay.calls:
        def at_call(cpu, name=name, line=line):
            tr.calls.append((cpu.cycles - recorder.t0 + 17, "CALL", name, line))

        def at_return(cpu, name=name, line=line):
            tr.calls.append((cpu.cycles - recorder.t0, "RET", name, line))
        previous = watch.get(site)
        watch[site] = _chain(previous, at_call)
        watch[site + 3] = _chain(watch.get(site + 3), at_return)
    return watch


def _mbasic_watch(tr: Trace, recorder: _Recorder, code_end: int):
    from .real import mbasic_line_marker

    marker = mbasic_line_marker()
    return _MbasicWatch(marker, code_end, tr, recorder)


class _MbasicWatch:
    """The watch of an MBASIC run (see ``CPM.run``): line starts at MBASIC's SHLD CURLIN;
    a CALL's entry when the PC leaves MBASIC's own code for memory above it (the
    routine, e.g. bytes in an array) and its return when it comes back."""

    def __init__(self, marker, code_end, tr, recorder):
        self.marker, self.code_end, self.tr, self.t0 = marker, code_end, tr, recorder.t0
        self.inside = False
        self.line = None
        self.entry = 0

    def __bool__(self):
        return True

    def get(self, pc, default=None):
        if pc == self.marker:
            return self._line
        inside = self.code_end <= pc < CCP_BASE
        if inside != self.inside:
            self.inside = inside
            return self._enter if inside else self._leave
        return default

    def _line(self, cpu):
        if cpu.hl < 0xFFFE:                  # FFFFH (and FFFEH): direct mode, no line
            self.line = cpu.hl
            self.tr.lines.append((cpu.cycles - self.t0, cpu.hl))

    def _enter(self, cpu):
        self.entry = cpu.pc
        self.tr.calls.append((cpu.cycles - self.t0, "CALL", f"{cpu.pc:04X}H", self.line))

    def _leave(self, cpu):
        self.tr.calls.append((cpu.cycles - self.t0, "RET", f"{self.entry:04X}H", self.line))


def _chain(first, second):
    if first is None:
        return second

    def both(cpu):
        first(cpu)
        second(cpu)
    return both
