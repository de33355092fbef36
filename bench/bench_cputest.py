"""Speed of the 8080 core on the CPU exercisers: emulated MHz per CPU second.

Runs CPUTEST.COM (SuperSoft Diagnostics II; from github superzazu/8080,
``cpu_tests/``) under retro's CP/M with no drive and prints its T-states,
the CPU seconds of this process, the emulated MHz per CPU second against the
30 MHz goal of issue 14, and whether it printed ``CPU TESTS OK``.  The
binaries are third-party and not in the repository: the folder holding them
is named by ``RETRO_CPU_TESTS``; without it the bench says so and measures
nothing.  Other exercisers (TST8080.COM, 8080PRE.COM, 8080EXM.COM) may be
named on the command line.

    RETRO_CPU_TESTS=/path/to/cpu_tests python bench/bench_cputest.py [NAME.COM ...]
"""

import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from retro.machine.cpm import run_com  # noqa: E402

GOAL_MHZ = 30.0
ENV = "RETRO_CPU_TESTS"
# what each exerciser prints when every test passed
PASSED = {"CPUTEST.COM": b"CPU TESTS OK", "TST8080.COM": b"CPU IS OPERATIONAL",
          "8080PRE.COM": b"8080 Preliminary tests complete",
          "8080EXM.COM": b"Tests complete"}
BUDGET = 10**11


def measure(name="CPUTEST.COM"):
    """Run one exerciser; return (tstates, cpu_seconds, mhz, passed) or None."""
    folder = os.environ.get(ENV)
    path = os.path.join(folder, name) if folder else None
    if path is None or not os.path.exists(path):
        print("%s: skipped (set %s to a folder holding it)" % (name, ENV))
        return None
    with open(path, "rb") as fh:
        program = fh.read()
    c0 = time.process_time()
    result = run_com(program, max_tstates=BUDGET)
    cpu_s = time.process_time() - c0
    mhz = result.tstates / cpu_s / 1e6
    mark = PASSED.get(name.upper())
    passed = result.ok and (mark is None or mark in result.output)
    print("%s: %d T-states, %d instructions in %.2f s of CPU: %.2f emulated MHz per CPU "
          "second (%.2fx the %.0f MHz goal); %s"
          % (name, result.tstates, result.instructions, cpu_s, mhz, mhz / GOAL_MHZ, GOAL_MHZ,
             "passed" if passed else "FAILED (%s %s)" % (result.reason, result.message)))
    return result.tstates, cpu_s, mhz, passed


def main(names=("CPUTEST.COM",)):
    return [measure(name) for name in names]


if __name__ == "__main__":
    main(sys.argv[1:] or ("CPUTEST.COM",))
