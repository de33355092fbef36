"""A whole sweep: plan the points, skip the finished ones, run the rest, write it all down.

    from retro.sweep import sweep
    rows = sweep("TEACH", vary={"zeta": "0.12:0.22:3", "wn": "7:9:3"},
                 inputs=["YES", "NO", "1"], out="teach-sweep")
    rows[0]["residual_fe_m_s"], rows[0]["error"]

``sweep`` returns the table, one dict per point in the points' order (``as_array``
turns it into a numpy structured array).  ``retro sweep`` (``retro/sweep/cli.py``) is
the same on the command line.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from . import engines
from .results import ResultsFile
from .spec import Plan, Study, SweepUsageError, parse_sample, parse_vary, plan


@dataclass
class SweepRun:
    """What a sweep did: the rows (the points' order), and how they came about."""

    rows: list
    plan: Plan
    ran: int = 0                 # points run this time
    skipped: int = 0             # points already in results.csv (--resume)
    failed: int = 0              # of all rows, those with an error
    engine: str = "serial"
    where: str = "this process"
    wall_s: float = 0.0
    start_s: float = 0.0         # of wall_s: starting (or reaching) the dask cluster
    out: Path | None = None
    files: list = field(default_factory=list)


def make_study(listing: str, inputs=(), *, dialect="bascom", machine="hle", pose=None,
               plant_config=None, noise_seed=0, sample_ms=10.0,
               max_virtual_seconds=3600.0) -> Study:
    """The shared part of every point (``listing``: a path or CONTROL, TEACH, ...)."""
    from plant.config import DEFAULT_PATH
    from retro.session import listing_text
    try:
        text = listing_text(listing)
    except (OSError, FileNotFoundError):
        raise SweepUsageError(f"cannot read the listing {listing}") from None
    cfg_path = Path(plant_config) if plant_config is not None else DEFAULT_PATH
    try:
        cfg_text = cfg_path.read_text()
    except OSError as exc:
        raise SweepUsageError(f"cannot read {cfg_path}: {exc.strerror}") from None
    if not sample_ms > 0:
        raise SweepUsageError(f"--sample-ms {sample_ms}: must be > 0")
    return Study(str(listing), text, cfg_text, tuple(str(x) for x in inputs), dialect, machine,
                 tuple(sorted((pose or {}).items())), int(noise_seed), float(sample_ms),
                 float(max_virtual_seconds))


def _config(study: Study):
    import tomllib

    from plant import PlantConfigError
    from plant.config import config_from_dict
    try:
        return config_from_dict(tomllib.loads(study.config_text))
    except (PlantConfigError, tomllib.TOMLDecodeError) as exc:
        raise SweepUsageError(f"plant: {exc}") from None


def make_plan(study: Study, vary=(), sample=(), n=None, seed=0) -> Plan:
    """``vary``/``sample``: 'NAME=SPEC' strings, or dicts NAME -> spec text or values."""
    cfg = _config(study)

    def specs(items):
        if isinstance(items, dict):
            out = []
            for k, v in items.items():
                if not isinstance(v, str):
                    v = ",".join(str(x).lower() if isinstance(x, bool) else str(x) for x in v)
                out.append(f"{k}={v}")
            return out
        return list(items)
    varies = [parse_vary(s, cfg) for s in specs(vary)]
    samples = [parse_sample(s, cfg) for s in specs(sample)]
    return plan(study, varies, samples, n, seed)


def _stderr(msg: str) -> None:
    print(f"retro: {msg}", file=sys.stderr)


def run_plan(p: Plan, out=None, *, engine="serial", workers=None, scheduler=None,
             resume=False, progress=False, say=_stderr) -> SweepRun:
    """Run the plan's points (those not done yet with ``resume``); see the module."""
    t0 = time.monotonic()
    results = ResultsFile(out, p.names) if out is not None else None
    done = {}
    fresh = False                       # results.csv made by this run
    if results is not None and results.exists():
        if not resume:
            raise SweepUsageError(f"{results.path} exists: --resume to continue that sweep, "
                                  f"or choose another --out")
        done = results.read()
    elif results is not None:
        results.start()
        fresh = True
    finished = {k for k, r in done.items() if r["error"] == ""}
    tasks = [(k, v) for k, v in zip(p.keys, p.points) if k not in finished]
    new = {}
    bar = _bar(len(tasks), progress)

    def on_row(row):
        new[row["key"]] = row
        if results is not None:
            results.append(row)
        bar.failed += bool(row["error"])
        bar.update(1)

    run = SweepRun([], p, skipped=len(p.keys) - len(tasks), out=Path(out) if out else None)
    try:
        if engine == "dask" and tasks:
            try:
                run.where, run.start_s = engines.run_dask(p.study, p.names, tasks, on_row,
                                                          workers, scheduler)
                run.engine = "dask"
            except engines.DaskMissing as exc:
                say(f"{exc}; running serially")
        if run.engine != "dask":
            engines.run_serial(p.study, p.names, [t for t in tasks if t[0] not in new], on_row)
    except SweepUsageError:
        # Nothing ran (e.g. no scheduler at --scheduler): leave no header-only results.csv
        # that would make the same command ask for --resume.
        if fresh and not new:
            results.path.unlink(missing_ok=True)
            results = None
        raise
    finally:
        bar.close()
        rows = {**done, **new}
        ordered = [rows[k] for k in p.keys if k in rows]
        others = [r for k, r in rows.items() if k not in set(p.keys)]
        if results is not None and results.path.exists():
            results.rewrite(ordered + others)
    run.rows = ordered
    run.ran = len(new)
    run.failed = sum(bool(r["error"]) for r in ordered)
    run.wall_s = time.monotonic() - t0
    return run


class _Bar:
    """tqdm's bar with done / failed / remaining; silent when not wanted."""

    def __init__(self, total: int, show: bool):
        self.total, self.failed, self.n = total, 0, 0
        self.tq = None
        if show and total:
            from tqdm import tqdm
            self.tq = tqdm(total=total, unit="point", file=sys.stderr, dynamic_ncols=True,
                           desc="retro sweep", bar_format="{desc}: {percentage:3.0f}%|{bar}| "
                           "[{elapsed}<{remaining}, {rate_fmt}{postfix}]")
            self._postfix()

    def _postfix(self):
        self.tq.set_postfix_str(f"done {self.n - self.failed}, failed {self.failed}, "
                                f"left {self.total - self.n}", refresh=False)

    def update(self, k: int) -> None:
        self.n += k
        if self.tq is not None:
            self._postfix()
            self.tq.update(k)

    def close(self) -> None:
        if self.tq is not None:
            self.tq.close()


def _bar(total, show):
    return _Bar(total, show)


def sweep(listing: str, vary=(), sample=(), *, n=None, seed=0, inputs=(), out=None,
          resume=False, engine="serial", workers=None, scheduler=None, dialect="bascom",
          machine="hle", pose=None, plant_config=None, noise_seed=0, sample_ms=10.0,
          max_virtual_seconds=3600.0, progress=False, plots=True, run_info=False):
    """Run ``listing`` on the arm at every point; returns the rows (list of dicts).

    ``vary``: NAME -> 'START:STOP:N' or a list of values (or 'NAME=SPEC' strings);
    ``sample``: NAME -> 'normal(mu,sigma)' etc., ``n`` draws seeded by ``seed``;
    ``inputs``: the typed lines.  With ``out`` the rows also go to ``out/results.csv``
    with plots and ``out/README.md``; ``resume`` skips the points already there.
    ``engine='dask'`` runs on dask.distributed (``workers`` local processes, or the
    cluster at ``scheduler``); the default runs here, which needs no ``__main__`` guard.
    ``run_info=True`` returns the ``SweepRun`` (counts, timing) instead of the rows.
    Raises ``SweepUsageError`` for a sweep that cannot run (the message says why).
    """
    study = make_study(listing, inputs, dialect=dialect, machine=machine, pose=pose,
                       plant_config=plant_config, noise_seed=noise_seed, sample_ms=sample_ms,
                       max_virtual_seconds=max_virtual_seconds)
    p = make_plan(study, vary, sample, n, seed)
    r = run_plan(p, out, engine=engine, workers=workers, scheduler=scheduler, resume=resume,
                 progress=progress)
    if out is not None:
        from .summary import write_summary
        r.files = write_summary(r, plots=plots)
    return r if run_info else r.rows
