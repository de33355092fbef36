"""What can be read off DINO: pots, the reach, the accelerometer and its analog integrators.

* **Pots** (report ch.2: 50 kOhm on axes 1-3) read the piston-side joint angle:
  ``volts = sense * volts_per_deg * (theta - theta_mid)``, 0 V at mid-stroke, so the
  report's regions (§3.7: fully extended when the shoulder or the elbow piston is past
  mid-stroke) are TEACH's test (line 2059: close-coupled when B% < 0 AND C% > 0).
  The region is decided on the very byte the A/D gives (``adc_byte``, the coding of
  ``retro.hardware``) and TEACH's conversion ``b > 127 -> b - 255``.
* **Reach** R: the hand's distance from the vertical axis-1 hinge, from the shoulder and
  elbow angles (upper arm measured from the vertical, forearm bent by pi - elbow).
* **Accelerometer** (report §3.4): tangential, ``volts_per_g`` * (a_t/g + pump hum +
  ripple + white noise) + a bias that grows with the reach.
* **Integrators**: velocity = gain * integral(accelerometer - manual correction + op-amp
  offset), position = gain * integral(velocity).  With the correction trimmed to the
  bias at one reach, they drift elsewhere, as in the report.  The white noise is left
  out of the integrals (an integrator smooths it away); everything else is integrated
  in closed form, with the reach held at its value at the start of each interval.
"""

from __future__ import annotations

import math

G = 9.80665

# The pots are read by the D+7A A/D: two's complement, 128 counts per 10 V.  The machine
# side of that coding is retro.hardware.volts_to_byte; the plant imports nothing of
# retro, so it is restated here, and tests/test_layers.py holds the two to the same
# byte for every voltage.
ADC_FULL_SCALE = 10.0
ADC_STEPS = 128
LSB = ADC_FULL_SCALE / ADC_STEPS


def adc_byte(v: float) -> int:
    """The A/D's byte for ``v`` volts: round half even, clip, two's complement."""
    code = max(-ADC_STEPS, min(ADC_STEPS - 1, int(round(v * ADC_STEPS / ADC_FULL_SCALE))))
    return code & 0xFF


def teach_signed(b: int) -> int:
    """TEACH 2030-2050 on a raw A/D byte: ``IF X > 127 THEN X = X - 255``."""
    return b - 255 if b > 127 else b


def region_of_volts(v2: float, v3: float) -> str:
    b2, b3 = teach_signed(adc_byte(v2)), teach_signed(adc_byte(v3))
    return "close-coupled" if (b2 < 0 and b3 > 0) else "fully extended"


class Pot:
    __slots__ = ("gain", "sense", "theta_mid")

    def __init__(self, volts_per_deg: float, sense: int, theta_mid: float):
        self.gain = volts_per_deg * 180.0 / math.pi       # volts per radian
        self.sense = sense
        self.theta_mid = theta_mid

    def volts(self, theta: float) -> float:
        return self.sense * self.gain * (theta - self.theta_mid)

    def theta(self, volts: float) -> float:
        return self.theta_mid + volts / (self.sense * self.gain)


def reach(r0: float, l1: float, l2: float, th2: float, th3: float) -> float:
    """Hand radius from the axis-1 hinge: shoulder angle th2 from the vertical, elbow
    included angle th3 (pi = straight)."""
    return max(0.05, r0 + l1 * math.sin(th2) + l2 * math.sin(th2 + math.pi - th3))


class Accelerometer:
    """Deterministic parts in closed form; ``hum`` is the pump's noise in g."""

    def __init__(self, cfg, rng):
        """``rng``: the hum's phases' stream, or a function giving it when first needed."""
        p = "accelerometer."
        self.S = cfg[p + "volts_per_g"]
        self.bias0 = cfg[p + "bias_v"]
        self.bias_slope = cfg[p + "bias_v_per_m"]
        self.r_ref = cfg[p + "ref_radius_m"]
        self.noise = cfg[p + "noise_g_rms"]
        self._cfg, self._rng, self._tones = cfg, rng, None

    @property
    def tones(self) -> list:
        """(amplitude g, rad/s, phase) of the pump and its ripple; the phases are the
        stream's first two draws, made at the first use (its own stream: the order of
        the arm's other draws does not move them)."""
        if self._tones is None:
            cfg, rng, p = self._cfg, self._rng, "accelerometer."
            if callable(rng):
                rng = rng()
            self._tones = [(cfg[p + "pump_g"], 2 * math.pi * cfg[p + "pump_hz"],
                            rng.uniform(0, 2 * math.pi)),
                           (cfg[p + "ripple_g"], 2 * math.pi * cfg[p + "ripple_hz"],
                            rng.uniform(0, 2 * math.pi))]
        return self._tones

    def bias(self, r: float) -> float:
        return self.bias0 + self.bias_slope * (r - self.r_ref)

    def hum(self, t: float) -> float:
        return sum(a * math.sin(w * t + ph) for a, w, ph in self.tones)

    def hum_int(self, a: float, b: float) -> float:
        """Integral of hum over [a, b]."""
        return sum(A / w * (math.cos(w * a + ph) - math.cos(w * b + ph)) for A, w, ph in self.tones)

    def hum_int2(self, a: float, b: float) -> float:
        """Integral over s in [a, b] of (integral of hum over [a, s])."""
        return sum(A / w
                   * (math.cos(w * a + ph) * (b - a)
                      - (math.sin(w * b + ph) - math.sin(w * a + ph)) / w)
                   for A, w, ph in self.tones)


class Integrators:
    """The analog computer's two integrators; state (vel, pos) in volts."""

    def __init__(self, cfg, acc: Accelerometer):
        p = "integrators."
        self.kv = cfg[p + "velocity_gain_per_s"]
        self.kp = cfg[p + "position_gain_per_s"]
        self.offset = cfg[p + "offset_v"]
        self.correction = cfg[p + "manual_correction_v"]
        self.limit = cfg[p + "limit_v"]
        self.acc = acc
        self.vel = 0.0
        self.pos = 0.0

    def step(self, vel, pos, a, b, r, vt_a, vt_b, dist, ):
        """(vel, pos) at b from (vel, pos) at a.  r: reach held over [a, b]; vt_a, vt_b:
        the hand's tangential velocity r*w1 at a and b; dist: r * (hand angle change)."""
        acc = self.acc
        tau = b - a
        if tau <= 0.0:
            return vel, pos
        k = acc.S / G
        const = acc.bias(r) - self.correction + self.offset
        dv = self.kv * (k * (vt_b - vt_a) + acc.S * acc.hum_int(a, b) + const * tau)
        dp_int = vel * tau + self.kv * (k * (dist - vt_a * tau) + acc.S * acc.hum_int2(a, b)
                                        + const * tau * tau / 2.0)
        lim = self.limit
        v2 = max(-lim, min(lim, vel + dv))
        p2 = max(-lim, min(lim, pos + self.kp * dp_int))
        return v2, p2
