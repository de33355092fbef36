"""``retro figures [--out DIR] [--only 4.3,5.1,...] [--format png|svg] [--jobs N]``.

    python -m retro.report.cli --out figures

Runs everything behind the report's figures (two worker processes by default), writes
each figure's picture and CSV into DIR, and DIR/REPORT.md + DIR/index.html with the
table of statements and verdicts.  Progress goes to stderr; the time to stdout.
"""

from __future__ import annotations

import argparse
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from pathlib import Path

ALL_IDS = (["abstract", "3.4.1", "3.4.2", "3.4.3", "3.4.4", "3.4.5", "3.4.6", "3.4.7", "3.4.8",
            "3.4.9", "3.4.10", "3.4.11", "3.4.12", "3.6.2", "4.1", "4.2", "4.3"]
           + [f"5.{k}" for k in range(1, 10)]
           + ["6.2.1", "6.2.2", "6.2.3", "6.2.4", "6.2-regions", "6.2-zero"]
           + ["7-adaptive"])


def add_figures_arguments(parser: argparse.ArgumentParser) -> None:
    from .. import cliargs

    parser.add_argument("--out", default="figures", type=cliargs.output_dir,
                        help="output directory (default: figures)")
    parser.add_argument("--only", default=None, type=_only, metavar="IDS",
                        help="comma-separated figure ids (a prefix such as 6.2 selects a group); "
                             "the ids: " + ", ".join(ALL_IDS))
    parser.add_argument("--format", default="png", choices=("png", "svg"), help="picture format")
    parser.add_argument("--jobs", type=cliargs.whole_in(1, cliargs.MAX_WORKERS), default=2,
                        help="worker processes (default 2)")


def _only(text: str) -> str:
    """argparse type of --only: the text, once every id in it is known."""
    try:
        expand_only(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return text


def expand_only(text: str | None):
    """The figure ids selected by --only; None = all.  '6.2' selects 6.2.1-6.2.4, 6.2-*."""
    if not text:
        return None
    want = [w.strip() for w in text.split(",") if w.strip()]
    sel = {f for f in ALL_IDS for w in want if f == w or f.startswith(w + ".")
           or f.startswith(w + "-")}
    unknown = [w for w in want
               if not any(f == w or f.startswith(w + ".") or f.startswith(w + "-")
                          for f in ALL_IDS)]
    if unknown:
        raise ValueError(f"unknown figure(s): {', '.join(unknown)}; known: {', '.join(ALL_IDS)}")
    return sel


# ---------------------------------------------------------------- the tasks (run in workers)
def _t_ch4(out, fmt, only):
    from . import figures_ch4
    return figures_ch4.run(Path(out), fmt, only)


def _t_ch5(out, fmt, only):
    from plant import load_config

    from . import figures_ch5
    cfg = load_config()
    return figures_ch5.run(Path(out), fmt, only,
                           arm_model=(cfg["axis1.fully_extended.zeta"],
                                      cfg["axis1.fully_extended.wn"]))


def _t_fe(out, fmt, only):
    from . import figures_ch6
    return figures_ch6.fe_figures(Path(out), fmt, only)


def _t_teach(out, fmt, only):
    from . import figures_ch6
    plain = figures_ch6.teach_routine(False)
    comp = figures_ch6.teach_routine(True)
    figs, _ = figures_ch6.cc_figures(Path(out), fmt, plain, comp, only)
    claim = figures_ch6.teach_fe_claim(plain, comp)
    free = figures_ch6.abstract_free_claim(plain, comp)
    poses = [s["pose"] for s in figures_ch6.teach_stops(*plain)]
    return figs, claim, poses, free


def _t_regions(out, fmt, only, poses):
    from . import figures_ch6
    return figures_ch6.region_figure(Path(out), fmt, poses)


def _t_asymptotes(out, fmt, only):
    from . import figures_ch3
    return figures_ch3.asymptote_figures(Path(out), fmt, only)


def _t_inputs(out, fmt, only):
    from . import figures_ch3
    return [figures_ch3.input_figure(Path(out), fmt)]


def _t_abstract(out, fmt, only):
    from . import statements
    return [statements.abstract_figure()]


def _t_bode_point(F):
    from . import bode
    return bode.sqbode_point(F)


def _t_adaptive(out, fmt, only):
    """Ch. 7, beyond 1983: stops designed from the mode identified at each configuration
    (retro.ident.adaptive) against the fixed per-region constants."""
    from .figures_ch7 import adaptive_figure

    n = adaptive_figure(Path(out), fmt)
    return adaptive_claim_figure(n, fmt)


def adaptive_claim_figure(n: dict, fmt: str):
    """§7's sentence against the payload runs of retro.ident.adaptive: do the fixed 1983
    constants stop being effective when the end-effector load changes?"""
    import csv as _csv

    from .common import ASSUMED, Claim, FigureOut, swing
    from .figures_ch6 import EFFECTIVE_PCT
    every = n["all"]
    rows = list(_csv.DictReader(open(n["csv"])))
    loaded = [(float(r["payload_kg"]), r["region"], float(r["res_1983_pct"]),
               float(r["res_adaptive_pct"]))
              for r in rows if r["part"].startswith("payload") and float(r["payload_kg"]) > 0]
    worst = max(x[2] for x in loaded)
    txt = "; ".join(f"{m:g} kg {'FE' if g == 'fully extended' else 'CC'}: {b:.0f} % (adaptive "
                    f"{a:.0f} %)"
                    for m, g, b, a in loaded)
    claim = Claim(
        "7-adaptive",
        "§7: a compensator that is not adaptive will no longer be effective when a parameter such "
        "as "
                      "the end-effector load changes significantly",
        f"the 1983 constants with a load in the hand, residual % of a plain stop: {txt} "
        f"(effective, ours: < "
        f"{EFFECTIVE_PCT:g} %). Beyond the report: stops designed from the mode identified at each "
        f"of "
        f"{every['n']} configurations and payloads average {every['mean_adaptive_pct']:.1f} % "
        f"against "
        f"{every['mean_1983_pct']:.1f} % for the 1983 constants",
        worst >= EFFECTIVE_PCT, kind=ASSUMED,
        quote="If a compensator is not adaptive, then every time a parameter is significantly "
        "changed, such as the "
              "end effector load, the compensator will no longer be effective.",
        note="the payload model (a point mass adding m·R² to the axis's inertia) and the arm's "
        "inertia are assumed "
             "(plant/MODEL.md); on it the fixed constants lose ground with the load but stay "
             "effective by our line",
        sensitivity=swing(EFFECTIVE_PCT, lambda x: (worst >= x, f"worst {worst:.0f} % vs {x:g} %"),
                          "threshold",
                          unit=" %"))
    fig = FigureOut("7-adaptive", "Beyond 1983: adaptive stops across the workspace and payloads",
                    files=[f"adaptive.{fmt}", "adaptive.csv"], claims=[claim], numbers=n)
    return [fig]


def _t_fit(out, fmt, only):
    from . import fit
    return [fit.fig_3_6_2(Path(out), fmt)]


class Progress:
    """tqdm's bar at a terminal; one line per job done in a log (a CI log gets no
    carriage-return redraws)."""

    def __init__(self, total: int, stream=None):
        self.total, self.done, self.t0 = total, 0, time.monotonic()
        self.stream = stream if stream is not None else sys.stderr
        self.bar = None
        if getattr(self.stream, "isatty", lambda: False)():
            from tqdm import tqdm
            self.bar = tqdm(total=total, file=self.stream, unit="job", desc="retro figures",
                            dynamic_ncols=True)

    def step(self, what: str) -> None:
        self.done += 1
        if self.bar is not None:
            self.bar.set_postfix_str(what[:40], refresh=False)
            self.bar.update(1)
            if self.done >= self.total:
                self.bar.close()
            return
        self.stream.write(f"[{self.done}/{self.total}] {time.monotonic() - self.t0:5.1f} s  "
                          f"{what}\n")
        self.stream.flush()


ORDER = {fid: k for k, fid in enumerate(ALL_IDS)}


def cmd_figures(args) -> int:
    """``retro figures``: each figure's run on worker processes, then the page."""
    t0 = time.monotonic()
    try:
        only = expand_only(args.only)
    except ValueError as e:
        print(f"retro: figures: {e}", file=sys.stderr)
        return 2
    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        print(f"retro: figures: cannot make the folder {out}: {exc.strerror}", file=sys.stderr)
        return 2
    print(f"retro figures: rerunning the report on {max(1, args.jobs)} worker processes "
          f"-> {out}/", file=sys.stderr, flush=True)     # the first line at once
    from . import bode
    fmt = args.format
    jobs = _jobs(str(out), fmt, only)
    regions = only is None or "6.2-regions" in only
    prog = Progress(len(jobs) + (1 if regions else 0) + 1)
    print(f"retro figures: {len(jobs)} runs", file=sys.stderr, flush=True)
    ran = _run_jobs(jobs, max(1, args.jobs), (str(out), fmt, only), regions, prog)
    if ran is None:
        return 70
    figs, points, extra_claims = ran
    if points:
        figs += bode.figures(points, out, fmt, only)
    for fid, c in extra_claims:
        for f in figs:
            if f.fig_id == fid:
                f.claims.append(c)
    figs.sort(key=lambda f: ORDER.get(f.fig_id, 99))
    _write_page(out, figs, t0, prog)
    return 0


def _jobs(out: str, fmt: str, only) -> list:
    """The runs the figures in ``only`` (None: all) need: (name, function, arguments)."""
    from . import bode

    def want(prefix):
        return only is None or any(f.startswith(prefix) for f in only)
    need_teach = only is None or bool(only & {"6.2.3", "6.2.4", "6.2-regions", "abstract"})
    common = (out, fmt, only)
    jobs = []
    if need_teach:
        jobs.append(("TEACH on the arm", _t_teach, common))
    if only is None or bool(only & {f"3.4.{k}" for k in range(6, 13)}):
        jobs += [(f"SQBODE F={F}", _t_bode_point, (F,)) for F in bode.SQBODE_F]
    if only is None or bool(only & {"3.4.1", "3.4.2", "3.4.3", "3.4.4"}):
        jobs.append(("§3.4 asymptotes", _t_asymptotes, common))
    if only is None or "3.4.5" in only:
        jobs.append(("§3.4.5 inputs on the arm", _t_inputs, common))
    if want("abstract"):
        jobs.append(("the abstract's statements", _t_abstract, common))
    if want("4."):
        jobs.append(("chapter 4", _t_ch4, common))
    if want("5.") or want("6.2-zero"):
        jobs.append(("chapter 5, eq. 3-6 zero", _t_ch5, common))
    if only is None or bool(only & {"6.2.1", "6.2.2"}):
        jobs.append(("CONTROL fully extended", _t_fe, common))
    if want("3.6"):
        jobs.append(("CONTROL step, fit", _t_fit, common))
    if want("7"):
        jobs.insert(0, ("adaptive stops (ch. 7)", _t_adaptive, common))
    return jobs


def _run_jobs(jobs, workers: int, common, regions: bool, prog):
    """Run ``jobs`` on ``workers`` processes: (figures, SQBODE points, extra claims), or
    None when one failed (said on stderr; the others are cancelled)."""
    figs, points, extra_claims = [], [], []
    _out, _fmt, only = common
    with ProcessPoolExecutor(max_workers=workers) as ex:
        pending = {ex.submit(fn, *a): name for name, fn, a in jobs}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                name = pending.pop(fut)
                try:
                    res = fut.result()
                except Exception as exc:            # a bug in one figure's run
                    # Stop at once, naming the run, rather than wait for the others and end
                    # in a traceback (issue 11); the page would be missing figures.
                    for other in pending:
                        other.cancel()
                    ex.shutdown(wait=False, cancel_futures=True)
                    print(f"\nretro: figures: the run '{name}' failed "
                          f"({type(exc).__name__}: {exc}); no page was written",
                          file=sys.stderr, flush=True)
                    return None
                if name.startswith("SQBODE"):
                    points.append(res)
                elif name.startswith("TEACH"):
                    f, claim, poses, free = res
                    figs += [x for x in f if only is None or x.fig_id in only]
                    extra_claims.append(("abstract", free))
                    if regions:
                        extra_claims.append(("6.2-regions", claim))
                        pending[ex.submit(_t_regions, *common, poses)] = "regions"
                else:
                    figs += res
                prog.step(name)
    return figs, points, extra_claims


def _write_page(out: Path, figs, t0: float, prog) -> None:
    """REPORT.md and index.html of ``figs``, and the tally on stdout."""
    from .common import tally
    from .page import write_html, write_markdown

    elapsed = time.monotonic() - t0
    # the command as typed: `retro figures ...` or `python -m retro.report.cli ...`
    words = sys.argv[1:]
    if words[:1] == ["figures"]:
        words = words[1:]
    argv = " ".join(["retro figures", *words])
    write_markdown(out / "REPORT.md", figs, elapsed, argv)
    write_html(out / "index.html", figs, elapsed, argv)
    prog.step("page")
    n = tally([c for f in figs for c in f.claims])
    print(f"retro figures: {len(figs)} figures, {n['n']} statements: {n['checked']} checked "
          f"({n['hold']} hold, "
          f"{n['differ']} differ), {n['by_construction']} by construction, {n['assumed']} assumed "
          f"-> {out}/REPORT.md, {out}/index.html; {time.monotonic() - t0:.1f} s wall")


def main(argv=None) -> int:
    from ..cliargs import Parser

    p = Parser(prog="retro figures", description=__doc__.splitlines()[0])
    add_figures_arguments(p)
    return cmd_figures(p.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
