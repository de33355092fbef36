"""The machine behind CALL: AXES's paths and costs, its error paths, ADC08, the 8255."""

import io
import textwrap

import pytest
from conftest import REPO, run_basic

from retro.basic.console import Console
from retro.machine.adc import volts_to_byte
from retro.machine.computer import Machine
from retro.machine.errors import WarmBoot
from retro.machine.pio8255 import PIO8255


class FakeRun:
    """Just what Machine.call needs of a run: its namespace and the console."""

    def __init__(self):
        self.ns = {}
        self.out = io.StringIO()
        self.con = Console(out=self.out, lines=iter([]))


def _call(m, run, name, *ints):
    keys = tuple(f"v{i}" for i in range(len(ints)))
    return m.call(name, ints, keys, ("int",) * len(ints), run)


@pytest.mark.parametrize("kind", ["hle", "lle"])
@pytest.mark.parametrize("routine,args,before,cost", [
    ("PORTS", (), [], 27),
    ("CLRALL", (), [], 102),
    ("ENABLE", (1,), [], 51),
    ("ENABLE", (0,), [], 51),
    ("AXIS", (1, 1), [], 342),
    ("AXIS", (1, 2), [], 342),
    ("AXIS", (1, 0), [("AXIS", (1, 1))], 273),
])
def test_routine_path_costs(kind, routine, args, before, cost):
    m, run = Machine(kind=kind), FakeRun()
    _call(m, run, "PORTS")
    for name, a in before:
        _call(m, run, name, *a)
    t0 = m.clock.tstates
    _call(m, run, routine, *args)
    assert m.clock.tstates - t0 == cost


def test_out_is_stamped_at_the_end_of_its_instruction():
    m, run = Machine(), FakeRun()
    _call(m, run, "PORTS")             # MVI A,88H (7) + OUT CNTL (10)
    assert m.bus.events[-1].tstates == 17
    m.clock.tstates = 1000
    _call(m, run, "AXIS", 1, 1)        # the OUT PORTB is 332 T after entry (RET follows)
    ev = m.bus.events[-1]
    assert (ev.port, ev.value, ev.tstates) == (0xE5, 0x01, 1332)
    assert m.pio.lines_on() == ["axis1.dir1"]


def _program(tmp_path, text):
    p = tmp_path / "p.bas"
    p.write_text(textwrap.dedent(text))
    return p


@pytest.mark.parametrize("kind", ["hle", "lle"])
@pytest.mark.parametrize("setup,message", [
    # direction >= 3 by a signed compare: 3..130 fail
    ("A% = 1 : D% = 3", "ERROR!!! AXIS DIRECTION OUT OF RANGE, ENTER 0 OR 1\r\n"),
    ("A% = 1 : D% = 130", "ERROR!!! AXIS DIRECTION OUT OF RANGE, ENTER 0 OR 1\r\n"),
    # MESS2 is CR,LF,LF,text,CR,LF,LF; CROUT adds CR,LF
    ("A% = 6 : D% = 1", "\r\n\nERROR!!! AXIS # OUT OF RANGE 1 TO 5\r\n\n\r\n"),
    ("A% = 0 : D% = 1", "\r\n\nERROR!!! AXIS # OUT OF RANGE 1 TO 5\r\n\n\r\n"),
])
def test_axes_error_paths(tmp_path, kind, setup, message):
    p = _program(tmp_path, f"""\
        10 CALL PORTS : CALL CLRALL
        20 {setup} : CALL AXIS(A%, D%)
        30 PRINT "NOT REACHED"
        """)
    status, out = run_basic(p, "bascom", machine=kind)
    assert status == 4                       # CALL CPM: the warm boot ends the program
    assert out == message.replace("\r", "")
    assert "NOT REACHED" not in out


@pytest.mark.parametrize("kind", ["hle", "lle"])
def test_driving_both_directions_names_the_axis_in_hex(tmp_path, kind):
    p = _program(tmp_path, """\
        10 CALL PORTS : CALL CLRALL
        20 A% = 3 : D% = 1 : CALL AXIS(A%, D%)
        30 D% = 2 : CALL AXIS(A%, D%)
        40 PRINT "NOT REACHED"
        """)
    status, out = run_basic(p, "bascom", machine=kind, events=None)
    assert status == 4
    # MESS4, TEMP4 in hex by NMOUT, MESS3, then CROUT
    assert out == "\n\nERROR!!!  AXIS #03 DRIVING IN BOTH DIRECTIONS\n\n\n"


@pytest.mark.parametrize("kind", ["hle", "lle"])
def test_directions_131_to_255_pass_and_drive_port_a(kind):
    m, run = Machine(kind=kind), FakeRun()
    _call(m, run, "PORTS")
    _call(m, run, "AXIS", 2, 200)            # 200 - 3 has its sign bit set: no error
    assert m.pio.lines_on() == ["axis2.dir2"]
    _call(m, run, "AXIS", 2, 0)
    _call(m, run, "AXIS", 258, 1)            # only the low byte: axis 2
    assert m.pio.lines_on() == ["axis2.dir1"]


def test_error_clears_the_ports(tmp_path):
    m, run = Machine(), FakeRun()
    _call(m, run, "PORTS")
    _call(m, run, "AXIS", 1, 1)
    with pytest.raises(WarmBoot, match="jumped to 0000H"):
        _call(m, run, "AXIS", 9, 1)            # axis 9: MESS2, clear the ports, CALL CPM
    assert m.pio.lines_on() == []
    run.con.flush()
    assert "AXIS # OUT OF RANGE 1 TO 5" in run.out.getvalue()


def test_adc08_writes_only_the_low_byte_and_teach_pairs_255(tmp_path):
    """TEACH 3100-3115: the high byte left by the last reading changes the next one."""
    p = _program(tmp_path, """\
        10 AX2% = 2 : E% = 0
        20 CALL ADC08(AX2%, E%) : PRINT E%;
        30 IF E% > 127 THEN E% = E% - 255
        40 IF E% < -127 THEN E% = E% + 255
        50 PRINT E%;
        60 CALL ADC08(AX2%, E%) : PRINT E%;
        70 IF E% > 127 THEN E% = E% - 255
        80 IF E% < -127 THEN E% = E% + 255
        90 PRINT E%
        """)
    # -4.375 V is code -56 = C8H: first reading 200 -> -55 (the -255 quirk);
    # then FFC8H = -56 as read, kept.
    status, out = run_basic(p, "bascom", adc={2: -4.375})
    assert out == " 200 -55 -56 -56 \n\n"
    # +1.25 V is code 16 = 10H: after a negative reading the high byte is FFH,
    # FF10H = -240, and +255 brings it to 15 (not 16).
    p2 = _program(tmp_path, """\
        10 AX2% = 2 : E% = -56
        20 CALL ADC08(AX2%, E%) : PRINT E%;
        30 IF E% < -127 THEN E% = E% + 255
        40 PRINT E%
        """)
    assert run_basic(p2, "bascom", adc={2: 1.25})[1] == "-240  15 \n\n"


def test_volts_to_byte_is_twos_complement_of_plus_minus_10_volts():
    assert volts_to_byte(0.0) == 0
    assert volts_to_byte(10.0) == 0x7F           # clipped at +127
    assert volts_to_byte(-10.0) == 0x80
    assert volts_to_byte(-0.078125) == 0xFF


def test_pio_mode_word_88h():
    pio = PIO8255()
    pio.write(0xE4, 0xFF, 0)
    assert pio.lines_on() == []                  # all inputs before the mode word
    pio.write(0xE7, 0x88, 1)
    pio.write(0xE4, 0x01, 2)
    pio.write(0xE6, 0xF1, 3)                     # upper C is input: only bit 0 drives
    assert pio.lines_on() == ["axis1.dir2", "enable"]
    pio.write(0xE7, 0x88, 4)                     # a mode word clears the latches
    assert pio.lines_on() == []


def test_teach_starts_and_its_motion_loop_is_stopped_by_the_budget(tmp_path, capsys):
    answers = tmp_path / "teach.in"
    answers.write_text("YES\nNO\n1\n")
    status, out = run_basic(REPO / "basic_src" / "TEACH.BAS", "bascom", answers,
                            max_virtual_seconds=5, adc={1: 0, 2: 0, 3: 0})
    assert out.startswith("DO YOU WANT THE SAVED ROUTINE\n? YES\n"
                          "DO YOU WANT THE HORIZONTAL CONTROL REMOVED\n? NO\n"
                          "HOW MANY TIMES DO YOU WANT THE ROUTINE RUN\n? 1\n")
    assert status == 3
    assert "Break in" in capsys.readouterr().err


def test_the_machine_owns_the_clock_and_a_run_counts_on_it():
    from retro.basic import Console, Run, compile_program, parse_program
    from retro.machine.clock import Clock

    m = Machine(clock_hz=1_000_000)
    m.clock.advance(500)                      # time passed before the program started
    compiled = compile_program(parse_program("10 CALL PORTS\n20 X = 1\n"), "bascom")
    run = Run(compiled, "bascom", Console(out=io.StringIO(), lines=iter([])), machine=m)
    # the run starts with BRUN's start-up before its first line (retro/basic/startup.py)
    assert compiled.startup > 0
    assert run.tstates == m.clock.tstates == 500 + compiled.startup
    run.run()
    assert run.tstates == m.clock.tstates > 500 + 27
    assert m.bus.events[0].tstates > 500      # PORTS' OUT, on the same count
    assert m.clock.seconds() == m.clock.tstates / 1e6
    with pytest.raises(ValueError, match="above 0 Hz"):
        Clock(0)


@pytest.mark.parametrize("dialect, out", [("bascom", "\nType Mismatch at address 403F\n\n"),
                                          ("mbasic", "Type mismatch in 20\n")])
def test_a_string_passed_to_a_routine_is_the_dialects_type_mismatch(tmp_path, dialect, out):
    """The machine refuses a string argument (MachineFault TM); the run reports it as the
    dialect does, through the compiled code's direct CALL (runtime.Run._caller)."""
    prog = tmp_path / "s.bas"
    prog.write_text('10 A$="X"\n20 CALL AXIS(A$, B%)\n30 PRINT "NO"\n')
    status, text = run_basic(prog, dialect)
    assert (status, text) == (1, out)
