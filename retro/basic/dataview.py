"""A BASCOM program's data area as bytes, over the run's variables.

The compiled program's variables lie where BASCOM put them (``datalayout.py``, kept in
the compiled program's layout as ``items``: address, bytes, python name, type, kind).
The run keeps their values in its namespace; this view makes each address read and
write the value there: PEEK of VARPTR(X) gives X's bytes as they are now, a POKE
changes X, and an element past its array's end in unchecked code (no /D) is the
bytes of whatever BASCOM laid out there (tests/corpus/m7_errlist: A(7) of DIM A(5) is
the FOR's I).  Bytes of no variable (the FOR limits' and temporaries', the runtime's)
are kept here as written.
"""

from __future__ import annotations

from bisect import bisect_right

from ..numbers.values import SIZE, from_bytes, to_bytes


class DataView:
    """The data area from ``items`` (sorted by address) over the namespace ``ns``."""

    def __init__(self, items, ns: dict):
        self.items = [tuple(it) for it in items]
        self.starts = [it[0] for it in self.items]
        self.ns = ns
        self.lo = self.items[0][0] if self.items else 0
        self.hi = self.items[-1][0] + self.items[-1][1] if self.items else 0
        self.other: dict = {}           # address -> byte, where no variable is

    def holds(self, addr: int) -> bool:
        return self.lo <= addr < self.hi

    def _item(self, addr: int):
        k = bisect_right(self.starts, addr) - 1
        if k >= 0:
            it = self.items[k]
            if addr < it[0] + it[1]:
                return it
        return None

    def _unit(self, it, addr: int):
        """The value the byte at ``addr`` belongs to: (its first address, getter,
        setter, type), or None for bytes kept as written."""
        base, size, py, type_, kind = it
        if kind == "var" or kind == "for" and py in self.ns:
            ns = self.ns
            return base, (lambda: ns[py]), (lambda v: ns.__setitem__(py, v)), type_
        if kind == "array":
            arr = self.ns.get(py)
            if arr is None or arr.bounds is None:
                return None
            n = SIZE[type_]
            j = (addr - base) // n
            flat = arr.memory_index(j)
            if flat is None:
                return None
            data = arr.data
            return (base + j * n, (lambda: data[flat]),
                    (lambda v: data.__setitem__(flat, v)), type_)
        return None

    def read(self, addr: int, n: int = 1) -> bytes:
        out = bytearray()
        a = addr
        while a < addr + n:
            it = self._item(a)
            unit = self._unit(it, a) if it is not None else None
            if unit is None:
                out.append(self.other.get(a, 0))
                a += 1
                continue
            start, get, _set, type_ = unit
            img = _image(get(), type_)
            take = min(addr + n, start + len(img)) - a
            out += img[a - start:a - start + take]
            a += take
        return bytes(out)

    def write(self, addr: int, data: bytes) -> None:
        a = addr
        end = addr + len(data)
        while a < end:
            it = self._item(a)
            unit = self._unit(it, a) if it is not None else None
            if unit is None or unit[3] == "str":
                self.other[a] = data[a - addr]   # a string's descriptor: not its string
                a += 1
                continue
            start, get, put, type_ = unit
            img = bytearray(_image(get(), type_))
            take = min(end, start + len(img)) - a
            img[a - start:a - start + take] = data[a - addr:a - addr + take]
            put(from_bytes(bytes(img), type_))
            a += take

    # unchecked code's element past its array: the bytes at its address
    def element(self, arr_py: str, offset: int, type_: str, value=None, store=False):
        it = next((i for i in self.items if i[2] == arr_py and i[4] == "array"), None)
        if it is None:
            raise KeyError(arr_py)
        addr = it[0] + offset * SIZE[type_]
        if store:
            if type_ == "str":
                raise KeyError(arr_py)
            self.write(addr, to_bytes(value, type_))
            return None
        if type_ == "str":
            raise KeyError(arr_py)
        return from_bytes(self.read(addr, SIZE[type_]), type_)


def _image(value, type_: str) -> bytes:
    if type_ == "str":          # a descriptor: its length (the address not modelled)
        return bytes((len(value) & 0xFF, 0, 0))
    return to_bytes(value, type_)
