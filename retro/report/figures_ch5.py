"""Chapter 5: sensitivity of the deadbeat times (figs. 5.1-5.9), and the zero of eq. 3-6
(the report's §6.2 explanation), all exact, on the sample system."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .common import (
    BY_CONSTRUCTION,
    CHECKED,
    Claim,
    FigureOut,
    mark_switches,
    plt,
    save,
    swing,
    write_csv,
)
from .figures_ch4 import DEADBEAT_PCT, DT, judge, trident2_sample
from .responses import SAMPLE_WN, SAMPLE_ZETA, deadbeat_input, quantise

# (figure, zeta factor, wn factor, caption) -- report ch.5
PARAM_CASES = [
    ("5.1", 0.8, 1.0, "damping ratio reduced by 20 %"),
    ("5.2", 1.0, 0.8, "natural frequency reduced by 20 %"),
    ("5.3", 0.8, 0.8, "damping ratio and natural frequency both reduced by 20 %"),
    ("5.4", 1.2, 1.0, "damping ratio increased by 20 %"),
    ("5.5", 1.0, 1.2, "natural frequency increased by 20 %"),
    ("5.6", 1.2, 1.2, "damping ratio and natural frequency both increased by 20 %"),
]
RES_CASES = [("5.7", 0.0012, "1.2 ms"), ("5.8", 0.01, "0.01 s"), ("5.9", 0.1, "0.1 s")]
# "quite sufficient" (ours): still deadbeat by fig. 4.3's test, both ratios below 1 %.  The
# old 5 % let 10 ms (4.0 % / 4.4 %) pass as well, so it did not separate 1.2 ms from 10 ms.
SUFFICIENT_PCT = DEADBEAT_PCT
# "far to the left" (ours): the zero at least 5 ωn out, past the Bode band's corner
FAR_LEFT_X = 5.0
# "relatively insensitive" (ours): every ±20 % case leaves below half the residual
INSENSITIVE_PCT = 50.0


def _plot(out, fmt, fid, title, j, sw, T12_label):
    n = int(4.0 / DT)
    t, y, y0 = j["t"][:n], j["y"][:n], j["y0"][:n]
    write_csv(out / f"fig_{fid.replace('.', '_')}.csv", ["t_s", "y_compensated", "y_uncompensated"],
              [t, y, y0])
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, y0, color="#bbbbbb", label="uncompensated u(t), same plant")
    ax.plot(t, y, color="#8a1b1b", linewidth=1.6, label=f"compensated, {T12_label}")
    ax.axhline(1.0, color="#444", linewidth=0.6, linestyle="--")
    mark_switches(ax, [s[0] for s in sw[1:]],
                  [f"t{k + 1}={s[0]:.4g} s" for k, s in enumerate(sw[1:])])
    ax.set(xlabel="time (s)", ylabel="output y", xlim=(0, 4.0), title=title)
    ax.text(0.99, 0.04,
            f"residual, % of uncompensated: RMS ratio {j['rms_pct']:.2f}, peak ratio "
            f"{j['peak_pct']:.2f}\n"
            f"overshoot {j['overshoot_pct']:.1f} %  (uncomp. {j['overshoot0_pct']:.0f} %)\n"
            f"settling 5 %: {j['ts5']:.2f} s (uncomp. {j['ts5_0']:.2f} s)",
            transform=ax.transAxes, ha="right", va="bottom", fontsize=8,
            bbox=dict(facecolor="white", edgecolor="#ccc"))
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    return [save(fig, out, fid, fmt), f"fig_{fid.replace('.', '_')}.csv"]


def _numbers(j):
    return {k: j[k]
            for k in ("residual_pct", "rms_pct", "peak_pct", "overshoot_pct", "overshoot0_pct",
                      "ts2", "ts5",
                              "ts2_0", "ts5_0")}


def _both(j) -> str:
    return f"RMS ratio {j['rms_pct']:.2f} %, peak ratio {j['peak_pct']:.2f} %"


def parameter_figures(out: Path, fmt: str, t12, only=None, progress=None):
    T1, T2, _ = t12
    sw = deadbeat_input(T1, T2)
    figs = []
    for fid, kz, kw, cap in PARAM_CASES:
        if only is not None and fid not in only:
            continue
        z, w = SAMPLE_ZETA * kz, SAMPLE_WN * kw
        j = judge(sw, z, w)
        files = _plot(out, fmt, fid, f"Fig. {fid}  Sample system with the {cap}\n"
                      f"(ζ = {z:.3g}, ωn = {w:.3g} rad/s; times kept from ζ = 0.05, ωn = 10)", j,
                      sw,
                      f"TRIDENT2's t1 = {T1:.4g}, t2 = {T2:.4g} s")
        f = FigureOut(fid, f"Deadbeat times with the {cap}", files, numbers=_numbers(j))
        f.claims.append(Claim(
            fid,
            f"§5: with the {cap}, the output is affected but still improved over the uncompensated "
            f"system",
            f"{_both(j)} of the uncompensated response's; overshoot "
            f"{j['overshoot_pct']:.1f} % vs {j['overshoot0_pct']:.0f} %; settling (5 %) "
            f"{j['ts5']:.2f} s vs "
            f"{j['ts5_0']:.2f} s",
            max(j["rms_pct"], j["peak_pct"]) < 100.0 and j["overshoot_pct"] < j["overshoot0_pct"],
            kind=CHECKED,
            quote="It can be seen that the output is indeed affected by parameter changes, but "
            "system performance "
                  "is still improved, as compared with the uncompensated system."))
        figs.append(f)
        if progress:
            progress(fid)
    return figs


def regions_claim(figs) -> Claim | None:
    """§5 on §3.7's regions: the ±20 % cases of figs. 5.1-5.6 show the technique relatively
    insensitive (ours: every case below INSENSITIVE_PCT on both ratios)."""
    nums = {f.fig_id: f.numbers for f in figs if f.fig_id in {c[0] for c in PARAM_CASES}}
    if len(nums) < len(PARAM_CASES):
        return None
    worst_id = max(nums, key=lambda k: max(nums[k]["rms_pct"], nums[k]["peak_pct"]))
    worst = max(nums[worst_id]["rms_pct"], nums[worst_id]["peak_pct"])
    zeta_only = max(max(nums[k]["rms_pct"], nums[k]["peak_pct"]) for k in ("5.1", "5.4"))
    return Claim(
        "5.1-5.6",
        "§5: the regions of §3.7 assume the technique is relatively insensitive to minor parameter "
                   "changes within a region; the sensitivity study shows the assumption valid",
        f"worst of the six ±20 % cases: fig. {worst_id}, {worst:.1f} % of the uncompensated "
        f"residual (the larger "
        f"ratio); ζ alone ±20 %: at most {zeta_only:.1f} % (criterion, ours: every case < "
        f"{INSENSITIVE_PCT:g} %)",
        worst < INSENSITIVE_PCT, kind=CHECKED,
        quote="This decision was based on the assumption that the compensation technique which "
        "would be developed "
              "would be relatively insensitive to minor parameter changes exhibited within the "
              "region. The study of "
              "sensitivity in this section has shown that this assumption was valid.",
        sensitivity=swing(INSENSITIVE_PCT, lambda x: (worst < x, f"{worst:.1f} % vs {x:g} %"),
                          "threshold", unit=" %"),
        note="on the sample system; ±20 % in ωn costs far more than ±20 % in ζ (an observation of "
        "ours, not a "
             "statement of the report)")


def sqbode_ms_per_count(f_lo: int = 1, f_hi: int = 100) -> float:
    """SQBODE's half period per count of its delay F, off the valve line (ms): the
    resolution §5 quotes, on retro's calibrated clock."""
    from retro.experiment import run_listing

    from .paths import listing_path

    def half(F):
        r = run_listing(str(listing_path("SQBODE")), ["1", str(F), "2"])
        on = [e[0] for e in r.line_events if e[1] == "axis1.dir1" and e[2]]
        off = [e[0] for e in r.line_events if e[1] == "axis1.dir1" and not e[2]]
        return off[0] - on[0]
    return 1000.0 * (half(f_hi) - half(f_lo)) / (f_hi - f_lo)


def resolution_claim() -> Claim:
    ms = sqbode_ms_per_count()
    return Claim(
        "5.7",
        "§5: with SQBODE and a period measuring device, a resolution of about 1.2 ms per loop "
        "count was "
               "achieved",
        f"SQBODE on retro's 8080 (default clock): its half period grows {ms:.4f} ms per count of F "
        f"(F = 1 → 100, "
        "off the valve line)",
        abs(ms - 1.2) < 0.05, kind=BY_CONSTRUCTION,
        quote="It was found, by using the \"SQBODE\" program found in Appendix C and a period "
        "measuring device, that "
              "resolution of approximately 1.2 milliseconds could be achieved.",
        note="a calibration input, not a result: retro's clock (2.407 MHz, retro/data/machine.csv) "
        "was chosen so "
             "that SQBODE's loop takes 1.20 ms per count")


def resolution_figures(out: Path, fmt: str, t12, only=None, progress=None):
    T1, T2, _ = t12
    figs = []
    for fid, q, cap in RES_CASES:
        if only is not None and fid not in only:
            continue
        q1, q2 = quantise(T1, q), quantise(T2, q)
        sw = deadbeat_input(q1, q2)
        j = judge(sw, SAMPLE_ZETA, SAMPLE_WN)
        files = _plot(out, fmt, fid, f"Fig. {fid}  Sample system with the times to within {cap}\n"
                      f"(TRIDENT2's {T1:.4g}, {T2:.4g} s rounded to {q1:.4g}, {q2:.4g} s)", j, sw,
                      f"t1 = {q1:.4g}, t2 = {q2:.4g} s")
        f = FigureOut(fid, f"Time resolution {cap}", files,
                      numbers={**_numbers(j), "t1": q1, "t2": q2})
        figs.append(f)
        if progress:
            progress(fid)
    _resolution_claims(figs)
    return figs


def _resolution_claims(figs: list) -> None:
    """Figs. 5.7-5.9's claims, from their numbers: which resolution is sufficient."""
    by = {f.fig_id: f for f in figs}
    worst = {k: max(f.numbers["rms_pct"], f.numbers["peak_pct"]) for k, f in by.items()}
    best = {k: min(f.numbers["rms_pct"], f.numbers["peak_pct"]) for k, f in by.items()}
    if "5.7" in by:
        j = by["5.7"].numbers
        ten = (f"; 10 ms gives {worst['5.8']:.1f} %, which fails the same test, so it separates "
               f"1.2 ms from 10 ms "
               f"(the old 5 % line did not)" if "5.8" in worst else "")
        by["5.7"].claims.append(Claim(
            "5.7", "§5: a resolution of about 1.2 ms is quite sufficient",
            f"{_both(j)} (criterion, ours: still deadbeat by fig. 4.3's test, both < "
            f"{SUFFICIENT_PCT:g} %){ten}",
            worst["5.7"] < SUFFICIENT_PCT
            and ("5.8" not in worst or worst["5.8"] >= SUFFICIENT_PCT), kind=CHECKED,
            quote="Figure 5.7 shows that this resolution is quite sufficient.",
            sensitivity=swing(SUFFICIENT_PCT, lambda x: (
                worst["5.7"] < x and ("5.8" not in worst or worst["5.8"] >= x),
                f"1.2 ms {worst['5.7']:.2f} %"
                + (f", 10 ms {worst['5.8']:.1f} %" if "5.8" in worst else "")),
                "threshold", unit=" %")))
    if "5.8" in by:
        ok = all(k in by for k in ("5.7", "5.9"))
        order = ok and all(by["5.7"].numbers[m] < by["5.8"].numbers[m] < by["5.9"].numbers[m]
                           for m in ("rms_pct", "peak_pct"))
        by["5.8"].claims.append(Claim(
            "5.8", "§5: the output is affected by a coarser resolution of t1, t2 (0.01 s)",
            f"{_both(by['5.8'].numbers)}"
            + (", between 1.2 ms's and 0.1 s's on both" if order else ""),
            bool(order), kind=CHECKED,
            quote="Again, it can be seen that the output is affected by changing resolution of t1 "
            "and t2.",
            note="the report gives no number; the verdict checks 1.2 ms < 10 ms < 0.1 s on both "
            "ratios"
            + ("" if ok else " (needs 5.7 and 5.9 in the same run)")))
    if "5.9" in by:
        j = by["5.9"].numbers
        by["5.9"].claims.append(Claim(
            "5.9",
            "§5: with poor resolution of t1, t2 (0.1 s) the compensation is adversely affected",
            f"{_both(j)} (not sufficient: ≥ {SUFFICIENT_PCT:g} %), overshoot "
            f"{j['overshoot_pct']:.1f} %, "
            f"settling (2 %) {j['ts2']:.2f} s against {by['5.9'].numbers['ts2_0']:.2f} s "
            f"uncompensated",
            best["5.9"] >= SUFFICIENT_PCT, kind=CHECKED,
            quote="If the computer was not able to achieve good resolution of t1 and t2, then the "
            "compensation "
                  "would be adversely affected.",
            sensitivity=swing(SUFFICIENT_PCT,
                              lambda x: (best["5.9"] >= x, f"{best['5.9']:.1f} % vs {x:g} %"),
                              "threshold", unit=" %")))


def zero_figure(out: Path, fmt: str, t12, arm_model=None, progress=None) -> FigureOut:
    """§6.2: 'the most probable reason for the imperfect response was the zero of eq. 3-6'.

    The zero s + wn/(2 zeta) is added to (a) the sample system, with TRIDENT2's sample
    times, and (b) the arm's fitted second-order model (dino.toml), with TRIDENT2 run for
    that model: how much residual does the compensation leave?"""
    from .responses import run_trident2
    T1, T2, _ = t12
    rows = [("sample system", SAMPLE_ZETA, SAMPLE_WN, T1, T2)]   # (name, zeta, wn, t1, t2)
    if arm_model is not None:
        za, wa = arm_model
        a1, a2, _, _ = run_trident2(2 * za * wa, wa * wa)
        rows.append(("arm model (dino.toml)", za, wa, a1, a2))
    fig, axes = plt.subplots(1, len(rows), figsize=(6 * len(rows), 4), squeeze=False)
    cols, header, nums = [], [], {}
    for k, (name, z, w, t1, t2) in enumerate(rows):
        zero = w / (2 * z)
        sw = deadbeat_input(t1, t2)
        jp = judge(sw, z, w)
        jz = judge(sw, z, w, zero=zero)
        n = int(3.0 / DT)
        t = jz["t"][:n]
        ax = axes[0][k]
        ax.plot(t, jz["y0"][:n], color="#cccccc", label="uncompensated, with the zero")
        ax.plot(t, jp["y"][:n], color="#1b2a8a",
                label=f"pure 2nd order: residual {jp['residual_pct']:.2f} %")
        ax.plot(t, jz["y"][:n], color="#8a1b1b",
                label=f"with zero s+{zero:.3g}: residual {jz['residual_pct']:.1f} %")
        mark_switches(ax, [t1, t2], [f"t1={t1:.4g}", f"t2={t2:.4g}"])
        ax.set(xlabel="time (s)", ylabel="output y", xlim=(0, 3.0),
               title=f"{name}: ζ = {z:.3g}, ωn = {w:.4g} rad/s")
        ax.legend(fontsize=7, loc="lower right")
        ax.grid(alpha=0.3)
        tag = "sample" if k == 0 else "arm"
        cols += [t, jp["y"][:n], jz["y"][:n]]
        header += [f"t_s_{tag}", f"y_2nd_order_{tag}", f"y_with_zero_{tag}"]
        nums[tag] = {"zero": zero, "residual_pct_zero": jz["residual_pct"],
                     "residual_pct_pure": jp["residual_pct"],
                     "overshoot_pct_zero": jz["overshoot_pct"], "t1": t1, "t2": t2,
                     "peak_pct_zero": jz["peak_pct"]}
    fig.suptitle("§6.2 / eq. 3-6  The deadbeat times on the model with the zero s + ωn/(2ζ) added")
    write_csv(out / "fig_6_2_zero.csv", header, cols)
    f = FigureOut("6.2-zero", "The zero of eq. 3-6",
                  [save(fig, out, "6.2-zero", fmt), "fig_6_2_zero.csv"],
                  numbers=nums)
    _zero_claims(f, nums, [row[2] for row in rows])
    if progress:
        progress("6.2-zero")
    return f


def _zero_claims(f: FigureOut, nums: dict, wns) -> None:
    """The zero figure's two claims from its numbers (``wns``: each system's ωn)."""
    s = nums["sample"]
    meas = (f"sample system: zero at −{s['zero']:.0f}, residual {s['residual_pct_zero']:.2f} % "
            f"(RMS ratio), "
            f"{s['peak_pct_zero']:.2f} % (peak ratio) of uncompensated")
    holds = max(s["residual_pct_zero"], s["peak_pct_zero"]) > DEADBEAT_PCT
    if "arm" in nums:
        a = nums["arm"]
        meas += (f"; arm model: zero at −{a['zero']:.1f}, residual {a['residual_pct_zero']:.2f} % "
                 f"/ "
                 f"{a['peak_pct_zero']:.2f} %")
        holds = max(a["residual_pct_zero"], a["peak_pct_zero"]) > DEADBEAT_PCT
        meas += f" (overshoot during the switching {a['overshoot_pct_zero']:.1f} %)"
    for k, tag in enumerate(("sample", "arm")):
        if tag in nums:
            nums[tag]["zero_over_wn"] = nums[tag]["zero"] / wns[k]
    zr = {k: v["zero_over_wn"] for k, v in nums.items()}
    tag = "arm" if "arm" in zr else "sample"
    f.claims.append(Claim(
        "6.2-zero",
        "§3.5: the zero of eq. 3-6 is far to the left of the complex poles, so the Bode analysis "
        "can "
                    "ignore it",
        f"zero at ωn/(2ζ): sample system −{nums['sample']['zero']:.0f} = {zr['sample']:.1f} ωn"
        + (f"; arm model −{nums['arm']['zero']:.1f} = {zr['arm']:.2f} ωn, a corner at "
           f"{nums['arm']['zero'] / (2 * np.pi):.2f} Hz, inside the 0.3-9 Hz SQBODE sweep"
           if "arm" in nums else "")
        + f" (criterion, ours: at least {FAR_LEFT_X:g} ωn)",
        zr[tag] >= FAR_LEFT_X, kind=CHECKED,
        quote="If the zero was shown to be much farther to the left in the s-plane than the "
        "complex poles, then for "
              "the Bode analysis it could be ignored. ... If ωn is assumed to be large and ζ is "
              "small, then the zero "
              "from equation 3-6 will be far to the left.",
        sensitivity=swing(FAR_LEFT_X, lambda x: (zr[tag] >= x, f"{zr[tag]:.2f} ωn vs {x:g} ωn"),
                          "criterion"),
        note="the arm's ζ and ωn are the fit to the report's Bode plot and TEACH's pulse; the zero "
        "follows from "
             "them by eq. 3-6 and was not fitted"))
    zres = max(nums[tag]["residual_pct_zero"], nums[tag]["peak_pct_zero"])
    f.claims.append(Claim(
        "6.2-zero",
        "§6.2: the zero of eq. 3-6, ignored by the deadbeat design, is the most probable reason "
                    "the fully extended response was not perfectly deadbeat", meas, holds,
                    kind=CHECKED,
        sensitivity=swing(DEADBEAT_PCT, lambda x: (zres > x, f"{zres:.2f} % vs {x:g} %"),
                          "deadbeat threshold (the zero explains the imperfection if it leaves "
                          "more)", unit=" %"),
        quote="The last, and most probable, reason for the imperfect response was the affect of "
        "the system zero "
              "shown in equation 3-6.",
        note="not in the model: the zero leaves the poles where they were, and the residual after "
        "t2 depends on the "
        "poles only (the deadbeat condition 1 − e^(p t1) + e^(p t2) = 0), so the times still "
        "cancel the "
        "oscillation exactly; the zero only adds an overshoot while the switching goes on. The "
        "simulated "
        "arm has no zero (second_order in dino.toml); its leftover residual comes from the valve "
        "lag, the "
        "bias and the csc φ input"))


def run(out: Path, fmt: str, only=None, progress=None, arm_model=None):
    t12 = trident2_sample()
    figs = parameter_figures(out, fmt, t12, only, progress)
    c = regions_claim(figs)
    if c:
        figs[-1].claims.append(c)
    figs += resolution_figures(out, fmt, t12, only, progress)
    if only is None or "5.7" in only:
        for f in figs:
            if f.fig_id == "5.7":
                f.claims.insert(0, resolution_claim())
    if only is None or "6.2-zero" in only:
        figs.append(zero_figure(out, fmt, t12, arm_model, progress))
    return figs
