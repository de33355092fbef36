"""One hydraulic axis: a three-state solenoid valve with its lag, and a piston with stops.

The valve line (one per axis; AXES drives direction 1 on port B, direction 2 on port A)
commands a target ``g`` in {-1, 0, +1} (+1 extends the piston).  Between the valve
and the piston sits the *lag state* ``c`` in [-1, 1]: the charge of the valve and
its line (spool travel, hose and chamber compliance).  ``c`` moves at constant rates,
so it is piecewise linear and every event time has a closed form:

* away from 0 toward the commanded side at ``1/t_open`` (charging),
* toward 0 at ``1/t_close`` when the valve is shut (the charge bleeds off),
* toward 0 at ``1/t_reverse`` when the other direction is commanded (an active
  reversal drives the charge out).

The piston moves at full speed while ``|c| > c0`` (``c0 = min_pulse_s / t_open_s``):

* **on-lag** = ``min_pulse_s`` from a drained line: a pulse shorter than that never
  moves the arm at all (report §3.4, the minimum pulse width);
* **off-lag** = ``(|c| - c0) t_close``: it grows with how long the valve has been on,
  up to ``(1 - c0) t_close`` after a long run.  So the on- and off-dynamics differ and
  the off-lag depends on history -- which is what puts TEACH's whole lag on the coast
  interval of its stop (see plant/MODEL.md).

The piston speed is ``v_push`` extending and ``v_pull`` retracting (report §3.4, the
bias to the right); it stops dead at the stroke ends.  The joint angle follows from the
piston length by the law of cosines (report eq. 3-1): x^2 = A^2 + B^2 - 2AB cos(theta).
"""

from __future__ import annotations

import math

INF = math.inf


def c_after(c: float, g: int, dt: float, r_open: float, r_close: float, r_rev: float) -> float:
    """The lag state ``dt`` seconds on, target ``g`` held (piecewise linear)."""
    # every pot read comes here: the clamps are written out, as max and min would give
    # them (min(1, v) is v only if v < 1), without two builtin calls of 0.4 us each
    if dt <= 0.0:
        return c
    if g == 0:
        if c > 0.0:
            v = c - r_close * dt
            return v if v > 0.0 else 0.0
        v = c + r_close * dt
        return v if v < 0.0 else 0.0
    if c * g < 0.0:                                   # reversal: driving the other side out first
        tz = abs(c) / r_rev
        if dt <= tz:
            return c + g * r_rev * dt
        v = r_open * (dt - tz)
        return g * (v if v < 1.0 else 1.0)
    v = abs(c) + r_open * dt
    return g * (v if v < 1.0 else 1.0)


def theta_of_x(A: float, B: float, x: float) -> float:
    v = (A * A + B * B - x * x) / (2.0 * A * B)
    v = v if v < 1.0 else 1.0                         # max(-1, min(1, v)), written out
    return math.acos(v if v > -1.0 else -1.0)


def mean_rate(A: float, B: float, x: float, v: float, tau: float, th0: float, th1: float) -> float:
    """The mean joint rate (rad/s) while the piston goes from x to x + v tau (angles th0,
    th1), well conditioned for short tau: cos th1 - cos th0 = -v tau (2x + v tau)/(2AB)
    = -2 sin((th0 + th1)/2) sin((th1 - th0)/2); the rate at tau = 0 is its limit."""
    s = math.sin((th0 + th1) / 2.0)
    if tau <= 0.0:
        return v * x / (A * B * s)
    return 2.0 * math.asin(v * tau * (2.0 * x + v * tau) / (4.0 * A * B * s)) / tau


def x_of_theta(A: float, B: float, theta: float) -> float:
    return math.sqrt(A * A + B * B - 2.0 * A * B * math.cos(theta))


class Axis:
    """Valve + lag + piston of one axis.  ``x`` is the piston length (m), or for a
    rotary axis (no geometry) the joint angle in degrees."""

    __slots__ = ("t", "c", "g", "flow", "x", "v", "ta", "xa", "t_flow", "flow_next", "c_next",
                 "r_open", "r_close", "r_rev", "c0", "v_push", "v_pull", "x_min", "x_max",
                 "ideal", "A", "B", "knots")

    def __init__(self, x, x_min, x_max, v_push, v_pull, valve=None, geometry=None):
        self.t = 0.0
        self.c = 0.0
        self.g = 0
        self.flow = 0
        self.x, self.x_min, self.x_max = x, x_min, x_max
        self.v_push, self.v_pull = v_push, v_pull
        self.ideal = valve is None
        if valve is not None:
            t_open, t_close, t_rev, min_pulse = valve
            self.r_open, self.r_close, self.r_rev = 1.0 / t_open, 1.0 / t_close, 1.0 / t_rev
            self.c0 = min_pulse / t_open
        else:
            self.r_open = self.r_close = self.r_rev = self.c0 = 0.0
        self.A, self.B = geometry if geometry else (None, None)
        self.v = 0.0
        self.ta, self.xa = 0.0, x      # where the present velocity began: x = xa + v (t - ta)
        self.t_flow, self.flow_next, self.c_next = INF, 0, 0.0
        # list of (t, x, v, flow) at every velocity change, when recording
        self.knots = None

    # -------------------------------------------------------------- geometry
    def theta(self, x=None) -> float:
        """Joint angle (rad) at piston length ``x`` (default: now)."""
        x = self.x if x is None else x
        if self.A is None:
            return math.radians(x)
        return theta_of_x(self.A, self.B, x)

    def set_theta(self, theta: float) -> None:
        x = math.degrees(theta) if self.A is None else x_of_theta(self.A, self.B, theta)
        if not self.x_min - 1e-12 <= x <= self.x_max + 1e-12:
            raise ValueError("joint angle outside the piston's stroke")
        self.x = min(self.x_max, max(self.x_min, x))
        self._velocity()
        self.ta, self.xa = self.t, self.x

    def set_motion(self, x: float, v: float) -> None:
        """The piston at ``x`` moving at ``v`` from now on (a hand pushing it)."""
        self.x, self.v = x, v
        self.ta, self.xa = self.t, x

    # -------------------------------------------------------------- motion
    def _velocity(self) -> None:
        f = self.flow
        if f > 0 and self.x < self.x_max:
            self.v = self.v_push
        elif f < 0 and self.x > self.x_min:
            self.v = -self.v_pull
        else:
            self.v = 0.0

    def advance(self, t: float) -> None:
        """Move the exact piecewise-linear state on to time ``t``."""
        self.run((), t)

    def command(self, t: float, g: int) -> None:
        """The valve's target from time ``t`` on."""
        self.run(((t, g),), t)

    def run(self, cmds, t_end: float) -> None:
        """Apply the targets ``cmds`` = [(t, g), ...] in time order, then move on to
        ``t_end``.  One tight loop (the hot path of the plant): every flow change and
        stroke end on the way is an exact event, recorded in ``knots``."""
        if not cmds:
            # A pot read: no new target, and most often no event before t_end.  Then the
            # loop below only moves on to t_end; this is that step, with the same
            # expressions (so the same floats), without building the loop's list.
            v = self.v
            if v > 0.0:
                ts = self.ta + (self.x_max - self.xa) / v
            elif v < 0.0:
                ts = self.ta + (self.x_min - self.xa) / v
            else:
                ts = INF
            if ts > t_end and self.t_flow > t_end:
                t0 = self.t
                if t_end > t0:
                    dt = t_end - t0
                    self.x = self.xa + v * (t_end - self.ta)
                    if not self.ideal:
                        self.c = c_after(self.c, self.g, dt, self.r_open, self.r_close,
                                         self.r_rev)
                    self.t = t_end
                return
        t0, c, g, flow, x, v = self.t, self.c, self.g, self.flow, self.x, self.v
        ta, xa = self.ta, self.xa      # x from the anchor, never summed: splits change nothing
        t_flow, fn, cn = self.t_flow, self.flow_next, self.c_next
        ro, rc, rr, c0 = self.r_open, self.r_close, self.r_rev, self.c0
        vp, vm, lo, hi = self.v_push, -self.v_pull, self.x_min, self.x_max
        ideal = self.ideal
        knots = self.knots
        rec = knots is not None
        for t, gn in (*cmds, (t_end, None)):
            while True:                                   # events up to t
                if v > 0.0:
                    ts = ta + (hi - xa) / v
                elif v < 0.0:
                    ts = ta + (lo - xa) / v
                else:
                    ts = INF
                if t_flow < ts:
                    if t_flow > t:
                        break
                    x = xa + v * (t_flow - ta)
                    t0, flow, c = t_flow, fn, cn
                    if flow == 0 or g == flow:            # next flow event
                        if g == 0 or flow != 0:
                            t_flow = INF
                        else:
                            d = (-c * g / rr + c0 / ro) if c * g < 0.0 else (c0 - c * g) / ro
                            t_flow, fn, cn = t0 + (d if d > 0.0 else 0.0), g, c0 * g
                    else:
                        d = (c * flow - c0) / (rc if g == 0 else rr)
                        t_flow, fn, cn = t0 + (d if d > 0.0 else 0.0), 0, c0 * flow
                else:
                    if ts > t:
                        break
                    c = c_after(c, g, ts - t0, ro, rc, rr)
                    x = hi if v > 0.0 else lo
                    t0 = ts
                v = vp if (flow > 0 and x < hi) else (vm if (flow < 0 and x > lo) else 0.0)
                ta, xa = t0, x
                if rec:
                    knots.append((t0, x, v, flow))
            if t > t0:                                    # move on to t
                dt = t - t0
                x = xa + v * (t - ta)
                if not ideal:
                    c = c_after(c, g, dt, ro, rc, rr)
                t0 = t
            if gn is None or gn == g:
                continue
            g = gn
            if ideal:
                flow = g
                v = vp if (flow > 0 and x < hi) else (vm if (flow < 0 and x > lo) else 0.0)
                ta, xa = t0, x
                if rec:
                    knots.append((t0, x, v, flow))
                continue
            if flow != 0:                                 # schedule the next flow event
                if g == flow:
                    t_flow = INF
                else:
                    d = (c * flow - c0) / (rc if g == 0 else rr)
                    t_flow, fn, cn = t0 + (d if d > 0.0 else 0.0), 0, c0 * flow
            elif g == 0:
                t_flow = INF
            else:
                d = (-c * g / rr + c0 / ro) if c * g < 0.0 else (c0 - c * g) / ro
                t_flow, fn, cn = t0 + (d if d > 0.0 else 0.0), g, c0 * g
        self.t, self.c, self.g, self.flow, self.x, self.v = t0, c, g, flow, x, v
        self.ta, self.xa = ta, xa
        self.t_flow, self.flow_next, self.c_next = t_flow, fn, cn

    def x_at(self, t: float) -> float:
        """Piston position at ``t`` >= self.t without changing the state."""
        if t <= self.t:
            return self.x
        saved = (self.t, self.c, self.g, self.flow, self.x, self.v, self.ta, self.xa, self.t_flow,
                 self.flow_next, self.c_next, self.knots)
        self.knots = None
        self.advance(t)
        x = self.x
        (self.t, self.c, self.g, self.flow, self.x, self.v, self.ta, self.xa, self.t_flow,
         self.flow_next, self.c_next, self.knots) = saved
        return x
