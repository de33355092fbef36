"""How stops and responses are judged: the residual vibration, two ways, defined once;
and the square-wave "Bode" plot read the report's way (§3.4).

* **RMS** ``residual_vibration(t, v, t0, window)``: the RMS, over the ``window``
  seconds from ``t0``, of the output about its settled value.  The settled value is the
  mean after the window (0 for a stopped arm; the caller records a tail long enough to
  show it), or ``settled`` when it is known (1 for the sample system's unit step).
* **Peak** ``residual_peak(t, v, t0, window)``: the largest |output - settled| over
  the same stretch.

A ratio compares a compensated response with the uncompensated one.  Which stretch
each is measured over is part of the definition, and every page row says it:

* ``RMS_RATIO``: each over ``WINDOW_S`` after its own last switch (the uncompensated
  step's is t = 0; a plain stop's is the valve closing);
* ``PEAK_RATIO``: both from the compensated input's last switch on (the same stretch of
  time), so it is the ratio a reader takes off the two traces of one figure;
* for a stop whose compensation lasts longer than the ringing it is meant to stop
  (TEACH's close-coupled dither), both from the **start** of each stop (the first
  valve switch of the stop) over the same window, so the time spent dithering counts.

Samples should be evenly spaced.  Chapters 4 and 5 evaluate the same definitions in
closed form (``retro.report.responses.residual_exact``).
"""

from __future__ import annotations

import numpy as np

WINDOW_S = 2.0
RMS_RATIO = (f"RMS ratio: the RMS of the output about its final value over the {WINDOW_S:g} s "
             f"after each "
             "response's own last switch (the uncompensated one's: its step, t = 0), compensated "
             "over uncompensated")
PEAK_RATIO = ("peak ratio: the largest |output − final value| from the compensated input's last "
              "switch on, "
              "compensated over uncompensated, both over that same stretch of time")


def _inside(t, v, t0: float, window: float, settled):
    t = np.asarray(t, float)
    v = np.asarray(v, float)
    inside = (t >= t0) & (t <= t0 + window)
    after = t > t0 + window
    if not inside.any():
        raise ValueError("no samples in the window after the last switch")
    if settled is None:
        settled = float(v[after].mean()) if after.any() else 0.0
    return v[inside] - settled


def residual_vibration(t, v, t_last: float, window: float = WINDOW_S,
                       settled: float | None = None) -> float:
    """RMS of ``v`` about its settled value over ``[t_last, t_last + window]``."""
    return float(np.sqrt(np.mean(_inside(t, v, t_last, window, settled) ** 2)))


def residual_peak(t, v, t_last: float, window: float = WINDOW_S,
                  settled: float | None = None) -> float:
    """Largest |``v`` - settled value| over ``[t_last, t_last + window]``."""
    return float(np.max(np.abs(_inside(t, v, t_last, window, settled))))


# ---------------------------------------------------------------- the figures' metrics (retro
# figures)
# One definition each, used by every figure of ``retro figures`` and by the tests.

def residual_percent(t, v, t_last: float, t0, v0, t_last0: float,
                     window: float = WINDOW_S) -> float:
    """Residual vibration of a compensated response (``t``, ``v``, last switch ``t_last``)
    as a percentage of the uncompensated one's (``t0``, ``v0``, its last switch
    ``t_last0``): 100 * residual_vibration(compensated) / residual_vibration(uncompensated),
    both over the same ``window`` after their own last switch."""
    r0 = residual_vibration(t0, v0, t_last0, window)
    return 100.0 * residual_vibration(t, v, t_last, window) / r0


def peak_overshoot(y, final: float = 1.0) -> float:
    """Peak overshoot in percent of the final value: 100 * (max y - final) / |final|
    (0 if the response never passes ``final``)."""
    y = np.asarray(y, float)
    return max(0.0, 100.0 * (float(y.max()) - final) / abs(final))


def settling_time(t, y, final: float = 1.0, band: float = 0.02, t_start: float = 0.0) -> float:
    """Time from ``t_start`` after which |y - final| stays within ``band`` * |final|
    (band 0.02 for the 2 % settling time, 0.05 for 5 %).  ``inf`` if it never settles
    within the record; samples should extend well past it."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    out = np.abs(y - final) > band * abs(final)
    if not out.any():
        return float(max(t[0] - t_start, 0.0))
    k = int(np.nonzero(out)[0][-1])
    if k == len(t) - 1:
        return float("inf")
    return float(t[k + 1] - t_start)


# ------------------------------------------------------------------ the Bode, read the report's way
def square_peaks(model, freqs, n_samples: int = 400) -> np.ndarray:
    """Largest |hand velocity| in the periodic steady state of a +-1 square wave, for a
    flexible-axis ``model`` (``plant.flex``) at each frequency of ``freqs``."""
    md = model.m(0)
    cwV = model.cw @ md.V
    out = []
    for f in freqs:
        H = 0.5 / f
        M = (md.V @ np.diag(np.exp(md.lam * H)) @ md.Vinv).real
        eye = np.eye(model.n)
        z0 = -(eye - M) @ np.linalg.solve(eye + M, md.zs)
        w = md.Vinv @ (z0 - md.zs)
        tau = np.linspace(0.0, H, n_samples)
        y = model.cw @ md.zs + (np.exp(np.outer(tau, md.lam)) @ (cwV * w)).real
        out.append(np.max(np.abs(y)))
    return np.array(out)


def read_bode(freqs, peaks, lf_band=(0.04, 0.1), slope_band=(3.0, 8.0)) -> dict:
    """What the report read off its square-wave plot: the low-frequency level (dB), the
    resonance (Hz; a parabola through the top three points) and its height over that
    level, and the final slope (dB/decade) over ``slope_band``."""
    f = np.asarray(freqs)
    db = 20 * np.log10(np.asarray(peaks))
    lf = db[(f >= lf_band[0]) & (f <= lf_band[1])].mean()
    i = int(np.argmax(db))
    peak_hz, peak_db = f[i], db[i]
    if 0 < i < len(f) - 1:                                  # parabola through the top three
        x = np.log10(f[i - 1:i + 2])
        c = np.polyfit(x, db[i - 1:i + 2], 2)
        if c[0] < 0:
            xv = -c[1] / (2 * c[0])
            peak_hz, peak_db = 10 ** xv, np.polyval(c, xv)
    hs = (f >= slope_band[0]) & (f <= slope_band[1])
    slope = np.polyfit(np.log10(f[hs]), db[hs], 1)[0]
    return {"lf_db": lf, "peak_hz": peak_hz, "peak_over_lf_db": peak_db - lf,
            "slope_db_dec": slope}
