"""A number of any BASIC type as another type, and a variable's bytes in memory.

``to_s``, ``to_d``, ``to_i`` convert as BASIC-80's FRCSNG, FRCDBL and FRCINT do (CINT's
rounding, Overflow out of range).  ``to_bytes`` and ``from_bytes`` are a value's image
in the 8080's memory, as BASCOM passes a variable to CALL and VARPTR points at it:
integers 16-bit little-endian, singles and doubles in MBF (``mbf``).
"""

from __future__ import annotations

from . import mbf
from .fac import SZero

SIZE = {"int": 2, "sng": 4, "dbl": 8, "str": 3}     # bytes of a variable (a string: its
                                                     # descriptor, length and address)


def to_s(x):
    """Any number -> single."""
    t = type(x)
    if t is float or t is SZero:
        return x
    if t is int:
        return float(x)
    return mbf.d2s(x)


def to_d(x):
    """Any number -> double."""
    t = type(x)
    if t is int:
        return mbf.i2d(x)
    if t is float or t is SZero:
        return mbf.s2d(x)
    return x


def to_i(x):
    """Any number -> integer, rounding as CINT does (Overflow when out of range)."""
    t = type(x)
    if t is int:
        return x
    if t is float or t is SZero:
        return mbf.cint_s(x)
    return mbf.cint_d(x)


def to_bytes(value, type_: str) -> bytes:
    """The memory image of a numeric value as type ``type_`` ('int', 'sng', 'dbl')."""
    if type_ == "int":
        return (to_i(value) & 0xFFFF).to_bytes(2, "little")
    if type_ == "sng":
        return mbf.sng_to_bytes(to_s(value))
    if type_ == "dbl":
        return mbf.dbl_to_bytes(to_d(value))
    raise TypeError(f"no memory image of a {type_} value")


def from_bytes(raw: bytes, type_: str):
    """The value of a memory image (``to_bytes`` undone)."""
    if type_ == "int":
        v = int.from_bytes(raw, "little")
        return v - 0x10000 if v & 0x8000 else v
    if type_ == "sng":
        return mbf.sng_from_bytes(raw)
    return mbf.dbl_from_bytes(raw)
