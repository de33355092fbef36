"""A program that names only the plain things (10 END, PRINT "HI", A=1, STOP) runs
without importing the cost model (retro/basic/runtime.py's _PLAIN), and gives the same
output, outcome and T-states as with the whole namespace."""

import subprocess
import sys

import pytest
from conftest import REPO

from retro.basic import runtime
from retro.session import RunSpec, Session

PLAIN = ["10 END\n", '10 PRINT "HELLO"\n', "10 A=1\n20 END\n", "10 REM\n20 STOP\n",
         "10 GOTO 20\n20 END\n", '10 PRINT "A";\n20 PRINT "B"\n30 GOTO 10\n']


def _run(source, dialect):
    s = Session(RunSpec(source, dialect=dialect, plant="none", max_virtual_seconds=0.05))
    r = s.run()
    return r.stdout, r.outcome.how, r.outcome.line, r.tstates


@pytest.mark.parametrize("dialect", ["bascom", "mbasic"])
@pytest.mark.parametrize("source", PLAIN)
def test_a_plain_program_runs_the_same_without_the_cost_model(source, dialect, monkeypatch):
    lean = _run(source, dialect)
    monkeypatch.setattr(runtime, "_PLAIN", frozenset())     # every program the whole way
    assert _run(source, dialect) == lean


def test_ten_end_imports_no_cost_module(tmp_path):
    prog = tmp_path / "end.bas"
    prog.write_text("10 END\n")
    probe = ("import sys; from retro import cli; cli.main(['run', sys.argv[1], '--plant', "
             "'none']); print(sorted(m for m in sys.modules if m.endswith('cost') "
             "or m.endswith('dmathb')))")
    env = {"RETRO_CACHE_DIR": str(tmp_path / "c"), "PATH": "/usr/bin:/bin",
           "PYTHONPATH": str(REPO)}
    outs = [subprocess.run([sys.executable, "-c", probe, str(prog)], capture_output=True,
                           text=True, cwd=REPO, env=env, timeout=120).stdout
            for _ in range(2)]              # compiled, then from the cache
    assert outs[1].strip() == "[]", outs
