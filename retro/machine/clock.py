"""The machine's one clock: a counter of 8080 T-states, and its rate.

The compiled BASIC adds its costs to the counter as the global ``T`` of its namespace
(``T += 37`` is the fastest thing Python can do), so the counter lives in that
namespace once a run is attached (``Clock.attach``); until then it lives in the clock.
Everyone else -- the machine's routines and ports, the A/D, the link to the arm, the
hand, the recorders -- reads and advances it through the ``Clock``, never through the
namespace.
"""

from __future__ import annotations

from ..hardware import DEFAULT_CLOCK_HZ

# The count's name in a run's namespace: the compiled code's ``T`` (retro/basic/names.py's
# CLOCK is this), written once here for the machine and the compiler both.
KEY = "T"


class Clock:
    """``tstates``: the count; ``hz``: the 8080's clock rate."""

    KEY = KEY
    __slots__ = ("hz", "_cell")

    def __init__(self, hz: float = DEFAULT_CLOCK_HZ):
        if not hz > 0:
            raise ValueError(f"the clock rate must be above 0 Hz, not {hz!r}")
        self.hz = hz
        self._cell: dict = {KEY: 0}

    def attach(self, namespace: dict) -> None:
        """Keep the count in ``namespace[KEY]`` from now on (a run's compiled code)."""
        namespace[KEY] = self._cell[KEY]
        self._cell = namespace

    @property
    def tstates(self) -> int:
        return self._cell[KEY]

    @tstates.setter
    def tstates(self, value: int) -> None:
        self._cell[KEY] = value

    def advance(self, tstates: int) -> int:
        """Let ``tstates`` T-states pass; the new count."""
        self._cell[KEY] += tstates
        return self._cell[KEY]

    def seconds(self, tstates: int | None = None) -> float:
        """Virtual seconds at ``tstates`` (default: now)."""
        return (self._cell[KEY] if tstates is None else tstates) / self.hz

    def ticks(self, seconds: float) -> int:
        """The T-states in ``seconds`` of virtual time (rounded)."""
        return round(seconds * self.hz)
