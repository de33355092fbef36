"""``retro shape``: switch times and the loop counts a CONTROL/TEACH user would type.

    retro shape --zeta Z --wn W [--shaper umzv|umzvd|zv|zvd|ei] [--loop-ms 1.2]
                [--clock-hz HZ] [--vtol 0.05] [--plot FILE.png]

Wiring, in retro/cli.py::

    from .shaping.cli import add_shape_arguments, cmd_shape
    shape = sub.add_parser("shape", help="input-shaper switch times and CONTROL loop counts")
    add_shape_arguments(shape)
    ...
    if args.command == "shape":
        return cmd_shape(args)

Until then the same command runs as ``python -m retro.shaping.cli ...``.

Exit statuses: 0 done; 2 bad input (zeta outside [0, 1), wn <= 0, not a
number, a shaper that does not exist for that damping, or a plot file that
cannot be written).
"""

from __future__ import annotations

import argparse
import math
import sys

from .. import cliargs
from . import loops
from .designs import design
from .shaper import KINDS
from .vibration import insensitivity_band, residual

__all__ = ["add_shape_arguments", "cmd_shape", "main"]

TRIDENT2_BRACKET = 0.2        # TRIDENT2 lines 50-70: A = 0, B = .1, C = .2


def _default_clock() -> float:
    from retro.hardware import DEFAULT_CLOCK_HZ
    return float(DEFAULT_CLOCK_HZ)


def add_shape_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add ``retro shape``'s options to ``parser`` (a sub-parser)."""
    parser.add_argument("--zeta", type=cliargs.finite_number, required=True, metavar="Z",
                        help="damping ratio of the mode, 0 <= Z < 1")
    parser.add_argument("--wn", type=cliargs.number_in(*cliargs.WN_RAD_S), required=True,
                        metavar="W", help="natural frequency of the mode, rad/s "
                        f"({cliargs.WN_RAD_S[0]:g} to {cliargs.WN_RAD_S[1]:g})")
    parser.add_argument("--shaper", choices=KINDS, default="umzv",
                        help="umzv: the report's u(t)-u(t-t1)+u(t-t2) (default); umzvd: "
                             "five-switch on-off ZVD; zv, zvd, ei: proportional shapers")
    parser.add_argument("--loop-ms", type=cliargs.number_in(0.0, 1000.0, open_lo=True),
                        default=None, metavar="MS",
                        help="flat cost of one loop count in ms (the report's 1.2) instead of "
                             "the measured BASCOM loop timing")
    parser.add_argument("--clock-hz", type=cliargs.number_in(*cliargs.CLOCK_HZ), default=None,
                        metavar="HZ",
                        help="8080 clock for the measured loop timing (default: retro's "
                             "calibrated clock, 2.407 MHz)")
    parser.add_argument("--vtol", type=cliargs.number_in(0.0, 1.0, open_lo=True), default=0.05,
                        metavar="V",
                        help="tolerable vibration for the insensitivity band and EI (default 0.05)")
    parser.add_argument("--plot", metavar="FILE.png", default=None, type=cliargs.picture_file,
                        help="write the sensitivity plot to FILE.png")
    parser.add_argument("--map", metavar="FILE.png", default=None, type=cliargs.picture_file,
                        help="write a 200 x 200 sensitivity map over frequency ratio "
                             "0.5..1.5 and damping 0..2x the model's")
    parser.add_argument("--monte-carlo", type=cliargs.whole_in(0, cliargs.MAX_MONTE_CARLO),
                        default=0, metavar="N",
                        help="residual vibration on N random plants around the model "
                             "(--wn-spread, --zeta-spread)")
    parser.add_argument("--wn-spread", type=cliargs.number_in(0.0, 1.0), default=0.1, metavar="S",
                        help="Monte Carlo: relative spread of wn (normal; default 0.1)")
    parser.add_argument("--zeta-spread", type=cliargs.number_in(0.0, 1.0), default=0.02,
                        metavar="S",
                        help="Monte Carlo: absolute spread of zeta (normal; default 0.02)")
    parser.add_argument("--workers", type=cliargs.whole_in(1, cliargs.MAX_WORKERS), default=None,
                        metavar="N",
                        help="run --map / --monte-carlo on N local processes (from Python, "
                             "pass any concurrent.futures executor: retro.shaping.sweeps)")
    return parser


def _err(msg: str) -> int:
    print(f"retro: shape: {msg}", file=sys.stderr)
    return 2


def _validate(args) -> str | None:
    if not 0.0 <= args.zeta < 1.0:
        return (f"--zeta {args.zeta:g} is not underdamped: need 0 <= zeta < 1 "
                "(the shapers cancel an oscillating mode)")
    if not args.wn > 0.0:
        return f"--wn {args.wn:g} must be > 0 rad/s"
    if args.loop_ms is not None and not args.loop_ms > 0.0:
        return f"--loop-ms {args.loop_ms:g} must be > 0"
    if args.clock_hz is not None and not args.clock_hz > 0.0:
        return f"--clock-hz {args.clock_hz:g} must be > 0"
    if not 0.0 < args.vtol < 1.0:
        return f"--vtol {args.vtol:g} must be between 0 and 1"
    return None


def _control_lines(shaper, counts) -> list[str]:
    if shaper.kind == "umzv":
        l1, l2 = counts
        return ["CONTROL (appendix A) answers, shaped start and mirrored shaped stop:",
                f"  ENTER T1  {l1:>6}   valve on   (0 .. t1)",
                f"  ENTER T2  {l2:>6}   valve off  (t1 .. t2)",
                "  ENTER N   (yours)  valve on   (the travel)",
                f"  ENTER T3  {l1:>6}   valve off  (stop: t1)",
                f"  ENTER T4  {l2:>6}   valve on   (stop: t2 - t1), then off",
                f"TEACH (appendix B) fully extended stop: 5000 FOR J = 1 TO {l1} / "
                f"5100 FOR J = 1 TO {l2}   (the listing has 240 / 79)"]
    if shaper.kind == "umzvd":
        a, b, c, d = counts
        return ["CONTROL (appendix A) answers, shaped start (its five segments allow no "
                "shaped stop):",
                f"  ENTER T1  {a:>6}   valve on", f"  ENTER T2  {b:>6}   valve off",
                f"  ENTER N   {c:>6}   valve on", f"  ENTER T3  {d:>6}   valve off",
                "  ENTER T4  (yours)  valve on   (the travel), then off"]
    return ["note: a proportional shaper needs intermediate input levels; CONTROL and TEACH "
            "drive on-off valves,", "      so these counts only time the steps between "
            "impulses."]


def cmd_shape(args) -> int:
    """Run ``retro shape`` with parsed ``args``.  Returns the exit status."""
    if getattr(args, "workers", None) is not None and args.workers < 1:
        return _err(f"--workers {args.workers}: need at least 1")
    problem = _validate(args)
    if problem:
        return _err(problem)
    try:
        shaper = design(args.shaper, args.zeta, args.wn, args.vtol)
    except (ValueError, ArithmeticError) as exc:
        return _err(str(exc))
    clock = args.clock_hz if args.clock_hz is not None else _default_clock()
    timing = loops.default_timing(clock, args.loop_ms)
    out = sys.stdout
    _print_shaper(shaper, args.vtol, out)
    _print_loop_counts(shaper, timing, out)
    return _studies(args, shaper, out)


def _print_shaper(shaper, vtol: float, out) -> None:
    """The switch times and levels, the residual at the model and the insensitivity band."""
    wd = shaper.wd
    print(f"{shaper.title} shaper for zeta = {shaper.zeta:g}, wn = {shaper.wn:g} rad/s "
          f"(wd = {wd:.6g} rad/s, damped period {2 * math.pi / wd:.6g} s)", file=out)
    print("", file=out)
    label = "input after" if shaper.on_off else "amplitude   input after"
    print(f" switch   time (s)     {label}", file=out)
    for k, (t, a, lev) in enumerate(zip(shaper.times, shaper.amplitudes, shaper.levels())):
        amp = "" if shaper.on_off else f"{a:<11.6f} "
        print(f" {k:>6}   {t:<12.6f} {amp}{lev:.6g}", file=out)
    print("", file=out)
    v1 = residual(shaper, shaper.wn)
    lo, hi = insensitivity_band(shaper, vtol)
    print(f"residual vibration at the model: V = {v1:.2g} (1 = an unshaped step)", file=out)
    if math.isnan(lo):
        print(f"insensitivity band (V <= {100 * vtol:g} %): none", file=out)
    else:
        print(f"insensitivity band (V <= {100 * vtol:g} %): {lo:.4f} .. {hi:.4f} x wn "
              f"(width {hi - lo:.4f})", file=out)
    print("", file=out)


def _print_loop_counts(shaper, timing, out) -> None:
    """Each segment's FOR-loop count and its error, CONTROL's lines, TRIDENT2's input."""
    print("loop counts, FOR I = 1 TO L : NEXT I, from: " + timing.source, file=out)
    print("(the loop alone: the GOSUB/RETURN and CALL AXIS between segments are not counted)",
          file=out)
    print(" segment   from (s)     to (s)       length (s)   input   L       "
          "loop time (s)   error (ms)", file=out)
    counts = []
    levels = shaper.levels()
    for k in range(len(shaper.times) - 1):
        t0, t1 = float(shaper.times[k]), float(shaper.times[k + 1])
        n = timing.count_for(t1 - t0)
        counts.append(n)
        lt = float(timing.seconds(n)) if n else 0.0
        print(f" {k + 1:>7}   {t0:<12.6f} {t1:<12.6f} {t1 - t0:<12.6f} {levels[k]:<7.4g} "
              f"{n:<7d} {lt:<15.6f} {1000 * (lt - (t1 - t0)):+.3f}", file=out)
    for line in _control_lines(shaper, counts):
        print(line, file=out)
    if shaper.kind == "umzv":
        d, x = 2 * shaper.zeta * shaper.wn, shaper.wn ** 2
        t1 = float(shaper.times[1])
        verdict = ("inside TRIDENT2's 0 .. 0.2 s bracket" if t1 < TRIDENT2_BRACKET else
                   f"TRIDENT2 never converges (it brackets T1 in 0 .. {TRIDENT2_BRACKET:g} s)")
        print(f"TRIDENT2 input (2*zeta*wn, wn^2): {d:.6g},{x:.6g}   t1 = {t1:.6g} s: {verdict}",
              file=out)


def _studies(args, shaper, out) -> int:
    """--monte-carlo, --map, --plot; the exit status (2 if a file cannot be written)."""
    if args.monte_carlo:
        from .sweeps import monte_carlo
        mc = monte_carlo(shaper, n=args.monte_carlo, wn_spread=args.wn_spread,
                         zeta_spread=args.zeta_spread, vtol=args.vtol, workers=args.workers)
        m = mc.summary()
        print(f"Monte Carlo over {m['n']} plants (wn x (1 + {args.wn_spread:g} N), zeta + "
              f"{args.zeta_spread:g} N): residual mean {m['mean']:.4f}, median {m['p50']:.4f}, "
              f"95 % {m['p95']:.4f}, max {m['max']:.4f}; V <= {args.vtol:g} for "
              f"{100 * m['fraction_within']:.1f} %", file=out)
    if args.map:
        import numpy as np

        from .plot import plot_map
        from .sweeps import sensitivity_map
        ratios = np.linspace(0.5, 1.5, 200)
        zetas = np.linspace(0.0, max(2 * args.zeta, 0.05), 200)
        v = sensitivity_map(shaper, ratios, zetas, workers=args.workers)
        try:
            plot_map(shaper, ratios, zetas, v, args.map, vtol=args.vtol)
        except (OSError, ValueError) as exc:
            return _err(f"cannot write the map {args.map!r}: {exc}")
        print(f"map written to {args.map}", file=out)
    if args.plot:
        from .plot import plot_sensitivity
        try:
            plot_sensitivity(shaper, args.plot, vtol=args.vtol)
        except (OSError, ValueError) as exc:
            return _err(f"cannot write the plot {args.plot!r}: {exc}")
        print(f"plot written to {args.plot}", file=out)
    return 0


def main(argv=None) -> int:
    parser = cliargs.Parser(prog="retro shape", description=__doc__.split("\n\n")[0])
    add_shape_arguments(parser)
    return cmd_shape(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
