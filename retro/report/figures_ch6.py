"""Chapter 6.2: strip charts of the simulated arm, from the listings themselves.

* Fully extended (figs. 6.2.1, 6.2.2): CONTROL at the centre of the region (plant/scenarios
  FE_POSE), a long move, then either the valve simply closed or TEACH's stop: coast
  ``coast`` loops, the same direction ``pulse`` loops (read off TEACH.BAS lines 5000/5100).
* Close-coupled (figs. 6.2.3, 6.2.4): TEACH's saved routine, with the horizontal control
  removed and with it, at its position 14 (the centre of the close-coupled region, CC_POSE):
  TEACH's own stop there is the dither of lines 4000-4105.
* Across the regions: CONTROL with the fully extended constants at the poses TEACH's
  routine stops at, and at the two region centres (§6.2: effective throughout the fully
  extended region, mostly ineffective in the close-coupled one).

Residual vibration is plant/metrics.py's, as a percentage of the plain stop's.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from plant.metrics import WINDOW_S, residual_peak, residual_vibration
from plant.scenarios import CC_POSE, FE_POSE
from retro.recorders.chart import write_chart, write_samples_csv
from retro.recorders.html import write_result_page

from .common import ASSUMED, BY_CONSTRUCTION, Claim, FigureOut, swing
from .paths import listing_path, teach_constants

NEARLY_DEADBEAT_PCT = 10.0     # "nearly deadbeat": residual below 10 % of the plain stop's
EFFECTIVE_PCT = 50.0           # "effective": residual below half the plain stop's
# "rings" (ours): RMS hand velocity after a plain stop above this
RINGS_FE_M_S, RINGS_CC_M_S = 0.01, 0.005
CHART_KEYS = ("hand_velocity", "integrator_velocity_v", "axis1_deg")
MOVE_S, AFTER_S = 2.0, 4.5


def _loop_s():
    from plant import load_config
    return load_config()["timing.loop_seconds"]


def control_stop(pose: dict, direction: int, stop, sample_ms: float = 5.0, seed: int = 0):
    """Run CONTROL on the arm: move axis 1 about MOVE_S in ``direction``, then ``stop``:
    None (the valve closed) or (coast, pulse) loops.  Returns a dict with the samples,
    line events, t_last (the last switch of the stop), the residual (m/s, plant/metrics)."""
    from retro.experiment import run_listing
    loop = _loop_s()
    move, after = str(round(MOVE_S / loop)), str(round(AFTER_S / loop))
    # D: move; off: `after`; then two 1-pass blips (below the minimum pulse)
    if stop is None:
        typed = [str(direction), move, after, "0", "0", "0"]
    else:                     # D: move; off: coast; D: pulse; off: `after`; one 1-pass blip
        typed = [str(direction), move, str(stop[0]), str(stop[1]), after, "0"]
    start = dict(pose)
    start.setdefault("axis1", 50.0 if direction == 1 else 105.0)
    r = run_listing(str(listing_path("CONTROL")), typed, pose=start, sample_ms=sample_ms, seed=seed)
    line = f"axis1.dir{direction}"
    offs = [e[0] for e in r.line_events if e[1] == line and not e[2]]
    t_last = offs[0] if stop is None else offs[1]
    t_end = t_last + WINDOW_S + 2.0
    samples = [s for s in r.samples if s[0] <= t_end]
    t = np.array([s[0] for s in samples])
    v = np.array([s[1]["hand_velocity"] for s in samples])
    events = [e for e in r.line_events if e[0] <= t_end]
    return {"samples": samples, "events": events, "t": t, "v": v, "t_last": t_last,
            "residual": residual_vibration(t, v, t_last), "typed": typed, "result": r}


def _chart(out: Path, fmt: str, fid: str, run: dict, title: str, t0: float = 0.0,
           keys=CHART_KEYS) -> list:
    """The strip chart and its CSV; times from ``t0`` (shifted to start at 0); and the
    whole run as a page (retro run --html's), opening at ``t0``."""
    name = f"fig_{fid.replace('.', '_')}"
    samples = [(t - t0, {k: d[k] for k in keys}) for t, d in run["samples"] if t >= t0]
    events = [(e[0] - t0, e[1], e[2]) for e in run["events"] if e[1].startswith("axis1")
              and e[0] >= t0]
    write_chart(samples, events, out / f"{name}.{fmt}", title)
    write_samples_csv(samples, out / f"{name}.csv")
    files = [f"{name}.{fmt}", f"{name}.csv"]
    if run.get("result") is not None:
        write_result_page(out / f"{name}.html", run["result"], title.split("\n")[0], start=t0)
        files.append(f"{name}.html")
    return files


class _Routine(tuple):
    """(samples, line_events) of a run, with the whole run (``result``) for its page."""

    result = None


# ---------------------------------------------------------------- TEACH's saved routine
def teach_routine(control: bool, sample_ms: float = 5.0):
    """TEACH's saved routine on the arm, with (``control``) or without the horizontal control."""
    from retro.experiment import run_listing
    r = run_listing(str(listing_path("TEACH")), ["YES", "NO" if control else "YES", "1"],
                    sample_ms=sample_ms)
    out = _Routine((r.samples, r.line_events))
    out.result = r
    return out


def _groups(events, gap=0.5):
    a1 = [e for e in sorted(events, key=lambda e: e[0]) if e[1].startswith("axis1")]
    out, cur = [], []
    for e in a1:
        if cur and e[0] - cur[-1][0] > gap:
            out.append(cur)
            cur = []
        cur.append(e)
    if cur:
        out.append(cur)
    return out


def teach_stops(samples, events):
    """Every axis-1 stop of the routine: (t_on, t_last, n switches, region, pose, t_next)."""
    ts = np.array([s[0] for s in samples])
    groups = _groups(events)
    out = []
    for k, g in enumerate(groups):
        if g[-1][2]:                                 # ends with a line on: a start, not a stop
            continue
        t_last = g[-1][0]
        d = samples[min(int(np.searchsorted(ts, t_last)), len(samples) - 1)][1]
        t_on = max([x[0] for gg in groups[:k + 1] for x in gg if x[2] and x[0] < g[0][0]] or [0.0])
        later = [e[0] for e in events if e[0] > t_last + 1e-6
                 and e[1][:5] in ("axis1", "axis2", "axis3")]
        out.append({"t_on": t_on, "t_first": g[0][0], "t_last": t_last, "n": len(g),
                    "region": d["region"],
                    "pose": {"axis2": d["axis2_deg"], "axis3": d["axis3_deg"]},
                    "t_next": min(later) if later else ts[-1]})
    return out


def _res(samples, t_last, window):
    t = np.array([s[0] for s in samples])
    v = np.array([s[1]["hand_velocity"] for s in samples])
    return residual_vibration(t, v, t_last, window)


def _cc_stop(stops):
    cc = [s for s in stops if s["region"] == "close-coupled"]
    return cc[0] if cc else None


def _pct(a, b):
    return 100.0 * a / b


def fe_figures(out: Path, fmt: str, only=None, progress=None):
    """Figs. 6.2.1 and 6.2.2: CONTROL at FE_POSE, both directions measured, direction 1 drawn."""
    k = teach_constants()
    stop = (k["coast"], k["pulse"])
    runs = {}
    for d in (1, 2):
        runs[("plain", d)] = control_stop(FE_POSE, d, None)
        runs[("comp", d)] = control_stop(FE_POSE, d, stop)
        if progress:
            progress(f"6.2 CONTROL dir {d}")
    pct = {d: _pct(runs[("comp", d)]["residual"], runs[("plain", d)]["residual"]) for d in (1, 2)}
    peak = {}
    for d in (1, 2):
        c, p0 = runs[("comp", d)], runs[("plain", d)]
        peak[d] = _pct(residual_peak(c["t"], c["v"], c["t_last"]),
                       residual_peak(p0["t"], p0["v"], c["t_last"]))
    worst = max(max(pct.values()), max(peak.values()))
    figs = []
    p, c = runs[("plain", 1)], runs[("comp", 1)]
    if only is None or "6.2.1" in only:
        files = _chart(out, fmt, "6.2.1", p,
                       "Fig. 6.2.1  System response with no compensation, fully extended "
                       f"region (CONTROL, valve closed at {p['t_last']:.3f} s)")
        f = FigureOut("6.2.1", "No compensation, fully extended", files,
                      numbers={"residual_m_s": p["residual"], "typed": p["typed"]})
        f.claims.append(_fe_plain_claim(p))
        figs.append(f)
    if only is None or "6.2.2" in only:
        files = _chart(out, fmt, "6.2.2", c,
                       f"Fig. 6.2.2  System response with compensation, fully extended region "
                       f"(CONTROL, TEACH's {stop[0]}/{stop[1]} loops): RMS {pct[1]:.1f} %, peak "
                       f"{peak[1]:.1f} % of fig. 6.2.1's")
        f = FigureOut("6.2.2", "Compensation, fully extended", files,
                      numbers={"residual_pct": pct[1], "residual_pct_dir2": pct[2],
                               "typed": c["typed"]})
        f.claims.append(_fe_compensated_claim(stop, pct, peak, worst, runs))
        f.claims.append(lag_claim(stop))
        figs.append(f)
    return figs


def _fe_compensated_claim(stop, pct: dict, peak: dict, worst: float, runs: dict) -> Claim:
    """Fig. 6.2.2's claim: with the 1983 constants the stop is most nearly deadbeat."""
    return Claim(
        "6.2.2",
        f"§6.2: with the 1983 constants (coast {stop[0]}, pulse {stop[1]} loops: TRIDENT2's "
        f"times plus "
                 "the lag) the fully extended response is substantially improved, most nearly "
                 "deadbeat",
        f"RMS ratio {pct[1]:.1f} % (direction 1), {pct[2]:.1f} % (direction 2), peak ratio "
        f"{peak[1]:.1f} % / "
        f"{peak[2]:.1f} % of the plain stop's (nearly deadbeat, ours: < "
        f"{NEARLY_DEADBEAT_PCT:g} %)",
        worst < NEARLY_DEADBEAT_PCT, kind=BY_CONSTRUCTION,
        quote="The improvement in system performance was substantial after this time lag was "
        "considered. ... it "
              "was in this region that compensated system response was most nearly deadbeat. "
              "Nevertheless, as "
              "shown in Figure 6.2. a theoretical deadbeat response was not completely "
              "achieved.",
        note="the plant's mode and valve lag are fitted so that TRIDENT2's times plus the lag "
        "are TEACH's 240/79 "
             "loops, so the RMS ratio is small because the fit makes it so; the peak ratio "
             "also counts the first "
             "swing after the last switch, and that is larger than our 10 % line",
        sensitivity=swing(NEARLY_DEADBEAT_PCT,
                          lambda x: (worst < x, f"{worst:.1f} % vs {x:g} %"), "threshold",
                          unit=" %") + "; "
                          + swing(WINDOW_S, lambda w: fe_verdict(runs, w), "window",
                                  unit=" s"))


def _fe_plain_claim(p: dict) -> Claim:
    """Fig. 6.2.1's claim: the arm rings after a plain stop."""
    return Claim("6.2.1",
                 "§6.2: uncompensated, the fully extended arm rings after the stop",
                 f"residual {p['residual']:.4f} m/s RMS over {WINDOW_S:g} s after the "
                 f"valve closes",
                 p["residual"] > RINGS_FE_M_S, kind=BY_CONSTRUCTION,
                 sensitivity=swing(RINGS_FE_M_S, lambda x: (p["residual"] > x,
                                                            f"{p['residual']:.4f} vs "
                                                            f"{x:g} m/s"),
                                   "line", unit=" m/s"),
                 quote="FIGURE 6.2.1 SYSTEM RESPONSE WITH NO COMPENSATION IN THE "
                 "FULLY-EXTENDED REGION",
                 note="the fully extended mode (ζ = 0.162) is fitted to the report's "
                 "Bode plot")


def _stretch(samples, t0, window):
    t = np.array([s[0] for s in samples if s[0] <= t0 + window])
    v = np.array([s[1]["hand_velocity"] for s in samples if s[0] <= t0 + window])
    return t, v


def cc_measure(teach_plain, teach_comp, window=None) -> dict:
    """TEACH's close-coupled stop (position 14) against the same stop with the horizontal
    control removed.  Both are measured from the **start** of the stop (the first valve
    switch: the valve closing, or the dither's first switch) over the same window, so the
    six seconds of dither count; RMS and peak of the hand velocity about rest.  ``window``
    defaults to what TEACH leaves the plain stop before its next move (at most WINDOW_S).
    The old reading, the dither's stop from its *last* switch, is kept as ``after_pct``."""
    sp, sc = _cc_stop(teach_stops(*teach_plain)), _cc_stop(teach_stops(*teach_comp))
    room = min(WINDOW_S, sp["t_next"] - sp["t_first"], sc["t_next"] - sc["t_first"]) - 0.01
    w = room if window is None else window
    tp, vp = _stretch(teach_plain[0], sp["t_first"], w)
    tc, vc = _stretch(teach_comp[0], sc["t_first"], w)
    rms = _pct(residual_vibration(tc, vc, sc["t_first"], w, 0.0),
               residual_vibration(tp, vp, sp["t_first"], w, 0.0))
    peak = _pct(residual_peak(tc, vc, sc["t_first"], w, 0.0),
                residual_peak(tp, vp, sp["t_first"], w, 0.0))
    wa = min(WINDOW_S, sp["t_next"] - sp["t_last"], sc["t_next"] - sc["t_last"]) - 0.01
    ta, va = _stretch(teach_comp[0], sc["t_last"], wa)
    after = _pct(residual_vibration(ta, va, sc["t_last"], wa, 0.0),
                 residual_vibration(tp, vp, sp["t_last"], wa, 0.0))
    return {"rms_pct": rms, "peak_pct": peak, "window_s": w, "room_s": room, "after_pct": after,
            "after_window_s": wa, "plain": sp, "comp": sc,
            "plain_peak_m_s": residual_peak(tp, vp, sp["t_first"], w, 0.0),
            "comp_peak_m_s": residual_peak(tc, vc, sc["t_first"], w, 0.0),
            "plain_rms_m_s": residual_vibration(tp, vp, sp["t_first"], w, 0.0),
            "dither_s": sc["t_last"] - sc["t_first"]}


def fe_verdict(runs, window):
    """Fig. 6.2.2's verdict (nearly deadbeat on both ratios, both directions) over another
    ``window`` after the last switch: (holds, text)."""
    worst = 0.0
    for d in (1, 2):
        c, p0 = runs[("comp", d)], runs[("plain", d)]
        rms = _pct(residual_vibration(c["t"], c["v"], c["t_last"], window),
                   residual_vibration(p0["t"], p0["v"], p0["t_last"], window))
        pk = _pct(residual_peak(c["t"], c["v"], c["t_last"], window),
                  residual_peak(p0["t"], p0["v"], c["t_last"], window))
        worst = max(worst, rms, pk)
    return worst < NEARLY_DEADBEAT_PCT, f"worst {worst:.1f} %"


def cc_figures(out: Path, fmt: str, teach_plain, teach_comp, only=None, progress=None):
    """Figs. 6.2.3 and 6.2.4 from TEACH's routine at position 14 (close-coupled)."""
    m = cc_measure(teach_plain, teach_comp)
    sp, sc, window = m["plain"], m["comp"], m["window_s"]
    worst = max(m["rms_pct"], m["peak_pct"])
    figs = []
    for fid, stop, run, cap in (("6.2.3", sp, teach_plain, "no compensation"),
                                ("6.2.4", sc, teach_comp, "compensation")):
        if only is not None and fid not in only:
            continue
        t0, t1 = stop["t_on"] - 0.3, stop["t_last"] + min(WINDOW_S,
                                                          stop["t_next"] - stop["t_last"]) + 0.3
        r = {"samples": [s for s in run[0] if t0 <= s[0] <= t1],
             "events": [e for e in run[1] if t0 <= e[0] <= t1],
             "result": getattr(run, "result", None)}
        extra = (f": RMS {m['rms_pct']:.0f} %, peak {m['peak_pct']:.0f} % of 6.2.3's, from the "
                 f"stop's start"
                 if fid == "6.2.4" else "")
        how = (f"TEACH's dither, {stop['n']} switches over {m['dither_s']:.1f} s" if fid == "6.2.4"
               else "horizontal control removed")
        files = _chart(out, fmt, fid, r,
                       f"Fig. {fid}  System response with {cap}, close-coupled region{extra}\n"
                       f"(TEACH's saved routine, position 14, {how}; window {window:.2f} s; time "
                       f"from {t0:.1f} s)",
                       t0, keys=("hand_velocity", "axis1_deg"))
        f = FigureOut(fid, f"{cap.capitalize()}, close-coupled", files,
                      numbers={"residual_pct": m["rms_pct"], "rms_pct": m["rms_pct"],
                               "peak_pct": m["peak_pct"],
                               "after_pct": m["after_pct"], "window_s": window,
                               "pose": stop["pose"],
                               "plain_peak_m_s": m["plain_peak_m_s"],
                               "comp_peak_m_s": m["comp_peak_m_s"]})
        if fid == "6.2.4":
            f.claims.append(_cc_compensated_claim(fid, stop, m, window, worst, teach_plain,
                                                  teach_comp))
        else:
            f.claims.append(_cc_plain_claim(fid, m, window))
        figs.append(f)
    if progress:
        progress("6.2.3/6.2.4")
    return figs, {"fe_stops": [s for s in teach_stops(*teach_plain)
                               if s["region"] == "fully extended"]}


def _cc_plain_claim(fid, m: dict, window: float) -> Claim:
    """Fig. 6.2.3's claim: the close-coupled arm rings after a plain stop."""
    return Claim(fid,
                 "§6.2: uncompensated, the close-coupled arm rings after the stop",
                 f"residual {m['plain_rms_m_s']:.4f} m/s RMS over {window:.2f} s "
                 "after the valve closes", m["plain_rms_m_s"] > RINGS_CC_M_S,
                 kind=ASSUMED,
                 sensitivity=swing(
                     RINGS_CC_M_S,
                     lambda x: (m["plain_rms_m_s"] > x,
                                f"{m['plain_rms_m_s']:.4f} vs {x:g} m/s"),
                     "line", unit=" m/s"),
                 quote="The close-coupled case was also recorded by strip chart.",
                 note="the close-coupled model is assumed (plant/MODEL.md)")


def _cc_compensated_claim(fid, stop: dict, m: dict, window: float, worst: float, teach_plain,
                          teach_comp) -> Claim:
    """Fig. 6.2.4's claim: TEACH's close-coupled stop improved, not deadbeat."""
    def verdict(w):
        mm = cc_measure(teach_plain, teach_comp, w)
        x = max(mm["rms_pct"], mm["peak_pct"])
        return x < 100.0, f"{mm['rms_pct']:.0f} % / {mm['peak_pct']:.0f} %"
    return Claim(
        fid,
        "§6.2: close-coupled, the output is improved with compensation but not perfectly "
        "deadbeat",
        f"TEACH's stop at position 14 (axis 2 {stop['pose']['axis2']:.1f}°, axis 3 "
        f"{stop['pose']['axis3']:.1f}°), "
        f"both stops from their start over the same {window:.2f} s (TEACH moves on after "
        f"that): RMS ratio "
        f"{m['rms_pct']:.0f} %, peak ratio {m['peak_pct']:.0f} % (peak "
        f"{m['comp_peak_m_s']:.3f} m/s during the "
        f"dither against {m['plain_peak_m_s']:.3f} m/s plain). Measured only after the "
        f"dither ends, as this "
        f"page used to, it is {m['after_pct']:.0f} % over {m['after_window_s']:.2f} s: the "
        f"{m['dither_s']:.0f} s "
        "of dither are themselves the motion they were to stop",
        NEARLY_DEADBEAT_PCT <= worst < 100.0, kind=ASSUMED,
        quote="Again, the output was improved with compensation, but the compensated "
        "response was not "
              "perfectly deadbeat.",
        note="the close-coupled model (two modes, valve-dependent damping) was chosen to "
        "show §6.2's "
             "behaviour, not identified (plant/MODEL.md)",
        sensitivity=swing(window, verdict, "window", "{:.2f}", " s")
        + (f" (past {m['room_s']:.2f} s the window reaches TEACH's next move)" if window
           * 1.2 > m["room_s"]
           else ""))


def region_figure(out: Path, fmt: str, teach_poses, only=None, progress=None):
    """§6.2: the fully extended constants, derived at the centre, across both regions:
    at the two centres, at the centre with axis 1 elsewhere, and at ``teach_poses`` (the
    poses TEACH's saved routine stops at, from ``teach_stops``)."""
    from .common import plt, save, write_csv
    k = teach_constants()
    stop = (k["coast"], k["pulse"])
    poses = [("FE centre (FE_POSE)", FE_POSE), ("CC centre (CC_POSE)", CC_POSE),
             ("FE centre, axis 1 from 40°", {**FE_POSE, "axis1": 40.0}),
             ("FE centre, axis 1 from 60°", {**FE_POSE, "axis1": 60.0})]
    seen = set()
    for pose in teach_poses:
        key = (round(pose["axis2"]), round(pose["axis3"]))
        if key not in seen:
            seen.add(key)
            poses.append(("TEACH stop", pose))
    rows = []
    for name, pose in poses:
        p = control_stop(pose, 1, None)
        c = control_stop(pose, 1, stop)
        region = p["samples"][-1][1]["region"]
        rows.append((name, region, pose["axis2"], pose["axis3"], p["samples"][-1][1]["radius_m"],
                     _pct(c["residual"], p["residual"])))
        if progress:
            progress(f"6.2 region {len(rows)}/{len(poses)}")
    write_csv(out / "fig_6_2_regions.csv",
              ["pose", "region", "axis2_deg", "axis3_deg", "reach_m", "residual_pct"],
              list(zip(*rows)))
    fig, ax = plt.subplots(figsize=(8, 4))
    for reg, col, mk in (("fully extended", "#1b2a8a", "o"), ("close-coupled", "#8a1b1b", "s")):
        sel = [r for r in rows if r[1] == reg]
        ax.plot([r[4] for r in sel], [r[5] for r in sel], mk, color=col, label=reg, markersize=7)
    key = []
    for n, r in enumerate(rows, 1):
        extra = (", axis 1 from " + r[0].split("from ")[1]) if "from" in r[0] else ""
        ax.annotate(str(n), (r[4], r[5]), xytext=(3 + 7 * (n % 3), 4 + 8 * (n % 3)),
                    textcoords="offset points",
                    fontsize=7)
        key.append(f"{n}: {r[2]:.0f}°/{r[3]:.0f}°{extra}, {r[5]:.1f} %")
    ax.text(1.02, 1.0, "poses (axis 2 / axis 3):\n" + "\n".join(key), transform=ax.transAxes,
            va="top",
            fontsize=7, family="monospace")
    ax.set_ylim(0, 105)
    ax.axhline(100, color="#444", linestyle="--", linewidth=0.8, label="plain stop (100 %)")
    ax.axhline(EFFECTIVE_PCT, color="#999", linestyle=":", linewidth=0.8,
               label=f"effective (< {EFFECTIVE_PCT:g} %)")
    ax.set(xlabel="reach R of the hand (m)", ylabel="residual vibration (% of plain stop)",
           title=f"§6.2  CONTROL with the fully extended constants ({stop[0]}/{stop[1]} loops) "
           f"across the regions\n"
                 "(numbers: the poses listed right)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    f = FigureOut("6.2-regions", "Fully extended constants across the regions",
                  [save(fig, out, "6.2-regions", fmt), "fig_6_2_regions.csv"])
    fe = [r[5] for r in rows if r[1] == "fully extended"]
    cc = [r[5] for r in rows if r[1] == "close-coupled"]
    f.numbers = {"fe_pct": fe, "cc_pct": cc, "rows": rows}
    f.claims.append(_fe_values_claim(fe))
    f.claims.append(_cc_values_claim(cc))
    return [f]


def _cc_values_claim(cc: list) -> Claim:
    """§6.2: the fully extended values are mostly ineffective close-coupled."""
    return Claim(
        "6.2-regions",
        "§6.2: the fully extended values are mostly ineffective in the close-coupled region",
        f"{len(cc)} close-coupled poses: residual {min(cc):.0f}-{max(cc):.0f} % of the plain "
        f"stop's",
        min(cc) >= EFFECTIVE_PCT, kind=ASSUMED,
        quote="The values used for the fully extended region were found to be mostly ineffective "
        "when applied to "
              "the close-coupled region, thus making it necessary to have a different set of "
              "control values for "
              "each region of motion.",
        note="the close-coupled model is assumed (plant/MODEL.md)",
        sensitivity=swing(EFFECTIVE_PCT, lambda x: (min(cc) >= x, f"{min(cc):.0f} % vs {x:g} %"),
                          "threshold",
                          unit=" %"))


def _fe_values_claim(fe: list) -> Claim:
    """§6.2: the fully extended values improve their whole region."""
    return Claim(
        "6.2-regions",
        "§6.2: the values derived at the centre of the fully extended region improve it "
                       "substantially throughout the region",
        f"{len(fe)} fully extended poses: residual {min(fe):.1f}-{max(fe):.1f} % of the plain "
        f"stop's",
        max(fe) < EFFECTIVE_PCT, kind=BY_CONSTRUCTION,
        quote="It was found that system improvement for the fully extended region was substantial "
        "throughout the "
              "entire region when using the set of control values derived for the center of the "
              "region.",
        note="the plant has one fully extended mode (dino.toml), so every pose differs only in "
        "reach, csc φ and "
             "the move before the stop",
        sensitivity=swing(EFFECTIVE_PCT, lambda x: (max(fe) < x, f"{max(fe):.1f} % vs {x:g} %"),
                          "threshold",
                          unit=" %"))


def lag_claim(stop) -> Claim:
    """§6.2: the lag "was simply added to the pulse width times".  TRIDENT2 run for the
    arm's fitted mode against TEACH's loop counts: where the plant puts the lag."""
    from plant import load_config

    from .responses import run_trident2
    cfg = load_config()
    z, w = cfg["axis1.fully_extended.zeta"], cfg["axis1.fully_extended.wn"]
    loop = cfg["timing.loop_seconds"]
    t1, t2, _, _ = run_trident2(2 * z * w, w * w)
    coast, pulse = t1 / loop, (t2 - t1) / loop
    dc, dp = stop[0] - coast, stop[1] - pulse
    return Claim(
        "6.2.2", "§6.2: the actuator's time lag was simply added to the pulse width times",
        f"TRIDENT2 for the arm's mode: coast {coast:.1f}, pulse {pulse:.1f} loops; TEACH: "
        f"{stop[0]}, {stop[1]}: "
        f"+{dc:.1f} loops on the coast, {dp:+.1f} on the pulse. Our plant's lag lands on the coast "
        f"only",
        abs(dp) > 0.5 * abs(dc), kind=BY_CONSTRUCTION,
        quote="This time lag, due to a signal delay at the actuator and pistons which controlled "
        "motion in the "
              "horizontal plane, was simply added to the pulse width times to make the "
              "compensation effective.",
        note="the valve model (plant/MODEL.md) was chosen so that the lag falls on the coast "
        "interval only: a lag "
             "added to both intervals fits neither TEACH's 240/79 nor the Bode plot; so this plant "
             "contradicts the "
             "sentence, by construction")


def abstract_free_claim(teach_plain, teach_comp) -> Claim:
    """The abstract's "essentially free of the undesirable oscillatory motions", over the
    horizontal stops of TEACH's saved routine, each measured as its figure measures it:
    the fully extended stops after their last switch (fig. 6.2.2, ``teach_fe_claim``), the
    close-coupled dither from the start of the stop (fig. 6.2.4, ``cc_measure``)."""
    fe = teach_fe_pcts(teach_plain, teach_comp)
    cc = cc_measure(teach_plain, teach_comp)
    worst = max([*fe, cc["rms_pct"]])
    txt = (f"TEACH's saved routine, RMS ratio to the same stop without the horizontal control: "
           f"fully extended stops "
           f"{min(fe):.0f}-{max(fe):.0f} % (after the last switch); the close-coupled stop "
           f"{cc['rms_pct']:.0f} % "
           f"(from its start, peak ratio {cc['peak_pct']:.0f} %)")
    return Claim(
        "abstract",
        "abstract: the actual system's response to the compensated input was essentially free of "
        "the "
                    "oscillatory motions, an apparently rigid system",
        txt + f" (essentially free, ours: every stop < {NEARLY_DEADBEAT_PCT:g} %)",
        worst < NEARLY_DEADBEAT_PCT,
        kind=ASSUMED,
        quote="Actual system response to the compensated input was observed to be essentially free "
        "of the "
              "undesirable oscillatory motions, thus yielding an apparently rigid system.",
        note="fully extended it holds by construction; the close-coupled stop decides the verdict "
        "and its model "
             "is assumed. §6.2 itself says the close-coupled response was not perfectly deadbeat",
        sensitivity=swing(NEARLY_DEADBEAT_PCT,
                          lambda x: (worst < x, f"worst {worst:.0f} % vs {x:g} %"), "threshold",
                          unit=" %"))


def teach_fe_pcts(teach_plain, teach_comp) -> list:
    """TEACH's own fully extended stops, with and without the horizontal control, paired in
    the routine's order; only stops the routine leaves alone for at least 0.5 s count.
    RMS ratio (%) of each, after its last switch."""
    sp = [s for s in teach_stops(*teach_plain) if s["region"] == "fully extended"]
    sc = [s for s in teach_stops(*teach_comp) if s["region"] == "fully extended"]
    pcts = []
    for a, b in zip(sp, sc):
        w = min(WINDOW_S, a["t_next"] - a["t_last"], b["t_next"] - b["t_last"]) - 0.01
        if w < 0.5:
            continue
        ra = _res([s for s in teach_plain[0] if s[0] <= a["t_last"] + w], a["t_last"], w)
        rb = _res([s for s in teach_comp[0] if s[0] <= b["t_last"] + w], b["t_last"], w)
        pcts.append(_pct(rb, ra))
    return pcts


def teach_fe_claim(teach_plain, teach_comp) -> Claim:
    pcts = teach_fe_pcts(teach_plain, teach_comp)
    return Claim("6.2-regions",
                 "§6.2: TEACH's fully extended stop (the centre's constants) works throughout "
                 "the region (TEACH's own routine)",
                 f"TEACH's saved routine, {len(pcts)} fully extended stops left alone ≥ 0.5 s: "
                 f"residual "
                 + ", ".join(f"{p:.0f} %" for p in pcts)
                 + " of the same stop without the horizontal control",
                 bool(pcts) and max(pcts) < EFFECTIVE_PCT, kind=BY_CONSTRUCTION,
                 quote="It was found that system improvement for the fully extended region was "
                 "substantial "
                       "throughout the entire region when using the set of control values derived "
                       "for the center "
                       "of the region.",
                 note="in the simulated arm the fully extended dynamics are one model (dino.toml), "
                 "so only the "
                 "reach, csc φ and the move before the stop change across the region")
