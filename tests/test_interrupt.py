"""^C (a real SIGINT to a real ``retro run``), closed and slow input, and recordings that
are written however a run ends."""

import os
import re
import select
import signal
import subprocess
import sys
import time

import pytest
from conftest import REPO

from retro import cli

TRIDENT2 = REPO / "basic_src" / "TRIDENT2.BAS"
SPIN = """\
10 PRINT "GO"
20 OUT 231,128
30 OUT 228,1
40 OUT 228,0
50 GOTO 30
"""


def _sigint_default():
    # a shell's background job starts with SIGINT ignored, and so would the child (the
    # suite run as `.ci/run &` then saw the ^C tests hang): the child gets ^C as a
    # terminal's foreground program does
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _start(*args, stdin=subprocess.PIPE):
    env = dict(os.environ, PYTHONPATH=str(REPO))
    return subprocess.Popen([sys.executable, "-m", "retro.cli", *map(str, args)], stdin=stdin,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, cwd=REPO,
                            preexec_fn=_sigint_default)


def _read_until(proc, marker: bytes, timeout=120) -> bytes:
    seen = b""
    deadline = time.time() + timeout
    while marker not in seen:
        assert time.time() < deadline, f"no {marker!r} in {seen!r}"
        if select.select([proc.stdout], [], [], 0.2)[0]:
            chunk = os.read(proc.stdout.fileno(), 4096)
            assert chunk, f"the output ended before {marker!r}: {seen!r}"
            seen += chunk
    return seen


def _interrupt(proc, seen: bytes):
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    return proc.returncode, (seen + out).decode("latin-1"), err.decode("latin-1")


@pytest.mark.parametrize("dialect", ["bascom", "mbasic"])
def test_ctrl_c_in_a_running_program_breaks_and_keeps_every_recording(tmp_path, dialect):
    prog = tmp_path / "spin.bas"
    prog.write_text(SPIN)
    rec = {k: tmp_path / f"spin.{k}" for k in ("csv", "vcd", "png")}
    events = tmp_path / "events.csv"
    proc = _start("run", prog, "--dialect", dialect, "--events", events, "--vcd", rec["vcd"],
                  "--csv", rec["csv"], "--chart", rec["png"], stdin=subprocess.DEVNULL)
    seen = _read_until(proc, b"GO\n")
    time.sleep(1.5)                                   # the loop runs a while
    status, out, err = _interrupt(proc, seen)
    assert status == 130
    assert "Traceback" not in err
    assert err.startswith("retro: ^C: Break in ") and "interrupted after" in err
    if dialect == "mbasic":                           # CTRLPT's ^C, then STPEND's message
        assert re.fullmatch(r"GO\n\^C\nBreak in (30|40|50)\n", out), out
    else:                                             # BRUN: as its STOP
        assert re.fullmatch(r"GO\n\^C\n\nSTOP at address [0-9A-F]{4}\n\n", out), out
    rows = events.read_text().splitlines()
    assert len(rows) > 100 and rows[-1].split(",")[2] == "OUT"
    assert rec["vcd"].read_text().count("\n") > 100
    assert rec["csv"].read_text().count("\n") > 100   # the arm sampled up to the break
    assert rec["png"].read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("dialect, tail", [
    ("mbasic", "? ^C\nBreak in 116\n"),
    ("bascom", "? ^C\n\nSTOP at address "),
])
def test_ctrl_c_at_an_input_waiting_on_a_pipe(tmp_path, dialect, tail):
    events = tmp_path / "e.csv"
    proc = _start("run", TRIDENT2, "--dialect", dialect, "--plant", "none", "--events", events)
    seen = _read_until(proc, b"? ")                   # the prompt at once, the pipe still open
    status, out, err = _interrupt(proc, seen)
    assert status == 130 and "Traceback" not in err
    assert tail in out and out.startswith("INPUT 2*ZETA*WN, WN^2\n")
    assert err.startswith("retro: ^C: Break in 116")
    assert events.exists()


def test_a_typed_ctrl_c_line_is_a_break_as_in_the_real_binaries(tmp_path, capsys):
    """What the real MBASIC 5.21 and BRUN 5.30 print for ^C typed at an INPUT (asked with
    ``retro oracle``): MBASIC ``Break in 20``; BASCOM a blank line, ``STOP at address``."""
    prog = tmp_path / "brk.bas"
    prog.write_text('10 PRINT "HELLO"\n20 INPUT A\n30 PRINT A\n40 END\n')
    typed = tmp_path / "brk.in"
    typed.write_text("\x03\n")
    assert cli.main(["run", str(prog), "--plant", "none", "--dialect", "mbasic",
                     "--input", str(typed)]) == 130
    assert capsys.readouterr().out == "HELLO\n? ^C\nBreak in 20\n"
    assert cli.main(["run", str(prog), "--plant", "none", "--input", str(typed)]) == 130
    out = capsys.readouterr().out
    assert re.fullmatch(r"HELLO\n\? \^C\n\nSTOP at address [0-9A-F]{4}\n\n", out), out


def test_slow_piped_input_is_read_when_the_program_asks(tmp_path):
    """(sleep; echo 1,100) | retro run TRIDENT2.BAS: the prompt comes before the line."""
    proc = _start("run", TRIDENT2, "--plant", "none")
    t0 = time.time()
    seen = _read_until(proc, b"? ")
    time.sleep(1.0)
    proc.stdin.write(b"1,100\n")
    proc.stdin.flush()
    out, err = proc.communicate(timeout=120)        # and closes stdin: the end of input
    assert seen == b"INPUT 2*ZETA*WN, WN^2\n? "
    assert time.time() - t0 > 1.0
    assert (seen + out).decode().startswith("INPUT 2*ZETA*WN, WN^2\n? 1,100\nYMAG =")
    assert proc.returncode == 0 and "line 116" in err.decode()


def test_closed_stdin_is_the_end_of_the_input():
    proc = _start("run", TRIDENT2, "--plant", "none", stdin=subprocess.DEVNULL)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0 and b"Traceback" not in err
    env = dict(os.environ, PYTHONPATH=str(REPO))      # stdin not open at all (<&-)
    r = subprocess.run(f"{sys.executable} -m retro.cli run {TRIDENT2} --plant none <&-",
                       shell=True, capture_output=True, env=env, cwd=REPO, timeout=120)
    assert r.returncode == 0 and b"Traceback" not in r.stderr
    assert r.stdout == b"INPUT 2*ZETA*WN, WN^2\n? "
    assert b"the input ran out at the INPUT in line 116" in r.stderr


@pytest.mark.parametrize("program, status", [
    ("10 OUT 231,128\n20 OUT 228,1\n30 GOTO 20\n", 3),              # the budget
    ("10 OUT 231,128\n20 OUT 228,1\n30 PRINT 1/0\n40 X%=40000\n", 1),   # an error
])
def test_every_ending_writes_the_recordings(tmp_path, capsys, program, status):
    prog = tmp_path / "p.bas"
    prog.write_text(program)
    events, vcd = tmp_path / "e.csv", tmp_path / "v.vcd"
    assert cli.main(["run", str(prog), "--plant", "none", "--dialect", "mbasic",
                     "--max-virtual-seconds", "0.05", "--events", str(events),
                     "--vcd", str(vcd)]) == status
    assert events.read_text().splitlines()[1].split(",")[2:4] == ["OUT", "0xE7"]
    assert vcd.read_text().startswith("$")


@pytest.mark.skipif(not hasattr(os, "fork"), reason="needs a pseudo-terminal")
def test_ctrl_c_typed_at_a_terminal_is_shown_once():
    from terminal import Terminal

    term = Terminal("run", TRIDENT2, "--dialect", "mbasic", "--plant", "none")
    term.read_until(b"? ", 60)
    term.type(b"\x03")                               # the terminal turns it into SIGINT
    term.read_for(3)
    code = term.wait()
    text = term.text
    assert code == 130
    assert "? ^C\nBreak in 116\n" in text and "^C^C" not in text
    assert "\nretro: ^C: Break in 116" in text        # retro's line on a fresh line


@pytest.mark.skipif(not hasattr(os, "fork"), reason="needs a pseudo-terminal")
def test_with_stdout_redirected_at_a_terminal_the_prompt_appears(tmp_path):
    from terminal import Terminal

    transcript = tmp_path / "out.txt"      # retro run TRIDENT2.BAS > out.txt, at a terminal
    term = Terminal("run", TRIDENT2, "--plant", "none", stdout_to=transcript)
    term.read_until(b"? ", 60)
    assert term.seen.replace(b"\r\n", b"\n") == b"INPUT 2*ZETA*WN, WN^2\n? "   # at once
    term.type(b"1,100\r")
    term.read_for(2)
    term.type(b"\x04")                               # ^D: the end of the input
    term.read_for(2)
    code = term.wait()
    assert code == 0
    out = transcript.read_text()
    assert out.startswith("INPUT 2*ZETA*WN, WN^2\n? 1,100\nYMAG =")    # the typed line kept
    assert "\nretro: the input ran out" in term.text


def test_a_ctrl_c_while_the_arm_is_built_waits_until_it_is_built():
    """The default arm is built at the first OUT (importing numpy): a ^C then must not
    leave a half-built arm (or a half-imported numpy) to the recordings that follow."""
    import os

    from retro.machine.plantlink import LazyArm

    class Built:
        value = 42

    def build():
        os.kill(os.getpid(), signal.SIGINT)           # ^C in the middle of the build
        time.sleep(0.05)
        return Built()

    arm = LazyArm(build)
    with pytest.raises(KeyboardInterrupt):
        arm.value  # noqa: B018  (reading the property is what is tested)
    assert arm.built and arm.value == 42
