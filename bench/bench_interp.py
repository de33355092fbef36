"""Speed of retro's BASIC against two Python peers, measured side by side.

NOT a test: the machines here are shared and noisy, so this prints ratios of
runs made in one session, interleaved round-robin (each round runs every tool
once), best of --repeats rounds.

Workloads
    loop      10 FOR I=1 TO 1000000: NEXT I / 20 PRINT I
    trident2  basic_src/TRIDENT2.BAS fed 1,000 different input lines (trident_inputs:
              2*zeta*wn from 0.6 to 3.0, wn^2 from 60 to 400, each converging; one
              solution = INPUT, bisection, three PRINT lines).  Different, because
              retro memoises the by-value costs of an expression on its operands'
              values: 1,000 copies of "1,100" would time its memo, not its arithmetic

Tools
    retro (--dialect bascom, the default, and --dialect mbasic)
    PC-BASIC 2.0.8   (PyPI pcbasic==2.0.8, a GW-BASIC interpreter)
    mbasic 1.0.1041  (PyPI mbasic==1.0.1041, an independent Python MBASIC 5.21)

The two peers are installed (once, with that venv's own pip) into a throwaway
venv, bench/.venv-peers by default, reused when it already holds the right
versions.  Nothing else is downloaded.  Peers run with HOME and the working
directory in a temporary folder (PC-BASIC writes a PCBASIC.INI and a session
file under HOME).

Every time is the wall clock of the whole command (start-up, parse, compile,
run), plus the CPU time (user+sys) of the child from getrusage.  PC-BASIC is
~100-300 us per statement, so by default it runs a scaled-down count and its
full-count time is estimated linearly:  T(full) = T0 + (T(n) - T0) * full/n,
with T0 the same command at (almost) no work; the table says "est." there.
Use --full to run every peer at the full counts.

    python bench/bench_interp.py [--repeats 2] [--full] [--timeout 900]
"""

from __future__ import annotations

import argparse
import io
import os
import re
import resource
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

TRIDENT2 = REPO / "basic_src" / "TRIDENT2.BAS"
DEFAULT_VENV = REPO / "bench" / ".venv-peers"
PEER_PACKAGES = {"pcbasic": "2.0.8", "mbasic": "1.0.1041"}

# The real compiled 1983 program (BASCOM 5.30a .COM) of the empty loop, run on
# the fastest 8080 emulator: 5.7 us per pass, as measured and given in our
# issue tracker.  Goal: retro at least 5x faster than that.
REAL_COMPILED_ON_FASTEST_EMULATOR_US = 5.7
GOAL_RATIO = 5.0
VIRTUAL_BUDGET = "1e7"      # virtual seconds (the most retro takes): TRIDENT2 x1000 needs > 3600


# --------------------------------------------------------------- the peers' venv
def ensure_peers(venv: Path) -> Path:
    """bin/ of a venv holding the two peers at the pinned versions."""
    py = venv / "bin" / "python"
    probe = ("import importlib.metadata as m; "
             "print(' '.join(m.version(p) for p in ('pcbasic', 'mbasic')))")
    want = " ".join(PEER_PACKAGES[p] for p in ("pcbasic", "mbasic"))
    if py.exists():
        got = subprocess.run([str(py), "-c", probe], capture_output=True, text=True)
        if got.returncode == 0 and got.stdout.strip() == want:
            return venv / "bin"
    print(f"# installing {', '.join(f'{k}=={v}' for k, v in PEER_PACKAGES.items())} "
          f"into {venv}", flush=True)
    if not py.exists():
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    subprocess.run([str(py), "-m", "pip", "install", "-q", "--disable-pip-version-check",
                    *(f"{k}=={v}" for k, v in PEER_PACKAGES.items())], check=True)
    got = subprocess.run([str(py), "-c", probe], capture_output=True, text=True, check=True)
    if got.stdout.strip() != want:
        sys.exit(f"peer venv {venv}: got versions {got.stdout.strip()!r}, want {want!r}")
    return venv / "bin"


def retro_command() -> list[str]:
    """This tree's retro (an installed ``retro`` script may be another version)."""
    return [sys.executable, "-m", "retro.cli"]


# --------------------------------------------------------------- running one command
@dataclass
class Sample:
    wall: float
    cpu: float
    status: int | None       # None: killed after the timeout
    out: str


def run_command(argv: list[str], stdin_path: Path | None, cwd: Path, env: dict,
                timeout: float, out_path: Path) -> Sample:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    with open(out_path, "wb") as out, \
            open(stdin_path if stdin_path else os.devnull, "rb") as inp:
        t0 = time.perf_counter()
        p = subprocess.Popen(argv, stdin=inp, stdout=out, stderr=subprocess.STDOUT,
                             cwd=cwd, env=env, start_new_session=True)
        try:
            status = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)     # our own child's process group
            p.wait()
            status = None
        wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return Sample(wall, cpu, status, out_path.read_text(encoding="latin-1"))


# --------------------------------------------------------------- output checks
NUM = r"(-?[0-9]*\.?[0-9]+(?:[ED][-+]?[0-9]+)?)"


def loop_value(out: str) -> float | None:
    """The number the loop program printed (the last number-only line)."""
    value = None
    for line in out.splitlines():
        m = re.fullmatch(r"\s*" + NUM + r"\s*", line)
        if m:
            value = float(m.group(1).replace("D", "E"))
    return value


def check_loop(out: str, n: int) -> str:
    v = loop_value(out)
    if v is None:
        return "no final value printed"
    if abs(v - (n + 1)) > max(1.0, 2e-6 * (n + 1)):      # single precision: 1E+06
        return f"printed {v:g}, expected {n + 1}"
    return ""


def trident_solutions(out: str) -> list[tuple[str, str, str]]:
    ymag = re.findall(r"YMAG =\s*" + NUM, out)
    t1 = re.findall(r"WHEN T1 =\s*" + NUM, out)
    t2 = re.findall(r"AND T2 =\s*" + NUM, out)
    return list(zip(ymag, t1, t2))


def trident_inputs(n: int) -> list[str]:
    """``n`` different TRIDENT2 input lines "2*ZETA*WN, WN^2", the same in every run.

    The grid walks 2*zeta*wn over 0.60..2.99 and wn^2 over 60..400 with co-prime
    strides (no line repeats below 81,840); every one of the first 300 converges in both
    of retro's dialects (checked when this list was made).
    """
    return [f"{round(0.6 + (i * 0.37) % 2.4, 2)},{60 + (i * 53) % 341}" for i in range(n)]


def check_trident(out: str, n: int) -> str:
    sols = trident_solutions(out)
    if len(sols) != n:
        return f"{len(sols)} solutions printed, expected {n}"
    return ""


def agree(a: tuple[str, ...], b: tuple[str, ...], rel: float) -> bool:
    return all(abs(float(x) - float(y)) <= rel * max(abs(float(x)), 1e-30)
               for x, y in zip(a, b))


# --------------------------------------------------------------- the jobs
@dataclass
class Job:
    workload: str            # "loop" | "trident2"
    tool: str
    argv: list[str]
    stdin: Path | None
    passes: int              # passes (loop) or solutions (trident2) this command does
    full: int                # the full count it stands for
    is_retro: bool
    base: Job | None = None     # the near-zero-work run, for a scaled peer
    samples: list[Sample] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def best(self) -> Sample | None:
        ok = [s for s in self.samples if s.status is not None]
        return min(ok, key=lambda s: s.wall) if ok else None

    def estimate(self) -> tuple[float, float] | None:
        """(wall, cpu) seconds of the whole command at the full count."""
        b = self.best()
        if b is None:
            return None
        if self.passes == self.full or self.base is None:
            return b.wall, b.cpu
        z = self.base.best()
        if z is None:
            return None
        cpu_best = min(s.cpu for s in self.samples if s.status is not None)
        cpu_base = min(s.cpu for s in self.base.samples if s.status is not None)
        k = self.full / self.passes
        return (z.wall + max(b.wall - z.wall, 0.0) * k,
                cpu_base + max(cpu_best - cpu_base, 0.0) * k)


def write_inputs(tmp: Path, loop_counts: set[int], solve_counts: set[int]) -> dict:
    files = {}
    for n in sorted(loop_counts):
        p = tmp / f"LOOP{n}.BAS"
        p.write_text(f"10 FOR I=1 TO {n}: NEXT I\n20 PRINT I\n")
        files["loop", n] = p
        m = tmp / f"loop{n}.mbasic.in"
        m.write_text("RUN\nSYSTEM\n")
        files["loop-mbasic-stdin", n] = m
    for n in sorted(solve_counts):
        lf = tmp / f"trident{n}.in"
        lines = trident_inputs(n)
        lf.write_text("".join(x + "\n" for x in lines))
        files["trident-lf", n] = lf
        crlf = tmp / f"trident{n}.crlf.in"      # PC-BASIC --input: needs CRLF lines
        crlf.write_bytes("".join(x + "\r\n" for x in lines).encode())
        files["trident-crlf", n] = crlf
        m = tmp / f"trident{n}.mbasic.in"       # typed at its prompt: RUN, then INPUTs
        m.write_text("RUN\n" + "".join(x + "\n" for x in lines))
        files["trident-mbasic-stdin", n] = m
    return files


def make_jobs(args, peers_bin: Path | None, tmp: Path) -> list[Job]:
    N, S = args.loop, args.solves
    pc_n = N if args.full else min(args.pcbasic_loop, N)
    pc_s = S if args.full else min(args.pcbasic_solves, S)
    mb_n = N if args.full else min(args.mbasic_loop, N)
    mb_s = S if args.full else min(args.mbasic_solves, S)
    loops = {N, 1} | ({pc_n, mb_n} if peers_bin else set())
    solves = {S, 0} | ({pc_s, mb_s} if peers_bin else set())
    f = write_inputs(tmp, loops, solves)
    retro = retro_command()
    jobs: list[Job] = []

    for d in ("bascom", "mbasic"):
        jobs.append(Job("loop", f"retro --dialect {d}",
                        retro + ["run", str(f["loop", N]), "--dialect", d,
                                 "--max-virtual-seconds", VIRTUAL_BUDGET],
                        None, N, N, True))
    for d in ("bascom", "mbasic"):
        jobs.append(Job("trident2", f"retro --dialect {d}",
                        retro + ["run", str(TRIDENT2), "--input", str(f["trident-lf", S]),
                                 "--dialect", d, "--max-virtual-seconds", VIRTUAL_BUDGET],
                        None, S, S, True))
    if peers_bin is None:
        return jobs

    pcbasic = [str(peers_bin / "pcbasic")]
    mbasic = [str(peers_bin / "mbasic"), "--ui", "cli"]

    def pc_loop(n):
        return pcbasic + [str(f["loop", n]), "-n", "-q", "--output=STDOUT:"]

    def pc_tri(n):
        return pcbasic + [str(TRIDENT2), "-n", "-q", f"--input={f['trident-crlf', n]}",
                          "--output=STDOUT:"]

    def add(workload, tool, argv_of, stdin_of, n, full, zero):
        job = Job(workload, tool, argv_of(n), stdin_of(n), n, full, False)
        if n != full:
            job.base = Job(workload, tool + " (no work)", argv_of(zero), stdin_of(zero),
                           zero, zero, False)
            jobs.append(job.base)
        jobs.append(job)

    add("loop", "PC-BASIC 2.0.8", pc_loop, lambda n: None, pc_n, N, 1)
    add("loop", "mbasic 1.0.1041", lambda n: mbasic + [str(f["loop", n])],
        lambda n: f["loop-mbasic-stdin", n], mb_n, N, 1)
    add("trident2", "PC-BASIC 2.0.8", pc_tri, lambda n: None, pc_s, S, 0)
    add("trident2", "mbasic 1.0.1041", lambda n: mbasic + [str(TRIDENT2)],
        lambda n: f["trident-mbasic-stdin", n], mb_s, S, 0)
    return jobs


# --------------------------------------------------------------- retro in-process
def retro_in_process(loop_n: int, solves: int, repeats: int) -> dict:
    """Virtual seconds of each workload and the run-only wall time, via the API."""
    from retro.basic import Console, Run, compile_program, parse_program
    from retro.hardware import DEFAULT_CLOCK_HZ

    hz = DEFAULT_CLOCK_HZ
    loop_src = f"10 FOR I=1 TO {loop_n}: NEXT I\n20 PRINT I\n"
    tri_src = TRIDENT2.read_text(encoding="latin-1")
    res = {}
    for workload, src, lines in (("loop", loop_src, []),
                                 ("trident2", tri_src, trident_inputs(solves))):
        for d in ("bascom", "mbasic"):
            best = None
            for _ in range(repeats):
                compiled = compile_program(parse_program(src, workload), d)
                out = io.StringIO()
                run = Run(compiled, d, Console(out=out, lines=iter(lines), echo=True),
                          max_tstates=int(1e12 * hz))
                t0 = time.perf_counter()
                outcome = run.run()
                dt = time.perf_counter() - t0
                best = dt if best is None else min(best, dt)
            res[workload, d] = {"virtual": run.tstates / hz, "run_wall": best,
                                "how": outcome.how, "out": out.getvalue()}
    return res


# --------------------------------------------------------------- main
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=2, help="rounds; best of (default 2)")
    ap.add_argument("--loop", type=int, default=1_000_000, help="empty-loop passes")
    ap.add_argument("--solves", type=int, default=1000, help="TRIDENT2 solutions")
    ap.add_argument("--pcbasic-loop", type=int, default=100_000,
                    help="passes PC-BASIC really runs (scaled to --loop; default 100000)")
    ap.add_argument("--pcbasic-solves", type=int, default=100,
                    help="solutions PC-BASIC really runs (default 100)")
    ap.add_argument("--mbasic-loop", type=int, default=1_000_000,
                    help="passes mbasic really runs (default: the full 1000000)")
    ap.add_argument("--mbasic-solves", type=int, default=1000,
                    help="solutions mbasic really runs (default: the full 1000)")
    ap.add_argument("--full", action="store_true", help="every peer at the full counts")
    ap.add_argument("--timeout", type=float, default=900.0,
                    help="seconds before a run is killed (default 900)")
    ap.add_argument("--venv", type=Path, default=DEFAULT_VENV,
                    help=f"the peers' venv (default {DEFAULT_VENV.relative_to(REPO)})")
    ap.add_argument("--no-peers", action="store_true", help="time retro only")
    args = ap.parse_args(argv)
    if args.repeats < 1:
        ap.error("--repeats must be at least 1")

    peers_bin = None if args.no_peers else ensure_peers(args.venv)
    with tempfile.TemporaryDirectory(prefix="bench_interp.") as td:
        tmp = Path(td)
        home = tmp / "home"
        home.mkdir()
        peer_env = dict(os.environ, HOME=str(home), XDG_CONFIG_HOME=str(home / ".config"),
                        XDG_DATA_HOME=str(home / ".local/share"),
                        XDG_STATE_HOME=str(home / ".local/state"))
        retro_env = dict(os.environ, PYTHONPATH=str(REPO))
        jobs = make_jobs(args, peers_bin, tmp)

        print("# commands (stdin is /dev/null unless given after '<'):")
        for j in jobs:
            cmd = " ".join(j.argv) + (f" < {j.stdin.name}" if j.stdin else "")
            print(f"#   {j.workload:8s} {j.tool:22s} n={j.passes:<8d} {cmd}")
        print(f"# {args.repeats} round(s), interleaved; timeout {args.timeout:g} s per run",
              flush=True)

        for r in range(args.repeats):
            for j in jobs:
                if any(x.status is None for x in j.samples):
                    continue                    # it hung before: don't wait again
                s = run_command(j.argv, j.stdin, tmp if not j.is_retro else REPO,
                                retro_env if j.is_retro else peer_env, args.timeout,
                                tmp / "out.txt")
                j.samples.append(s)
                new = []
                if s.status is None:
                    new.append(f"KILLED: no end after {args.timeout:g} s (hung?), "
                               "not timed")
                elif s.status != 0:
                    new.append(f"exit status {s.status}")
                check = "" if s.status is None else (
                    check_loop if j.workload == "loop" else check_trident)(s.out, j.passes)
                if check:
                    new.append("output: " + check)
                j.notes += new
                print(f"#   round {r + 1}: {j.workload:8s} {j.tool:22s} n={j.passes:<8d}"
                      f" {s.wall:8.2f} s wall {s.cpu:8.2f} s cpu"
                      + (f"  !! {'; '.join(new)}" if new else ""), flush=True)

        inproc = retro_in_process(args.loop, args.solves, args.repeats)
    report(jobs, inproc, args)
    return 0


def report(jobs: list[Job], inproc: dict, args) -> None:
    main_jobs = [j for j in jobs if not (j.base is None and j.tool.endswith("(no work)"))]
    retro_t = {(j.workload, j.tool): j.estimate() for j in main_jobs if j.is_retro}

    # ---- agreement of the TRIDENT2 numbers
    print()
    print("== output agreement")
    ref_job = next(j for j in main_jobs if j.workload == "trident2" and j.is_retro)
    ref_sol = trident_solutions(ref_job.samples[0].out) if ref_job.samples else []
    ref = ref_sol[0] if ref_sol else None
    print(f"  trident2 reference ({ref_job.tool}): YMAG, T1, T2 = {ref}")
    for j in main_jobs:
        if j.workload == "trident2" and j is not ref_job and j.samples and ref:
            sols = trident_solutions(j.samples[0].out)
            if not sols:
                verdict = "NO SOLUTIONS"
            elif sols == ref_sol[:len(sols)]:
                verdict = f"identical ({len(sols)} solutions)"
            elif all(agree(a, b, 1.2e-5) for a, b in zip(sols, ref_sol)):
                # within a unit of the 6th digit: PC-BASIC prints 7, and BASCOM works
                # out TRIDENT2's re-ordered lines in its own order (bascomplan.py), whose
                # last bit the interpreters' order as written can part from
                verdict = (f"agrees to 6 significant digits, within a unit of the last"
                           f" ({len(sols)} solutions)")
            else:
                verdict = "DIFFERS"
                j.notes.append("trident2 numbers differ from retro's")
            print(f"  trident2 {j.tool:22s} {sols[0] if sols else None}  {verdict}")
        if j.workload == "loop" and j.samples:
            v = loop_value(j.samples[0].out)
            print(f"  loop     {j.tool:22s} n={j.passes}: printed "
                  f"{'nothing' if v is None else format(v, '.0f')}"
                  f" (expected {j.passes + 1}, single precision)")

    # ---- the table
    print()
    print("== times: whole command, best of %d round(s); cpu = user+sys of the child"
          % args.repeats)
    head = (f"{'workload':9s} {'tool':22s} {'passes':>8s} {'ran':>8s} {'wall s':>9s} "
            f"{'cpu s':>8s} {'per pass':>13s} {'÷bascom':>8s} {'÷mbasic':>8s} "
            f"{'cpu÷bascom':>10s}")
    print(head)
    print("-" * len(head))
    for workload in ("loop", "trident2"):
        rb = retro_t.get((workload, "retro --dialect bascom"))
        rm = retro_t.get((workload, "retro --dialect mbasic"))
        peer_walls = []
        for j in (j for j in main_jobs if j.workload == workload):
            est = j.estimate()
            if est is None:
                print(f"{workload:9s} {j.tool:22s} {j.full:8d} {j.passes:8d}  "
                      f"no timing: {'; '.join(dict.fromkeys(j.notes))}")
                continue
            wall, cpu = est
            unit = (f"{wall / j.full * 1e6:9.2f} µs" if workload == "loop"
                    else f"{wall / j.full * 1e3:9.3f} ms")
            ran = f"{j.passes:8d}" if j.passes == j.full else f"{j.passes:7d}*"
            if j.is_retro:
                ratios = f"{'':>8s} {'':>8s} {'':>10s}"
            else:
                peer_walls.append((wall, cpu, j.tool))
                ratios = (f"{wall / rb[0]:7.1f}× {wall / rm[0]:7.1f}× "
                          f"{cpu / rb[1]:9.1f}×")
            flag = "  est." if j.passes != j.full else ""
            notes = ("  !! " + "; ".join(dict.fromkeys(j.notes))) if j.notes else ""
            print(f"{workload:9s} {j.tool:22s} {j.full:8d} {ran} {wall:9.2f} {cpu:8.2f} "
                  f"{unit} {ratios}{flag}{notes}")
        if peer_walls and rb and rm:
            fw, fc, ft = min(peer_walls)
            for name, rt in (("bascom", rb), ("mbasic", rm)):
                ratio = fw / rt[0]
                print(f"{'':9s} faster peer ({ft}) / retro --dialect {name}: "
                      f"{ratio:.1f}× wall, {fc / rt[1]:.1f}× cpu   goal ≥ {GOAL_RATIO:g}×: "
                      f"{'met' if ratio >= GOAL_RATIO else 'NOT met'}")
        print()
    print("  * ran a scaled-down count; 'est.' = T0 + (T(ran) - T0) × passes/ran, T0 = the")
    print("    same command with (almost) no work; per pass = seconds / passes.")
    print("  PC-BASIC calls time.sleep(0) three times per statement (pcbasic/basic/eventcycle.py)")
    print("  so on a busy machine its wall time runs well past its cpu time.")

    # ---- against the real 1983 program, and virtual time
    print()
    print(f"== the empty loop against the real compiled 1983 program: "
          f"{REAL_COMPILED_ON_FASTEST_EMULATOR_US} µs per pass")
    print("   (BASCOM 5.30a .COM on the fastest 8080 emulator, as measured: the figure in our")
    print(f"   issue tracker; goal: retro ≥ {GOAL_RATIO:g}× faster, "
          f"≤ {REAL_COMPILED_ON_FASTEST_EMULATOR_US / GOAL_RATIO:.2f} µs per pass)")
    for d in ("bascom", "mbasic"):
        t = retro_t.get(("loop", f"retro --dialect {d}"))
        run_only = inproc["loop", d]["run_wall"]
        for label, secs in (("whole command", t[0] if t else None),
                            ("run only, in-process", run_only)):
            if secs is None:
                continue
            us = secs / args.loop * 1e6
            x = REAL_COMPILED_ON_FASTEST_EMULATOR_US / us
            print(f"   retro --dialect {d:6s} {label:21s} {us:6.3f} µs/pass = {x:5.1f}× "
                  f"faster   goal: {'met' if x >= GOAL_RATIO else 'NOT met'}")
    print()
    from retro.hardware import DEFAULT_CLOCK_HZ
    print(f"== retro's virtual 8080 time ({DEFAULT_CLOCK_HZ / 1e6:g} MHz clock) per wall second")
    for workload in ("loop", "trident2"):
        for d in ("bascom", "mbasic"):
            ip = inproc[workload, d]
            t = retro_t.get((workload, f"retro --dialect {d}"))
            v = ip["virtual"]
            line = f"   {workload:9s} retro --dialect {d:6s} {v:10.1f} virtual s"
            if t:
                line += f"  {v / t[0]:8.0f} virtual s / wall s (whole command)"
            line += f"  {v / ip['run_wall']:8.0f} (run only)"
            print(line)


if __name__ == "__main__":
    sys.exit(main())
