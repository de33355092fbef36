"""WAIT on a port: a device's bit ends it; the open bus (FFH for ever) never does."""

import pytest

from retro.session import RunSpec, Session


@pytest.mark.parametrize("dialect", ["bascom", "mbasic"])
def test_wait_on_an_open_port_runs_to_the_budget_without_a_log_per_pass(dialect):
    # WAIT 255,0 can never end; with the default hour of virtual time it once made one
    # IN event per pass, 10 GB of log, before the budget stopped it
    r = Session(RunSpec("10 PRINT INP(255)\n20 WAIT 255,0\n30 PRINT \"NO\"\n",
                        dialect=dialect, plant="none")).run()
    assert r.stdout == " 255 \n"
    assert r.outcome.status == 3 and r.outcome.line == 20
    assert len(r.events) <= 3


@pytest.mark.parametrize("dialect", ["bascom", "mbasic"])
def test_wait_for_a_bit_the_open_bus_has(dialect):
    r = Session(RunSpec("10 WAIT 255,1\n20 WAIT 255,128,127\n30 PRINT \"YES\"\n",
                        dialect=dialect, plant="none")).run()
    assert r.stdout.startswith("YES\n")
    assert r.outcome.status == 0
