"""A CALL site's own call (retro/machine/sites.py) against ``Machine.call``: the same
results, memory, clock and bus events, on random passes of AXIS and ADC08 (the paths the
site replays, the ones it walks first, the error paths' warm boot) and of the rest."""

import io
import random

import pytest

from retro.basic.console import Console
from retro.machine.adc import ConstantSource
from retro.machine.computer import Machine
from retro.machine.errors import MachineFault, WarmBoot


class FakeRun:
    def __init__(self):
        self.ns = {}
        self.out = io.StringIO()
        self.con = Console(out=self.out, lines=iter([]))


def _machine():
    m = Machine(source=ConstantSource({1: 2.5, 2: -3.75, 3: 9.9, 5: -10.0}))
    m.clock.attach(FakeRun().ns)
    return m, FakeRun()


def _fault(exc):
    return RuntimeError(exc.code)


def _steps(seed: int, n: int):
    rnd = random.Random(seed)
    sites = [("AXIS", ("vAX", "vD")), ("AXIS", ("vAY", "vC")), ("ADC08", ("vAX", "vE")),
             ("ADC08", ("vAY", "vF")), ("ENABLE", ("vS",)), ("AXIS", (None, "vD")),
             ("ADC08", ("vAX", "vAX"))]
    for _ in range(n):
        name, keys = rnd.choice(sites)
        if name == "AXIS":
            values = tuple(rnd.choice((1, 2, 3, 4, 5, 1, 2, 3, 6, 0, 257, -255))
                           if k in ("vAX", "vAY", None) else rnd.choice((0, 1, 2, 1, 2, 3))
                           for k in keys)
        else:
            values = tuple(rnd.choice((0, 1, 2, 3, 5, 7, 257, -1, -32768, 32767))
                           for _ in keys)
        yield name, keys, values, rnd.randrange(0, 400)


def _run(seed: int, n: int, use_sites: bool):
    m, run = _machine()
    made: dict = {}
    results = []
    for name, keys, values, gap in _steps(seed, n):
        m.clock.tstates += gap
        types = ("int",) * len(keys)
        try:
            if use_sites:
                go = made.get((name, keys))
                if go is None:
                    go = made[(name, keys)] = m.site(name, keys, types, run, _fault)
                r = go(*values)
            else:
                try:
                    r = m.call(name, values, keys, types, run)
                except MachineFault as exc:
                    raise _fault(exc) from None
        except WarmBoot as boot:
            r = ("warm boot", str(boot))
        results.append((r, m.clock.tstates))
    return results, bytes(m.memory), list(m.bus.events), run.out.getvalue()


@pytest.mark.parametrize("seed", range(6))
def test_sites_do_what_machine_call_does(seed):
    assert _run(seed, 300, True) == _run(seed, 300, False)
