"""Where retro keeps what it derives once and reads back on later runs.

``$RETRO_CACHE_DIR``, else ``$XDG_CACHE_HOME/retro``, else ``~/.cache/retro``; never
inside the package.  ``RETRO_CACHE_DIR=off`` (or ``0``, ``none``) turns it off.  What
lives there: compiled programs (``retro/basic/cache.py``), the T-states of the
instructions the Python AXES/ADC08 name (``retro/machine/axes_hle.py``), the 8080
core's generated handlers (``retro/machine/i8080_template.py``), the timing profiles'
costs (``retro/basic/timing.py``) and the arm's pot noise draws (``plant/noise.py``,
keyed on numpy's files; the plant is handed the folder by ``retro/runspec.py``).  Each entry
holds a key made from the sizes and times of the files it was derived from
(``stamp``), so an edited retro never reads a stale one.
"""

from __future__ import annotations

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parent          # the retro package


def directory() -> Path | None:
    env = os.environ.get("RETRO_CACHE_DIR")
    if env:
        return None if env.lower() in ("off", "0", "none") else Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "retro"


def stamp(sub: str, keep) -> list[str]:
    """``sub/name:size:mtime`` of each file of ``retro/sub`` whose name ``keep(name)``
    accepts, by name (os.scandir: no Path per file, every start-up stamps ~100)."""
    parts = []
    with os.scandir(ROOT / sub) as it:
        entries = sorted((e.name, e) for e in it if keep(e.name))
    for name, e in entries:
        st = e.stat()
        parts.append(f"{sub}/{name}:{st.st_size}:{st.st_mtime_ns}")
    return parts
