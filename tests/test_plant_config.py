"""plant/dino.toml: every constant has a source; bad files are refused, naming the field."""

import tomllib

import pytest

from plant import PlantConfigError, load_config
from plant.config import DEFAULT_PATH, SCHEMA, config_from_dict


def raw():
    with open(DEFAULT_PATH, "rb") as f:
        return tomllib.load(f)


def test_default_loads_and_every_field_has_a_source():
    cfg = load_config()
    assert set(cfg.fields()) == set(SCHEMA)
    for name in cfg.fields():
        src = cfg.source(name)
        assert src.startswith(("report", "fit", "assumed", "TEACH")), (name, src)


def refused(data, *words):
    with pytest.raises(PlantConfigError) as e:
        config_from_dict(data)
    for w in words:
        assert w in str(e.value)
    return str(e.value)


def test_zeta_of_one_is_refused():
    d = raw()
    d["axis1"]["fully_extended"]["zeta"]["value"] = 1.0
    refused(d, "axis1.fully_extended.zeta", "underdamped")


def test_close_coupled_zeta_above_one_is_refused():
    d = raw()
    d["axis1"]["close_coupled"]["zeta2_closed"]["value"] = 1.7
    refused(d, "axis1.close_coupled.zeta2_closed")


def test_negative_stroke_is_refused():
    d = raw()
    d["axis2"]["piston"]["x_max_m"]["value"] = 0.21          # below x_min_m = 0.22
    refused(d, "axis2.piston.x_max_m", "stroke")


def test_impossible_geometry_is_refused():
    d = raw()
    d["axis3"]["piston"]["x_max_m"]["value"] = 0.9           # longer than A + B
    refused(d, "axis3.piston.x_max_m", "A+B")


def test_negative_speed_is_refused():
    d = raw()
    d["axis1"]["piston"]["v_pull_mps"]["value"] = -0.03
    refused(d, "axis1.piston.v_pull_mps")


def test_missing_value_is_refused():
    d = raw()
    del d["axis1"]["fully_extended"]["wn"]
    refused(d, "axis1.fully_extended.wn", "missing")


def test_missing_source_is_refused():
    d = raw()
    d["accelerometer"]["pump_hz"] = {"value": 29.0}
    refused(d, "accelerometer.pump_hz", "source")


def test_unknown_field_and_wrong_type_are_refused():
    d = raw()
    d["axis1"]["valve"]["spool_colour"] = {"value": 1, "source": "assumed"}
    refused(d, "axis1.valve.spool_colour", "unknown")
    d = raw()
    d["timing"]["loop_seconds"]["value"] = "fast"
    refused(d, "timing.loop_seconds", "not a number")
    d = raw()
    d["axis1"]["fully_extended"]["model"]["value"] = "three_mass"
    refused(d, "axis1.fully_extended.model")


def test_file_errors(tmp_path):
    with pytest.raises(PlantConfigError, match="no such"):
        load_config(tmp_path / "nothing.toml")
    p = tmp_path / "bad.toml"
    p.write_text("[timing\n")
    with pytest.raises(PlantConfigError, match="TOML"):
        load_config(p)


def test_replace_is_checked_too():
    with pytest.raises(PlantConfigError, match="axis1.fully_extended.zeta"):
        load_config().replace(axis1__fully_extended__zeta=1.2)


def test_the_parsed_file_kept_in_a_cache_is_the_file(tmp_path):
    import os
    import shutil

    import plant.config as config
    cache = tmp_path / "cache"
    toml = tmp_path / "arm.toml"
    shutil.copy(DEFAULT_PATH, toml)
    plain = load_config(toml)
    first = load_config(toml, cache_dir=cache)           # parsed, then kept
    assert len(list(cache.iterdir())) == 1
    again = load_config(toml, cache_dir=cache)           # read back
    for cfg in (first, again):
        assert [(f, cfg[f], cfg.source(f)) for f in cfg.fields()] == \
            [(f, plain[f], plain.source(f)) for f in plain.fields()]
    # an edited file (another size or time) is parsed again, never the stale entry
    text = toml.read_text().replace("value = 0.005", "value = 0.006", 1)
    assert text != toml.read_text()
    toml.write_text(text)
    st = os.stat(toml)
    os.utime(toml, ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000))
    assert [load_config(toml, cache_dir=cache)[f] for f in plain.fields()] == \
        [load_config(toml)[f] for f in plain.fields()]
    # a corrupt entry is a miss; a refused file is refused with a cache too
    (entry,) = cache.iterdir()
    entry.write_bytes(b"not marshal")
    assert load_config(toml, cache_dir=cache)["timing.loop_seconds"] == \
        load_config(toml)["timing.loop_seconds"]
    with pytest.raises(PlantConfigError):
        load_config(tmp_path / "none.toml", cache_dir=cache)
    assert config._cached(toml, tmp_path / "no such folder") is None
