"""Every speed figure of issue 14, each beside its peer or its goal, from one run.

NOT a test: a measurement on a shared machine.  The load average is printed before
and after (``os.getloadavg``, what ``uptime`` shows); peers and retro run side by
side in the same run, interleaved where they are compared.

    python bench/bench_all.py [--quick] [--no-figures] [--no-peers] [--repeats N]

Figures (goal in brackets):
  start-up       ``retro run`` of ``10 END`` (a cached program), whole command,
                 beside a bare ``python -c pass``                        [<= 0.15 s]
  interpreter    TRIDENT2 x 200 and the 200,000-pass empty FOR loop, whole command,
                 retro (bascom) against mbasic 1.0.1041 [>= 10x, >= 30x] and
                 PC-BASIC 2.0.8 (scaled, as bench_interp.py does)          [>= 5x]
  recorder       the arm's samples per second, batch (plant/recorder.py) beside
                 one Arm.sample call each, the same drive             [>= 100,000/s]
  TEACH          the saved routine on the arm (101.6 virtual s): times real time
                 without a chart [>= 200x], and the whole command with --chart [< 2 s]
  8080 core      emulated MHz on bench_i8080.py's mixed loop              [>= 30 MHz]
                 and per CPU second on CPUTEST.COM (bench_cputest.py; from the
                 folder RETRO_CPU_TESTS names, skipped without it)         [>= 30 MHz]
  figures        ``retro figures`` wall [< 30 s] and its first progress line [<= 2 s]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "bench"))

import bench_interp as bi  # noqa: E402

RETRO = [sys.executable, "-m", "retro.cli"]
# as an installed retro runs: with its bytecode (this sandbox sets PYTHONDONTWRITEBYTECODE)
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
ENV["PYTHONPATH"] = str(REPO)
TEACH_INPUT = "YES\nNO\n1\n"             # the saved routine: 18 positions
ROWS: list[tuple[str, str, str, bool | None]] = []   # (figure, measured, beside, goal met)


def load() -> str:
    a, b, c = os.getloadavg()
    return (f"load average {a:.2f}, {b:.2f}, {c:.2f} (uptime's 1, 5, 15 min) "
            f"on {os.cpu_count()} cores")


def row(figure: str, measured: str, beside: str, met: bool | None) -> None:
    ROWS.append((figure, measured, beside, met))
    mark = "" if met is None else ("  [goal met]" if met else "  [goal NOT met]")
    print(f"  {figure}: {measured}   | {beside}{mark}", flush=True)


def wall_of(argv, stdin_text=None, cwd=REPO, env=ENV, repeats=3) -> tuple[float, float]:
    """Best (wall, cpu) of the whole command over ``repeats`` runs."""
    best = None
    with tempfile.TemporaryDirectory() as td:
        inp = None
        if stdin_text is not None:
            inp = Path(td) / "in.txt"
            inp.write_text(stdin_text)
        for _ in range(repeats):
            s = bi.run_command(argv, inp, cwd, env, 600, Path(td) / "out.txt")
            if s.status not in (0,):
                raise SystemExit(f"bench_all: {' '.join(map(str, argv))} -> status {s.status}\n"
                                 f"{s.out[-2000:]}")
            best = (s.wall, s.cpu) if best is None or s.wall < best[0] else best
    return best


# ------------------------------------------------------------------ the figures
def startup(args) -> None:
    print("== start-up", flush=True)
    with tempfile.TemporaryDirectory() as td:
        end = Path(td) / "END.BAS"
        end.write_text("10 END\n")
        wall_of(RETRO + ["run", str(end)], repeats=1)          # warm: the compiled cache
        bare = wall_of([sys.executable, "-c", "pass"], repeats=args.repeats + 2)
        r = wall_of(RETRO + ["run", str(end)], repeats=args.repeats + 2)
    row("start-up, retro run 10 END", f"{r[0]:.3f} s wall ({r[1]:.3f} s cpu)",
        f"python -c pass {bare[0]:.3f} s; goal <= 0.15 s", r[0] <= 0.15)


def interpreter(args) -> None:
    print("== interpreter: TRIDENT2 x 200, 200,000-pass empty loop (whole commands)", flush=True)
    ns = argparse.Namespace(loop=200_000, solves=200, full=False, pcbasic_loop=20_000,
                            pcbasic_solves=20, mbasic_loop=200_000, mbasic_solves=200)
    peers = None if args.no_peers else bi.ensure_peers(bi.DEFAULT_VENV)
    with tempfile.TemporaryDirectory(prefix="bench_all.") as td:
        tmp = Path(td)
        home = tmp / "home"
        home.mkdir()
        peer_env = dict(os.environ, HOME=str(home), XDG_CONFIG_HOME=str(home / ".config"),
                        XDG_DATA_HOME=str(home / ".local/share"))
        jobs = [j for j in bi.make_jobs(ns, peers, tmp) if "mbasic" not in j.tool
                or not j.is_retro]                    # retro's bascom dialect, the peers
        for j in jobs:                                # warm retro's compiled cache
            if j.is_retro:
                bi.run_command(j.argv, j.stdin, REPO, ENV, 600, tmp / "out.txt")
        for _ in range(args.repeats):
            for j in jobs:
                s = bi.run_command(j.argv, j.stdin, REPO if j.is_retro else tmp,
                                   ENV if j.is_retro else peer_env, 900, tmp / "out.txt")
                bad = f"exit status {s.status}" if s.status != 0 else (
                    bi.check_loop if j.workload == "loop" else bi.check_trident)(s.out, j.passes)
                if bad:                        # a run that did not do the work is not timed
                    raise SystemExit(f"bench_all: {j.tool} {j.workload}: {bad}\n{s.out[-1500:]}")
                j.samples.append(s)
                print(f"    {j.workload:8s} {j.tool:24s} n={j.passes:<7d} {s.wall:7.2f} s wall"
                      f" {s.cpu:7.2f} s cpu  (output checked)", flush=True)
    est = {(j.workload, j.tool): j.estimate() for j in jobs if not j.tool.endswith("(no work)")}
    for w, name, goal in (("trident2", "TRIDENT2 x 200", 10.0),
                          ("loop", "200,000-pass loop", 30.0)):
        r = est[w, "retro --dialect bascom"]
        mb = est.get((w, "mbasic 1.0.1041"))
        pc = est.get((w, "PC-BASIC 2.0.8"))
        if mb:
            row(f"{name}, mbasic / retro", f"{mb[0] / r[0]:.1f}x wall ({mb[1] / r[1]:.1f}x cpu)",
                f"retro {r[0]:.2f} s, mbasic {mb[0]:.2f} s; goal >= {goal:g}x",
                mb[0] / r[0] >= goal)
        else:
            row(f"{name}, retro", f"{r[0]:.2f} s wall", "no peers (--no-peers)", None)
        if pc:
            row(f"{name}, PC-BASIC / retro", f"{pc[0] / r[0]:.1f}x wall ({pc[1] / r[1]:.1f}x cpu)",
                f"PC-BASIC {pc[0]:.1f} s (est. from a scaled run); goal >= 5x", pc[0] / r[0] >= 5)


def recorder(args) -> None:
    print("== the arm's recorder", flush=True)
    import numpy as np

    from plant import Arm

    def drive(batch: bool, dt: float):
        arm = Arm(seed=5)
        arm.place({"axis2": 70.0, "axis3": 58.0}, 0.0)       # it crosses the regions
        rng = np.random.default_rng(1)
        cmds, t = [(0.05, 0, 1)], 0.1
        for _ in range(150):
            cmds.append((t, int(rng.integers(1, 6)), int(rng.integers(0, 3))))
            t += float(rng.uniform(0.01, 0.4))
        times = np.arange(0.0, t + 2.0, dt)
        spent, ci = 0.0, 0
        for tt in times:
            while ci < len(cmds) and cmds[ci][0] < tt:
                tc, a, d = cmds[ci]
                ci += 1
                arm.set_enable(tc, True) if a == 0 else arm.set_drive(tc, a, d)
                arm.voltage(1, tc)
            t0 = time.perf_counter()
            arm.want_samples([float(tt)]) if batch else arm.sample(float(tt))
            spent += time.perf_counter() - t0
        t0 = time.perf_counter()
        if batch:
            arm.take_samples()
        return len(times), spent + time.perf_counter() - t0

    n_old, t_old = drive(False, 0.005)
    n_new, t_new = drive(True, 0.001)
    rate_new, rate_old = n_new / t_new, n_old / t_old
    row("recorder, samples per second", f"{rate_new:,.0f}/s (batch)",
        f"one Arm.sample each: {rate_old:,.0f}/s ({rate_new / rate_old:.0f}x); goal >= 100,000/s",
        rate_new >= 100_000)


def teach(args) -> None:
    print("== TEACH's saved routine on the arm", flush=True)
    from retro.session import RunSpec, Session
    best, best_cpu, virtual = None, None, None
    for _ in range(args.repeats + 1):
        s = Session(RunSpec("TEACH", inputs=TEACH_INPUT.split()))
        t0, c0 = time.perf_counter(), time.process_time()
        s.run()
        dt, dc = time.perf_counter() - t0, time.process_time() - c0
        virtual = s.basic_run.tstates / s.spec.hz
        best = dt if best is None else min(best, dt)
        best_cpu = dc if best_cpu is None else min(best_cpu, dc)
    teach_bas = str(REPO / "basic_src" / "TEACH.BAS")
    whole = wall_of(RETRO + ["run", teach_bas], TEACH_INPUT, repeats=args.repeats)
    row("TEACH without a chart, times real time", f"{virtual / whole[0]:.0f}x (whole command "
        f"{whole[0]:.2f} s wall, {whole[1]:.2f} s cpu, for {virtual:.1f} virtual s)",
        f"the run alone {virtual / best:.0f}x wall, {virtual / best_cpu:.0f}x per cpu s; "
        "goal >= 200x", virtual / whole[0] >= 200)
    with tempfile.TemporaryDirectory() as td:
        chart = wall_of(RETRO + ["run", teach_bas, "--chart", str(Path(td) / "t.png")],
                        TEACH_INPUT, repeats=args.repeats)
    row("TEACH --chart, whole command", f"{chart[0]:.2f} s wall ({chart[1]:.2f} s cpu)",
        f"without the chart {whole[0]:.2f} s; goal < 2 s", chart[0] < 2.0)


def i8080(args) -> None:
    print("== the 8080 core", flush=True)
    import bench_i8080
    mhz = bench_i8080.main(1.0 if args.quick else 2.5)
    row("8080 core, emulated MHz", f"{mhz:.2f} MHz", "goal >= 30 MHz", mhz >= 30)
    import bench_cputest
    got = bench_cputest.measure("CPUTEST.COM")
    if got is None:
        row("8080 core, CPUTEST.COM", "skipped", f"set {bench_cputest.ENV}", None)
    else:
        tstates, cpu_s, mhz, passed = got
        row("8080 core, CPUTEST.COM", f"{mhz:.2f} MHz per CPU s ({cpu_s:.1f} s)",
            "goal >= 30 MHz" + ("" if passed else "; the exerciser FAILED"),
            mhz >= 30 and passed)


def figures(args) -> None:
    print("== retro figures", flush=True)
    import resource
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    with tempfile.TemporaryDirectory() as td:
        t0 = time.perf_counter()
        p = subprocess.Popen(RETRO + ["figures", "--out", str(Path(td) / "figs")], cwd=REPO,
                             env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        first = p.stderr.readline()
        t_first = time.perf_counter() - t0
        rest = p.stderr.read()
        out = p.stdout.read()
        status = p.wait()
        wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)     # with its worker processes
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if status != 0:
        raise SystemExit(f"bench_all: retro figures -> status {status}\n{rest[-2000:]}")
    print(f"    first line: {first.strip()}\n    {out.strip()}")
    row("retro figures, wall", f"{wall:.1f} s ({cpu:.1f} s cpu, workers included)",
        "goal < 30 s (README once: 180 s)", wall < 30)
    row("retro figures, first progress line", f"{t_first:.2f} s", "goal <= 2 s", t_first <= 2)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=2, help="runs per figure; best of (default 2)")
    ap.add_argument("--quick", action="store_true", help="shorter 8080 run")
    ap.add_argument("--no-figures", action="store_true", help="skip retro figures (~30 s)")
    ap.add_argument("--no-peers", action="store_true", help="skip mbasic and PC-BASIC")
    args = ap.parse_args(argv)
    print(f"# bench_all: {load()}", flush=True)
    t0 = time.perf_counter()
    startup(args)
    interpreter(args)
    recorder(args)
    teach(args)
    i8080(args)
    if not args.no_figures:
        figures(args)
    print(f"\n== summary ({time.perf_counter() - t0:.0f} s; at the start and at the end: see the "
          f"load lines)")
    w = max(len(r[0]) for r in ROWS)
    for fig, measured, beside, met in ROWS:
        mark = "" if met is None else ("met" if met else "NOT met")
        print(f"  {fig:<{w}}  {measured:<44s} {mark:8s} {beside}")
    print(f"# bench_all: {load()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
