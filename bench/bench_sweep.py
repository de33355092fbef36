"""Speed of retro sweep: a 64-point TEACH sweep, serial against 2 local dask workers.

NOT a test.  It runs what a user types, twice, one after the other, as new processes:

    retro sweep TEACH.BAS --vary zeta=... --vary wn=... --vary payload=... --engine serial
    retro sweep TEACH.BAS --vary zeta=... --vary wn=... --vary payload=... --workers 2

(both with ``--no-plots --no-progress``: the plots cost the same either way) and prints,
for each, the command's whole wall time (Python's start, the imports, for dask importing
it and starting the LocalCluster, every point, closing) and the CPU time of all its
processes (the command and its workers); then the ratio of the wall times (the goal is
>= 1.7x on 2 cores), the seconds of the dask run spent starting the cluster (counted in
its time), whether both wrote the same rows, and the load average before and after.
A warm-up point first fills retro's compiled-program cache, as any earlier run would.
Last, for reference, the same points on a plain ``multiprocessing`` Pool of forked
processes, no dask (``--no-reference`` skips it): the most 2 processes give here.

    python bench/bench_sweep.py [--points 64] [--virtual-seconds S] [--workers 2]

Each point is TEACH's whole saved routine (``YES``, ``NO``, ``1``; 18 positions, about
100 virtual s) on an arm from a grid of zeta x wn x payload; ``--virtual-seconds``
shortens every run to that budget.

Other programs on the machine take cores from the workers: when the load before the
run is above ``BUSY`` the wall ratio says little, and it says so.  Linux's autogroup
scheduler (``/proc/sys/kernel/sched_autogroup_enabled``) shares the CPU fairly between
sessions, not processes: while another session keeps a core busy, two workers get no
more CPU than one process.  The CPU times still compare: the dask run's CPU beyond the
serial run's is what dask costs.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]              # this tree's retro
TEACH = str(ROOT / "basic_src" / "TEACH.BAS")
SAVED = ["YES", "NO", "1"]
BUSY = 0.5          # load average (other programs) above which 2 workers cannot both run


def grid(points: int) -> dict:
    """zeta x wn x payload with about ``points`` points (4 x 4 x 4 for 64)."""
    k = max(1, round(points ** (1 / 3)))
    m = max(1, math.ceil(points / (k * k)))

    def span(a, b, j):                  # one value: the start alone
        return f"{a}:{b}:{j}" if j > 1 else f"{a}"
    return {"zeta": span(0.13, 0.20, k), "wn": span(7.4, 9.0, k), "payload": span(0, 1, m)}


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)    # waited-for children and theirs
    return r.ru_utime + r.ru_stime


def run_command(words: list, env: dict) -> tuple[float, float, str]:
    """Run ``python -m retro.cli WORDS``: (wall s, CPU s of it and its workers, stdout)."""
    c0, t0 = _children_cpu(), time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "retro.cli", *words], env=env, cwd=ROOT,
                       capture_output=True, text=True)
    wall, cpu = time.perf_counter() - t0, _children_cpu() - c0
    if p.returncode != 0:
        sys.exit(f"bench_sweep: retro {' '.join(words[:2])} ... failed ({p.returncode}):\n"
                 f"{p.stderr[-2000:]}")
    return wall, cpu, p.stdout


def pool_child(points: int, virtual_seconds: float, workers: int) -> None:
    """The reference: the same points on a plain multiprocessing Pool (forked, no dask)."""
    import multiprocessing

    sys.path.insert(0, str(ROOT))
    from retro.sweep import make_plan, make_study, point
    study = make_study(TEACH, SAVED, max_virtual_seconds=virtual_seconds)
    plan = make_plan(study, grid(points))
    args = [(plan.study, plan.names, v, k) for k, v in zip(plan.keys, plan.points)]
    with multiprocessing.get_context("fork").Pool(workers) as pool:
        rows = list(pool.starmap(point.evaluate, args, chunksize=1))
    if len(rows) != len(args) or any(r["error"] for r in rows):
        sys.exit("bench_sweep: the reference pool's points failed")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=64)
    ap.add_argument("--virtual-seconds", type=float, default=3600.0,
                    help="each run's budget (default: TEACH's whole routine)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--no-reference", action="store_true",
                    help="skip the reference run on a plain multiprocessing Pool")
    ap.add_argument("--pool-child", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.pool_child:
        return pool_child(a.points, a.virtual_seconds, a.workers)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])])}
    g = grid(a.points)
    cores = os.cpu_count() or 1
    with tempfile.TemporaryDirectory(prefix="bench_sweep-") as tmp:
        answers = Path(tmp) / "answers"
        answers.write_text("\n".join(SAVED) + "\n")
        common = ["sweep", TEACH, "--input", str(answers), "--no-plots", "--no-progress",
                  "--max-virtual-seconds", str(a.virtual_seconds)]
        run_command([*common, "--vary", "wn=8.2", "--max-virtual-seconds", "0.5",
                     "--engine", "serial", "--out", f"{tmp}/warm"], env)
        vary = [w for k, v in g.items() for w in ("--vary", f"{k}={v}")]
        load0 = os.getloadavg()
        n = math.prod(int(v.rsplit(":", 1)[1]) if ":" in v else 1 for v in g.values())
        print(f"{n} points of TEACH's saved routine; {cores} cores; load average before: "
              f"{load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f}")
        t_s, cpu_s, _ = run_command([*common, *vary, "--engine", "serial",
                                     "--out", f"{tmp}/serial"], env)
        t_d, cpu_d, out_d = run_command([*common, *vary, "--workers", str(a.workers),
                                         "--out", f"{tmp}/dask"], env)
        t_p = cpu_p = None
        if not a.no_reference and sys.platform.startswith("linux"):
            c0, t0 = _children_cpu(), time.perf_counter()
            subprocess.run([sys.executable, __file__, "--pool-child", "--points", str(a.points),
                            "--virtual-seconds", str(a.virtual_seconds),
                            "--workers", str(a.workers)], env=env, check=True)
            t_p, cpu_p = time.perf_counter() - t0, _children_cpu() - c0
        load1 = os.getloadavg()
        same = (Path(tmp, "serial", "results.csv").read_text()
                == Path(tmp, "dask", "results.csv").read_text())
    m = re.search(r"on (a LocalCluster of .*?|this process); .*?s, ([\d.]+) s of it starting",
                  out_d)
    if m is None:
        sys.exit(f"bench_sweep: the dask run did not run on a LocalCluster:\n{out_d}")
    where, start = m.group(1), float(m.group(2))
    w = 44
    print(f"{'whole command (Python start to exit)':{w}s}      wall   CPU, all processes")
    print(f"{'retro sweep ... --engine serial':{w}s}{t_s:8.1f} s  {cpu_s:8.1f} s   "
          f"{t_s / n:.2f} s a point")
    print(f"{f'retro sweep ... --workers {a.workers}':{w}s}{t_d:8.1f} s  {cpu_d:8.1f} s   "
          f"{t_d / n:.2f} s a point, on {where}")
    print(f"{'  of which importing dask, starting cluster':{w}s}{start:8.1f} s   (counted)")
    print(f"{f'ratio serial / {a.workers} workers (wall)':{w}s}{t_s / t_d:8.2f} x   "
          f"(goal >= 1.7 x)")
    print(f"{'CPU of the dask run beyond the serial run':{w}s}{cpu_d - cpu_s:+8.1f} s")
    if t_p is not None:
        print(f"reference, no dask: the same points on a plain multiprocessing Pool({a.workers}), "
              f"forked, as a whole command:")
        print(f"{f'  Pool({a.workers})':{w}s}{t_p:8.1f} s  {cpu_p:8.1f} s   "
              f"ratio serial / Pool {t_s / t_p:.2f} x: what {a.workers} processes give here")
    print(f"same rows: {same}")
    print(f"load average after: {load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f}")
    try:
        autogroup = Path("/proc/sys/kernel/sched_autogroup_enabled").read_text().strip() == "1"
    except OSError:
        autogroup = False
    if autogroup:
        print("autogroup scheduling is on: this session's processes share one fair slice of "
              "the CPU with every other busy session's")
    if load0[0] > BUSY:
        print(f"the machine was busy before the run (load {load0[0]:.2f} on {cores} cores): "
              f"the workers shared the cores with other programs, so the wall ratio is not "
              f"meaningful; the CPU times are")


if __name__ == "__main__":
    main()
