"""Reading and checking plant/dino.toml: every constant of the plant, each with its source.

``load_config(path=None)`` reads the file (default: the dino.toml next to this module)
with tomllib, checks every field against the schema below and returns a ``Config``:
``cfg["axis1.fully_extended.zeta"]`` gives the value, ``cfg.source(...)`` its source.
A missing field, an unknown field, a wrong type or an impossible value (zeta >= 1 for
an underdamped mode, a negative stroke, a stroke the piston geometry cannot reach, ...)
raises ``PlantConfigError`` with a message that names the field.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

DEFAULT_PATH = Path(__file__).with_name("dino.toml")


class PlantConfigError(ValueError):
    """A parameter file the plant refuses; the message names the field."""


def _pos(v):
    return v > 0, "must be > 0"


def _nonneg(v):
    return v >= 0, "must be >= 0"


def _frac(v):
    return 0 < v < 1, "must be strictly between 0 and 1"


def _zeta(v):
    return 0 < v < 1, "is impossible: an underdamped mode needs 0 < zeta < 1"


def _sense(v):
    return v in (1, -1), "must be 1 or -1"


def _model(v):
    return v in ("second_order", "two_mass", "one_mass_zero"), \
        "must be 'second_order', 'two_mass' or 'one_mass_zero'"


def _any(v):
    return True, ""


NUM, BOOL, STR = (int, float), (bool,), (str,)

_PISTON = {"A_m": (NUM, _pos), "B_m": (NUM, _pos), "x_min_m": (NUM, _pos), "x_max_m": (NUM, _pos),
           "v_push_mps": (NUM, _pos), "v_pull_mps": (NUM, _pos), "dir1_extends": (BOOL, _any)}
_VALVE = {"t_open_s": (NUM, _pos), "t_close_s": (NUM, _pos), "t_reverse_s": (NUM, _pos),
          "min_pulse_s": (NUM, _pos)}
_POT = {"volts_per_deg": (NUM, _pos), "sense": (NUM, _sense)}
_ROTARY = {"rate_deg_s": (NUM, _pos), "min_deg": (NUM, _any), "max_deg": (NUM, _any),
           "dir1_positive": (BOOL, _any)}

SCHEMA: dict[str, tuple] = {
    "timing.loop_seconds": (NUM, _pos),
    "engine.geometry_substep_s": (NUM, _pos),
    **{f"axis1.piston.{k}": v for k, v in _PISTON.items()},
    **{f"axis1.valve.{k}": v for k, v in _VALVE.items()},
    **{f"axis1.pot.{k}": v for k, v in _POT.items()},
    "axis1.fully_extended.model": (STR, _model),
    "axis1.fully_extended.zeta": (NUM, _zeta),
    "axis1.fully_extended.wn": (NUM, _pos),
    **{f"axis1.fully_extended.{k}": (NUM, _pos)
       for k in ("J1", "J2", "k1", "k2", "beta1", "beta2")},
    "axis1.close_coupled.wn1": (NUM, _pos),
    "axis1.close_coupled.zeta1_open": (NUM, _zeta),
    "axis1.close_coupled.zeta1_closed": (NUM, _zeta),
    "axis1.close_coupled.wn2": (NUM, _pos),
    "axis1.close_coupled.zeta2_open": (NUM, _zeta),
    "axis1.close_coupled.zeta2_closed": (NUM, _zeta),
    "axis1.close_coupled.share2": (NUM, _frac),
    "axis1.payload.mass_kg": (NUM, _nonneg),
    "axis1.payload.arm_inertia_kg_m2": (NUM, _pos),
    **{f"axis{a}.{part}.{k}": v for a in (2, 3)
       for part, fields in (("piston", _PISTON), ("valve", _VALVE), ("pot", _POT))
       for k, v in fields.items()},
    **{f"axis{a}.{k}": v for a in (4, 5) for k, v in _ROTARY.items()},
    "kinematics.r0_m": (NUM, _nonneg),
    "kinematics.upper_arm_m": (NUM, _pos),
    "kinematics.forearm_m": (NUM, _pos),
    "pots.noise_v_rms": (NUM, _nonneg),
    "accelerometer.volts_per_g": (NUM, _pos),
    "accelerometer.bias_v": (NUM, _any),
    "accelerometer.bias_v_per_m": (NUM, _any),
    "accelerometer.ref_radius_m": (NUM, _pos),
    "accelerometer.pump_hz": (NUM, _pos),
    "accelerometer.pump_g": (NUM, _nonneg),
    "accelerometer.ripple_hz": (NUM, _pos),
    "accelerometer.ripple_g": (NUM, _nonneg),
    "accelerometer.noise_g_rms": (NUM, _nonneg),
    "integrators.velocity_gain_per_s": (NUM, _pos),
    "integrators.position_gain_per_s": (NUM, _pos),
    "integrators.offset_v": (NUM, _any),
    "integrators.manual_correction_v": (NUM, _any),
    "integrators.limit_v": (NUM, _pos),
}


class Config:
    """The checked constants: ``cfg[field]`` -> value, ``cfg.source(field)`` -> its source."""

    def __init__(self, values: dict, sources: dict, path: Path | None):
        self._values = values
        self._sources = sources
        self.path = path

    def __getitem__(self, field: str):
        return self._values[field]

    def source(self, field: str) -> str:
        return self._sources[field]

    def fields(self) -> list[str]:
        return list(self._values)

    def replace(self, **changes) -> Config:
        """A copy with some values changed (keys use '__' for '.'), checked again."""
        values = dict(self._values)
        for k, v in changes.items():
            values[k.replace("__", ".")] = v
        return _check(values, dict(self._sources), self.path)


def _flatten(table: dict, prefix: str, out: dict, where) -> None:
    for key, item in table.items():
        name = f"{prefix}{key}"
        if isinstance(item, dict) and "value" not in item:
            _flatten(item, name + ".", out, where)
        else:
            out[name] = item


def load_config(path=None, cache_dir=None) -> Config:
    """The checked constants of ``path`` (default: plant/dino.toml).  With ``cache_dir``
    (retro passes the user's cache) the parsed file is kept there as ``marshal`` under
    the file's path, size and mtime, and read back while they are the same: importing
    tomllib and parsing dino.toml cost 35 M instructions of every ``retro run`` on the
    arm.  What is read back is checked as a freshly parsed file is."""
    p = Path(path) if path is not None else DEFAULT_PATH
    data = _cached(p, cache_dir) if cache_dir is not None else None
    if data is None:
        import tomllib
        try:
            with open(p, "rb") as f:
                data = tomllib.load(f)
        except FileNotFoundError:
            raise PlantConfigError(f"{p}: no such parameter file") from None
        except tomllib.TOMLDecodeError as e:
            raise PlantConfigError(f"{p}: not valid TOML: {e}") from None
        if cache_dir is not None:
            _keep(p, cache_dir, data)
    return config_from_dict(data, p)


_FORMAT = "plant-config-1"


def _cache_key(p: Path, cache_dir):
    """(the file in ``cache_dir``, the key it must hold), or None if ``p`` cannot be stat'ed."""
    import zlib
    try:
        st = os.stat(p)
    except OSError:
        return None
    where = os.path.abspath(p)
    key = (_FORMAT, where, st.st_size, st.st_mtime_ns)
    name = f"plant-config-{zlib.crc32(where.encode('utf-8', 'surrogatepass')):08x}.marshal"
    return os.path.join(os.fspath(cache_dir), name), key


def _cached(p: Path, cache_dir) -> dict | None:
    import marshal
    found = _cache_key(p, cache_dir)
    if found is None:
        return None
    try:
        with open(found[0], "rb") as f:
            key, data = marshal.loads(f.read())
    except (OSError, ValueError, EOFError, TypeError):
        return None
    return data if key == found[1] and isinstance(data, dict) else None


def _keep(p: Path, cache_dir, data: dict) -> None:
    import marshal
    found = _cache_key(p, cache_dir)
    if found is None:
        return
    try:
        blob = marshal.dumps((found[1], data))
        os.makedirs(os.fspath(cache_dir), exist_ok=True)
        tmp = f"{found[0]}.{os.getpid()}.tmp"
        with open(tmp, "wb") as f:
            f.write(blob)
        os.replace(tmp, found[0])
    except (OSError, ValueError):       # a value marshal cannot hold: no cache
        pass


def config_from_dict(data: dict, path: Path | None = None) -> Config:
    flat: dict = {}
    _flatten(data, "", flat, path)
    values, sources = {}, {}
    for name, item in flat.items():
        if name not in SCHEMA:
            raise PlantConfigError(f"{name}: unknown field")
        if not isinstance(item, dict) or "value" not in item:
            raise PlantConfigError(f"{name}: must be a table {{ value = ..., source = \"...\" }}")
        src = item.get("source")
        if not isinstance(src, str) or not src.strip():
            raise PlantConfigError(f"{name}: has no source (say where the value comes from, "
                                   f"or 'assumed, because ...')")
        values[name] = item["value"]
        sources[name] = src
    return _check(values, sources, path)


def _check(values: dict, sources: dict, path) -> Config:
    for name, (types, check) in SCHEMA.items():
        if name not in values:
            raise PlantConfigError(f"{name}: missing")
        v = values[name]
        if types is NUM and (isinstance(v, bool) or not isinstance(v, NUM)):
            raise PlantConfigError(f"{name}: {v!r} is not a number")
        if types is not NUM and not isinstance(v, types):
            raise PlantConfigError(f"{name}: {v!r} must be a {types[0].__name__}")
        if types is NUM and not math.isfinite(v):
            raise PlantConfigError(f"{name}: {v!r} is not finite")
        ok, why = check(v)
        if not ok:
            raise PlantConfigError(f"{name}: {v!r} {why}")
    for a in (1, 2, 3):
        p = f"axis{a}.piston."
        A, B, lo, hi = (values[p + k] for k in ("A_m", "B_m", "x_min_m", "x_max_m"))
        if not lo < hi:
            raise PlantConfigError(f"{p}x_max_m: {hi!r} must exceed x_min_m ({lo!r}): a stroke "
                                   f"must be positive")
        if lo <= abs(A - B):
            raise PlantConfigError(f"{p}x_min_m: {lo!r} is impossible: the triangle A, B, x needs "
                                   f"x > |A-B| = {abs(A - B):.4g}")
        if hi >= A + B:
            raise PlantConfigError(f"{p}x_max_m: {hi!r} is impossible: the triangle A, B, x needs "
                                   f"x < A+B = {A + B:.4g}")
    for a in (4, 5):
        if not values[f"axis{a}.min_deg"] < values[f"axis{a}.max_deg"]:
            raise PlantConfigError(f"axis{a}.max_deg: must exceed axis{a}.min_deg")
    for a in (1, 2, 3):
        if values[f"axis{a}.valve.min_pulse_s"] >= values[f"axis{a}.valve.t_open_s"]:
            raise PlantConfigError(f"axis{a}.valve.min_pulse_s: must be shorter than t_open_s")
    return Config(values, sources, path)
