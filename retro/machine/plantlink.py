"""The wires between the 8255 and the simulated arm, and the arm's pots into the A/D.

Each time the PIO's driven lines change, the arm gets the new valve commands at that
virtual time: axis n's direction 1 is port B bit n-1, direction 2 port A bit n-1, the
drive enable port C bit 0.  Both directions at once can only come from a raw OUT
(AXES refuses it): the spool cannot go both ways, so we take it as off (assumed).

A recorder may ask for the arm's state on a regular grid of virtual time.  Before
every bus access the grid points up to it are asked of the arm, which computes them
in batches (plant/recorder.py) without moving the experiment; ``finish`` samples on
past the program's end for a tail.  ``samples`` is every sample asked for so far.
"""

from __future__ import annotations

from .pio8255 import PORT_A, PORT_B, PORT_C, line_name

# the bits of each port that are named lines (the valves, the enable)
_NAMED = {port: sum(1 << bit for bit in range(8) if line_name(port, bit)) for port in
          (PORT_A, PORT_B, PORT_C)}


class LazyArm:
    """The arm, built when first touched: a run that never drives a valve nor reads a
    pot never imports the plant (and numpy).  ``build()`` makes the real ``plant.Arm``;
    its methods are then bound here, its data read through."""

    def __init__(self, build):
        self._build = build
        self._arm = None

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        arm = self.__dict__["_arm"]
        if arm is None:
            arm = _whole(self.__dict__, self.__dict__["_build"])
        value = getattr(arm, name)
        if callable(value) and hasattr(value, "__self__"):
            self.__dict__[name] = value          # a bound method: the next call is direct
        return value

    @property
    def built(self) -> bool:
        return self._arm is not None


def _whole(into: dict, build):
    """``into["_arm"] = build()`` with ^C held until it is done, then let through: a ^C
    in the middle of importing numpy leaves a half-imported numpy, and the recordings
    of the interrupted run (which go on to use the arm) would fail on it."""
    import threading
    if threading.current_thread() is not threading.main_thread():
        into["_arm"] = arm = build()
        return arm
    import _signal  # signal's C module: no enums to make
    caught = []
    old = _signal.signal(_signal.SIGINT, lambda *_: caught.append(True))
    try:
        into["_arm"] = arm = build()
    finally:
        if old is not None:
            _signal.signal(_signal.SIGINT, old)
    if caught and callable(old):
        old(_signal.SIGINT, None)         # Python's handler: KeyboardInterrupt, now
    elif caught and old == _signal.SIG_DFL:
        import os
        os.kill(os.getpid(), _signal.SIGINT)
    return arm


class PlantLink:
    def __init__(self, machine, arm, sample_every: float | None = None):
        self.machine = machine
        self.arm = arm
        self.drive = {a: 0 for a in range(1, 6)}
        self.enable = False
        self.sample_every = sample_every
        self._samples: list[tuple[float, dict]] = []
        self.line_events: list[tuple[float, str, bool]] = []
        self._next_sample = 0.0
        self._driven = (0, 0, 0)          # what ports A, B, C drove at the last OUT
        self._changes = -1                # len(pio.changes) then (-1: look at the first)
        machine.bus.out_listeners.append(self._after)     # the valves: OUTs only
        if sample_every:
            machine.bus.before.append(self._sample_to)

    def seconds(self, tstates: int) -> float:
        return self.machine.clock.seconds(tstates)

    @property
    def samples(self) -> list[tuple[float, dict]]:
        """``(t, arm sample)`` on the grid, up to the last bus access (or ``finish``)."""
        if self.sample_every:
            self._samples.extend(self.arm.take_samples())
        return self._samples

    def _sample_to(self, tstates: int) -> None:
        # before every bus access: the clock's rate read straight, not through the
        # machine's clock_hz property (a second Python call on each of TEACH's 37,319)
        nxt = self._next_sample
        if nxt > tstates / self.machine.clock.hz:
            return
        t = tstates / self.machine.clock.hz
        times = []
        while nxt <= t:
            times.append(nxt)
            nxt += self.sample_every
        self._next_sample = nxt
        self.arm.want_samples(times)

    def sample_to(self, tstates: int) -> None:
        """The recorder's grid up to ``tstates`` (before a hand moves the arm there)."""
        if self.sample_every:
            self._sample_to(tstates)

    def _after(self, ev) -> None:
        pio = self.machine.pio
        n = len(pio.changes)              # the 8255 notes every change of a driven byte
        if n == self._changes:            # none since the last OUT: nothing to tell the arm
            return
        self._changes = n
        now = (pio.driven(PORT_A), pio.driven(PORT_B), pio.driven(PORT_C))
        old = self._driven
        if now == old:                    # most OUTs rewrite what is already driven
            return
        self._driven = now
        a, b, c = now
        t = self.seconds(ev.tstates)
        enable = bool(c & 1)
        if enable != self.enable:
            self.enable = enable
            self.arm.set_enable(t, enable)
        if a != old[0] or b != old[1]:
            for axis in range(1, 6):
                bit = 1 << (axis - 1)
                d1, d2 = bool(b & bit), bool(a & bit)
                direction = 1 if d1 and not d2 else 2 if d2 and not d1 else 0
                if direction != self.drive[axis]:
                    self.drive[axis] = direction
                    self.arm.set_drive(t, axis, direction)
        for k, port in enumerate((PORT_A, PORT_B, PORT_C)):
            diff = (now[k] ^ old[k]) & _NAMED[port]
            while diff:
                bit = (diff & -diff).bit_length() - 1     # lowest first, as the lines go
                diff &= diff - 1
                self.line_events.append((t, line_name(port, bit), bool(now[k] >> bit & 1)))

    def finish(self, tstates: int, tail: float = 0.0) -> None:
        """Sample up to the end of the run, and ``tail`` seconds past it."""
        if self.sample_every:
            self._sample_to(tstates + int(tail * self.machine.clock.hz))
