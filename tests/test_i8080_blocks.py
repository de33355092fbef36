"""Translated blocks (retro/machine/i8080_blocks.py) against the core one handler at a
time: the same registers, flags, memory, T-states, instruction count, stops and bus
stamps, on random memory run as code (its stores rewrite the code it runs), on loops,
self-modifying code, code written from outside between runs, cycle budgets and
until_pc inside a block."""

import random

import pytest

from retro.machine import i8080_blocks
from retro.machine.asm80 import assemble
from retro.machine.i8080 import I8080


@pytest.fixture(autouse=True)
def hot_at_once(monkeypatch):
    # translate an address the first time it is missed, so every test runs blocks
    monkeypatch.setattr(i8080_blocks, "THRESHOLD", 1)


class Bus:
    def __init__(self):
        self.log = []

    def io_in(self, port, cycles):
        self.log.append(("in", port, cycles))
        return (port * 7 + cycles) & 0xFF

    def io_out(self, port, value, cycles):
        self.log.append(("out", port, value, cycles))


def pair(mem, pc=0x100, seed=0, translate=(False, True)):
    cpus = []
    for t in translate:
        cpu = I8080(bytearray(mem), Bus())
        cpu.translate = t
        cpu.pc = pc
        rnd = random.Random(seed)
        cpu.sp = rnd.randrange(0x10000)
        for name in "abcdehl":
            setattr(cpu, name, rnd.randrange(256))
        cpu.flags = rnd.randrange(256)
        cpus.append(cpu)
    return cpus


def state(cpu):
    return (cpu.r, cpu.f, cpu.sp, cpu.pc, cpu.cycles, cpu.instructions, cpu.halted,
            cpu.inte, bytes(cpu.mem), cpu.bus.log)


def same_runs(cpus, budgets, until=None, resume=False):
    for budget in budgets:
        whys = [cpu.run(max_cycles=budget, until_pc=until) for cpu in cpus]
        assert whys[0] == whys[1]
        assert state(cpus[0]) == state(cpus[1])
        if whys[0] == "halt" and resume:
            for cpu in cpus:
                cpu.halted = False


@pytest.mark.parametrize("seed", range(6))
def test_random_memory_as_code(seed):
    rnd = random.Random(seed)
    mem = bytearray(rnd.randrange(256) for _ in range(0x10000))
    cpus = pair(mem, pc=rnd.randrange(0x10000), seed=seed)
    made = len(i8080_blocks._FUNCS)
    same_runs(cpus, [rnd.randrange(1, 3000) for _ in range(10)], resume=True)
    assert len(i8080_blocks._FUNCS) > made            # blocks were made and run


def _program(source):
    asm = assemble(source, origin=0x100)
    mem = bytearray(0x10000)
    asm.load_into(mem)
    return mem, asm.symbols


LOOPS = """
START:  LXI  SP,8000H
        LXI  H,4000H
        MVI  C,4
OUTER:  MVI  B,0
INNER:  MOV  A,B
        ADD  M
        MOV  M,A
        INX  H
        INR  B
        JNZ  INNER
        DAD  B
        JNC  SKIP
        INX  D
SKIP:   PUSH H
        CALL SUB
        POP  D
        DCR  C
        JNZ  OUTER
        HLT
SUB:    XCHG
        LXI  H,5000H
        MOV  A,E
        XRA  D
        RRC
        DAA
        CMP  M
        RZ
        RC
        MOV  M,A
        OUT  3
        IN   4
        RET
"""


def test_loops_calls_io_and_budgets():
    mem, _ = _program(LOOPS)
    cpus = pair(mem)
    same_runs(cpus, [7, 1, 2, 15, 16, 100, 333, 5000, 12345, 10**6])
    assert cpus[1].halted and cpus[1]._bk.meta        # it ran, and from blocks


SELF_MODIFYING = """
START:  LXI  SP,8000H
        MVI  C,200
LOOP:   LDA  PATCH+1
        INR  A
        STA  PATCH+1       ; the immediate of the MVI below
PATCH:  MVI  B,0
        MOV  A,B
        ADD  D
        MOV  D,A
        LXI  H,OP          ; rewrite an opcode ahead in the same block
        MOV  A,C
        ANI  1
        ADI  3CH           ; INR A or DCR A (3C / 3D)
        MOV  M,A
        MOV  A,E
OP:     INR  A
        MOV  E,A
        DCR  C
        JNZ  LOOP
        HLT
"""


def test_self_modifying_code():
    mem, symbols = _program(SELF_MODIFYING)
    cpus = pair(mem)
    same_runs(cpus, [50, 10**6])
    assert cpus[0].halted
    vol = cpus[1]._bk.vol
    assert vol[symbols["PATCH"] + 1] and vol[symbols["OP"]]   # stores hit translated code


def test_code_written_between_runs():
    mem, symbols = _program(LOOPS)
    cpus = pair(mem)
    same_runs(cpus, [20000])
    for cpu in cpus:                      # as a loader or the BDOS would
        cpu.mem[symbols["INNER"] + 3] = 0x05      # INX H -> DCR B
        cpu.mem[symbols["SUB"]:symbols["SUB"] + 1] = b"\x00"
    same_runs(cpus, [20000, 10**6])


def test_until_pc_inside_a_block():
    mem, symbols = _program(LOOPS)
    cpus = pair(mem)
    same_runs(cpus, [3000])
    inside = symbols["INNER"] + 1                 # ADD M, inside INNER's block
    assert inside in cpus[1]._bk.interior
    same_runs(cpus, [10**6] * 3, until=inside)
    assert cpus[1].pc == inside
    same_runs(cpus, [10**6] * 3, until=symbols["SUB"])


CALLS = """
START:  LXI  SP,8000H
        MVI  C,100
LOOP:   CALL F1            ; nested calls, a conditional return
        CALL TRICK         ; its RET goes elsewhere
        DCR  C
        JNZ  LOOP
        HLT
F1:     INR  B
        CALL F2
        INR  D
        RET
F2:     INR  E
        RZ
        RET
TRICK:  POP  H
        LXI  H,SKIP
        PUSH H
        RET
        HLT
SKIP:   INR  L
        DCR  C
        JNZ  LOOP
        HLT
"""


def test_calls_and_returns():
    mem, symbols = _program(CALLS)
    cpus = pair(mem)
    same_runs(cpus, [100, 10**6])
    assert cpus[1].halted and cpus[1].l == cpus[0].l and cpus[1]._bk.meta
