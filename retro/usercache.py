"""Where retro keeps what it derives once and reads back on later runs.

``$RETRO_CACHE_DIR``, else ``$XDG_CACHE_HOME/retro``, else ``~/.cache/retro``; never
inside the package.  ``RETRO_CACHE_DIR=off`` (or ``0``, ``none``) turns it off.  Two
things live there: compiled programs (``retro/basic/cache.py``) and the T-states of the
instructions the Python AXES/ADC08 name (``retro/machine/axes_hle.py``).  Each entry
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
    """``name:size:mtime`` of each file of ``retro/sub`` for which ``keep(path)`` holds."""
    parts = []
    for p in sorted((ROOT / sub).iterdir()):
        if keep(p):
            st = p.stat()
            parts.append(f"{sub}/{p.name}:{st.st_size}:{st.st_mtime_ns}")
    return parts
