"""Outputs of the real MBASIC 5.21 and BASCOM 5.30a for the corpus in tests/corpus.

For each ``NAME.bas`` (and its ``NAME.in``, typed lines) this runs the real binaries
from ``RETRO_BINARIES`` under the PyPI ``cpm80`` CP/M 2.2 emulator, the same way the
ground truth of ``../shared/conformance`` was made (``../shared/binaries/README.md``):
``MBASIC P``; ``BASCOM =P`` (plus the switches in ``NAME.switches``, e.g. ``/E/X``),
``L80 P,P/N/E``, ``P``.  It writes ``NAME.mbasic.out`` and
``NAME.bascom.out`` (the compiled program's console output; when the compiler refused
the program, ``NAME.bascom.out`` holds the compiler's report and
``NAME.bascom.status`` says ``refused``), stripped as the conformance README says.

Not part of retro and not needed by its tests: ``pip install cpm80==1.3.0`` and set
``RETRO_BINARIES`` to run it.  The binaries are Microsoft's and are never copied into
the repository; only their console output is stored.

    python tools/corpus_oracle.py tests/corpus/*.bas      # (re)make the outputs
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

TIMEOUT_S = 60          # a run still going after this (a hang) is stored as such


class _Keys:
    """Typed lines, each ended with CR; None (the run stops) when they are used up."""

    def __init__(self, lines):
        self.text = "".join(line + "\r" for line in lines)
        self.i = 0

    def input(self):
        if self.i >= len(self.text):
            return None
        self.i += 1
        return ord(self.text[self.i - 1])

    def ready(self):
        return False


class _Screen:
    def __init__(self):
        self.data = bytearray()

    def output(self, c):
        self.data.append(c & 0xFF)


BIOS = 0xE600           # cpm80's BIOS jump table
BODIES = 0xFF00         # our BIOS routine bodies (one RET each)


def _machine_class():
    """cpm80's machine with a BIOS table of real JMPs to routine bodies.

    cpm80 puts a trapped RET at each BIOS vector; MBASIC and the BASCOM runtime read
    the JMP targets out of the table and call them directly, so each vector here is a
    JMP to a body (a RET) where the trap sits."""
    import cpm80

    class Machine(cpm80.I8080CPMMachine):
        def on_boot(self):
            names = ("boot", "wboot", "const", "conin", "conout", "list", "punch",
                     "reader", "home", "seldsk", "settrk", "setsec", "setdma", "read",
                     "write", "listst", "sectran")
            self._bodies = {}
            for i, name in enumerate(names):
                body = BODIES + i
                self._bodies[body] = getattr(self, "on_" + name)
                self.set_breakpoint(body)
            super().on_boot()

        def on_wboot(self):
            super().on_wboot()
            self._jumps()

        def _jumps(self):
            for i, body in enumerate(sorted(self._bodies)):
                addr = BIOS + 3 * i
                self.clear_breakpoint(addr)
                self.set_memory_block(addr, bytes([0xC3, body & 0xFF, body >> 8]))
                self.set_memory_block(body, b"\xC9")

        def on_breakpoint(self):
            handler = self._bodies.get(self.pc)
            if handler is not None:
                handler()
            else:
                super().on_breakpoint()
    return Machine


def _session(folder: Path, lines: list[str]) -> bytes:
    """Console bytes of one CP/M session typing ``lines`` at A> and to the program."""
    import cpm80

    screen = _Screen()
    drive = cpm80.HostDrive(folder)
    m = _machine_class()(drives=[drive], console_reader=_Keys(lines),
                         console_writer=screen)
    try:
        m.run()
    finally:
        drive.flush_files()
    return bytes(screen.data)


def _child(args):
    """In a child process: run one session, console bytes to stdout."""
    folder, *lines = args
    sys.stdout.buffer.write(_session(Path(folder), lines))


def session(folder: Path, lines: list[str]) -> tuple[bytes, bool]:
    """(console bytes, finished) of a session in a child process with a time limit."""
    out = folder / ".console"
    with open(out, "wb") as f:
        proc = subprocess.Popen([sys.executable, __file__, "--child", str(folder), *lines],
                                stdout=f)
        try:
            proc.wait(TIMEOUT_S)
            done = True
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            done = False
    return out.read_bytes(), done


def _crlf(data: bytes) -> str:
    return data.replace(b"\r\n", b"\n").decode("latin-1")


def strip_mbasic(data: bytes) -> str:
    m = re.search(rb"\d+ Bytes free\r\n", data)
    body = data[m.end():] if m else data
    text = _crlf(body)
    # everything from the first line that is exactly "Ok"
    k = re.search(r"(?m)^Ok$", text)
    return text[:k.start()] if k else text


def strip_bascom(data: bytes) -> str:
    k = data.find(b"A>P\r")
    body = data[k:]
    body = body[body.find(b"\n") + 1:]
    if body.endswith(b"\r\nA>"):
        body = body[:-4]
    elif body.endswith(b"A>"):
        body = body[:-2]
    return _crlf(body)


def compile_report(data: bytes) -> str:
    k = data.find(b"A>BASCOM =P")
    body = data[k:]
    body = body[body.find(b"\n") + 1:]
    j = body.rfind(b"A>")
    return _crlf(body[:j] if j >= 0 else body)


def _steps(folder: Path, typed: list[str], switches: str, dialect: str) -> dict:
    """Every session of one dialect of one case, in this process: MBASIC; or BASCOM,
    L80 and the program."""
    if dialect == "mbasic":
        return {"mbasic": strip_mbasic(_session(folder, ["MBASIC P", *typed]))}
    report = compile_report(_session(folder, ["BASCOM =P" + switches, "exit"]))
    if not re.search(r"\b00000 Fatal Error", report):
        return {"bascom": report, "bascom_status": "refused"}
    _session(folder, ["L80 P,P/N/E", "exit"])
    if not (folder / "P.COM").exists():
        return {"bascom": report, "bascom_status": "not linked"}
    data = _session(folder, ["P", *typed])
    return {"bascom": strip_bascom(data),
            "bascom_status": "crashed" if b"CP/M vers 2.2" in data[20:] else "ran"}


def _folder(tmp: str, source: bytes, binaries: Path) -> Path:
    folder = Path(tmp)
    (folder / "P.BAS").write_bytes(source)
    for name in ("MBASIC.COM", "BASCOM.COM", "BASLIB.REL", "BRUN.COM", "L80.COM",
                 "BCLOAD"):
        shutil.copy(binaries / name, folder / name)
    return folder


def run_case(bas: Path, binaries: Path) -> dict:
    """The case's outputs, from child processes (a hung program is stopped).

    Each dialect starts from a fresh folder: cpm80's HostDrive writes a file made or
    renamed in a session to the host folder but never removes one that was deleted or
    renamed, so files the MBASIC run left (both names of a NAME, a KILLed file) would
    be on the disk the compiled program sees (file_kill_name once printed ``File
    Already Exists`` at NAME for that alone)."""
    import json

    inp = bas.with_suffix(".in")
    typed = inp.read_text(encoding="latin-1").splitlines() if inp.exists() else []
    sw = bas.with_suffix(".switches")
    switches = sw.read_text().strip() if sw.exists() else ""
    source = bas.read_bytes().replace(b"\r\n", b"\n").replace(b"\n", b"\r\n") + b"\x1a"
    result = {}
    for dialect in ("mbasic", "bascom"):
        with tempfile.TemporaryDirectory() as tmp:
            folder = _folder(tmp, source, binaries)
            proc = subprocess.run([sys.executable, __file__, "--child-case", tmp, dialect,
                                   switches, *typed], capture_output=True, timeout=None)
            if proc.returncode == 0:
                result.update(json.loads(proc.stdout))
            elif dialect == "mbasic":      # a hang: the child was stopped
                data, done = session(folder, ["MBASIC P", *typed])
                result["mbasic"] = strip_mbasic(data) + ("" if done else "\n[hung]\n")
            else:                          # run the steps one by one to see which hung
                data, _ = session(folder, ["BASCOM =P" + switches, "exit"])
                report = compile_report(data)
                if not re.search(r"\b00000 Fatal Error", report):
                    result.update(bascom=report, bascom_status="refused")
                    continue
                session(folder, ["L80 P,P/N/E", "exit"])
                data, done = session(folder, ["P", *typed])
                result["bascom"] = strip_bascom(data) + ("" if done else "\n[hung]\n")
                result["bascom_status"] = "ran" if done else "hung"
    return result


def main(argv: list[str]) -> int:
    if argv[:1] == ["--child"]:
        _child(argv[1:])
        return 0
    if argv[:1] == ["--child-case"]:
        import json
        import signal
        signal.alarm(TIMEOUT_S)          # a hang ends the child; the parent retries
        folder, dialect, switches, *typed = argv[1:]
        sys.stdout.write(json.dumps(_steps(Path(folder), typed, switches, dialect)))
        return 0
    binaries = Path(os.environ.get("RETRO_BINARIES", ""))
    if not (binaries / "MBASIC.COM").exists():
        print("corpus_oracle: set RETRO_BINARIES to the folder of the real binaries",
              file=sys.stderr)
        return 2
    for name in argv:
        bas = Path(name)
        r = run_case(bas, binaries)
        bas.with_suffix(".mbasic.out").write_bytes(r["mbasic"].encode("latin-1"))
        bas.with_suffix(".bascom.out").write_bytes(r["bascom"].encode("latin-1"))
        status = bas.with_suffix(".bascom.status")
        if r["bascom_status"] != "ran":
            status.write_text(r["bascom_status"] + "\n")
        elif status.exists():
            status.unlink()
        print(f"{bas.stem}: bascom {r['bascom_status']}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
