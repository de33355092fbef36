"""BASIC arrays: DIM, automatic DIM 10 on first use, subscript checking per dialect.

MBASIC checks every subscript (``Subscript out of range``).  Code compiled by BASCOM
without /D does not: an element past the end is memory the real program would have
overwritten; we keep such elements aside so that the run goes on as it did, without
letting them alias other variables, unless the run has the compiled program's data
area (``dataview.py``, set as ``outside``): then the element is the bytes BASCOM laid
out there, the variables after the array (tests/corpus/m7_errlist).
"""

from __future__ import annotations

from math import prod

from . import memory
from .errors import BasicError

_ZERO = {"int": 0, "sng": 0.0, "str": ""}
ELEMENT_BYTES = {"int": 2, "sng": 4, "dbl": 8, "str": 3}
# MBASIC 5.21 under our ground truth's 62K CP/M says "29763 Bytes free" at start; what
# a program's arrays may take of it (one run at a time: Run resets "used")
MEMORY = {"free": 29763, "used": 0}


class BasicArray:
    __slots__ = ("name", "type", "bounds", "data", "zero", "checked", "stray", "strides", "lo",
                 "nbytes", "common", "outside", "made")

    def __init__(self, name: str, type_: str, zero, checked):
        self.name = name
        self.type = type_
        self.zero = zero
        self.checked = checked
        self.bounds: tuple[int, ...] | None = None
        self.data: list = []
        self.stray: dict = {}
        self.strides: tuple[int, ...] = ()
        self.lo = 0                  # OPTION BASE: the lowest subscript
        self.nbytes = 0
        self.common = False          # BASCOM: came through a CHAIN's COMMON, DIMmed
        self.outside = None          # BASCOM: the data area (dataview.DataView)
        self.made = 0                # MBASIC: the order the run made the arrays in

    def dim(self, bounds: tuple[int, ...]) -> None:
        if self.common and bounds == self.bounds:
            self.common = False      # the new program's own DIM of it: its data stay
            return
        if self.bounds is not None:
            raise BasicError("DD")
        if any(b < 0 for b in bounds):
            raise BasicError("FC")
        if self.checked:
            # MBASIC's array in memory: a size over 64K is a subscript out of range, one
            # over what is left, Out of memory (MEMORY: the bytes all arrays hold)
            nbytes = memory.array_bytes(self.name, self.type, bounds)
            if prod(b + 1 for b in bounds) * ELEMENT_BYTES[self.type] > 0xFFFF:
                raise BasicError("BS")
            room = MEMORY.get("room")      # MBASIC's run: string space counts too
            if not (room(nbytes) if room else MEMORY["used"] + nbytes <= MEMORY["free"]):
                raise BasicError("OM")
            MEMORY["used"] += nbytes
            self.nbytes = nbytes
            self.made = MEMORY["made"] = MEMORY.get("made", 0) + 1
        self.lay_out(bounds)

    def lay_out(self, bounds: tuple[int, ...]) -> None:
        """The array's elements for ``bounds``, all zero (BASCOM's compiler does this for
        each DIM; the checks are the compiler's)."""
        size = 1
        strides = []
        for b in reversed(bounds):
            strides.append(size)
            size *= b + 1
        self.bounds = bounds
        self.strides = tuple(reversed(strides))
        self.data = [self.zero] * size

    def erase(self) -> None:
        if self.bounds is None:
            raise BasicError("FC")
        self.bounds = None
        self.data = []
        self.stray = {}
        MEMORY["used"] -= self.nbytes
        self.nbytes = 0

    def _auto(self, n: int) -> None:
        self.dim((10,) * n)

    def _flat(self, subs: tuple[int, ...]) -> int | None:
        """The element's index in ``data``; None for an element past the bounds that
        unchecked (BASCOM) code reaches: it is kept in ``stray``."""
        if self.bounds is None:
            self._auto(len(subs))
        if len(subs) != len(self.bounds):
            raise BasicError("BS")
        flat = 0
        for s, b, k in zip(subs, self.bounds, self.strides):
            if not self.lo <= s <= b:
                if self.checked:
                    # MBASIC: a negative subscript is refused as it is made an integer;
                    # BASCOM's /D check calls it out of range too (measured: b6_dimneg)
                    raise BasicError("FC" if s < 0 and self.checked == "mbasic" else "BS")
                return self._alias(subs)
            flat += s * k
        return flat

    def _offset(self, subs: tuple[int, ...]) -> int:
        """The element's place in memory, in elements from the array's first (first
        subscript fastest), whatever the bounds."""
        offset, size = 0, 1
        for s, b in zip(subs, self.bounds):
            offset += (s - self.lo) * size
            size *= b + 1 - self.lo
        return offset

    def memory_index(self, j: int) -> int | None:
        """The index in ``data`` of the element ``j`` elements from the first in
        memory; None outside the array."""
        if self.bounds is None or not 0 <= j < len(self.data):
            return None
        flat = 0
        for b, k in zip(self.bounds, self.strides):
            n = b + 1 - self.lo
            flat += (j % n + self.lo) * k
            j //= n
        return flat

    def _alias(self, subs: tuple[int, ...]) -> int | None:
        """Unchecked code's element for subscripts out of their bounds: BASCOM lays an
        array out first subscript fastest, so an offset still inside the array is the
        element there (measured: T%(3,0,0) of DIM T%(2,3,4) is T%(0,1,0), m7_matrix3);
        None past either end (kept in ``stray``)."""
        offset, size = 0, 1
        for s, b in zip(subs, self.bounds):
            offset += (s - self.lo) * size
            size *= b + 1 - self.lo
        if not 0 <= offset < size:
            return None
        flat = 0
        for b, k in zip(self.bounds, self.strides):
            n = b + 1 - self.lo
            flat += (offset % n + self.lo) * k
            offset //= n
        return flat

    # one subscript: the common case, kept short
    def get1(self, i: int):
        b = self.bounds
        if b is not None and len(b) == 1 and self.lo <= i <= b[0]:
            return self.data[i]
        return self.get((i,))

    def set1(self, i: int, value) -> None:
        b = self.bounds
        if b is not None and len(b) == 1 and self.lo <= i <= b[0]:
            self.data[i] = value
            return
        self.set((i,), value)

    def slot1(self, i: int) -> int:
        """Where element ``i`` is in ``data``, checked (MBASIC's LET finds its target
        before it works out the value: tests/corpus/ng_exd_combo)."""
        b = self.bounds
        if b is not None and len(b) == 1 and self.lo <= i <= b[0]:
            return i
        return self._flat((i,))

    def slot(self, subs: tuple[int, ...]) -> int:
        return self._flat(subs)

    def get(self, subs: tuple[int, ...]):
        k = self._flat(subs)
        if k is None:
            if self.outside is not None:
                try:
                    return self.outside.element("a" + self.name, self._offset(subs),
                                                self.type)
                except KeyError:
                    pass
            return self.stray.get(subs, self.zero)
        return self.data[k]

    def set(self, subs: tuple[int, ...], value) -> None:
        k = self._flat(subs)
        if k is None:
            if self.outside is not None:
                try:
                    self.outside.element("a" + self.name, self._offset(subs), self.type,
                                         value, store=True)
                    return
                except KeyError:
                    pass
            self.stray[subs] = value
        else:
            self.data[k] = value


def held_strings(ns: dict, scalars: list[str]):
    """Each string the run's variables hold now, as ``(name, string)``: the string
    scalars ``scalars`` of the namespace ``ns``, then every element of its string
    arrays (name ``None``).  What both dialects' string spaces keep at a collection."""
    for py in scalars:
        yield py, ns[py]
    for v in ns.values():
        if isinstance(v, BasicArray) and v.type == "str":
            for e in v.data:
                yield None, e
