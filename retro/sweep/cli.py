"""``retro sweep LISTING --vary NAME=START:STOP:N ... [--sample NAME=DIST --n K] --out DIR``.

Runs the listing on the simulated arm at every point and writes ``DIR/results.csv``
(a row per point), the plots and ``DIR/README.md``.  See ``retro/sweep/spec.py`` for
the names, ``retro/sweep/point.py`` for the measures.  Exit status 0 when the sweep
ran (failed points are rows with an ``error``, counted on stderr), 2 for a usage error.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from .spec import SweepUsageError


def add_sweep_arguments(p: argparse.ArgumentParser) -> None:
    from retro import basic
    p.add_argument("listing", help="the .BAS file, or CONTROL, TEACH, SQBODE, TRIDENT2")
    p.add_argument("--vary", action="append", default=[], metavar="NAME=START:STOP:N",
                   help="N values of NAME from START to STOP (or NAME=A,B,C); NAME is a "
                        "dino.toml field (zeta, wn, axis1.valve.t_open_s, ...), payload, "
                        "pose.axisN, input.K, noise_seed, dialect or machine; repeatable")
    p.add_argument("--sample", action="append", default=[], metavar="NAME=DIST",
                   help="draw NAME from normal(mu,sigma), uniform(a,b) or lognormal(mu,sigma); "
                        "repeatable; needs --n")
    p.add_argument("--n", type=int, default=None, metavar="K", help="draws of the --sample names")
    p.add_argument("--seed", type=int, default=0, help="seed of the --sample draws (default 0)")
    p.add_argument("--input", type=Path, metavar="FILE",
                   help="typed lines, one per INPUT (input.K replaces line K)")
    p.add_argument("--dialect", choices=basic.DIALECTS, default="bascom")
    p.add_argument("--machine", choices=("hle", "lle"), default="hle")
    p.add_argument("--pose", metavar="AXIS=DEG,...", help="the arm's start pose, as retro run's")
    p.add_argument("--plant-config", type=Path, metavar="FILE.toml",
                   help="the arm's constants (default: plant/dino.toml)")
    p.add_argument("--noise-seed", type=int, default=0, help="seed of the arm's sensor noise")
    p.add_argument("--sample-ms", type=float, default=10.0,
                   help="the arm's samples for the measures, every N virtual ms (default 10)")
    p.add_argument("--max-virtual-seconds", type=float, default=3600.0, metavar="N",
                   help="each point's budget of 8080 time (default 3600)")
    p.add_argument("--engine", choices=("dask", "serial"), default="dask",
                   help="dask: dask.distributed (default; serial if it is not installed); "
                        "serial: one point after another here")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="worker processes of the local cluster (default: the core count)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="use the dask cluster whose scheduler is at ADDRESS (tcp://host:8786)")
    p.add_argument("--out", type=Path, required=True, metavar="DIR",
                   help="where results.csv, the plots and README.md go")
    p.add_argument("--resume", action="store_true",
                   help="continue DIR's sweep: run only the points not yet done "
                        "(failed points run again)")
    p.add_argument("--no-plots", action="store_true", help="write no plots")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _say(msg: str) -> None:
    print(f"retro: {msg}", file=sys.stderr)


def cmd_sweep(args, argv=None) -> int:
    from retro.session import parse_pose

    from .runner import make_plan, make_study, run_plan
    from .summary import write_summary
    try:
        typed = []
        if args.input is not None:
            try:
                typed = args.input.read_text(encoding="latin-1").splitlines()
            except OSError as exc:
                raise SweepUsageError(f"cannot read {args.input}: {exc.strerror}") from None
        try:
            pose = parse_pose(args.pose) if args.pose else None
        except ValueError as exc:
            raise SweepUsageError(str(exc)) from None
        if args.out.exists() and not args.out.is_dir():
            raise SweepUsageError(f"--out {args.out}: exists and is not a folder")
        if args.workers is not None and args.workers < 1:
            raise SweepUsageError(f"--workers {args.workers}: must be at least 1")
        study = make_study(args.listing, typed, dialect=args.dialect, machine=args.machine,
                           pose=pose, plant_config=args.plant_config, noise_seed=args.noise_seed,
                           sample_ms=args.sample_ms, max_virtual_seconds=args.max_virtual_seconds)
        plan = make_plan(study, args.vary, args.sample, args.n, args.seed)
        try:
            args.out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise SweepUsageError(f"--out {args.out}: cannot make the folder "
                                  f"({exc.strerror})") from None
        run = run_plan(plan, args.out, engine=args.engine, workers=args.workers,
                       scheduler=args.scheduler, resume=args.resume,
                       progress=not args.no_progress, say=_say)
    except SweepUsageError as exc:
        _say(str(exc))
        return 2
    except KeyboardInterrupt:
        _say(f"interrupted; the points done are in {args.out}/results.csv "
             "(--resume continues)")
        return 130
    words = sys.argv[1:] if argv is None else list(argv)
    command = shlex.join(["retro", *words]) if words[:1] == ["sweep"] else None
    run.files = write_summary(run, plots=not args.no_plots, command=command)
    failed = f", {run.failed} failed (their error is in results.csv)" if run.failed else ""
    start = f", {run.start_s:.1f} s of it starting the cluster" if run.engine == "dask" else ""
    print(f"retro sweep: {len(run.rows)} points ({run.ran} run, {run.skipped} already done"
          f"{failed}) on {run.where}; {run.wall_s:.1f} s{start} -> {args.out}/results.csv, "
          f"{args.out}/README.md")
    return 0
