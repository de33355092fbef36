"""The simulated DINO arm: five hydraulic axes, the flexible horizontal axis, the sensors.

Event-driven and exact.  Valve commands (``set_drive``, ``set_enable``) are queued in
O(1); any read (``voltage``, ``sample``, ``region``, ``pose``) or a full queue runs
them.  The hydraulics (plant/hydraulics.py) are piecewise linear, so every event --
the lagged flow turning on or off, a stroke end -- has a closed-form time.  The
flexible axis (plant/flex.py) is linear between *breakpoints*: the velocity changes of
the pistons of axes 1-3, the region crossings, and a fixed time grid of
``geometry_substep_s`` while the axis-1 piston moves (there the joint rate of a
constant-speed piston changes with csc(phi); the input over each piece is its exact
mean rate, so the hand never drifts from the pot).  The committed state always sits on
a breakpoint; a read evaluates the open piece in closed form without committing it,
so reading the arm never changes its motion.
"""

from __future__ import annotations

import math
from math import acos

from .config import Config, load_config
from .hydraulics import INF, Axis, c_after, mean_rate, x_of_theta
from .noise import PotNoise, streams
from .sensors import LSB, Accelerometer, G, Integrators, Pot, reach, region_of_volts

FE, CC = "fully extended", "close-coupled"
QUEUE_LIMIT = 20000
SAMPLE_BATCH = 4096             # samples computed together by plant/recorder.py
NOISE_BATCH = 1024              # pot noise draws made together (Arm.voltage)


class _Numpy:
    """numpy, imported at the first use of ``np.anything``: a run that only drives
    valves and reads pots (plant/noise.py) never imports it."""

    def __getattr__(self, name):
        import numpy
        globals()["np"] = numpy
        return getattr(numpy, name)


np = _Numpy()


class Arm:
    def __init__(self, config: Config | None = None, seed: int = 0, record_segments: bool = False,
                 cache_dir=None):
        cfg = config if config is not None else load_config(cache_dir=cache_dir)
        self.cfg = cfg
        # Each noise source draws from its own stream, spawned from the one seed, so that
        # reading one sensor more often (a recorder sampling the accelerometer) never
        # shifts the noise of another (the pots ADC08 reads).  The streams are made when
        # first drawn from, the pots' from ``cache_dir`` if an earlier run left them there
        # (plant/noise.py): the same draws, without importing numpy.
        self.seed = seed
        self._rngs = None
        self._pot_noise = {a: PotNoise(seed, a - 1, cache_dir) for a in (1, 2, 3)}
        # the pots' draws, NOISE_BATCH at a time: numpy gives n draws at once exactly as n
        # draws one by one, and one scalar draw cost as much as the rest of a pot read
        self._pot_draws: dict[int, list[float]] = {1: [], 2: [], 3: []}
        self.loop_seconds = cfg["timing.loop_seconds"]
        self.h = cfg["engine.geometry_substep_s"]
        self.axes: dict[int, Axis] = {}
        self.pots: dict[int, Pot] = {}
        self.sign: dict[int, int] = {}
        for a in (1, 2, 3):
            p, v = f"axis{a}.piston.", f"axis{a}.valve."
            A, B, lo, hi = (cfg[p + k] for k in ("A_m", "B_m", "x_min_m", "x_max_m"))
            ax = Axis((lo + hi) / 2, lo, hi, cfg[p + "v_push_mps"], cfg[p + "v_pull_mps"],
                      valve=(cfg[v + "t_open_s"], cfg[v + "t_close_s"], cfg[v + "t_reverse_s"],
                             cfg[v + "min_pulse_s"]),
                      geometry=(A, B))
            ax.knots = []
            self.axes[a] = ax
            self.pots[a] = Pot(cfg[f"axis{a}.pot.volts_per_deg"], int(cfg[f"axis{a}.pot.sense"]),
                               ax.theta((lo + hi) / 2))
            self.sign[a] = 1 if cfg[p + "dir1_extends"] else -1
        for a in (4, 5):
            p = f"axis{a}."
            lo, hi, rate = cfg[p + "min_deg"], cfg[p + "max_deg"], cfg[p + "rate_deg_s"]
            self.axes[a] = Axis(min(max(0.0, lo), hi), lo, hi, rate, rate)
            self.axes[a].knots = []
            self.sign[a] = 1 if cfg[p + "dir1_positive"] else -1
        k = "kinematics."
        self._reach = (cfg[k + "r0_m"], cfg[k + "upper_arm_m"], cfg[k + "forearm_m"])
        self.pot_noise = cfg["pots.noise_v_rms"]
        self.acc = Accelerometer(cfg, lambda: self.tone_rng)
        self.integ = Integrators(cfg, self.acc)
        self.payload_kg = cfg["axis1.payload.mass_kg"]
        self._models = None             # built when first asked for (numpy's eig)
        self._z = None
        if self.payload_kg:             # for the load at this reach: now
            self._models = self._loaded_models()
        self.cmd = {a: 0 for a in range(1, 6)}
        self.enabled = False
        self.pend: dict[int, list] = {a: [] for a in range(1, 6)}     # (t, target) per axis
        self.n_pending = 0
        self.t_last = 0.0
        self.record = [] if record_segments else None
        self._want: list[float] = []          # sample times asked for, not yet computed
        self._got: list = []                  # samples computed, not yet taken
        self._hist = [(-math.inf, False, (0, 0, 0, 0, 0))]   # (t, enabled, directions) commands
        self._reset_flex(0.0)

    # ------------------------------------------------------------------ made when first used
    @property
    def tone_rng(self):
        """The pump hum's phases' stream."""
        return self._streams()[0]

    @property
    def acc_rng(self):
        """The accelerometer's white noise stream."""
        return self._streams()[1]

    def _streams(self):
        if self._rngs is None:
            self._rngs = streams(self.seed)
        return self._rngs

    @property
    def models(self):
        """The flexible axis's model of each region (plant/flex.py), with the payload."""
        if self._models is None:        # (a payload's are made at once: __init__, place)
            from .flex import models_from_config
            self._models = models_from_config(self.cfg)
        return self._models

    @models.setter
    def models(self, value) -> None:
        self._models = value

    @property
    def z(self):
        """The flexible axis's state at the commit time ``tf`` (zero at a reset)."""
        if self._z is None:
            self._z = np.zeros(self.models[self.reg].n)
        return self._z

    @z.setter
    def z(self, value) -> None:
        self._z = value

    # ================================================================== the interface
    def set_drive(self, t: float, axis: int, direction: int) -> None:
        if t < self.t_last:
            raise ValueError(f"time went backwards: {t} < {self.t_last}")
        if axis not in self.cmd or direction not in (0, 1, 2):
            raise ValueError(f"bad valve command: axis {axis}, direction {direction}")
        self.t_last = t
        self.cmd[axis] = direction
        self._log(t)
        if self.enabled:
            s = self.sign[axis]
            self.pend[axis].append((t, 0 if direction == 0 else (s if direction == 1 else -s)))
            self.n_pending += 1
            if self.n_pending >= QUEUE_LIMIT:
                self._sync(t)

    def set_enable(self, t: float, on: bool) -> None:
        if t < self.t_last:
            raise ValueError(f"time went backwards: {t} < {self.t_last}")
        self.t_last = t
        self.enabled = bool(on)
        self._log(t)
        for b in self.pend:
            self.pend[b].append((t, self._target(b)))
        self.n_pending += 5

    def voltage(self, channel: int, t: float) -> float:
        """A/D source protocol: channels 1-3 are the pots of axes 1-3, the rest 0 V."""
        if channel not in (1, 2, 3):
            return 0.0
        # _axis_to, Axis.theta and Pot.volts written out (the same expressions): every
        # ADC08 of TEACH comes here, 25,419 times
        if t < self.t_last:
            raise ValueError(f"time went backwards: {t} < {self.t_last}")
        self.t_last = t
        p = self.pend[channel]
        ax = self.axes[channel]
        if p:
            ax.run(p, t)
            p.clear()
        else:
            # Axis.run's step for no command and no event before t, written out (the
            # same expressions): most pot reads are only that
            v = ax.v
            if v > 0.0:
                ts = ax.ta + (ax.x_max - ax.xa) / v
            elif v < 0.0:
                ts = ax.ta + (ax.x_min - ax.xa) / v
            else:
                ts = INF
            if ts > t and ax.t_flow > t:
                if t > ax.t:
                    ax.x = ax.xa + v * (t - ax.ta)
                    if not ax.ideal:
                        ax.c = c_after(ax.c, ax.g, t - ax.t, ax.r_open, ax.r_close, ax.r_rev)
                    ax.t = t
            else:
                ax.run(p, t)
        if len(ax.knots) > QUEUE_LIMIT:
            self._axis_to(channel, t)                  # bounds the memory, moves nothing
        pot = self.pots[channel]
        A, B, x = ax.A, ax.B, ax.x                     # theta_of_x, written out
        v = (A * A + B * B - x * x) / (2.0 * A * B)
        v = v if v < 1.0 else 1.0
        v = pot.sense * pot.gain * (acos(v if v > -1.0 else -1.0) - pot.theta_mid)
        if self.pot_noise:
            draws = self._pot_draws[channel]
            if not draws:                  # the next batch, popped from the end in order
                draws += self._pot_noise[channel].batch(NOISE_BATCH)[::-1]
            v += self.pot_noise * draws.pop()
        return v

    def region(self, t: float) -> str:
        self._axis_to(2, t)
        self._axis_to(3, t)
        return region_of_volts(self._pot_volts(2, t), self._pot_volts(3, t))

    def pose(self, t: float) -> dict:
        for a in self.pend:
            self._axis_to(a, t)
        out = {}
        for a in (1, 2, 3):
            out[f"axis{a}"] = math.degrees(self.axes[a].theta(self.axes[a].x_at(t)))
        for a in (4, 5):
            out[f"axis{a}"] = self.axes[a].x_at(t)
        return out

    def place(self, pose: dict, t: float) -> None:
        """Set joint angles (degrees; keys axis1..axis5), the arm at rest there."""
        self._sync(t, force=True)
        for key, deg in pose.items():
            a = int(str(key).removeprefix("axis"))
            ax = self.axes[a]
            try:
                ax.set_theta(math.radians(deg))
            except ValueError:
                lo, hi = self.joint_range(a)
                raise ValueError(f"{key}: {deg:g} deg is outside the joint's range "
                                 f"{lo:.1f}..{hi:.1f} deg") from None
        if self.payload_kg:
            self.models = self._loaded_models()
        self._reset_flex(t)

    def set_payload(self, mass_kg: float, t: float) -> None:
        """A hand load of ``mass_kg`` from time t (dino.toml [axis1.payload]): the modes
        are rebuilt for the load at the present reach; the motion carries on from the
        present deflection and hand rate.  0 kg is the unloaded arm."""
        if not mass_kg >= 0:
            raise ValueError(f"payload {mass_kg!r} kg must be >= 0")
        self._sync(t, force=True)
        common = self.models[self.reg].to_common(self.z)
        self.payload_kg = float(mass_kg)
        from .flex import models_from_config
        self.models = self._loaded_models() if mass_kg else models_from_config(self.cfg)
        self.z = self.models[self.reg].from_common(*common)

    # ------------------------------------------------------------------ a hand on the arm
    # What a person pushing the arm needs (retro/machine/byhand.py uses only these).
    def sync(self, t: float) -> None:
        """Bring everything to time ``t`` and commit it: the state at ``t`` is settled
        history, so a hand may move the arm from there."""
        self._sync(t, force=True)

    def valve_open(self, a: int) -> bool:
        """Whether the program has axis ``a``'s valve open (enabled and driven)."""
        return bool(self.enabled and self.cmd[a])

    def flow_ends(self, a: int) -> float | None:
        """When the oil still flowing into axis ``a`` (the off-lag after its valve shut)
        stops; None if none flows."""
        ax = self.axes[a]
        return ax.t_flow if ax.flow != 0 else None

    def piston(self, a: int) -> float:
        """Axis ``a``'s piston length now (m; a rotary axis: its angle in degrees)."""
        return self.axes[a].x

    def piston_for(self, a: int, deg: float) -> float:
        """The piston length that puts joint ``a`` at ``deg`` degrees, within the stroke."""
        ax = self.axes[a]
        x = deg if ax.A is None else x_of_theta(ax.A, ax.B, math.radians(deg))
        return min(ax.x_max, max(ax.x_min, x))

    def joint_deg(self, a: int, x: float) -> float:
        """Joint ``a``'s angle (degrees) at piston length ``x``."""
        return math.degrees(self.axes[a].theta(x))

    def back_drive(self, a: int, x: float, v: float) -> None:
        """A hand drives axis ``a``: its piston at ``x`` moving at ``v`` from the last
        ``sync`` on; the flexible axis takes that motion as its input."""
        ax = self.axes[a]
        ax.set_motion(x, v)
        self.start[a] = (x, v, ax.flow)     # the open piece the flexible axis and recorder read
        self.anchor[a] = (ax.ta, ax.xa)

    def pot_volts(self, a: int, t: float) -> float:
        """Pot ``a``'s voltage at ``t`` without its noise (1-3)."""
        return self._pot_volts(a, t)

    def pot_angle_deg(self, a: int, volts: float) -> float:
        """The joint angle (degrees) at which pot ``a`` gives ``volts``."""
        return math.degrees(self.pots[a].theta(volts))

    def _loaded_models(self):
        """The models with the load's m R^2, R the reach where the arm is now."""
        from .flex import load_ratio, models_from_config
        r = self._reach_x(self.axes[2].x, self.axes[3].x)
        return models_from_config(self.cfg, load_ratio(self.cfg, self.payload_kg, r))

    def joint_range(self, a: int) -> tuple[float, float]:
        """The joint angles (degrees) of axis ``a`` at its two stroke ends, low first."""
        ax = self.axes[a]
        if ax.A is None:
            return float(ax.x_min), float(ax.x_max)
        return math.degrees(ax.theta(ax.x_min)), math.degrees(ax.theta(ax.x_max))

    def pot_targets_reachable(self, a: int) -> tuple[float, float]:
        """The pot voltages at the two stroke ends of axis ``a`` (1-3)."""
        ax = self.axes[a]
        return self.pots[a].volts(ax.theta(ax.x_min)), self.pots[a].volts(ax.theta(ax.x_max))

    def trim_integrators(self, t: float) -> None:
        """The operator's manual correction (report §3.4): null the drift at this pose."""
        self._sync(t, force=True)
        r = self._reach_x(self.start[2][0], self.start[3][0])
        self.integ.correction = self.acc.bias(r) + self.integ.offset

    def reset_integrators(self, t: float) -> None:
        self._sync(t, force=True)
        self.integ.vel = self.integ.pos = 0.0

    def want_samples(self, times) -> None:
        """Ask for samples at the sorted ``times`` (each after the last command); they are
        computed in batches by plant/recorder.py, never moving the experiment."""
        self._want.extend(times)
        if len(self._want) >= SAMPLE_BATCH:
            self._flush_samples()

    def take_samples(self) -> list[tuple[float, dict]]:
        """Every sample asked for so far, as ``(t, dict)``, oldest first (then forgotten)."""
        self._flush_samples()
        got, self._got = self._got, []
        return got

    def _flush_samples(self) -> None:
        if self._want:
            from .recorder import sample_many
            want, self._want = self._want, []
            self._got.extend(sample_many(self, want))

    def _log(self, t: float) -> None:
        self._hist.append((t, self.enabled, tuple(self.cmd[a] for a in range(1, 6))))

    def _command_history(self):
        """(times, enabled) and per axis (times, direction) of the commands since the commit."""
        h = self._hist
        t = np.array([e[0] for e in h])
        en = np.array([e[1] for e in h], bool)
        d = np.array([e[2] for e in h], float)
        return t, en, {a: (t, d[:, a - 1]) for a in range(1, 6)}

    def sample(self, t: float) -> dict:
        """One sample at ``t``, committing the arm to ``t`` (runs the axes: for open-loop
        studies; a recorder uses ``want_samples``, which leaves the experiment alone)."""
        self._sync(t)
        st = self._state_at(t)
        r = st["r"]
        acc = self.acc
        a_t = r * st["a1"]
        accel_v = acc.S * (a_t / G + acc.hum(t) + acc.noise
                           * self.acc_rng.standard_normal()) + acc.bias(r)
        ax = self.axes
        out = {
            "t": t,
            "hand_velocity": r * st["w1"],
            "hand_acceleration": a_t,
            "hand_angle_deg": math.degrees(st["th0"] - st["delta"]),
            "deflection_deg": math.degrees(st["delta"]),
            "joint_rate_deg_s": math.degrees(st["rate"]),
            "accelerometer_v": accel_v,
            "integrator_velocity_v": st["iv"],
            "integrator_position_v": st["ip"],
            "radius_m": r,
            "region": st["region"],
            "close_coupled": 1.0 if st["region"] == CC else 0.0,
            "enabled": 1.0 if self.enabled else 0.0,
        }
        for a in (1, 2, 3):
            th = ax[a].theta(ax[a].x_at(t))
            out[f"axis{a}_deg"] = math.degrees(th)
            out[f"pot{a}_v"] = self.pots[a].volts(th)
        for a in (4, 5):
            out[f"axis{a}_deg"] = ax[a].x_at(t)
        for a in range(1, 6):
            # the line AXES drives: 0/1/2
            out[f"valve{a}"] = float(self.cmd[a] if self.enabled else 0)
            # what reaches the piston after the lag: -1/0/+1
            out[f"flow{a}"] = float(ax[a].flow)
        return out

    # ================================================================== internals
    def _target(self, a: int) -> int:
        d = self.cmd[a] if self.enabled else 0
        return 0 if d == 0 else (self.sign[a] if d == 1 else -self.sign[a])

    def _pot_volts(self, a: int, t: float) -> float:
        ax = self.axes[a]
        return self.pots[a].volts(ax.theta(ax.x_at(t)))

    def _region_xy(self, x2, x3) -> str:
        a2, a3 = self.axes[2], self.axes[3]
        return region_of_volts(self.pots[2].volts(a2.theta(x2)), self.pots[3].volts(a3.theta(x3)))

    def _reach_x(self, x2, x3) -> float:
        return reach(*self._reach, self.axes[2].theta(x2), self.axes[3].theta(x3))

    def _reset_flex(self, t: float) -> None:
        ax = self.axes
        self.tf = t
        self.start = {a: (ax[a].x, ax[a].v, ax[a].flow) for a in range(1, 6)}
        self.anchor = {a: (ax[a].ta, ax[a].xa) for a in range(1, 6)}   # x = xa + v (t - ta)
        self.reg = self._region_xy(ax[2].x, ax[3].x)
        self._z = None                  # zero, made when first read
        for a in range(1, 6):
            ax[a].knots = []
        self._hist = self._hist[-1:]

    def _axis_to(self, a: int, t: float) -> None:
        """Run axis a's queued valve targets and move it on to t (exact, cheap)."""
        if t < self.t_last:
            raise ValueError(f"time went backwards: {t} < {self.t_last}")
        self.t_last = t
        p = self.pend[a]
        self.axes[a].run(p, t)
        if p:
            p.clear()
        if len(self.axes[a].knots) > QUEUE_LIMIT:      # bound the memory, moving nothing
            self._flush_samples()
            from .recorder import sample_many
            sample_many(self, [], t_end=t)

    def _sync(self, t: float, force: bool = False) -> None:
        """Every axis to t, and the flexible axis committed to its last breakpoint <= t."""
        self._flush_samples()
        if t < self.t_last:
            raise ValueError(f"time went backwards: {t} < {self.t_last}")
        self.t_last = t
        ax = self.axes
        for a, p in self.pend.items():
            ax[a].run(p, t)
            p.clear()
        self.n_pending = 0
        st = self.start
        if force or ax[1].knots or ax[2].knots or ax[3].knots or st[1][1] or st[2][1] or st[3][1]:
            self._flex_commit(t, force)

    # ------------------------------------------------------------------ flex
    def _traj(self, a: int):
        """Knot arrays (times, x, v, flow) of axis a from the commit time on."""
        _, v0, f0 = self.start[a]
        tf = self.tf
        rows = [(*self.anchor[a], v0, f0)] + [k for k in self.axes[a].knots if k[0] > tf]
        arr = np.array(rows, float)
        return arr[:, 0], arr[:, 1], arr[:, 2], arr[:, 3]

    @staticmethod
    def _x_at(tk, xk, vk, T):
        i = np.searchsorted(tk, T, side="right") - 1
        return xk[i] + vk[i] * (T - tk[i]), i

    def _flex_pieces(self, trajs, t: float, force: bool = False):
        """The flexible axis's breakpoints in (tf, t] and its input over each piece:
        (T with tf first, joint angle at T, taus, mean rates, valve levels, regions),
        or None when there is no breakpoint."""
        tf, h = self.tf, self.h
        pts = [np.concatenate([trajs[a][0][1:] for a in (1, 2, 3)])]
        if force:
            pts.append(np.array([t]))
        tk1, xk1, vk1, fk1 = trajs[1]
        moving = vk1 != 0.0                               # the geometry grid while moving
        if moving.any():
            tg = tk1.copy()
            tg[0] = tf                                    # the first row is the anchor, <= tf
            ta, tb = tg[moving], np.append(tk1[1:], t)[moving]
            k0 = np.floor(ta / h) + 1                     # the grid k h with ta < k h <= tb,
            k0 -= (k0 - 1) * h > ta                       # exactly, wherever the commits fall
            k1 = np.floor(tb / h)
            k1 += (k1 + 1) * h <= tb
            cnt = np.maximum(k1 - k0 + 1, 0).astype(np.int64)
            total = int(cnt.sum())
            if total:
                first = np.repeat(np.cumsum(cnt) - cnt, cnt)
                pts.append((np.repeat(k0, cnt) + (np.arange(total) - first)) * h)
        for a, thr in ((2, self._x_thr(2)), (3, self._x_thr(3))):
            tk, xk, vk, _ = trajs[a]
            for i in np.flatnonzero(vk):
                tc = tk[i] + (thr - xk[i]) / vk[i]
                tb = tk[i + 1] if i + 1 < len(tk) else t
                if tk[i] < tc <= tb:
                    pts.append(np.array([tc]))
        T = np.unique(np.concatenate(pts))
        T = T[(T > tf) & (T <= t)]
        if len(T) == 0:
            return None
        T = np.concatenate([[tf], T])
        x1, i1 = self._x_at(tk1, xk1, vk1, T)
        A1, B1 = self.axes[1].A, self.axes[1].B
        th = np.arccos(np.clip((A1 * A1 + B1 * B1 - x1 * x1) / (2 * A1 * B1), -1.0, 1.0))
        taus = np.diff(T)
        us = np.diff(th) / taus
        mids = (T[:-1] + T[1:]) / 2
        _, il = self._x_at(tk1, xk1, vk1, mids)
        levels = fk1[il]
        if len(trajs[2][0]) > 1 or len(trajs[3][0]) > 1 or trajs[2][2][0] or trajs[3][2][0]:
            x2m, _ = self._x_at(*trajs[2][:3], mids)
            x3m, _ = self._x_at(*trajs[3][:3], mids)
            from .recorder import regions
            regs = regions(self, x2m, x3m).tolist()
        else:
            regs = [self.reg] * len(taus)
        return T, th, taus, us, levels, regs

    def _flex_commit(self, t: float, force: bool = False) -> None:
        tf = self.tf
        trajs = {a: self._traj(a) for a in range(1, 6)}
        pieces = self._flex_pieces(trajs, t, force)
        if pieces is None:
            return
        T, th, taus, us, levels, regs = pieces
        # integrator interval start values
        r0 = self._reach_x(self.start[2][0], self.start[3][0])
        m0 = self.models[self.reg]
        d0, w0 = m0.to_common(self.z)
        th0_start = th[0]
        z, reg = self.z, self.reg
        i, n = 0, len(taus)
        while i < n:
            j = i
            while j < n and regs[j] == regs[i]:
                j += 1
            if regs[i] != reg:
                z = self.models[regs[i]].from_common(*self.models[reg].to_common(z))
                reg = regs[i]
            m = self.models[reg]
            if m.lti:
                z = m.propagate_many(z, taus[i:j], us[i:j])
            else:
                for k in range(i, j):
                    z = m.propagate(z, int(levels[k]), us[k], taus[k])
            i = j
        if self.record is not None:
            self.record.extend(zip(T[:-1], taus, us, levels, regs))
        Tc = float(T[-1])
        d1, w1 = self.models[reg].to_common(z)
        dist = r0 * ((th[-1] - d1) - (th0_start - d0))
        vel, pos = self.integ.step(self.integ.vel, self.integ.pos, tf, Tc, r0, r0 * w0, r0 * w1,
                                   dist)
        starts = {}
        for a in range(1, 6):
            tk, xk, vk, fk = trajs[a]
            xc, ic = self._x_at(tk, xk, vk, np.array([Tc]))
            i = ic[0]
            starts[a] = (float(xc[0]), float(vk[i]), int(fk[i]), float(tk[i]), float(xk[i]))
        self._commit_flex(Tc, z, reg, vel, pos, starts)

    def _commit_flex(self, Tc: float, z, reg: str, vel: float, pos: float, starts: dict) -> None:
        """The flexible axis and the integrators committed at the breakpoint Tc."""
        self.z, self.reg, self.tf = z, reg, Tc
        self.integ.vel, self.integ.pos = vel, pos
        for a in range(1, 6):
            self.start[a] = starts[a][:3]
            self.anchor[a] = starts[a][3:]
            ax = self.axes[a]
            ax.knots = [k for k in ax.knots if k[0] > Tc]
        h = self._hist
        k = len(h) - 1
        while k > 0 and h[k][0] >= Tc:
            k -= 1
        if k > 0:
            del h[:k]

    def _x_thr(self, a: int) -> float:
        """Piston length where axis a's pot crosses the close-coupled boundary byte."""
        v = -1.5 * LSB if a == 2 else 0.5 * LSB
        ax = self.axes[a]
        th = self.pots[a].theta(v)
        return math.sqrt(ax.A ** 2 + ax.B ** 2 - 2 * ax.A * ax.B * math.cos(th))

    def _state_at(self, t: float) -> dict:
        """Everything at time t >= tf, from the committed state, in closed form."""
        tf = self.tf
        x1f, v1f, f1 = self.start[1]
        an = self.anchor
        x2 = an[2][1] + self.start[2][1] * (t - an[2][0])
        x3 = an[3][1] + self.start[3][1] * (t - an[3][0])
        ax1 = self.axes[1]
        th_f = ax1.theta(x1f)
        th_t = ax1.theta(an[1][1] + v1f * (t - an[1][0]))
        tau = t - tf
        u = mean_rate(ax1.A, ax1.B, x1f, v1f, tau, th_f, th_t)
        rate = mean_rate(ax1.A, ax1.B, x1f + v1f * tau, v1f, 0.0, th_t, th_t)   # at t itself
        reg = self.reg
        z = self.z
        if tau > 0 and (self.start[2][1] or self.start[3][1]):
            x2m = self.start[2][0] + self.start[2][1] * tau / 2
            x3m = self.start[3][0] + self.start[3][1] * tau / 2
            reg_m = self._region_xy(x2m, x3m)
            if reg_m != reg:
                z = self.models[reg_m].from_common(*self.models[reg].to_common(z))
                reg = reg_m
        m = self.models[reg]
        z = m.propagate(z, f1, u, tau)
        delta, w1 = m.to_common(z)
        a1 = m.accel(z, f1, u)
        r0 = self._reach_x(self.start[2][0], self.start[3][0])
        d0, w0 = self.models[self.reg].to_common(self.z)
        dist = r0 * ((th_t - delta) - (th_f - d0))
        iv, ip = self.integ.step(self.integ.vel, self.integ.pos, tf, t, r0, r0 * w0, r0 * w1, dist)
        return {"th0": th_t, "delta": delta, "w1": w1, "a1": a1, "rate": rate, "region": reg,
                "r": self._reach_x(x2, x3), "iv": iv, "ip": ip}
