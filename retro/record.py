"""Plain records for the classes ``retro run`` makes at start-up, without ``dataclasses``.

Importing ``dataclasses`` (it imports ``inspect``, and with it ``ast``, ``dis`` and
``tokenize``) and generating each class's methods cost about 30 M instructions and
3 M more per class (callgrind; ``python -c pass`` is 142 M), a third of retro's
start-up with its 16 such classes.  A ``Record`` subclass writes its ``__init__`` by
hand and names its ``_fields``; ``repr`` and ``==`` are those a dataclass would have
(the fields in order; equal when of the same class with equal fields), and, as for
a dataclass with ``eq``, instances are not hashable.
"""

from __future__ import annotations


class Record:
    """``repr`` and ``==`` over ``_fields`` (a subclass's fields, in order)."""

    __slots__ = ()
    _fields: tuple[str, ...] = ()

    def __repr__(self) -> str:
        inner = ", ".join(f"{f}={getattr(self, f)!r}" for f in self._fields)
        return f"{type(self).__qualname__}({inner})"

    def __eq__(self, other):
        if other.__class__ is not self.__class__:
            return NotImplemented
        return (tuple(getattr(self, f) for f in self._fields)
                == tuple(getattr(other, f) for f in self._fields))

    __hash__ = None       # mutable and compared by value, as a dataclass with eq
