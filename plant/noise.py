"""The arm's noise streams, and the pots' draws kept in a cache so a run needs no numpy.

Every noise source draws from its own numpy stream, spawned from the one seed
(``SeedSequence(seed).spawn(5)``: the pump hum's phases, the accelerometer, the pots of
axes 1-3), so reading one sensor more often never shifts another's noise.

A run that only drives valves and reads pots (TEACH without a recorder) uses numpy for
nothing but the pots' standard normal draws, yet importing numpy cost about 300 M
instructions, a tenth of TEACH's whole command.  ``PotNoise`` gives the same draws in
the same order from a file in a cache directory the caller names (retro passes the
user's cache, ``retro/usercache.py``), written by an earlier run that drew them with
numpy.  The file holds its key -- the seed, the stream, and the size and mtime of
numpy's version file and of its ``random`` package's files -- and is used only when
the key matches in full, so another numpy never reads stale draws.  A draw past the
file's end (a longer run) draws the stream again from its start with numpy, twice as
far, and writes that file (n draws at once are the same n draws one at a time, so the
batches do not matter).  A missing, unwritable or corrupt cache is simply a miss.
"""

from __future__ import annotations

import marshal
import os
import sys

FORMAT = "plant-noise-1"
STREAMS = 5                     # tones, accelerometer, pots 1-3: the order of ``spawn``
FIRST = 16 * 1024               # draws the first file holds (TEACH's routine: ~9,000 a pot)


def streams(seed):
    """The five generators of ``seed``: (tones, accelerometer, pot 1, pot 2, pot 3)."""
    import numpy as np
    return [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(STREAMS)]


def _numpy_stamp() -> str | None:
    """Size and mtime of numpy's version file and of numpy/random's files, without
    importing numpy (None when numpy is not found)."""
    from importlib.util import find_spec
    try:
        spec = find_spec("numpy")
    except (ImportError, ValueError):
        return None
    if spec is None or not spec.submodule_search_locations:
        return None
    root = list(spec.submodule_search_locations)[0]
    parts = []
    try:
        st = os.stat(os.path.join(root, "version.py"))
        parts.append(f"version.py:{st.st_size}:{st.st_mtime_ns}")
        with os.scandir(os.path.join(root, "random")) as it:
            for name, e in sorted((e.name, e) for e in it if e.is_file()):
                st = e.stat()
                parts.append(f"random/{name}:{st.st_size}:{st.st_mtime_ns}")
    except OSError:
        return None
    return ";".join(parts)


class PotNoise:
    """Pot ``index``'s (0-2) standard normal draws for ``seed``, in order, ``batch(n)`` at
    a time; from ``cache_dir`` when a run before drew them, else from numpy."""

    def __init__(self, seed, index: int, cache_dir=None):
        self.seed, self.index = seed, index
        self.used = 0                   # draws handed out
        self._rng = None                # the stream itself, when there is no cache
        self._cached = None             # the file's draws (a memoryview of doubles)
        self._key = None
        self._path = None
        if cache_dir is not None and type(seed) is int and seed >= 0:
            self._path = os.path.join(os.fspath(cache_dir),
                                      f"pot-noise-{seed}-{index}-{sys.byteorder}.marshal")

    def batch(self, n: int) -> list[float]:
        """The next ``n`` draws, oldest first."""
        if self._path is not None:
            if self._cached is None:
                self._cached = self._load()
            if self._path is not None:
                if self.used + n > len(self._cached):
                    self._extend(max(FIRST, 2 * len(self._cached), self.used + n))
                out = self._cached[self.used:self.used + n].tolist()
                self.used += n
                return out
        if self._rng is None:
            self._rng = streams(self.seed)[2 + self.index]
        self.used += n
        return self._rng.standard_normal(n).tolist()

    def _load(self):
        """The file's draws if its key is this one's; else none (and no file without numpy)."""
        none = memoryview(b"").cast("d")
        stamp = _numpy_stamp()
        if stamp is None:
            self._path = None
            return none
        self._key = (FORMAT, self.seed, self.index, stamp)
        try:
            with open(self._path, "rb") as f:
                key, raw = marshal.loads(f.read())
            if key == self._key and type(raw) is bytes and len(raw) % 8 == 0:
                return memoryview(raw).cast("d")
        except (OSError, ValueError, EOFError, TypeError):
            pass
        return none

    def _extend(self, n: int) -> None:
        """The stream's first ``n`` draws, made with numpy, kept and written to the file."""
        raw = streams(self.seed)[2 + self.index].standard_normal(n).tobytes()
        self._cached = memoryview(raw).cast("d")
        try:
            os.makedirs(os.path.dirname(self._path), exist_ok=True)
            tmp = f"{self._path}.{os.getpid()}.tmp"
            with open(tmp, "wb") as f:
                f.write(marshal.dumps((self._key, raw)))
            os.replace(tmp, self._path)
        except OSError:
            pass
