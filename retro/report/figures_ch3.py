"""§3.4's textbook figures and its input waveforms.

* Figs. 3.4.1-3.4.4: the straight-line (asymptotic) Bode approximations of a real pole or
  zero and of a complex pair, and the corrections from the asymptotes to the true curve
  (exact: 20 log10 |H(jw)| against the asymptote, on a grid of w / corner).
* Fig. 3.4.5 (a)-(d): the four inputs §3.4 weighs.  (a) is SQBODE's square wave, taken off
  the valve lines of a run of SQBODE (Appendix C) on the simulated arm.  The report lists
  no program for (b)-(d), so ``modulated_program`` writes one for each in SQBODE's idiom
  (CALL PORTS / CLRALL / ENABLE / AXIS, FOR-loop delays; the sine sampled into arrays
  first, as SIN is slow on the 8080), and it runs the same way on the simulated machine
  and arm; the page keeps the programs (``fig_3_4_5_b.bas`` ...).  Each panel shows the
  valve line and what the arm does with it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .common import ASSUMED, BY_CONSTRUCTION, Claim, FigureOut, plt, save, swing, write_csv

W = np.logspace(-2, 2, 801)                  # w / corner


def _real(w, sign=-1):
    """20 log10 |1 + j w|^sign and its asymptote (0 dB, then sign * 20 dB/decade from 1)."""
    exact = sign * 10 * np.log10(1 + w ** 2)
    return exact, np.where(w < 1, 0.0, sign * 20 * np.log10(w))


def _pair(w, zeta, sign=-1):
    """Complex pair (s^2 + 2 zeta s + 1)^sign at s = j w, and its asymptote (0, sign * 40
    dB/dec)."""
    exact = sign * 20 * np.log10(np.abs(1 - w ** 2 + 2j * zeta * w))
    return exact, np.where(w < 1, 0.0, sign * 40 * np.log10(w))


ZETAS = (0.05, 0.1, 0.2, 0.3, 0.5, 0.707, 1.0)


def asymptote_figures(out: Path, fmt: str, only=None):
    """Figs. 3.4.1-3.4.4 (those in ``only``; None: all): Bode asymptotes by hand."""
    return [draw(out, fmt) for fid, draw in (("3.4.1", _fig_3_4_1), ("3.4.2", _fig_3_4_2),
                                             ("3.4.3", _fig_3_4_3), ("3.4.4", _fig_3_4_4))
            if only is None or fid in only]


def _fig_3_4_1(out: Path, fmt: str) -> FigureOut:
    """Fig. 3.4.1: the asymptotes of a real pole or zero."""
    fig, ax = plt.subplots(figsize=(8, 4))
    cols = [W]
    for sign, name, col in ((1, "zero (s + a)", "#1b2a8a"), (-1, "pole 1/(s + a)", "#8a1b1b")):
        ex, asy = _real(W, sign)
        ax.semilogx(W, asy, color=col, linestyle="--",
                    label=f"{name}: asymptotes, 0 then {20 * sign:+d} dB/decade")
        ax.semilogx(W, ex, color=col, linewidth=0.9, label=f"{name}: exact")
        cols += [ex, asy]
    ax.set(xlabel="ω / a", ylabel="gain (dB)",
           title="Fig. 3.4.1  Asymptotic approximation of a real pole or zero")
    ax.grid(which="both", alpha=0.3)
    ax.legend(fontsize=8)
    write_csv(out / "fig_3_4_1.csv",
              ["w_over_a", "zero_db", "zero_asym_db", "pole_db", "pole_asym_db"], cols)
    f = FigureOut("3.4.1", "Asymptotes of a real pole or zero",
                  [save(fig, out, "3.4.1", fmt), "fig_3_4_1.csv"])
    f.numbers = {"pole_db_at_corner": float(_real(np.array([1.0]))[0][0])}
    return f


def _fig_3_4_2(out: Path, fmt: str) -> FigureOut:
    """Fig. 3.4.2: the asymptotes of a complex pair of zeros or poles."""
    fig, ax = plt.subplots(figsize=(8, 4))
    cols, head = [W], ["w_over_wn"]
    for sign, name, col in ((1, "zero pair", "#1b2a8a"), (-1, "pole pair", "#8a1b1b")):
        ex, asy = _pair(W, 0.3, sign)
        ax.semilogx(W, asy, color=col, linestyle="--",
                    label=f"{name}: asymptotes, 0 then {40 * sign:+d} dB/decade")
        ax.semilogx(W, ex, color=col, linewidth=0.9, label=f"{name}: exact, ζ = 0.3")
        cols += [ex, asy]
        head += [f"{name.replace(' ', '_')}_db", f"{name.replace(' ', '_')}_asym_db"]
    ax.set(xlabel="ω / ωn", ylabel="gain (dB)",
           title="Fig. 3.4.2  Asymptotic approximation of a complex pair of zeros or poles")
    ax.grid(which="both", alpha=0.3)
    ax.legend(fontsize=8)
    write_csv(out / "fig_3_4_2.csv", head, cols)
    return FigureOut("3.4.2", "Asymptotes of a complex pair",
                     [save(fig, out, "3.4.2", fmt), "fig_3_4_2.csv"])


def _fig_3_4_3(out: Path, fmt: str) -> FigureOut:
    """Fig. 3.4.3: the corrections to a real pole's or zero's asymptotes."""
    ex, asy = _real(W, -1)
    corr = ex - asy
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.semilogx(W, corr, color="#8a1b1b",
                label="pole: exact − asymptote (a zero: the same, sign reversed)")
    for x in (0.5, 1.0, 2.0):
        c = float(-10 * np.log10(1 + x * x) - (0 if x < 1 else -20 * np.log10(x)))
        ax.plot([x], [c], "o", color="#8a1b1b")
        ax.annotate(f"{c:.2f} dB at ω = {x:g} a", (x, c), xytext=(6, -12),
                    textcoords="offset points", fontsize=8)
    ax.set(xlabel="ω / a", ylabel="correction (dB)",
           title="Fig. 3.4.3  Corrections to the asymptotic approximation of a real pole or "
           "zero")
    ax.grid(which="both", alpha=0.3)
    ax.legend(fontsize=8)
    write_csv(out / "fig_3_4_3.csv", ["w_over_a", "pole_correction_db"], [W, corr])
    f = FigureOut("3.4.3", "Corrections for a real pole or zero",
                  [save(fig, out, "3.4.3", fmt), "fig_3_4_3.csv"])
    f.numbers = {"correction_at_corner_db": float(-10 * np.log10(2.0))}
    return f


def _fig_3_4_4(out: Path, fmt: str) -> FigureOut:
    """Fig. 3.4.4: a complex pair of poles against its asymptotes, for several ζ."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    cols, head = [W], ["w_over_wn"]
    for z in ZETAS:
        ex, asy = _pair(W, z)
        ax.semilogx(W, ex, linewidth=1.0,
                    label=f"ζ = {z:g}: {-20 * np.log10(2 * z):+.1f} dB at ωn")
        cols.append(ex)
        head.append(f"db_zeta_{z:g}")
    ax.semilogx(W, _pair(W, 0.5)[1], color="#000", linestyle="--",
                label="asymptotes: 0, then −40 dB/decade")
    ax.set(xlabel="ω / ωn", ylabel="gain (dB)", ylim=(-40, 22),
           title="Fig. 3.4.4  A complex pair of poles: the true curve against the asymptotes, "
           "for several ζ")
    ax.grid(which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    write_csv(out / "fig_3_4_4.csv", head, cols)
    f = FigureOut("3.4.4", "Corrections for a complex pair",
                  [save(fig, out, "3.4.4", fmt), "fig_3_4_4.csv"])
    f.numbers = {"peak_at_wn_db": {z: float(-20 * np.log10(2 * z)) for z in ZETAS}}
    return f


# ---------------------------------------------------------------- fig. 3.4.5: the inputs on the arm
SINE_HZ = 1.0                 # the sine each modulated input stands for (near the 1.3 Hz resonance)
SAMPLES = 16                  # samples per sine period: "enough samples to approximate a sine-wave"
FM_MAX_PULSES = 4             # (b): pulses per sample at the sine's crest
SQUARE_F = 320                # (a): SQBODE's delay F near the resonance
# the sampling period, in 1.2 ms loops (1 / (SINE_HZ * SAMPLES) = 62.5 ms)
SAMPLE_LOOPS = 52
FM_LOOPS = 7                  # (b): each pulse and each gap, in loops (8.4 ms)


def modulated_program(kind: str, periods: int = 3) -> str:
    """A BASIC-80 program, in SQBODE's idiom, that puts input (b) ``fm``, (c) ``pwm`` or
    (d) ``offtime`` on axis 1: the sampled sine first into arrays, then the valve loop."""
    n = periods * SAMPLES
    half = SAMPLE_LOOPS // 2
    head = [f"10 REM FIG. 3.4.5 ({ {'fm': 'B', 'pwm': 'C', 'offtime': 'D'}[kind] }) {kind.upper()} "
            f"INPUT, WRITTEN FOR "
            "RETRO (NOT IN THE REPORT)",
            "20 NUM0% = 0", "30 NUM1% = 1", "40 A% = 1", f"50 DIM N%({n}), D%({n})",
            f"60 FOR K = 0 TO {n - 1}", f"70 S = SIN(6.283185*(K+.5)/{SAMPLES})",
            "80 IF S >= 0 THEN D%(K) = 1 ELSE D%(K) = 2"]
    if kind == "fm":
        head.append(f"90 N%(K) = INT(ABS(S)*{FM_MAX_PULSES}+.5)")
    elif kind == "pwm":
        head.append(f"90 N%(K) = INT(ABS(S)*{SAMPLE_LOOPS}+.5)")
    elif kind == "offtime":
        head.append(f"90 N%(K) = INT({half}*(1+.8*S)+.5)")
    else:
        raise ValueError(kind)
    head += ["100 NEXT K", "110 CALL PORTS", "120 CALL CLRALL", "130 CALL ENABLE(NUM1%)",
             f"140 FOR K = 0 TO {n - 1}",
             "150 D% = D%(K)", "160 W = N%(K)"]
    if kind == "fm":
        body = [f"170 R = {SAMPLE_LOOPS} - {2 * FM_LOOPS}*W", "180 IF W = 0 THEN 260",
                "190 FOR P = 1 TO W",
                "200 CALL AXIS(A%,D%)", f"210 FOR J = 1 TO {FM_LOOPS}", "220 NEXT J",
                "230 CALL AXIS(A%,NUM0%)",
                f"240 FOR J = 1 TO {FM_LOOPS}", "250 NEXT J", "255 NEXT P"]
    elif kind == "pwm":
        body = [f"170 R = {SAMPLE_LOOPS} - W", "180 IF W = 0 THEN 260", "200 CALL AXIS(A%,D%)",
                "210 FOR J = 1 TO W",
                "220 NEXT J", "230 CALL AXIS(A%,NUM0%)"]
    else:
        body = [f"170 V = {SAMPLE_LOOPS} - W", f"175 IF V > {half} THEN V = {half}",
                f"180 R = {SAMPLE_LOOPS} - W - V",
                "190 D% = 1", "200 CALL AXIS(A%,D%)", "210 FOR J = 1 TO W", "220 NEXT J",
                "225 CALL AXIS(A%,NUM0%)",
                "230 D% = 2", "235 CALL AXIS(A%,D%)", "240 FOR J = 1 TO V", "250 NEXT J",
                "255 CALL CLRALL"]
    tail = ["260 FOR J = 1 TO R", "270 NEXT J", "280 NEXT K", "290 CALL CLRALL",
            "300 CALL ENABLE(NUM0%)", "310 END"]
    return "\n".join(head + body + tail) + "\n"


def run_program(path: Path, pose: dict, sample_ms: float = 2.0, tail_s: float = 1.0):
    """Run a listing on the simulated machine and arm: (t, valve line +1/-1/0, samples,
    widths of the valve-open stretches in s, off the line events)."""
    from retro.experiment import run_listing
    r = run_listing(str(path), [], pose=pose, sample_ms=sample_ms, tail_s=tail_s, seed=1)
    t = np.array([s[0] for s in r.samples])
    valve = np.array([{0: 0, 1: 1, 2: -1}[int(s[1]["valve1"])] for s in r.samples])
    widths, start = [], {}
    for te, name, on in sorted(r.line_events, key=lambda e: e[0]):
        if not name.startswith("axis1.dir"):
            continue
        if on:
            start[name] = te
        elif name in start:
            widths.append(te - start.pop(name))
    return t, valve, r.samples, widths


def sqbode_square(F: int = SQUARE_F, periods: int = 4, sample_ms: float = 2.0):
    """(a): SQBODE itself on the arm; its valve line and the arm's response."""
    from plant.scenarios import FE_POSE
    from retro.experiment import run_listing

    from .paths import listing_path
    r = run_listing(str(listing_path("SQBODE")), ["1", str(F), str(periods)],
                    pose={**FE_POSE, "axis1": 62.0},
                    sample_ms=sample_ms, seed=1)
    t = np.array([s[0] for s in r.samples])
    valve = np.array([{0: 0, 1: 1, 2: -1}[int(s[1]["valve1"])] for s in r.samples])
    return t, valve, r.samples


def input_figure(out: Path, fmt: str):
    from plant.scenarios import FE_POSE
    pose = {**FE_POSE, "axis1": 62.0}
    panels = {}
    ta, va, sa = sqbode_square()
    panels["a"] = (ta, va, sa,
                   f"(a) square wave: SQBODE, F = {SQUARE_F} (its valve line, 1983 listing)")
    names = {"b": ("fm",
                   f"(b) frequency modulated: up to {FM_MAX_PULSES} pulses of {FM_LOOPS} loops per "
                   f"sample, "
                         f"{SAMPLES} samples of {SAMPLE_LOOPS} loops per period"),
             "c": ("pwm", "(c) pulse width modulated: one pulse per sample, width ∝ |sin|"),
             "d": ("offtime",
                   "(d) off-time modulated: a fast square wave, the push half ∝ 1 + 0.8 sin")}
    widths = {}
    for key, (kind, title) in names.items():
        prog = out / f"fig_3_4_5_{key}.bas"
        prog.write_text(modulated_program(kind), encoding="latin-1")
        t, valve, samples, widths[key] = run_program(prog, pose)
        # from just before the first valve edge (SIN takes a while)
        k0 = max(0, int(np.argmax(valve != 0)) - 50)
        t, valve, samples = t[k0:], valve[k0:], samples[k0:]
        panels[key] = (t, valve, samples, title + f" — {prog.name} on the simulated 8080")
    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=False)
    nums, csv_cols, head = {}, [], []
    for ax, key in zip(axes, "abcd"):
        t, valve, samples, title = panels[key]
        vel = np.array([s[1]["hand_velocity"] for s in samples])
        ang = np.array([s[1]["axis1_deg"] for s in samples])
        ax.fill_between(t, 0, valve, step="post", color="#cfd8ea",
                        label="valve line (+1 right, −1 left)")
        ax2 = ax.twinx()
        ax2.plot(t, vel, color="#8a1b1b", linewidth=0.9, label="hand velocity (m/s)")
        ax.set_ylim(-1.3, 1.3)
        ax.set_title(title, fontsize=9)
        ax.set_ylabel("valve")
        ax2.set_ylabel("m/s")
        ax.set_xlim(t[0], t[-1])
        on = valve != 0
        wk = widths.get(key, [])
        nums[key] = {"hand_velocity_rms": float(np.sqrt(np.mean(vel ** 2))),
                     "axis1_drift_deg": float(ang[-1] - ang[0]), "duration_s": float(t[-1] - t[0]),
                     "valve_on_fraction": float(on.mean()),
                     "min_pulse_ms": 1000 * float(min(wk)) if wk else 0.0,
                     "max_pulse_ms": 1000 * float(max(wk)) if wk else 0.0}
        csv_cols += [t, valve, vel]
        head += [f"t_s_{key}", f"valve_{key}", f"hand_velocity_{key}"]
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("Fig. 3.4.5  Inputs from bang-bang valves, and the simulated arm's response",
                 fontsize=11)
    fig.tight_layout()
    n = min(len(c) for c in csv_cols)
    write_csv(out / "fig_3_4_5.csv", head, [c[:n] for c in csv_cols])
    f = FigureOut("3.4.5", "Input waveforms (a)-(d)",
                  [save(fig, out, "3.4.5", fmt), "fig_3_4_5.csv",
                                                       *(f"fig_3_4_5_{k}.bas" for k in "bcd")],
                                                       numbers=nums)
    _input_claims(f, nums)
    return f


def _input_claims(f: FigureOut, nums: dict) -> None:
    """Fig. 3.4.5's claims from its numbers: the FM input ignored, the bias to the right."""
    from plant import load_config as _lc
    cfg = _lc()
    min_pulse = cfg["axis1.valve.min_pulse_s"]
    sq = nums["a"]["hand_velocity_rms"]
    fm = nums["b"]["hand_velocity_rms"]
    f.claims.append(Claim(
        "3.4.5",
        "§3.4: with the frequency modulated input, every pulse is shorter than the minimum the arm "
                 "follows, so it ignores the entire input",
        f"FM pulses {nums['b']['max_pulse_ms']:.1f} ms (minimum pulse {1000 * min_pulse:.0f} ms): "
        f"hand velocity RMS "
        f"{fm:.2g} m/s against {sq:.3f} m/s under the square wave ({100 * fm / sq:.2g} %)",
        fm < 0.01 * sq, kind=BY_CONSTRUCTION,
        quote="The maximum pulse width governed by the desired frequency input and sampling rate "
        "was much less than "
              "the minimum fixed time needed for the system to follow a pulse input. The net "
              "result was that the "
              "system mechanically ignored the entire input.",
        note="the valve's minimum pulse is built into the plant from this sentence (its 20 ms is "
        "assumed)",
        sensitivity=swing(min_pulse * 1000, lambda x: (nums["b"]["max_pulse_ms"] < x,
                                                        f"FM pulse {nums['b']['max_pulse_ms']:.1f} "
                                                        f"ms vs {x:.0f} ms"),
                          "minimum pulse", "{:.0f}", " ms")))
    drift = nums["a"]["axis1_drift_deg"]
    f.claims.append(Claim(
        "3.4.5",
        "§3.4: DINO has a bias to the right: under a symmetric square wave the arm does not stay "
        "put but "
                 "moves to the right",
        f"SQBODE's square wave (F = {SQUARE_F}, {nums['a']['duration_s']:.1f} s): axis 1 walks "
        f"{drift:+.1f}° "
        "(+ = direction 1, to the right)",
        drift > 0.5, kind=ASSUMED,
        quote="In the DINO system, there was a bias to the right. This meant that when the piston "
        "controlling "
              "horizontal motion was instructed to push the manipulator to the right, it always "
              "moved considerably "
              "farther than when it was instructed to pull the manipulator to the left for the "
              "same amount of time.",
        note=f"the plant pushes at {cfg['axis1.piston.v_push_mps']:g} m/s and pulls at "
             f"{cfg['axis1.piston.v_pull_mps']:g} m/s (the ratio is assumed from this sentence)"))


