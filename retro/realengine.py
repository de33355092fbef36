"""``RunSpec(engine='real')``: the real BASCOM 5.30a + L80 or MBASIC 5.21 run the program.

``retro.session.Session`` dispatches here: the binaries from ``RETRO_BINARIES`` run on
retro's CP/M (``retro.oracle``, ``retro.real``) with the spec's 1983 machine on the bus
(the 8255, the A/D, the arm), so the recorders see the real program's port traffic as
they see the interpreter's.  The console's bytes go to the Session's ``stdout`` (CR LF
made LF; MBASIC's banner and ``Ok`` left out); the typed input is the spec's lines, or
the terminal's keys as they are pressed.

This module imports nothing of the Session (which imports it): the spec, the result and
the errors are in ``retro/runspec.py``.
"""

from __future__ import annotations

import contextlib
import sys
from dataclasses import dataclass
from pathlib import Path

from .recorders.outputs import HtmlPage
from .runspec import RunSpec, SessionError, UsageError

# How a real run ended, and the exit status retro run gives it (README's table); a
# 'hang' is a HLT with no interrupt to wake it, which would run out the budget.
STATUS = {"end": 0, "input": 0, "error": 1, "budget": 3, "hang": 3, "warmboot": 4,
          "break": 130}


@dataclass
class RealOutcome:
    """How the real program's run ended; as ``retro.basic.Outcome``, plus ``said``:
    what ``retro run`` says about it on stderr (``Result.notice``), None for nothing."""

    how: str
    message: str = ""
    said: str | None = None
    line: int | None = None

    @property
    def status(self) -> int:
        return STATUS[self.how]


class LineEnds:
    """Console bytes to a text stream, CR LF made LF (a lone CR is kept)."""

    def __init__(self, out, raw=False, keep=None):
        self.out = out
        self.raw = raw
        self.cr = False
        self.keep = keep            # keep(text) -> text still to print (a filter)
        self.tap = None             # tap(text): also told what is printed (the run's page)

    def __call__(self, ch: int) -> None:
        if self.raw:
            self._emit(chr(ch))
            return
        if self.cr:
            self.cr = False
            if ch != 0x0A:
                self._emit("\r")
        if ch == 0x0D:
            self.cr = True
            return
        self._emit(chr(ch))

    def _emit(self, text: str) -> None:
        if self.keep is not None:
            text = self.keep(text)
        if text:
            self.out.write(text)
            if self.tap is not None:
                self.tap(text)
            if text.endswith(("\n", " ", "?")):
                self.out.flush()

    def flush(self) -> None:
        self.out.flush()


class MbasicView:
    """What of MBASIC's console ``retro run`` shows: after the banner, before ``Ok``."""

    def __init__(self):
        self.state = "banner"
        self.line = ""

    def __call__(self, text: str) -> str:
        out = ""
        for ch in text:
            if self.state == "done":
                break
            self.line += ch
            if self.state == "banner":
                if ch == "\n":
                    if self.line.rstrip().endswith("Bytes free"):
                        self.state = "program"
                    self.line = ""
                continue
            if self.line == "Ok\n":
                self.state = "done"
            elif not "Ok\n".startswith(self.line):
                out += self.line
                self.line = ""
            if ch == "\n":
                self.line = ""
        return out


class TerminalKeys:
    """The terminal as the CP/M console's keyboard: each key goes to the program as it
    is pressed, unechoed (the program echoes), Enter as CR.  ^C still stops retro."""

    def __init__(self, fd: int, done=None):
        self.fd = fd
        self.done = done or (lambda: False)
        self._saved = None

    def __enter__(self):
        import termios

        self._saved = termios.tcgetattr(self.fd)
        mode = termios.tcgetattr(self.fd)
        mode[3] &= ~(termios.ECHO | termios.ICANON)
        mode[6][termios.VMIN], mode[6][termios.VTIME] = 1, 0
        termios.tcsetattr(self.fd, termios.TCSADRAIN, mode)
        return self

    def __exit__(self, *exc):
        import termios

        termios.tcsetattr(self.fd, termios.TCSADRAIN, self._saved)
        return False

    def ready(self) -> bool:
        import select

        return bool(select.select([self.fd], [], [], 0)[0])

    def read_key(self) -> int | None:
        import os

        if self.done():
            return None
        key = os.read(self.fd, 1)
        if not key or key == b"\x04":          # end of file, or ^D: no more typing
            return None
        return 0x0D if key == b"\n" else key[0]


def typed_keys(inputs, stdin, stdout):
    """(lines, terminal): the typed lines of ``inputs`` (a list, a ``Path``, or None for
    ``stdin``: read to its end, or the terminal's keys when both ends are a terminal)."""
    if isinstance(inputs, Path):
        return inputs.read_text(encoding="latin-1").splitlines(), None
    if inputs is not None:
        return list(inputs), None
    stdin = stdin if stdin is not None else sys.stdin
    try:
        if stdin.isatty() and stdout.isatty():
            return [], TerminalKeys(stdin.fileno())
        return stdin.read().splitlines(), None
    except (OSError, ValueError, AttributeError):   # no readable standard input: nothing typed
        return [], None


class RealEngine:
    """The real binaries' run of ``spec`` (``text``: its source) on ``machine``'s bus."""

    def __init__(self, spec: RunSpec, text: str, stdout, stdin):
        from .real import NEEDED, MissingBinary, binaries_folder

        if spec.poses:
            raise UsageError("--poses and the ! commands are for --engine interp: the real "
                             "binaries read the keyboard themselves")
        if any(isinstance(r, HtmlPage) for r in spec.recorders):  # BASIC's console, stamped
            raise UsageError("--html follows retro's interpreter: use it with --engine "
                             "interp (or retro cpm)")
        if spec.stamps:
            raise UsageError("stamps follow retro's interpreter's console: engine 'interp'")
        try:
            binaries_folder(NEEDED[spec.dialect])
        except MissingBinary as exc:
            raise UsageError(str(exc)) from None
        self.spec = spec
        self.text = text
        try:
            self.lines, self.terminal = typed_keys(spec.inputs, stdin, stdout)
        except OSError as exc:
            raise UsageError(f"cannot read {exc.filename}: {exc.strerror}") from None
        self.typed = self.lines          # Session.feed adds to it (the list is read lazily)
        self.view = MbasicView() if spec.dialect == "mbasic" else None
        self.sink = LineEnds(stdout, keep=self.view)
        if self.view is not None:        # after MBASIC's Ok nothing more is typed: it ends
            self.lines = _until_ok(self.lines, self.view)
            if self.terminal is not None:
                self.terminal.done = lambda: self.view.state == "done"
        self.real = None                 # retro.oracle.RealRun, once run

    def feed(self, lines) -> None:
        if self.terminal is not None:
            raise UsageError("feed() needs scripted input (inputs is not None)")
        self.typed.extend(lines)

    def run(self, machine):
        """Run it: (``RealOutcome``, T-states, line starts).  A program BASCOM refuses,
        a missing binary or a failed build raise ``SessionError``."""
        from .oracle import run_real_full
        from .real import BuildFailed, MissingBinary

        spec = self.spec
        terminal = self.terminal
        try:
            with terminal if terminal is not None else contextlib.nullcontext():
                r = run_real_full(self.text, spec.dialect, self.lines, devices=machine.bus,
                                  sink=self.sink,
                                  max_tstates=int(spec.max_virtual_seconds * spec.hz),
                                  interactive=terminal, switches=spec.bascom_switches or "",
                                  trace=spec.line_trace)
        except KeyboardInterrupt:
            self.sink.flush()
            events = machine.bus.events      # the run's end is not known: its last IN/OUT
            return (RealOutcome("break", "^C", "interrupted (^C)"),
                    events[-1].tstates if events else 0, [])
        except MissingBinary as exc:
            raise UsageError(str(exc)) from None
        except BuildFailed as exc:
            raise SessionError(f"the real toolchain failed: {exc}", 1) from None
        except ValueError as exc:
            raise UsageError(str(exc)) from None
        self.sink.flush()
        self.real = r
        if r.kind == "refused":
            raise SessionError("the BASCOM compiler refused the program", 1,
                               r.text.splitlines())
        lines = list(r.trace.lines) if r.trace is not None else []
        return self._outcome(r), r.tstates, lines

    def _outcome(self, r) -> RealOutcome:
        seconds = r.tstates / self.spec.hz
        if r.kind == "input":
            return RealOutcome("input", r.message, "scripted input ran out at a key read; "
                               f"the run ends here ({seconds:.6f} virtual s)")
        if r.kind == "budget":
            return RealOutcome("budget", r.message, f"stopped after "
                               f"{self.spec.max_virtual_seconds:g} virtual seconds: "
                               f"{r.message}")
        if r.kind == "hang":
            return RealOutcome("hang", r.message, f"{r.message}; it would wait there until "
                               "the budget (--max-virtual-seconds) ran out")
        if r.kind == "crash":
            return RealOutcome("error", r.message, f"the program stopped: {r.message}")
        if r.kind == "boot":
            return RealOutcome("warmboot", r.message, "the program jumped to 0000H (CP/M "
                               "warm boot); MBASIC has no AXES linked, so a CALL goes to "
                               "the address its variable holds")
        if r.kind == "end" and _warm_boot_from_routine(r):
            return RealOutcome("warmboot", r.message,
                               "a machine routine jumped to 0000H (CP/M warm boot)")
        return RealOutcome("error" if r.kind == "error" else "end", r.message)


def _until_ok(lines, view):
    for line in lines:
        if view.state == "done":
            return
        yield line


_AXES_LAST_WORDS = ("ENTER 0 OR 1", "OUT OF RANGE 1 TO 5", "DRIVING IN BOTH DIRECTIONS")


def _warm_boot_from_routine(r) -> bool:
    """AXES's error paths end the program with their message and CALL CPM (0000H).

    A compiled program's END also ends in 0000H, so the message tells them apart: the
    run's text ends with one of AXES's messages (and its CR LFs).
    """
    return (r.build is not None and "AXES" in r.build.modules
            and r.text.rstrip("\n").endswith(_AXES_LAST_WORDS))
