"""The command line fuzzed: random options and values for ``retro run``, ``cpm``, ``asm``,
``shape`` and ``figures``, random programs and typed input.  Whatever the command line,
retro answers with a usage error (one ``retro:`` line, status 2) or a run with one of
the README's statuses -- never a traceback, never an internal error (status 70).

Each example is kept cheap: every run ends with a small virtual-time budget appended
(argparse keeps the last value; every earlier one is still checked), and ``figures``
stops after its checks (its runs are tested in test_figures_cli.py).

    RETRO_CLI_FUZZ_EXAMPLES=10000 python -m pytest -q tests/test_fuzz_cli.py -s

prints how many command lines were tried; CI runs the default, 150 per command.
"""

import contextlib
import io
import os
import sys
from collections import Counter

import pytest
from conftest import REPO
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from retro import cli

EXAMPLES = int(os.environ.get("RETRO_CLI_FUZZ_EXAMPLES", "150"))
STATUSES = {0, 1, 2, 3, 4, 5, 130}
TALLY: Counter = Counter()

PROGRAMS = [
    '10 PRINT "HI"\n20 END\n',
    "10 INPUT A\n20 PRINT A*2\n30 GOTO 10\n",
    '10 INPUT "NAME";A$\n20 PRINT A$;LEN(A$)\n30 GOTO 10\n',
    "10 LINE INPUT L$\n20 PRINT L$\n",
    "10 OUT 231,128\n20 OUT 228,1\n30 OUT 228,0\n40 GOTO 20\n",
    "10 CALL PORTS\n20 CALL CLRALL\n30 E%=1\n40 CALL ENABLE(E%)\n50 A%=1\n60 D%=1\n"
    "70 CALL AXIS(A%,D%)\n80 GOTO 80\n",
    "10 C%=1\n20 CALL ADC08(C%,X%)\n30 PRINT X%\n40 GOTO 20\n",
    '10 PRINT "PLACE ROBOT IN POSITION"\n20 INPUT Z\n30 C%=1\n40 CALL ADC08(C%,X%)\n'
    "50 PRINT X%\n60 GOTO 10\n",
    "10 STOP\n", "10 PRINT 1/0\n20 X%=40000\n", "PRINT 1\n", "10 FOR I=1 TO 10\n",
    "10 GOSUB 100\n", "", "10 RANDOMIZE\n20 PRINT RND(1)\n", "10 A(11)=1\n",
    "10 CALL NOSUCH\n", "10 DIM A(5)\n20 READ X\n30 DATA 1\n40 READ Y\n",
    "10 PRINT USING \"##.##\";3.14159\n", "10 WIDTH 20\n20 PRINT STRING$(50,65)\n",
]
LINES = ["1", "1,100", "3.516,34.34", "YES", "NO", "0", "", "abc", "99999999999", "\x03",
         "A\x03B", "!where", "!help", "!wait 0.5", "!wait 1e9", "!wait -1", "!wait nan",
         "!pose axis1=60", "!pose axis1=60 speed=1e-9", "!pose axis2=200",
         "!pose axis1=70 speed=1e9", "!pose axis1=61 settle=1e9", "!pose pot1=300", "!bogus",
         "\x00", "é", "1" * 300]
NUMBERS = ["0", "-5", "-1", "1", "2.5", "1e-9", "1e308", "nan", "inf", "-inf", "abc", "",
           "0x10", "1_000", "3600", "2407000", "1e6", "0.1", "5", " 7 "]


def _numbers(*good):
    """Half the time one of ``good`` (values that run), else anything."""
    anything = st.one_of(st.sampled_from(NUMBERS), st.integers(-10**7, 10**13).map(str),
                         st.floats(allow_nan=True, allow_infinity=True).map(repr),
                         st.text(max_size=5))
    return st.one_of(st.sampled_from(good), anything) if good else anything


@pytest.fixture(scope="module")
def place(tmp_path_factory):
    """A folder of files the fuzzed command lines point at."""
    d = tmp_path_factory.mktemp("fuzz")
    (d / "answers.txt").write_text("1,100\nYES\nNO\n1\n")
    (d / "poses.txt").write_text("p1: axis1=60 axis2=100 axis3=40\np1 speed=400\n")
    (d / "bad_poses.txt").write_text("p1: axis9=1\n")
    (d / "bench.csv").write_text("seconds,channel,volts\n0,2,-1.5\n0.01,2,1\n")
    (d / "bad_bench.csv").write_text("0,9,1\nx,y\n")
    (d / "binary.bin").write_bytes(bytes(range(256)))
    (d / "folder").mkdir()
    (d / "a.mac").write_text("\tORG 100H\nSTART:\tMVI A,1\n\tOUT 0E4H\n\tJMP 0\n\tEND START\n")
    (d / "bad.mac").write_text("\tFOO BAR\n\tMVI Q,1\n")
    (d / "t.com").write_bytes(bytes([0x3E, 0x41, 0x5F, 0x0E, 2, 0xCD, 5, 0, 0xC3, 0, 0]))
    (d / "spin.com").write_bytes(bytes([0xC3, 0, 1]))
    os.environ["RETRO_CACHE_DIR"] = "off"          # no cache files for random programs
    os.environ["RETRO_REAL_CACHE"] = "off"
    return d


def _paths(place, kind):
    """File names of one kind: some right, some wrong."""
    wrong = [str(place / "missing.xyz"), str(place / "folder"), str(place / "nofolder" / "x.csv"),
             str(place / "answers.txt" / "x"), ""]
    right = {"in": ["answers.txt", "poses.txt", "bad_poses.txt", "bench.csv", "bad_bench.csv",
                    "binary.bin"],
             "out": ["out.csv", "out.vcd", "out.png", "out.svg", "out.html", "out.foo", "out"],
             "dir": ["figs", "folder"]}[kind]
    return st.sampled_from([str(place / r) for r in right] + wrong)


def _options(table):
    """A list of (flag, value) pairs from ``table`` (flag -> value strategy or None)."""
    flags = sorted(table)
    return st.lists(st.sampled_from(flags), max_size=4).flatmap(
        lambda chosen: st.tuples(*[
            st.just([f]) if table[f] is None else table[f].map(lambda v, f=f: [f, v])
            for f in chosen]))


def _flatten(pairs):
    return [x for p in pairs for x in p]


def _machine_table(place):
    return {
        "--clock-hz": _numbers("2407000", "2e6", "4e6"),
        "--plant": st.sampled_from(["dino", "none", "x"]),
        "--plant-config": _paths(place, "in"),
        "--pose": st.sampled_from(["axis2=107.4,axis3=109.8", "axis1=60", "axis9=1",
                                   "axis2=200", "axis1=nan", "bogus", ""]),
        "--seed": _numbers("0", "1", "12345"), "--chart": _paths(place, "out"),
        "--csv": _paths(place, "out"),
        "--sample-ms": _numbers("5", "1", "20"), "--chart-tail": _numbers("0", "0.5"),
        "--adc": st.sampled_from(["2=-1.5", "1=0", "9=1", "2=nan", "x", "3=1e9"]),
        "--adc-script": _paths(place, "in"), "--vcd": _paths(place, "out"),
        "--events": _paths(place, "out"),
        "--max-virtual-seconds": _numbers("0.01", "1"),
    }


def _run_argv(place):
    table = dict(_machine_table(place))
    table.update({
        "--input": _paths(place, "in"), "--dialect": st.sampled_from(["bascom", "mbasic", "gw"]),
        "--machine": st.sampled_from(["hle", "lle", "x"]), "--poses": _paths(place, "in"),
        "--html": _paths(place, "out"),
        "--bascom-switches": st.sampled_from(["/E", "/X", "/D", "/Q", ""]),
    })
    return st.tuples(_options(table), st.sampled_from(["0.002", "0.02", "0.05"])).map(
        lambda t: ["run", str(place / "prog.bas"), *_flatten(t[0]),
                   "--max-virtual-seconds", t[1], "--chart-tail", "0.05"])


def _cpm_argv(place):
    table = dict(_machine_table(place))
    table.update({"--input": _paths(place, "in"), "--call-cost": _numbers("0", "10"),
                  "--max-tstates": _numbers("1000", "50000"), "--raw": None,
                  "--drive": _paths(place, "dir"),
                  "--do": st.sampled_from(["T", "SPIN", "NOSUCH", "DIR", ""])})
    program = st.sampled_from([str(place / "t.com"), str(place / "spin.com"),
                               str(place / "missing.com"), str(place / "a.mac"), None])
    return st.tuples(program, _options(table)).map(
        lambda t: ["cpm", *([t[0]] if t[0] else []), *_flatten(t[1]),
                   "--max-tstates", "20000", "--chart-tail", "0.05", "--plant", "none"])


def _asm_argv(place):
    table = {"--org": st.sampled_from(["0", "100H", "0x100", "65536", "-1", "ZZ", "1E"]),
             "--listing": st.sampled_from(["-"]) | _paths(place, "out"), "--symbols": None,
             "-o": _paths(place, "out")}
    source = st.sampled_from([str(place / n) for n in ("a.mac", "bad.mac", "binary.bin",
                                                       "missing.mac", "folder")]
                             + [str(REPO / "asm_src" / "AXES.MAC")])
    return st.tuples(source, _options(table)).map(lambda t: ["asm", t[0], *_flatten(t[1])])


def _shape_argv(place):
    table = {"--zeta": _numbers() | st.sampled_from(["0.1", "0.162", "0.3", "0.99"]),
             "--wn": _numbers() | st.sampled_from(["8.236", "5.86", "0.5", "100"]),
             "--shaper": st.sampled_from(["umzv", "umzvd", "zv", "zvd", "ei", "posicast"]),
             "--loop-ms": _numbers("1.2", "0.5"), "--clock-hz": _numbers("2e6"),
             "--vtol": _numbers("0.05", "0.2"),
             "--monte-carlo": st.sampled_from(["0", "50", "-5", "1e3", "x"]),
             "--wn-spread": _numbers("0.1"), "--zeta-spread": _numbers("0.02"),
             "--workers": st.sampled_from(["0", "1", "65", "x"]),
             "--plot": _paths(place, "out"),
             "--map": st.sampled_from([str(place / "m.foo"), str(place / "nofolder/m.png")])}
    # a real run needs a mode: --zeta and --wn come first, and may be overridden
    return _options(table).map(lambda pairs: ["shape", "--zeta", "0.1", "--wn", "8",
                                              *_flatten(pairs)])


def _figures_argv(place):
    table = {"--out": _paths(place, "dir") | _paths(place, "out"),
             "--only": st.sampled_from(["4.1", "4.1,7-adaptive", "6.2", "9.9", "", ",", "x"]),
             "--format": st.sampled_from(["png", "svg", "pdf"]), "--jobs": _numbers("1", "2")}
    return _options(table).map(lambda pairs: ["figures", *_flatten(pairs)])


def _call(argv, stdin_text, monkeypatch):
    """retro's exit status for argv; a traceback fails the test."""
    import retro.report.cli as figures_cli

    # figures: the checks and the output folder, not the hour of work behind them
    monkeypatch.setattr(figures_cli, "cmd_figures", lambda args: 0)
    monkeypatch.setattr(sys, "stdin", io.StringIO(stdin_text))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = cli.main(argv)
        except SystemExit as exc:               # argparse: a usage error, or --help
            status = exc.code
    assert status in STATUSES, (argv, status, err.getvalue()[-2000:])
    assert "Traceback" not in err.getvalue(), (argv, err.getvalue()[-2000:])
    if status == 2:
        assert err.getvalue().startswith("retro") or "usage:" in err.getvalue(), argv
    TALLY[argv[0], status] += 1
    return status


FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.function_scoped_fixture])


@FUZZ
@given(data=st.data())
def test_run(place, monkeypatch, data):
    text = data.draw(st.sampled_from(PROGRAMS) | st.lists(st.sampled_from(PROGRAMS),
                                                          max_size=3).map("".join))
    (place / "prog.bas").write_text(text, encoding="latin-1")
    typed = data.draw(st.lists(st.sampled_from(LINES) | st.text(max_size=8), max_size=6))
    _call(data.draw(_run_argv(place)), "\n".join(typed) + "\n", monkeypatch)


@FUZZ
@given(data=st.data())
def test_cpm(place, monkeypatch, data):
    typed = data.draw(st.lists(st.sampled_from(LINES), max_size=3))
    _call(data.draw(_cpm_argv(place)), "\n".join(typed), monkeypatch)


@FUZZ
@given(data=st.data())
def test_asm(place, monkeypatch, data):
    _call(data.draw(_asm_argv(place)), "", monkeypatch)


@FUZZ
@given(data=st.data())
def test_shape(place, monkeypatch, data):
    _call(data.draw(_shape_argv(place)), "", monkeypatch)


@FUZZ
@given(data=st.data())
def test_figures(place, monkeypatch, data):
    _call(data.draw(_figures_argv(place)), "", monkeypatch)


def test_zz_report_the_count():
    """How many command lines were tried, by command and status (shown with -s)."""
    total = sum(TALLY.values())
    print(f"\nfuzzed command lines: {total}; tracebacks: 0; by (command, status): "
          f"{dict(sorted(TALLY.items()))}")
    assert total == 0 or total >= EXAMPLES
