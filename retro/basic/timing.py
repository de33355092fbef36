"""Timing profiles: what each BASIC construct costs in 8080 T-states, as data.

The numbers live in ``retro/data/timing.csv`` with their source, one row per
(profile, construct); this module only reads them.  Every run needs them (the cost
tables are made from them at import), so the costs read are kept in the user's cache
(``retro/usercache.py``) under the CSV's size and time: reading the 286 rows of 35 KB
took 5 M instructions of each start-up, the kept table's ``marshal`` a tenth of that.
"""

from __future__ import annotations

import marshal
import os
import zlib
from functools import cache

from ..hardware import data_rows

PROFILES = {"bascom": "bascom-5.30a", "mbasic": "mbasic-5.21"}
_FORMAT = "retro-timing-1"


class Profile:
    def __init__(self, name: str, costs: dict[str, int], sources: dict[str, str] | None = None):
        self.name = name
        self.costs = costs
        self._sources = sources

    @property
    def sources(self) -> dict[str, str]:
        """Each construct's source (read from the CSV when asked: the cache holds costs)."""
        if self._sources is None:
            self._sources = {row["construct"]: row["source"] for row in data_rows("timing.csv")
                             if row["profile"] == self.name}
        return self._sources

    def __getitem__(self, construct: str) -> int:
        """Cost of a construct; an unlisted one costs the profile's 'other'."""
        return self.costs.get(construct, self.costs.get("other", 0))


def _read() -> dict[str, dict[str, int]]:
    table: dict[str, dict[str, int]] = {}
    for row in data_rows("timing.csv"):
        table.setdefault(row["profile"], {})[row["construct"]] = int(row["tstates"])
    return table


@cache
def _table() -> dict[str, dict[str, int]]:
    """Every profile's costs by construct: the user cache's copy while it was made from
    this very CSV (its name, size and mtime in the key), else the CSV read and kept."""
    from ..usercache import directory, stamp

    where = directory()
    if where is None:
        return _read()
    key = ";".join([_FORMAT] + stamp("data", lambda name: name == "timing.csv"))
    path = os.path.join(where, f"timing-{zlib.crc32(key.encode()):08x}.marshal")
    try:
        with open(path, "rb") as f:
            stored, table = marshal.loads(f.read())
        if stored == key:
            return table
    except Exception:          # noqa: BLE001 -- missing or unreadable: read the CSV
        pass
    table = _read()
    try:
        os.makedirs(where, exist_ok=True)
        part = f"{path}.{os.getpid()}"
        with open(part, "wb") as f:
            f.write(marshal.dumps((key, table)))
        os.replace(part, path)              # atomic: a concurrent reader sees all or nothing
    except OSError:
        pass
    return table


@cache
def load(name: str) -> Profile:
    name = PROFILES.get(name, name)
    costs = _table().get(name)
    if not costs:
        raise KeyError(f"no timing profile {name!r}")
    return Profile(name, dict(costs))
