"""Figs. 3.4.6-3.4.12: the square-wave "Bode" plots, from SQBODE on the simulated arm.

Each frequency is one run of SQBODE (Appendix C) on the arm at the centre of the fully
extended region (plant/scenarios FE_POSE, axis 1 from 62° as retro/tools/calibrate.py does),
axis 1, F loops per half period.  The frequency is measured off the valve lines (the
report's period measuring device), not computed from F.  The magnitude is read the
report's way, as retro/tools/calibrate.py reads it: the largest peak of the last two periods,
about the chart's centre line (the mean; the bias to the right walks the arm), then
``plant.metrics.read_bode`` for resonance, peak over the low-frequency level and the
final slope.  The measuring chains (§3.4):

* velocity, manual adjustment: the analog velocity integrator (``integrator_velocity_v``)
  with the constant correction trimmed at this pose (``Arm.trim_integrators``);
* velocity, feedback: the accelerometer through an integrator with a feedback resistor
  (a leaky integrator, time constant FEEDBACK_TAU_S, assumed), which needs no trim;
* velocity, manual adjustment left at the reference reach (not re-trimmed: it drifts);
* acceleration: the accelerometer itself (pump hum and noise on it), and, for reference,
  the noise-free tangential acceleration.

The plant model's true response |H(jw)| (dino.toml's fully extended second-order model)
and its square-wave reading (``plant.metrics.square_peaks``) are drawn over the data.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from plant.metrics import read_bode, square_peaks
from plant.scenarios import FE_POSE

from .common import ASSUMED, BY_CONSTRUCTION, Claim, FigureOut, plt, save, swing, write_csv
from .paths import listing_path

SQBODE_F = (1400, 700, 420, 350, 320, 300, 280, 260, 240, 220, 200, 170, 140, 100, 70, 52)
FEEDBACK_TAU_S = 1.0          # assumed: the feedback integrator's time constant (R_f C)
SETTLE_S = 6.0                # run at least this long before the two periods that are read
SAMPLE_MS = 2.0
TARGET = {"peak_hz": 1.3, "peak_over_lf_db": 4.0, "slope_db_dec": -40.0}   # §3.4, fig. 3.4.12


def leaky_integral(t, x, gain: float, tau: float) -> np.ndarray:
    """y' = gain x - y / tau, exactly for x linear between the samples (y(0) = 0)."""
    y = np.zeros_like(x)
    for k in range(1, len(t)):
        h = t[k] - t[k - 1]
        e = math.exp(-h / tau)
        a, b = x[k - 1], (x[k] - x[k - 1]) / h           # x = a + b s on [0, h]
        # integral of e^{-(h-s)/tau} (a + b s) ds
        ia = tau * (1 - e)
        ib = tau * h - tau * tau * (1 - e)
        y[k] = e * y[k - 1] + gain * (a * ia + b * ib)
    return y


def sqbode_point(F: int, seed: int = 1) -> dict:
    """Run SQBODE at F loops per half period; the peak readings of every chain."""
    from plant import Arm, load_config
    from retro.experiment import run_listing
    cfg = load_config()
    loop = cfg["timing.loop_seconds"]
    periods = max(3, math.ceil(SETTLE_S / (2 * F * loop)) + 2)
    out = {"F": F, "periods": periods}
    for trim in (True, False):
        arm = Arm(cfg, seed=seed)
        arm.place({**FE_POSE, "axis1": 62.0}, 0.0)
        if trim:
            arm.trim_integrators(0.0)
        r = run_listing(str(listing_path("SQBODE")), ["1", str(F), str(periods)], arm=arm,
                        sample_ms=SAMPLE_MS)
        ons = [e[0] for e in r.line_events if e[1] == "axis1.dir1" and e[2]]
        period = float(np.mean(np.diff(ons[-3:])))
        t0, t1 = ons[-2] - period, ons[-1] + period          # the last two whole periods
        t = np.array([s[0] for s in r.samples])
        pick = (t >= t0) & (t <= t1)

        def peak(key, series=None, r=r, pick=pick):      # this point's run and window
            x = series if series is not None else np.array([s[1][key] for s in r.samples])
            y = x[pick]
            return float(np.max(np.abs(y - y.mean())))
        if trim:
            acc = np.array([s[1]["accelerometer_v"] for s in r.samples])
            kv = cfg["integrators.velocity_gain_per_s"]
            fb = leaky_integral(t, acc, kv, FEEDBACK_TAU_S)
            for tag, k in (("lo", 0.8), ("hi", 1.2)):     # the assumed time constant, ±20 %
                out[f"v_feedback_{tag}"] = peak(None,
                                                leaky_integral(t, acc, kv, k * FEEDBACK_TAU_S))
            out.update(freq_hz=1.0 / period, v_manual=peak("integrator_velocity_v"),
                       v_feedback=peak(None, fb),
                       v_true=peak("hand_velocity"), a_meter=peak("accelerometer_v"),
                       a_true=peak("hand_acceleration"),
                       radius_m=float(r.samples[0][1]["radius_m"]))
        else:
            out["v_untrimmed"] = peak("integrator_velocity_v")
    return out


def _model():
    from plant import load_config
    from plant.flex import build_model
    cfg = load_config()
    z, w = cfg["axis1.fully_extended.zeta"], cfg["axis1.fully_extended.wn"]
    return z, w, build_model(cfg["axis1.fully_extended.model"], {"zeta": z, "wn": w})


def _db_rel(peaks, f):
    p = np.asarray(peaks, float)
    return 20 * np.log10(p / p[np.argmin(f)])


# Figs. 3.4.6-3.4.11: (id, title, [(series key, label, marker)], acceleration?)
BODE_FIGURES = [
    ("3.4.6",
     "Fig. 3.4.6  Bode response, velocity; analog output manually adjusted (trimmed at the "
     "pose)",
     [("v_manual", "SQBODE, velocity integrator, manual correction", "o-")], False),
    ("3.4.7", "Fig. 3.4.7  Bode response, velocity; drift countered by analog feedback "
              f"(leaky integrator, τ = {FEEDBACK_TAU_S:g} s)",
     [("v_feedback", "SQBODE, feedback integrator", "s-")], False),
    ("3.4.8",
     "Fig. 3.4.8 (content guessed: the OCR lost its caption)\nBode response, velocity; manual "
     "correction left at the reference reach (drifting)",
     [("v_untrimmed", "SQBODE, velocity integrator, not re-trimmed", "^-")], False),
    ("3.4.9",
     "Fig. 3.4.9 (content guessed: the OCR lost its caption)\nBode response, velocity; the two "
     "drift corrections compared, both re the manual reading at the lowest frequency",
     [("v_manual", "manual correction", "o-"), ("v_feedback", "feedback", "s-"),
      ("v_true", "hand velocity itself (no instrument)", "x:")], False),
    ("3.4.10",
     "Fig. 3.4.10  Bode response, acceleration (accelerometer, pump hum and noise on it)",
     [("a_meter", "SQBODE, accelerometer", "o-")], True),
    ("3.4.11",
     "Fig. 3.4.11  Bode response, acceleration: the accelerometer against the noise-free "
     "acceleration",
     [("a_meter", "accelerometer", "o-"),
      ("a_true", "tangential acceleration, noise-free", "x:")], True),
]


def _model_curves(f):
    """The model's curves under the points: (frequencies, |H| dB, the square wave read
    the same way dB, the acceleration dB), each re the lowest measured frequency."""
    zeta, wn, model = _model()
    ff = np.logspace(np.log10(f.min() * 0.8), np.log10(f.max() * 1.2), 300)
    w = 2 * np.pi * ff
    H = wn ** 2 / np.abs(-(w ** 2) + 2j * zeta * wn * w + wn ** 2)
    sq = square_peaks(model, ff)
    sq_db = 20 * np.log10(sq / square_peaks(model, [f.min()])[0])
    A_db = 20 * np.log10(H * w / (2 * np.pi * f.min()))     # acceleration: s H(s)
    return ff, 20 * np.log10(H), sq_db, A_db


def _bode_fig(pts, f, curves, title, series, accel=False, common=False):
    """One Bode figure: (the figure, {series key: dB per point}).  ``common``: one
    reference for every series (the first series' lowest-frequency reading), so that
    differences between the series show with their sign."""
    ff, H_db, sq_db, A_db = curves
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.semilogx(ff, A_db if accel else H_db, color="#999",
                label="model |H(jω)| (true frequency response)")
    if not accel:
        ax.semilogx(ff, sq_db, color="#999", linestyle="--",
                    label="model, square wave read the same way")
    ref = None
    if common:
        ref = float(np.array([p[series[0][0]] for p in pts])[np.argmin(f)])
    plotted = {}
    for key, lab, mk in series:
        vals = np.array([p[key] for p in pts])
        y = 20 * np.log10(vals / ref) if ref else _db_rel(vals, f)
        if common and key == "v_true":
            y = _db_rel(vals, f)                    # another quantity (m/s): its own reference
            lab += ", re its own lowest reading"
        ax.semilogx(f, y, mk, label=lab, markersize=6)
        plotted[key] = [float(v) for v in y]
    ax.set(xlabel="input frequency (Hz, measured off the valve line)",
           ylabel="magnitude (dB, re the lowest frequency)", title=title)
    ax.grid(which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    return fig, plotted


def figures(points: list, out: Path, fmt: str, only=None) -> list:
    """Figs. 3.4.6-3.4.12 from the SQBODE points, with their numbers and claims."""
    pts = sorted(points, key=lambda p: p["freq_hz"])
    f = np.array([p["freq_hz"] for p in pts])
    curves = _model_curves(f)
    cols = ["freq_hz", "v_manual", "v_feedback", "v_untrimmed", "v_true", "a_meter", "a_true"]
    write_csv(out / "fig_3_4_bode.csv", cols + ["F_loops", "periods"],
              [[p[c] for p in pts] for c in cols]
              + [[p["F"] for p in pts], [p["periods"] for p in pts]])
    readings = {k: read_bode(f, [p[k] for p in pts], lf_band=(0, f.min() * 1.01),
                             slope_band=(2.9, 9.0))
                for k in ("v_manual", "v_feedback", "v_untrimmed", "v_true")}
    figs, by = [], {}
    for fid, title, series, accel in BODE_FIGURES:
        if only is not None and fid not in only:
            continue
        fig, plotted = _bode_fig(pts, f, curves, title, series, accel=accel,
                                 common=(fid == "3.4.9"))
        by[fid] = FigureOut(fid, title, [save(fig, out, fid, fmt), "fig_3_4_bode.csv"])
        figs.append(by[fid])
        if fid == "3.4.9":
            _drift_corrections(by[fid], pts, plotted)
        if fid == "3.4.11":
            _acceleration_noise(by[fid], pts, f)
    if only is None or "3.4.12" in only:
        ff, H_db, sq_db, _A_db = curves
        figs.append(_fig_3_4_12(out, fmt, f, pts, readings, ff, H_db, sq_db))
    if "3.4.6" in by:
        by["3.4.6"].numbers = {k: float(v) for k, v in readings["v_manual"].items()}
    return figs


def _drift_corrections(fo: FigureOut, pts, plotted) -> None:
    """Fig. 3.4.9's numbers and claim: the feedback integrator against the manual trim."""
    f = np.array([p["freq_hz"] for p in pts])
    hi = f >= 2.0
    lo = f <= 0.7

    def fb_minus_man(key="v_feedback"):
        return 20 * np.log10(np.array([p[key] / p["v_manual"] for p in pts]))
    fb_vs_man = fb_minus_man()

    def filt_verdict(tau):
        key = {0.8: "v_feedback_lo", 1.0: "v_feedback",
               1.2: "v_feedback_hi"}[round(tau / FEEDBACK_TAU_S, 3)]
        d = fb_minus_man(key)
        return (abs(d[lo].mean()) < 1.0 and d[hi].mean() < -1.0,
                f"{d[lo].mean():+.2f} dB low, {d[hi].mean():+.2f} dB high")
    fo.numbers = {"plotted_db": plotted,
                  "fb_minus_manual_db": fb_vs_man.tolist(),
                  "fb_minus_manual_hi_db": float(fb_vs_man[hi].mean()),
                  "fb_minus_manual_lo_db": float(fb_vs_man[lo].mean())}
    fo.claims.append(Claim(
        "3.4.9",
        "§3.4: the drift correction method matters little at low frequencies; at high "
        "frequencies the feedback method shows undesired filtering",
        f"feedback − manual: {fb_vs_man[lo].mean():+.2f} dB below 0.7 Hz, "
        f"{fb_vs_man[hi].mean():+.2f} dB above 2 Hz",
        abs(fb_vs_man[lo].mean()) < 1.0 and fb_vs_man[hi].mean() < -1.0,
        f"our feedback integrator is a leaky integrator (τ = {FEEDBACK_TAU_S:g} s, assumed): "
        "it changes the reading by well under 1 dB at every frequency here, and a leaky "
        "integrator would filter the low end (below 1/(2πτ)), not the high end; the report "
        "does not describe its feedback circuit, so the filtering it saw is not reproduced. "
        "Which figure shows this comparison is our guess: the OCR lost the captions of 3.4.8 "
        "and 3.4.9", kind=ASSUMED,
        quote="A comparison of the plots showed that for low frequencies, the method of "
              "countering the analog drift had little influence on the output. For high "
              "frequencies, though, the feedback method of compensating for the analog drift "
              "showed some undesired filtering characteristics.",
        sensitivity=swing(FEEDBACK_TAU_S, filt_verdict, "feedback time constant τ", unit=" s")))


def _acceleration_noise(fo: FigureOut, pts, f) -> None:
    """Fig. 3.4.11's numbers and claim: what each instrument adds to what it measures."""
    def rel(k):
        return _db_rel([p[k] for p in pts], f)
    # each chain's reading against the noise-free quantity it measures
    err = {"velocity": float(np.sqrt(np.mean((rel("v_manual") - rel("v_true")) ** 2))),
           "acceleration": float(np.sqrt(np.mean((rel("a_meter") - rel("a_true")) ** 2)))}
    fo.numbers = {"instrument_error_db": err}
    fo.claims.append(Claim(
        "3.4.10-11",
        "§3.4: the acceleration Bode plots were less helpful than the velocity ones, because "
        "of the pump's high-frequency noise",
        f"RMS error of the reading against the noise-free quantity: accelerometer "
        f"{err['acceleration']:.1f} dB, velocity integrator {err['velocity']:.2f} dB",
        err["acceleration"] > 2 * err["velocity"] + 1.0,
        kind=ASSUMED,
        sensitivity=swing(2.0, lambda k: (err["acceleration"] > k * err["velocity"] + 1.0,
                                          f"{err['acceleration']:.1f} vs "
                                          f"{k * err['velocity'] + 1.0:.1f} dB"),
                          "factor", "{:.1f}", "×"),
        quote="This was mainly due to the difficulty in reading the magnitude of the output "
              "due to high frequency noise interference from the hydraulic pump.",
        note="the pump's hum and noise on the accelerometer are assumed in size (dino.toml); "
             "the criterion (ours): the accelerometer's error more than twice the "
             "integrator's plus 1 dB"))


# "drawn through the data points" (ours): the curve within 1 dB of every point
THROUGH_DB = 1.0
# no pole or zero at the origin (ours): low-frequency slope within ±10 dB/decade of flat
ORIGIN_DB_DEC = 10.0


def _analytic(x, freqs):
    """The analytical curve of fig. 3.4.12: L + the reading of K/(s^2 + 2 zeta wn s + wn^2)
    (K = wn^2) under SQBODE's square wave, read the report's way (its largest peak), in dB."""
    from plant.flex import build_model
    L, z, w = x
    return L + 20 * np.log10(square_peaks(build_model("second_order", {"zeta": z, "wn": w}), freqs))


def fit_through(f, db):
    """(L, zeta, wn) of the analytical curve through the data points: least squares in dB,
    then the largest miss made as small as it goes (a curve drawn *through* the points)."""
    from scipy.optimize import least_squares, minimize
    r = least_squares(lambda x: _analytic(x, f) - db, [0.0, 0.2, 8.0],
                      bounds=([-30, 0.02, 2.0], [30, 0.9, 30.0]))
    m = minimize(lambda x: float(np.max(np.abs(_analytic(x, f) - db))) if 0.02 < x[1] < 0.9
                 else 1e9, r.x,
                 method="Nelder-Mead", options={"xatol": 1e-6, "fatol": 1e-6, "maxiter": 3000})
    x = m.x if m.fun < np.max(np.abs(r.fun)) else r.x
    return float(x[0]), float(x[1]), float(x[2]), float(np.max(np.abs(_analytic(x, f) - db)))


def _fig_3_4_12(out, fmt, f, pts, readings, ff, H_db, sq_db):
    r = readings["v_manual"]
    db = _db_rel([p["v_manual"] for p in pts], f)
    L, zf, wnf, miss = fit_through(f, db)
    # the asymptotes' corner: the fitted wn
    fn = wnf / (2 * np.pi)
    w = 2 * np.pi * ff
    curve = _analytic((L, zf, wnf), ff)
    sine = L + 20 * np.log10(wnf ** 2 / np.abs(-(w ** 2) + 2j * zf * wnf * w + wnf ** 2))
    asym = L + np.where(ff < fn, 0.0, -40.0 * np.log10(ff / fn))
    lo2 = np.argsort(f)[:2]
    lf_slope = float((db[lo2[1]] - db[lo2[0]]) / np.log10(f[lo2[1]] / f[lo2[0]]))
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.semilogx(f, db, "o", color="#1b2a8a", label="data of fig. 3.4.6 (SQBODE, velocity, manual)")
    ax.semilogx(ff, curve, color="#8a1b1b",
                label=f"analytical curve through the data: 2nd order ζ = {zf:.3f}, ωn = {wnf:.2f} "
                f"rad/s, read as "
                      f"SQBODE's square wave is read (largest miss {miss:.2f} dB)")
    ax.semilogx(ff, sine, color="#8a1b1b", linestyle=":", linewidth=0.9,
                label="the same 2nd order, sine |H(jω)|")
    ax.semilogx(ff, asym, color="#2a8a4a", linestyle="--",
                label=f"its asymptotes: {L:+.1f} dB, then −40 dB/decade from ωn/2π = {fn:.2f} Hz")
    ax.semilogx(ff, H_db, color="#aaa", linewidth=0.8, label="plant model |H(jω)| (dino.toml)")
    ax.axvline(r["peak_hz"], color="#888", linestyle=":")
    ax.annotate(f"resonance {r['peak_hz']:.2f} Hz, {r['peak_over_lf_db']:+.1f} dB",
                (r["peak_hz"], r["peak_over_lf_db"]),
                xytext=(8, 6), textcoords="offset points", fontsize=8)
    ax.set(xlabel="input frequency (Hz)", ylabel="magnitude (dB, re the lowest-frequency reading)",
           title="Fig. 3.4.12  Analytical Bode curve and asymptotic approximation through the data "
           "of fig. 3.4.6",
           ylim=(min(-30, db.min() - 3), 10))
    ax.grid(which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=1)
    write_csv(out / "fig_3_4_12.csv", ["freq_hz", "analytical_db", "sine_db", "asymptote_db"],
              [ff, curve, sine, asym])
    fo = FigureOut("3.4.12", "Asymptotic fit",
                   [save(fig, out, "3.4.12", fmt), "fig_3_4_12.csv", "fig_3_4_bode.csv"])
    misses = np.abs(_analytic((L, zf, wnf), f) - db)
    fo.numbers = {**{k: float(v) for k, v in r.items()}, "zeta_fit": zf, "wn_fit": wnf,
                  "level_db": L,
                  "corner_hz": float(fn), "max_miss_db": miss, "misses_db": misses.tolist(),
                  "lf_slope_db_dec": lf_slope}
    _claims_3_4_12(fo, pts, f)
    return fo


def _claims_3_4_12(fo: FigureOut, pts, f) -> None:
    """Fig. 3.4.12's claims, from its numbers (the reading, the fit, the slope).

    Long only for the report's sentences it quotes: one claim after another, each whole."""
    r = n = fo.numbers                  # the reading's keys are among the numbers
    zf, wnf, miss = n["zeta_fit"], n["wn_fit"], n["max_miss_db"]
    fn, lf_slope = n["corner_hz"], n["lf_slope_db_dec"]
    lo2 = np.argsort(f)[:2]
    zp, wp = _model()[0], _model()[1]
    fitted = ("the plant is fitted to this reading (retro/tools/calibrate.py: 1.3 Hz, +4 dB and "
              "TEACH's pulse)")
    fo.claims.append(Claim("3.4.12", "§3.4: resonance at about 1.3 Hz", f"{r['peak_hz']:.2f} Hz",
                           abs(r["peak_hz"] - TARGET["peak_hz"]) <= 0.15, kind=BY_CONSTRUCTION,
                           quote="The prominent resonant frequency occurred at approximately 1.3 "
                           "Hz", note=fitted))
    fo.claims.append(Claim("3.4.12", "§3.4: about 4 dB above the low-frequency asymptote",
                           f"{r['peak_over_lf_db']:+.1f} dB over the lowest-frequency reading",
                           abs(r["peak_over_lf_db"] - TARGET["peak_over_lf_db"]) <= 1.5,
                           kind=BY_CONSTRUCTION,
                           quote="at a magnitude of approximately 4 dB above the low frequency "
                           "asymptote", note=fitted))
    fo.claims.append(Claim("3.4.12", "§3.4: final slope most nearly −40 dB/decade",
                           f"{r['slope_db_dec']:.0f} dB/decade (least squares above 2.9 Hz)",
                           abs(r["slope_db_dec"] - TARGET["slope_db_dec"]) <= 10.0,
                           kind=BY_CONSTRUCTION,
                           quote="The final slope of the Bode plot was most nearly -40 dB/decade.",
                           note="the plant's fully extended mode is a second-order model, chosen "
                           "from this sentence"))
    fo.claims.append(Claim(
        "3.4.12",
        "§3.4: a single complex pair of poles, K/(s² + 2ζωn s + ωn²), yields Bode plots very "
        "similar to "
                  "the experimental ones (the analytical curve drawn through the data points)",
        f"the curve through the 16 points: ζ = {zf:.3f}, ωn = {wnf:.2f} rad/s, largest miss "
        f"{miss:.2f} dB (criterion, "
        f"ours: ≤ {THROUGH_DB:g} dB); its asymptotes' corner is its own ωn, {fn:.2f} Hz (the "
        f"plant: ζ = {zp:.3f}, "
        f"ωn = {wp:.3f}; the fitted ζ, ωn differ, one reason the report did not take ζ, ωn from "
        f"the Bode plot)",
        miss <= THROUGH_DB, kind=BY_CONSTRUCTION,
        quote="it was found that a single complex pair of poles of the form K/(s^2 + 2ζωn s + "
        "ωn^2) where K < ωn^2 "
              "would yield Bode plots very similar to those found experimentally, if the proper "
              "values of ζ and ωn "
              "were chosen.",
        note="the analytical curve is the 2nd order's reading under SQBODE's square wave (largest "
        "peak), since that "
             "is what the data are; the plant is a single complex pair behind a valve lag, so this "
             "holds by "
             "construction",
        sensitivity=swing(THROUGH_DB, lambda x: (miss <= x, f"{miss:.2f} dB vs {x:g} dB"),
                          "criterion", unit=" dB")))
    fo.claims.append(Claim(
        "3.4.12", "§3.4: the low-frequency response shows no poles or zeros at the origin",
        f"slope between the two lowest frequencies ({f[lo2[0]]:.2f}, {f[lo2[1]]:.2f} Hz): "
        f"{lf_slope:+.1f} dB/decade "
        f"(a pole at the origin: −20; criterion, ours: within ±{ORIGIN_DB_DEC:g})",
        abs(lf_slope) <= ORIGIN_DB_DEC, kind=BY_CONSTRUCTION,
        quote="The low frequency response of the system indicated that there were no poles or "
        "zeros at the origin",
        note="the plant's velocity model has none; the square-wave reading at low frequency "
        "carries the step's "
             "overshoot, which tilts these two points",
        sensitivity=swing(ORIGIN_DB_DEC,
                          lambda x: (abs(lf_slope) <= x, f"{lf_slope:+.1f} vs ±{x:g}"), "criterion",
                          unit=" dB/decade")))
    lf = float(np.array([p["v_manual"] for p in pts])[np.argmin(f)])
    fo.claims.append(Claim(
        "3.4.12", "§3.4: the gain K was less than one",
        f"low-frequency reading {lf:.2f} V of integrator output per unit valve command "
        f"({20 * np.log10(lf):+.1f} dB); "
        f"the hand's own velocity {float(np.array([p['v_true'] for p in pts])[np.argmin(f)]):.3f} "
        f"m/s",
        lf < 1.0, kind=ASSUMED,
        quote="and that the gain K was less than one.",
        note="K's size depends on the units of the measuring chain (the integrator's gain, volts "
        "per m/s, assumed in "
             "dino.toml); the report gives neither, so the verdict is about our units"))
