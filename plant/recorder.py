"""The arm's recorder: many samples at once, from the exact solution between breakpoints.

``sample_many(arm, ts)`` gives what ``Arm.sample(t)`` gives for every ``t`` of the
sorted times ``ts``, with numpy over all of them at once instead of one call each.
It follows the one-sample path step for step -- the flexible axis is committed to the
last breakpoint at or before each sample, the open piece is evaluated in closed
form from there, the integrators are stepped from commit to commit -- so the values
agree to rounding (tests/test_plant_recorder.py holds them to 1e-12).

It never moves the experiment: the pistons are read from their recorded knots and
from *copies* run ahead with the queued commands, so the real axes, their queues and
the pots' noise stream are exactly as they would be with no recorder at all.  Only
the recorder's own state (the flexible axis, the integrators) is committed.
"""

from __future__ import annotations

import gc
import math
from collections.abc import Mapping

import numpy as np

from .hydraulics import Axis
from .sensors import ADC_FULL_SCALE, ADC_STEPS, G

CC, FE = "close-coupled", "fully extended"
_MISSING = object()


class Row(Mapping):
    """One sample: a read-only mapping onto the batch's columns (cheaper than a dict).
    A column becomes Python floats the first time any row of the batch reads it."""

    __slots__ = ("_cols", "_i")

    def __init__(self, cols: dict, i: int):
        self._cols, self._i = cols, i

    def __getitem__(self, key):
        col = self._cols[key]
        if type(col) is not list:
            col = self._cols[key] = col.tolist()
        return col[self._i]

    def get(self, key, default=None):
        """As ``Mapping.get``, in one call (a chart reads every sample of a channel)."""
        col = self._cols.get(key, _MISSING)
        if col is _MISSING:
            return default
        if type(col) is not list:
            col = self._cols[key] = col.tolist()
        return col[self._i]

    def __iter__(self):
        return iter(self._cols)

    def __len__(self) -> int:
        return len(self._cols)

    def __repr__(self) -> str:
        return repr(dict(self))


def regions(arm, x2, x3) -> np.ndarray:
    """Vectorised ``arm._region_xy``: TEACH's test on the A/D bytes of pots 2 and 3
    (``sensors.adc_byte``: round half even, clip, two's complement;
    then TEACH's ``b > 127 -> b - 255``)."""
    def signed(a, x):
        v = arm.pots[a].volts(_theta(arm.axes[a], x))
        code = np.clip(np.rint(v * ADC_STEPS / ADC_FULL_SCALE), -ADC_STEPS, ADC_STEPS - 1)
        b = code.astype(int) & 0xFF
        return np.where(b > 127, b - 255, b)
    return np.where((signed(2, x2) < 0) & (signed(3, x3) > 0), CC, FE).astype(object)


def _ahead(arm, a: int, t_end: float):
    """Knot arrays (times, x, v, flow) of axis ``a`` from the commit time to ``t_end``."""
    ax = arm.axes[a]
    tf = arm.tf
    knots = [k for k in ax.knots if k[0] > tf]
    if t_end > ax.t:
        cp = Axis.__new__(Axis)
        for s in Axis.__slots__:
            setattr(cp, s, getattr(ax, s))
        cp.knots = []
        cp.run([c for c in arm.pend[a] if c[0] <= t_end], t_end)
        knots += cp.knots
    _, v0, f0 = arm.start[a]
    arr = np.array([(*arm.anchor[a], v0, f0)] + knots, float)
    return arr[:, 0], arr[:, 1], arr[:, 2], arr[:, 3]


def _at(tr, T, side="right", anchors=False):
    """(x, v, flow) of a knot trajectory at the times T (the knot at T itself counts,
    unless side="left": then a valve command at a sample's own time comes after it);
    with ``anchors``, also the (time, x) of the knot each is reckoned from."""
    tk, xk, vk, fk = tr
    i = np.maximum(np.searchsorted(tk, T, side=side) - 1, 0)
    out = xk[i] + vk[i] * (T - tk[i]), vk[i], fk[i]
    return (*out, tk[i], xk[i]) if anchors else out


def _theta(ax, x):
    if ax.A is None:
        return np.radians(x)
    A, B = ax.A, ax.B
    return np.arccos(np.clip((A * A + B * B - x * x) / (2.0 * A * B), -1.0, 1.0))


def _reach(arm, x2, x3):
    r0, l1, l2 = arm._reach
    th2, th3 = _theta(arm.axes[2], x2), _theta(arm.axes[3], x3)
    return np.maximum(0.05, r0 + l1 * np.sin(th2) + l2 * np.sin(th2 + math.pi - th3))


def _hum_ints(acc, a, b):
    """Vectorised Accelerometer.hum_int and hum_int2 over the intervals [a, b]."""
    i1 = i2 = 0.0
    for A, w, ph in acc.tones:
        ca, sa, sb = np.cos(w * a + ph), np.sin(w * a + ph), np.sin(w * b + ph)
        i1 = i1 + A / w * (ca - np.cos(w * b + ph))
        i2 = i2 + A / w * (ca * (b - a) - (sb - sa) / w)
    return i1, i2


def _integ_step(integ, vel, pos, a, b, r, vt_a, vt_b, dist):
    """Integrators.step over arrays (every tau = b - a > 0 here)."""
    acc = integ.acc
    tau = b - a
    k = acc.S / G
    const = acc.bias(r) - integ.correction + integ.offset
    h1, h2 = _hum_ints(acc, a, b)
    dv = integ.kv * (k * (vt_b - vt_a) + acc.S * h1 + const * tau)
    dp = vel * tau + integ.kv * (k * (dist - vt_a * tau) + acc.S * h2 + const * tau * tau / 2.0)
    lim = integ.limit
    return np.clip(vel + dv, -lim, lim), np.clip(pos + integ.kp * dp, -lim, lim)


def _commits(integ, vel, pos, Tc, r0, w0, w1, dist):
    """(vel, pos) at each commit from the first: Integrators.step from commit to commit,
    as a cumulative sum while nothing clips, else one step at a time."""
    if len(Tc) < 2:
        return np.array([vel]), np.array([pos])
    a, b = Tc[:-1], Tc[1:]
    acc = integ.acc
    k = acc.S / G
    const = acc.bias(r0[:-1]) - integ.correction + integ.offset
    tau = b - a
    h1, h2 = _hum_ints(acc, a, b)
    vt_a, vt_b = r0[:-1] * w0[:-1], r0[:-1] * w1[1:]
    dv = integ.kv * (k * (vt_b - vt_a) + acc.S * h1 + const * tau)
    rest = integ.kv * (k * (dist - vt_a * tau) + acc.S * h2 + const * tau * tau / 2.0)
    vs = np.cumsum(np.concatenate([[vel], dv]))
    dp = vs[:-1] * tau + rest
    ps = np.cumsum(np.concatenate([[pos], integ.kp * dp]))
    lim = integ.limit
    if np.all(np.abs(vs) < lim) and np.all(np.abs(ps) < lim):
        return vs, ps
    vs, ps = [vel], [pos]
    for i in range(len(tau)):
        v, p = vs[-1], ps[-1]
        dpi = v * tau[i] + rest[i]
        vs.append(max(-lim, min(lim, v + dv[i])))
        ps.append(max(-lim, min(lim, p + integ.kp * dpi)))
    return np.array(vs), np.array(ps)


def sample_many(arm, ts, t_end: float | None = None) -> list[tuple[float, dict]]:
    """``[(t, arm.sample(t)) for t in ts]``, computed at once; ``ts`` sorted, each at or
    after the flexible axis's commit time and before any later command.  Commits the
    recorder's state (flexible axis, integrators) to the last breakpoint <= ts[-1]
    (with no samples, to the last breakpoint <= ``t_end``).

    Long, and kept so: one vectorised pass (commit points, then every sample from its
    commit) whose stages share a dozen arrays; the self-contained stages are apart."""
    ts = np.asarray(ts, float)
    if len(ts) == 0 and t_end is None:
        return []
    t_end = float(ts[-1]) if len(ts) else float(t_end)
    tf = arm.tf
    trajs = {a: _ahead(arm, a, t_end) for a in range(1, 6)}
    pieces = arm._flex_pieces(trajs, t_end, False)
    T, th, zs, regs_after = _breakpoints(arm, tf, pieces)
    # ---- the commit point of each sample: the last breakpoint at or before it
    j = np.searchsorted(T, ts, side="right") - 1
    cj = np.unique(np.concatenate([[0, len(T) - 1 if len(ts) == 0 else 0], j])).astype(int)
    st = {a: _at(trajs[a], T[cj]) for a in (1, 2, 3)}
    Zc = [zs[i] for i in cj]
    Rc = [regs_after[i] for i in cj]
    d_c = np.array([arm.models[r].to_common(z)[0] for z, r in zip(Zc, Rc)])
    w_c = np.array([arm.models[r].to_common(z)[1] for z, r in zip(Zc, Rc)])
    r0_c = _reach(arm, st[2][0], st[3][0])
    r0_c[0] = arm._reach_x(arm.start[2][0], arm.start[3][0])
    th_c = th[cj]
    dist = r0_c[:-1] * ((th_c[1:] - d_c[1:]) - (th_c[:-1] - d_c[:-1]))
    integ = arm.integ
    vel_c, pos_c = _commits(integ, integ.vel, integ.pos, T[cj], r0_c, w_c, w_c, dist)
    if len(ts) == 0:
        _commit(arm, cj[-1], T, zs, regs_after, vel_c, pos_c, trajs, pieces)
        return []
    # ---- every sample from its commit, in closed form
    pos_of = np.searchsorted(cj, j)                 # index into the commit arrays
    ax1 = arm.axes[1]
    x1f, v1f, f1 = st[1][0][pos_of], st[1][1][pos_of], st[1][2][pos_of]
    x2f, v2f = st[2][0][pos_of], st[2][1][pos_of]
    x3f, v3f = st[3][0][pos_of], st[3][1][pos_of]
    Tf = T[j]
    tau = ts - Tf
    th_f = _theta(ax1, x1f)
    th_t = _theta(ax1, _at(trajs[1], ts)[0])
    pos_tau = tau > 0
    sm = np.sin((th_f + th_t) / 2.0)
    A1B1 = ax1.A * ax1.B
    with np.errstate(divide="ignore", invalid="ignore"):      # hydraulics.mean_rate
        half = v1f * tau * (2.0 * x1f + v1f * tau) / (4.0 * A1B1 * sm)
        u = np.where(pos_tau, 2.0 * np.arcsin(half) / np.where(pos_tau, tau, 1.0),
                     v1f * x1f / (A1B1 * sm))
    reg_s = [Rc[p] for p in pos_of]
    z0 = [Zc[p] for p in pos_of]
    moving = np.flatnonzero(pos_tau & ((v2f != 0.0) | (v3f != 0.0)))
    if len(moving):
        reg_m = regions(arm, x2f[moving] + v2f[moving] * tau[moving] / 2,
                        x3f[moving] + v3f[moving] * tau[moving] / 2)
        for k, rm in zip(moving, reg_m):
            if rm != reg_s[k]:
                z0[k] = arm.models[rm].from_common(*arm.models[reg_s[k]].to_common(z0[k]))
                reg_s[k] = rm
    K = len(ts)
    delta, w1, a1 = _flex_at(arm, reg_s, z0, f1.astype(int), u, tau)
    r0 = r0_c[pos_of]
    dist_s = r0 * ((th_t - delta) - (th_f - d_c[pos_of]))
    iv, ip = vel_c[pos_of].copy(), pos_c[pos_of].copy()
    if pos_tau.any():
        p = pos_tau
        iv[p], ip[p] = _integ_step(integ, iv[p], ip[p], Tf[p], ts[p], r0[p],
                                   r0[p] * w_c[pos_of][p], r0[p] * w1[p], dist_s[p])
    x2, x3 = _at(trajs[2], ts)[0], _at(trajs[3], ts)[0]
    r = _reach(arm, x2, x3)
    acc = arm.acc
    a_t = r * a1
    hum = 0.0
    for A, w, ph in acc.tones:
        hum = hum + A * np.sin(w * ts + ph)
    accel_v = acc.S * (a_t / G + hum + acc.noise * arm.acc_rng.standard_normal(K)) + acc.bias(r)
    cols = {
        "t": ts,
        "hand_velocity": r * w1,
        "hand_acceleration": a_t,
        "hand_angle_deg": np.degrees(th_t - delta),
        "deflection_deg": np.degrees(delta),
        "joint_rate_deg_s": np.degrees(v1f * (x1f + v1f * tau) / (A1B1 * np.sin(th_t))),
        "accelerometer_v": accel_v,
        "integrator_velocity_v": iv,
        "integrator_position_v": ip,
        "radius_m": r,
        "region": reg_s,
        "close_coupled": np.array([1.0 if g == CC else 0.0 for g in reg_s]),
        "enabled": None,
    }
    _joints_and_valves(arm, trajs, ts, cols)
    _commit(arm, cj[-1], T, zs, regs_after, vel_c, pos_c, trajs, pieces)
    ts_list = ts.tolist()
    was = gc.isenabled()
    gc.disable()                # many small objects, no cycles: spare the collector's passes
    try:
        return [(t, Row(cols, i)) for i, t in enumerate(ts_list)]
    finally:
        if was:
            gc.enable()


def _breakpoints(arm, tf: float, pieces):
    """The flexible axis's state after every breakpoint (T[0] = tf, the commit):
    (T, axis 1's angle there, the states, their regions)."""
    zs, regs_after = [arm.z], [arm.reg]
    if pieces is None:
        return np.array([tf]), _theta(arm.axes[1], np.array([arm.start[1][0]])), zs, regs_after
    T, th, taus, us, levels, regs = pieces
    z, reg = arm.z, arm.reg
    for i in range(len(taus)):
        if regs[i] != reg:
            z = arm.models[regs[i]].from_common(*arm.models[reg].to_common(z))
            reg = regs[i]
        z = arm.models[reg].propagate(z, int(levels[i]), us[i], taus[i])
        zs.append(z)
        regs_after.append(reg)
    return T, th, zs, regs_after


def _flex_at(arm, reg_s, z0, lvl, u, tau):
    """Each sample's deflection, hand rate and its derivative, ``tau`` after its commit
    state ``z0`` (in region ``reg_s``, valve level ``lvl``, joint rate ``u``), in closed
    form, the samples of one model and level at once."""
    K = len(tau)
    delta, w1, a1 = np.empty(K), np.empty(K), np.empty(K)
    reg_arr = np.array(reg_s, dtype=object)
    for rname, m in arm.models.items():
        for level in ((0,) if m.lti else (0, 1)):
            sel = reg_arr == rname
            if not m.lti:
                sel = sel & ((lvl != 0) if level else (lvl == 0))
            if not sel.any():
                continue
            md = m.m(level)
            Zs = np.array([z0[k] for k in np.flatnonzero(sel)], float).T     # (n, k)
            U, TAU = u[sel], tau[sel]
            ZS = md.zs[:, None] * U
            W = md.Vinv @ (Zs - ZS)
            Z = ZS + (md.V @ (np.exp(md.lam[:, None] * TAU) * W)).real
            Z = np.where(TAU > 0, Z, Zs)
            delta[sel] = m.cd @ Z
            w1[sel] = m.cw @ Z
            a1[sel] = m.cw @ (md.A @ Z + md.b[:, None] * U)
    return delta, w1, a1


def _joints_and_valves(arm, trajs, ts, cols) -> None:
    """The columns of the enable line, each joint's angle, pot and flow, each valve."""
    en_t, en_v, cmd_hist = arm._command_history()
    e_i = np.searchsorted(en_t, ts, side="left") - 1       # a command at t itself comes after
    enabled = en_v[e_i]
    cols["enabled"] = enabled.astype(float)
    flows = {}
    for a in (1, 2, 3):
        xa, _, fa = _at(trajs[a], ts, "left")
        tha = _theta(arm.axes[a], xa)
        cols[f"axis{a}_deg"] = np.degrees(tha)
        cols[f"pot{a}_v"] = arm.pots[a].volts(tha)
        flows[a] = fa
    for a in (4, 5):
        xa, _, fa = _at(trajs[a], ts, "left")
        cols[f"axis{a}_deg"] = xa
        flows[a] = fa
    for a in range(1, 6):
        ct, cv = cmd_hist[a]
        c_i = np.searchsorted(ct, ts, side="left") - 1
        cols[f"valve{a}"] = np.where(enabled, cv[c_i], 0.0)
        cols[f"flow{a}"] = flows[a].astype(float)


def _commit(arm, last, T, zs, regs_after, vel_c, pos_c, trajs, pieces) -> None:
    """The recorder's state (flexible axis, integrators) on to the breakpoint T[last]."""
    if last == 0:
        return
    Tl = float(T[last])
    if arm.record is not None:
        _, _, taus, us, levels, regs = pieces
        arm.record.extend(zip(T[:last], taus[:last], us[:last], levels[:last], regs[:last]))
    starts = {}
    for a in range(1, 6):
        x, v, f, ta, xa = _at(trajs[a], np.array([Tl]), anchors=True)
        starts[a] = (float(x[0]), float(v[0]), int(f[0]), float(ta[0]), float(xa[0]))
    arm._commit_flex(Tl, zs[last], regs_after[last], float(vel_c[-1]), float(pos_c[-1]), starts)
