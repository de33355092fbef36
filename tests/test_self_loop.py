"""A block that jumps to its own start (an empty FOR's NEXT, a delay loop, an IF that
goes back to its own line) loops in place (retro/basic/emitter.py): the same output,
outcome, T-states and line trace as through the runner, pass by pass."""

import pytest

from retro.basic import emitter
from retro.session import RunSpec, Session

PROGRAMS = [
    "10 FOR I=1 TO 3000: NEXT I\n20 PRINT I\n",
    "10 FOR J=1 TO 3: FOR K=1 TO 40: NEXT K: PRINT J;K: NEXT J\n",
    "10 FOR I=10 TO 1 STEP -0.5: NEXT I: PRINT I\n20 FOR I%=1 TO 300: NEXT: PRINT I%\n",
    "10 I=0\n20 I=I+1: IF I<500 THEN 20\n30 PRINT I\n",
    "10 FOR D#=1 TO 50: NEXT D#: PRINT D#\n20 WHILE I<200: I=I+1: WEND: PRINT I\n",
    "10 ON ERROR GOTO 100\n20 Z=0: FOR I=1 TO 10: NEXT I: X=1/Z\n30 END\n"
    "100 PRINT ERR;ERL: RESUME 30\n",
    "10 FOR I=1 TO 1E6: NEXT I\n",                    # stopped by the budget inside the loop
    "10 FOR X=1E+38 TO 1.7E+38 STEP 1E+38: NEXT X: PRINT X\n",   # the step's add overflows
]


def _run(source, dialect):
    s = Session(RunSpec(source, dialect=dialect, bascom_switches="/E" if "ERROR" in source
                        else "", plant="none", max_virtual_seconds=0.5, line_trace=True))
    r = s.run()
    looped = "    while True:" in s.basic_run.compiled.source
    return looped, (r.stdout, r.outcome.how, r.outcome.line, r.tstates,
                    list(s.basic_run.line_starts))


@pytest.mark.parametrize("dialect", ["bascom", "mbasic"])
def test_a_block_looping_in_place_runs_as_through_the_runner(dialect, monkeypatch):
    monkeypatch.setenv("RETRO_CACHE_DIR", "off")        # compiled here, both ways
    fast = [_run(p, dialect) for p in PROGRAMS]
    monkeypatch.setattr(emitter, "_loops_on_itself", lambda body, label: False)
    slow = [_run(p, dialect) for p in PROGRAMS]
    assert [r for _, r in slow] == [r for _, r in fast]
    assert all(looped for (looped, _), p in zip(fast, PROGRAMS) if "ERROR" not in p)
    assert not any(looped for looped, _ in slow)
    assert fast[-2][1][1] == "budget"


def test_only_a_block_without_a_python_loop_of_its_own_loops_in_place():
    assert emitter._loops_on_itself([("    return 3", 10)], 3)
    assert not emitter._loops_on_itself([("    return 4", 10)], 3)
    assert not emitter._loops_on_itself([("    for _x in y:", 10), ("        return 3", 10)], 3)
